// RobotView: the Qt3D implementation of SceneView, a Qt3DWindow inside a widget container.
#pragma once

#include <QKeyEvent>
#include <QPointF>
#include <QWidget>
#include <QWindow>
#include <map>
#include <memory>
#include <string>

#include "core/render/authoring_view.h"
#include "widgets/robot_view/robot_view_interface.h"

namespace Qt3DCore {
class QEntity;
class QTransform;
}  // namespace Qt3DCore
namespace Qt3DExtras {
class QOrbitCameraController;
class Qt3DWindow;
}  // namespace Qt3DExtras
namespace Qt3DRender {
class QMaterial;
class QRenderCapture;
}  // namespace Qt3DRender

namespace sb {

class RobotView : public QWidget, public SceneView {
    Q_OBJECT

public:
    explicit RobotView(QWidget* parent = nullptr);
    ~RobotView() override;

    QWidget* widget() override { return this; }
    void setScene(const SceneDescription& scene) override;
    void setCamera(const Camera& camera) override;
    Camera camera() const override;
    void showPreset(CameraPreset preset) override;
    void captureFrame(std::function<void(const QImage&)> done) override;

    // How many drawables, polylines and tubes are on screen (for tests and the status bar).
    int drawnItems() const;

    // While set, a left press whose ray `press` accepts (a handle under the pointer) drags that
    // instead of moving the camera: `move` gets the ray of every later position, `release`
    // follows. Rays are in the world frame (core/render/authoring_view.h).
    struct Dragger {
        std::function<bool(const Ray&)> press;
        std::function<void(const Ray&)> move;
        std::function<void()> release;
    };
    void setDragger(Dragger dragger) { dragger_ = std::move(dragger); }
    // The Qt3D window inside (tests send it mouse events).
    QWindow* surface() const;
    // The ray through a point of the 3D window (its own coordinates, in pixels).
    Ray rayAt(const QPointF& point) const;

signals:
    // Space, Left, Right, Home or End pressed while the 3D window has the keyboard (its own
    // camera keys are the others): the timeline's keys, for whoever plays the view.
    void timelineKey(QKeyEvent* event);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Item;
    struct Path;

    void updateDrawable(const Drawable& d);
    void updatePath(const std::string& id, const std::vector<Eigen::Vector3d>& points,
                    const std::vector<double>& radii, const Rgba& color, bool tube);
    Qt3DRender::QMaterial* makeMaterial(const Rgba& color, bool lit, Qt3DCore::QEntity* owner);

    bool dragEvent(QEvent* event);

    Qt3DExtras::Qt3DWindow* window_;
    Qt3DExtras::QOrbitCameraController* controller_;
    Dragger dragger_;
    bool dragging_ = false;
    Qt3DCore::QEntity* root_;   // z-up world, turned into Qt3D's y-up frame
    Qt3DCore::QEntity* world_;  // what the description holds lives under here
    Qt3DRender::QRenderCapture* capture_;
    std::map<std::string, std::unique_ptr<Item>> items_;
    std::map<std::string, std::unique_ptr<Path>> paths_;
    Eigen::AlignedBox3d bounds_;
};

}  // namespace sb
