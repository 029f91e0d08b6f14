// Qt3D drawing of scene descriptions: one entity per drawable, moved in place between frames.
#include "widgets/robot_view/robot_view.h"

#include <QMouseEvent>
#include <QVBoxLayout>
#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QGeometry>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QForwardRenderer>
#include <Qt3DExtras/QOrbitCameraController>
#include <Qt3DExtras/QPhongAlphaMaterial>
#include <Qt3DExtras/QPhongMaterial>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QDirectionalLight>
#include <Qt3DRender/QEffect>
#include <Qt3DRender/QFilterKey>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QGraphicsApiFilter>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QRenderSettings>
#include <Qt3DRender/QShaderProgram>
#include <Qt3DRender/QTechnique>
#include <cstring>

namespace sb {
namespace {

// World (z up) to Qt3D's camera conventions (y up): a turn of -90 degrees about x.
QVector3D toQt(const Eigen::Vector3d& v) {
    return {static_cast<float>(v.x()), static_cast<float>(v.z()), static_cast<float>(-v.y())};
}
Eigen::Vector3d fromQt(const QVector3D& v) { return {v.x(), -v.z(), v.y()}; }

QColor qtColor(const Rgba& c) { return QColor::fromRgbF(c[0], c[1], c[2], c[3]); }

QMatrix4x4 qtMatrix(const Eigen::Isometry3d& pose) {
    const Eigen::Matrix4f m = pose.matrix().cast<float>();
    QMatrix4x4 q;
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) q(r, c) = m(r, c);
    }
    return q;
}

Qt3DCore::QAttribute* attribute(Qt3DCore::QGeometry* g, Qt3DCore::QBuffer* buffer,
                                const QString& name, uint offset, uint count) {
    auto* a = new Qt3DCore::QAttribute(g);
    a->setName(name);
    a->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
    a->setVertexBaseType(Qt3DCore::QAttribute::Float);
    a->setVertexSize(3);
    a->setBuffer(buffer);
    a->setByteStride(6 * sizeof(float));
    a->setByteOffset(offset);
    a->setCount(count);
    g->addAttribute(a);
    return a;
}

// Interleaved positions and normals, plus indices when the primitive uses them.
Qt3DRender::QGeometryRenderer* makeRenderer(const TriangleMesh& mesh,
                                            Qt3DRender::QGeometryRenderer::PrimitiveType type,
                                            Qt3DCore::QNode* parent) {
    auto* renderer = new Qt3DRender::QGeometryRenderer(parent);
    auto* geometry = new Qt3DCore::QGeometry(renderer);
    QByteArray vertices(static_cast<qsizetype>(mesh.vertices.size() * 6 * sizeof(float)),
                        Qt::Uninitialized);
    auto* out = reinterpret_cast<float*>(vertices.data());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        std::memcpy(out + 6 * i, mesh.vertices[i].data(), 3 * sizeof(float));
        std::memcpy(out + 6 * i + 3, mesh.normals[i].data(), 3 * sizeof(float));
    }
    auto* vertexBuffer = new Qt3DCore::QBuffer(geometry);
    vertexBuffer->setData(vertices);
    const auto count = static_cast<uint>(mesh.vertices.size());
    geometry->setBoundingVolumePositionAttribute(attribute(
        geometry, vertexBuffer, Qt3DCore::QAttribute::defaultPositionAttributeName(), 0, count));
    attribute(geometry, vertexBuffer, Qt3DCore::QAttribute::defaultNormalAttributeName(),
              3 * sizeof(float), count);
    if (!mesh.indices.empty()) {
        QByteArray indices(reinterpret_cast<const char*>(mesh.indices.data()),
                           static_cast<qsizetype>(mesh.indices.size() * sizeof(std::uint32_t)));
        auto* indexBuffer = new Qt3DCore::QBuffer(geometry);
        indexBuffer->setData(indices);
        auto* index = new Qt3DCore::QAttribute(geometry);
        index->setAttributeType(Qt3DCore::QAttribute::IndexAttribute);
        index->setVertexBaseType(Qt3DCore::QAttribute::UnsignedInt);
        index->setBuffer(indexBuffer);
        index->setCount(static_cast<uint>(mesh.indices.size()));
        geometry->addAttribute(index);
    }
    renderer->setGeometry(geometry);
    renderer->setPrimitiveType(type);
    return renderer;
}

// A line strip as a "mesh" without indices; the normal is unused (the line is unlit).
TriangleMesh lineStrip(const std::vector<Eigen::Vector3d>& points) {
    TriangleMesh m;
    for (const Eigen::Vector3d& p : points) {
        m.vertices.push_back(p.cast<float>());
        m.normals.push_back(Eigen::Vector3f::UnitZ());
    }
    return m;
}

// The two directional lights of the view (world frame, z up), also used by the lit material.
const Eigen::Vector3d kKeyLight(0.4, 0.3, -1.0);
constexpr float kKeyIntensity = 0.8F;
const Eigen::Vector3d kFillLight(0.8, -0.6, -0.2);
constexpr float kFillIntensity = 0.45F;

// Opaque lit surfaces are shaded per vertex: with directional lights and no specular term a flat
// face comes out exactly as with Qt3D's per-pixel Phong, and llvmpipe spends most of a frame in
// fragment shading, so this is what makes playback fast on a software renderer.
constexpr const char* kGouraudVertex150 = R"(#version 150 core
in vec3 vertexPosition;
in vec3 vertexNormal;
out vec3 color;
uniform mat4 modelViewProjection;
uniform mat3 modelNormalMatrix;
uniform vec3 ambient;
uniform vec3 diffuse;
uniform vec3 keyDirection;
uniform vec3 fillDirection;
uniform float keyIntensity;
uniform float fillIntensity;
void main() {
    vec3 n = normalize(modelNormalMatrix * vertexNormal);
    float light = keyIntensity * max(dot(n, -keyDirection), 0.0) +
                  fillIntensity * max(dot(n, -fillDirection), 0.0);
    color = ambient + diffuse * light;
    gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
}
)";
constexpr const char* kGouraudFragment150 = R"(#version 150 core
in vec3 color;
out vec4 fragColor;
void main() { fragColor = vec4(color, 1.0); }
)";

Qt3DRender::QMaterial* gouraudMaterial(const QColor& c, Qt3DCore::QNode* owner) {
    auto* material = new Qt3DRender::QMaterial(owner);
    auto* effect = new Qt3DRender::QEffect(material);
    auto* technique = new Qt3DRender::QTechnique(effect);
    technique->graphicsApiFilter()->setApi(Qt3DRender::QGraphicsApiFilter::OpenGL);
    technique->graphicsApiFilter()->setProfile(Qt3DRender::QGraphicsApiFilter::CoreProfile);
    technique->graphicsApiFilter()->setMajorVersion(3);
    technique->graphicsApiFilter()->setMinorVersion(2);
    auto* key = new Qt3DRender::QFilterKey(technique);
    key->setName(QStringLiteral("renderingStyle"));  // what QForwardRenderer draws
    key->setValue(QStringLiteral("forward"));
    technique->addFilterKey(key);
    auto* pass = new Qt3DRender::QRenderPass(technique);
    auto* program = new Qt3DRender::QShaderProgram(pass);
    program->setVertexShaderCode(kGouraudVertex150);
    program->setFragmentShaderCode(kGouraudFragment150);
    pass->setShaderProgram(program);
    technique->addRenderPass(pass);
    effect->addTechnique(technique);
    material->setEffect(effect);
    const QColor ambient = c.darker(300);
    auto param = [material](const char* name, const QVariant& value) {
        material->addParameter(new Qt3DRender::QParameter(QString::fromLatin1(name), value));
    };
    param("ambient", QVector3D(ambient.redF(), ambient.greenF(), ambient.blueF()));
    param("diffuse", QVector3D(c.redF(), c.greenF(), c.blueF()));
    param("keyDirection", toQt(kKeyLight.normalized()));
    param("fillDirection", toQt(kFillLight.normalized()));
    param("keyIntensity", kKeyIntensity);
    param("fillIntensity", kFillIntensity);
    return material;
}

void addLight(Qt3DCore::QEntity* parent, const Eigen::Vector3d& direction, float intensity) {
    auto* entity = new Qt3DCore::QEntity(parent);
    auto* light = new Qt3DRender::QDirectionalLight(entity);
    light->setWorldDirection(toQt(direction.normalized()));
    light->setIntensity(intensity);
    entity->addComponent(light);
}

}  // namespace

struct RobotView::Item {
    Qt3DCore::QEntity* entity = nullptr;
    Qt3DCore::QTransform* transform = nullptr;
    Qt3DRender::QGeometryRenderer* renderer = nullptr;
    Qt3DRender::QMaterial* material = nullptr;
    DrawShape shape;
    Rgba color{};
};

struct RobotView::Path {
    Qt3DCore::QEntity* entity = nullptr;
    std::vector<Eigen::Vector3d> points;
    std::vector<double> radii;
    Rgba color{};
};

RobotView::RobotView(QWidget* parent) : QWidget(parent) {
    // Qt3D picks its renderer when the window's aspect engine starts; the RHI one is not
    // reliable on llvmpipe under Xvfb.
    if (!qEnvironmentVariableIsSet("QT3D_RENDERER")) qputenv("QT3D_RENDERER", "opengl");
    window_ = new Qt3DExtras::Qt3DWindow();
    window_->defaultFrameGraph()->setClearColor(QColor(236, 239, 243));
    window_->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::OnDemand);

    // The capture node wraps the default frame graph, so captures show what is on screen.
    capture_ = new Qt3DRender::QRenderCapture();
    window_->activeFrameGraph()->setParent(capture_);
    window_->setActiveFrameGraph(capture_);

    root_ = new Qt3DCore::QEntity();
    world_ = new Qt3DCore::QEntity(root_);
    auto* turn = new Qt3DCore::QTransform(world_);
    turn->setRotationX(-90.0F);
    world_->addComponent(turn);
    addLight(world_, kKeyLight, kKeyIntensity);
    addLight(world_, kFillLight, kFillIntensity);

    Qt3DRender::QCamera* cam = window_->camera();
    cam->lens()->setPerspectiveProjection(45.0F, 4.0F / 3.0F, 0.02F, 50.0F);
    controller_ = new Qt3DExtras::QOrbitCameraController(root_);
    controller_->setCamera(cam);
    controller_->setLinearSpeed(2.0F);
    controller_->setLookSpeed(180.0F);
    controller_->setZoomInLimit(0.1F);
    window_->setRootEntity(root_);
    setCamera(Camera{});
    window_->installEventFilter(this);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    QWidget* container = QWidget::createWindowContainer(window_, this);
    container->setMinimumSize(320, 240);
    container->setFocusPolicy(Qt::ClickFocus);
    layout->addWidget(container);
}

// The container owns the window, which owns the root entity; items are entities under world_.
RobotView::~RobotView() = default;

Qt3DRender::QMaterial* RobotView::makeMaterial(const Rgba& color, bool lit,
                                               Qt3DCore::QEntity* owner) {
    const QColor c = qtColor(color);
    if (color[3] < 1.0F) {
        auto* m = new Qt3DExtras::QPhongAlphaMaterial(owner);
        m->setDiffuse(c);
        m->setAmbient(c.darker(180));
        m->setSpecular(QColor(8, 8, 8));
        m->setAlpha(color[3]);
        return m;
    }
    // No specular (seen from above, the counter top would wash out to white).
    if (lit) return gouraudMaterial(c, owner);
    auto* m = new Qt3DExtras::QPhongMaterial(owner);  // unlit: lines
    m->setAmbient(c);
    m->setDiffuse(Qt::black);
    m->setSpecular(Qt::black);
    return m;
}

void RobotView::setScene(const SceneDescription& scene) {
    std::map<std::string, bool> seen;
    for (const Drawable& d : scene.drawables) {
        updateDrawable(d);
        seen[d.id] = true;
    }
    for (auto it = items_.begin(); it != items_.end();) {
        if (seen.count(it->first) == 0) {
            delete it->second->entity;
            it = items_.erase(it);
        } else {
            ++it;
        }
    }
    seen.clear();
    for (const Polyline& p : scene.polylines) {
        updatePath("line/" + p.id, p.points, {}, p.color, false);
        seen["line/" + p.id] = true;
    }
    for (const Tube& t : scene.tubes) {
        updatePath("tube/" + t.id, t.points, t.radii, t.color, true);
        seen["tube/" + t.id] = true;
    }
    for (auto it = paths_.begin(); it != paths_.end();) {
        if (seen.count(it->first) == 0) {
            delete it->second->entity;
            it = paths_.erase(it);
        } else {
            ++it;
        }
    }
    bounds_ = framedBounds(scene);
}

void RobotView::updateDrawable(const Drawable& d) {
    auto& slot = items_[d.id];
    if (!slot) {
        slot = std::make_unique<Item>();
        slot->entity = new Qt3DCore::QEntity(world_);
        slot->transform = new Qt3DCore::QTransform(slot->entity);
        slot->entity->addComponent(slot->transform);
    }
    Item& item = *slot;
    if (!item.renderer || !(item.shape == d.shape)) {
        delete item.renderer;
        item.renderer = makeRenderer(triangulate(d.shape), Qt3DRender::QGeometryRenderer::Triangles,
                                     item.entity);
        item.entity->addComponent(item.renderer);
        item.shape = d.shape;
    }
    if (!item.material || item.color != d.color) {
        delete item.material;
        item.material = makeMaterial(d.color, true, item.entity);
        item.entity->addComponent(item.material);
        item.color = d.color;
    }
    item.transform->setMatrix(qtMatrix(d.pose));
}

void RobotView::updatePath(const std::string& id, const std::vector<Eigen::Vector3d>& points,
                           const std::vector<double>& radii, const Rgba& color, bool tube) {
    auto& slot = paths_[id];
    if (slot && slot->points == points && slot->radii == radii && slot->color == color) return;
    if (slot) delete slot->entity;
    slot = std::make_unique<Path>();
    slot->points = points;
    slot->radii = radii;
    slot->color = color;
    slot->entity = new Qt3DCore::QEntity(world_);
    if (tube) {
        slot->entity->addComponent(makeRenderer(triangulate(Tube{id, points, radii, color}),
                                                Qt3DRender::QGeometryRenderer::Triangles,
                                                slot->entity));
    } else {
        slot->entity->addComponent(makeRenderer(
            lineStrip(points), Qt3DRender::QGeometryRenderer::LineStrip, slot->entity));
    }
    slot->entity->addComponent(makeMaterial(color, tube, slot->entity));
}

void RobotView::setCamera(const Camera& camera) {
    Qt3DRender::QCamera* cam = window_->camera();
    cam->setFieldOfView(static_cast<float>(camera.fovDegrees));
    cam->setPosition(toQt(camera.eye));
    cam->setViewCenter(toQt(camera.center));
    cam->setUpVector(toQt(camera.up));
}

Camera RobotView::camera() const {
    const Qt3DRender::QCamera* cam = window_->camera();
    Camera c;
    c.eye = fromQt(cam->position());
    c.center = fromQt(cam->viewCenter());
    c.up = fromQt(cam->upVector());
    c.fovDegrees = cam->fieldOfView();
    return c;
}

void RobotView::showPreset(CameraPreset preset) {
    setCamera(presetCamera(preset, bounds_, window_->camera()->fieldOfView()));
}

void RobotView::captureFrame(std::function<void(const QImage&)> done) {
    Qt3DRender::QRenderCaptureReply* reply = capture_->requestCapture();
    connect(reply, &Qt3DRender::QRenderCaptureReply::completed, this,
            [reply, done = std::move(done)] {
                done(reply->image());
                reply->deleteLater();
            });
}

QWindow* RobotView::surface() const { return window_; }

Ray RobotView::rayAt(const QPointF& point) const {
    const QSize size = window_->size();
    const double w = std::max(1, size.width()), h = std::max(1, size.height());
    const Eigen::Vector2d ndc(2.0 * point.x() / w - 1.0, 1.0 - 2.0 * point.y() / h);
    return cameraRay(camera(), w / h, ndc);
}

// A press on a handle drags it; the camera controller is off until the release, so the same
// press and moves do not also pan the view.
bool RobotView::dragEvent(QEvent* event) {
    const auto* mouse = static_cast<QMouseEvent*>(event);
    switch (event->type()) {
        case QEvent::MouseButtonPress:
            if (mouse->button() != Qt::LeftButton || !dragger_.press) return false;
            if (!dragger_.press(rayAt(mouse->position()))) return false;
            dragging_ = true;
            controller_->setEnabled(false);
            return true;
        case QEvent::MouseMove:
            if (!dragging_) return false;
            if (dragger_.move) dragger_.move(rayAt(mouse->position()));
            return true;
        case QEvent::MouseButtonRelease:
            if (!dragging_ || mouse->button() != Qt::LeftButton) return false;
            dragging_ = false;
            controller_->setEnabled(true);
            if (dragger_.release) dragger_.release();
            return true;
        default:
            return false;
    }
}

bool RobotView::eventFilter(QObject* watched, QEvent* event) {
    if (watched != window_) return false;
    if (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::MouseMove ||
        event->type() == QEvent::MouseButtonRelease) {
        return dragEvent(event);
    }
    if (event->type() != QEvent::KeyPress) return false;
    auto* key = static_cast<QKeyEvent*>(event);
    if (key->modifiers() != Qt::NoModifier) return false;
    switch (key->key()) {
        case Qt::Key_Space:
        case Qt::Key_Left:
        case Qt::Key_Right:
        case Qt::Key_Home:
        case Qt::Key_End:
            emit timelineKey(key);
            return true;  // not also a camera move
        default:
            return false;
    }
}

int RobotView::drawnItems() const { return static_cast<int>(items_.size() + paths_.size()); }

}  // namespace sb
