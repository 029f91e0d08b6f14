// The 3D view of the kitchen and the robot drawn in it: the view is created with the first use
// (Qt3D is costly), the robot is read on a worker thread, and View > Camera moves the camera.
#pragma once

#include <QList>
#include <QObject>
#include <memory>
#include <optional>

#include "core/sim/scene.h"
#include "widgets/robot_view/robot_load_task.h"
#include "widgets/shell/background_work.h"

class QAction;
class QMenu;
class QStackedWidget;

namespace sb {

class ProjectHost;
class RobotViewPanel;

class RobotViewController : public QObject {
    Q_OBJECT

public:
    // The view goes into `center` when first shown.
    RobotViewController(ProjectHost& host, QStackedWidget* center);

    // The kitchen view at rest, created on first use, brought to the front.
    RobotViewPanel* show();
    // show(), with the kitchen in its initial state and no replay.
    void showAtRest();
    RobotViewPanel* panel() const { return panel_; }  // null until first shown
    // The default kitchen the view shows (read on first use).
    const KitchenScene& scene() const;

    // Reads the robot and its meshes with the package search paths of the settings; robotLoaded
    // follows. On success it is drawn and remembered for the next start; on failure the robot
    // drawn stays, and with none yet the bundled UR10 stands in. `file` empty: the bundled UR10.
    // `show` opens the 3D view when done.
    void loadRobot(const QString& file, bool show);
    bool isLoading() const { return work_.isRunning(); }
    // The robot replays use; null until the first load finished.
    std::shared_ptr<const RobotModel> robot() const { return robot_; }
    void loadRobotWithDialog(QWidget* parent);
    void reloadForNewPackagePaths();

    // File > Load robot (URDF), Use bundled UR10.
    QList<QAction*> createFileActions();
    // View > Camera: presets, enabled once the view exists.
    void addCameraMenu(QMenu* view);

signals:
    void robotLoaded(bool ok);

private:
    void startLoad(const QString& file);
    void finishLoad(const RobotLoadOutcome& outcome);
    void updateStatus();

    ProjectHost& host_;
    QStackedWidget* center_;
    RobotViewPanel* panel_ = nullptr;
    mutable std::optional<KitchenScene> scene_;
    std::shared_ptr<const RobotModel> robot_;
    bool bundled_ = true;
    bool showWhenLoaded_ = false;  // a load the user asked for opens the 3D view when done
    QString failure_;              // why the last load failed, shown until one succeeds
    bool fallback_ = false;        // the bundled robot is loading because the asked one failed
    QString loadingFile_;          // the file being loaded, for the status strip
    QList<QAction*> cameraActions_;
    BackgroundWork work_{this};  // last: stopped first when the controller goes
};

}  // namespace sb
