// Authoring demonstrations: state, edits, the live arm, Preview, Save and variations.
#include "widgets/authoring/authoring_controller.h"

#include <QMessageBox>
#include <QStringList>
#include <QTableView>
#include <QUndoStack>
#include <algorithm>
#include <cmath>

#include "core/data/demonstration.h"
#include "core/data/ground_truth.h"
#include "core/render/kitchen_replay.h"
#include "core/render/robot_visuals.h"
#include "core/sim/demonstrator.h"
#include "core/sim/trajectory.h"
#include "core/util/diagnostic.h"
#include "widgets/authoring/author_command.h"
#include "widgets/authoring/author_panel.h"
#include "widgets/authoring/key_table_model.h"
#include "widgets/data/data_controller.h"
#include "widgets/data/demonstrations_panel.h"
#include "widgets/robot_view/robot_view.h"
#include "widgets/robot_view/robot_view_controller.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/shell/project_host.h"
#include "widgets/shell/qt_text.h"

namespace sb {
namespace {

constexpr double kStep = 0.01, kFineStep = 0.001;  // m
constexpr double kTurn = 5.0, kFineTurn = 1.0;     // degrees
constexpr double kKeyGap = 2.0;                    // s between a new key and the last

// Whether the arm may keep its follower: the same robot base and fixtures.
bool sameFixtures(const KitchenScene& a, const KitchenScene& b) {
    if (a.fixtures.size() != b.fixtures.size() ||
        !a.robot.base.position.isApprox(b.robot.base.position))
        return false;
    for (std::size_t i = 0; i < a.fixtures.size(); ++i) {
        const Fixture &f = a.fixtures[i], &g = b.fixtures[i];
        if (f.name != g.name || f.pose.position != g.pose.position || f.shape.size != g.shape.size)
            return false;
    }
    return true;
}

bool samePlacements(const KitchenScene& a, const KitchenScene& b) {
    if (a.initial.size() != b.initial.size()) return false;
    for (std::size_t i = 0; i < a.initial.size(); ++i) {
        const Placement &p = a.initial[i], &q = b.initial[i];
        if (p.held != q.held || p.pose.position != q.pose.position) return false;
    }
    return true;
}

QString poseText(const Eigen::Isometry3d& t, double gripper) {
    const Eigen::Vector3d p = t.translation();
    return AuthoringController::tr("x %1  y %2  z %3 m · gripper %4")
        .arg(p.x(), 0, 'f', 3)
        .arg(p.y(), 0, 'f', 3)
        .arg(p.z(), 0, 'f', 3)
        .arg(gripper < 0.5 ? AuthoringController::tr("closed") : AuthoringController::tr("open"));
}

}  // namespace

AuthoringController::AuthoringController(ProjectHost& host, RobotViewController& view,
                                         DataController& data, QUndoStack* undo, QWidget* parent)
    : QObject(parent),
      host_(host),
      view_(view),
      data_(data),
      undo_(undo),
      panel_(new AuthorPanel(parent)) {
    connect(panel_, &AuthorPanel::moveRequested, this, &AuthoringController::moveTarget);
    connect(panel_, &AuthorPanel::turnRequested, this, &AuthoringController::turnTarget);
    connect(panel_, &AuthorPanel::gripperToggled, this, &AuthoringController::toggleGripper);
    connect(panel_, &AuthorPanel::addKeyRequested, this, &AuthoringController::addKey);
    connect(panel_, &AuthorPanel::deleteKeyRequested, this, &AuthoringController::deleteKey);
    connect(panel_, &AuthorPanel::moveKeyRequested, this, &AuthoringController::moveKey);
    connect(panel_, &AuthorPanel::placeRequested, this, &AuthoringController::place);
    connect(panel_, &AuthorPanel::labelChanged, this, &AuthoringController::setLabel);
    connect(panel_, &AuthorPanel::newRequested, this, &AuthoringController::startOver);
    connect(panel_, &AuthorPanel::fromDemoRequested, this,
            &AuthoringController::startFromSelectedDemo);
    connect(panel_, &AuthorPanel::previewRequested, this, &AuthoringController::preview);
    connect(panel_, &AuthorPanel::saveRequested, this, &AuthoringController::save);
    connect(panel_, &AuthorPanel::variationsRequested, this, &AuthoringController::makeVariations);
    connect(panel_, &AuthorPanel::cancelRequested, this, [this] { work_.requestStop(); });
    panel_->keys()->setEditors([this](int row, double t) { editTime(row, t); },
                               [this](int row, double g) { editGripper(row, g); });
    connect(panel_->keyTable()->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& index) { selectKey(index.row()); });
    fillChoices(view_.scene());
    panel_->showResult(tr("Click the target box, then move the gripper with the keys or drag its "
                          "handles in the 3D view; Enter adds a key."),
                       true);
}

AuthoringController::~AuthoringController() = default;

void AuthoringController::setRobot(std::shared_ptr<const RobotModel> robot) {
    robot_ = replayRobot(std::move(robot));
    if (!started_) return;
    reset(state_.scene);
    apply(state_);
}

void AuthoringController::ensureStarted() {
    if (!started_) begin(freshState(), {});
}

AuthorState AuthoringController::freshState() const {
    AuthorState fresh;
    fresh.scene = view_.scene();
    fresh.target = fresh.scene.robot.home.isometry();
    fresh.gripper = initialState(fresh.scene).held >= 0 ? 0.0 : 1.0;
    return fresh;
}

void AuthoringController::reset(const KitchenScene& scene) {
    if (!robot_) robot_ = replayRobot(view_.robot());
    RobotView* view = view_.show()->view();
    view->setDragger({[this](const Ray& r) { return pressHandle(r); },
                      [this](const Ray& r) { dragHandle(r); }, [this] { releaseHandle(); }});
    // The follower for this kitchen's fixtures, the lists for its objects and regions.
    follower_.reset();
    chain_.reset();
    fixtures_ = std::make_unique<KitchenScene>(scene);
    if (robot_) {
        try {
            chain_ =
                std::make_unique<KinematicChain>(*robot_, robot_->root, defaultTipLink(*robot_));
            if (chain_->dof() > 0) follower_ = std::make_unique<PoseFollower>(*chain_, *fixtures_);
        } catch (const Error& e) {
            host_.log(LogView::Level::Warning,
                      tr("Authoring draws the gripper only: %1").arg(QString::fromUtf8(e.what())));
        }
    }
    fillChoices(scene);
}

// A demonstration to author from here on; after the first, an undoable edit like any other.
void AuthoringController::begin(AuthorState state, const QString& text) {
    savedKeys_.clear();
    if (!started_) {
        started_ = true;
        apply(state);
    } else {
        edit(std::move(state), text);
    }
}

void AuthoringController::fillChoices(const KitchenScene& scene) {
    QStringList objects, regions, skills;
    for (const SceneObject& o : scene.objects) objects << toQString(o.name);
    for (const Region& r : scene.regions) regions << toQString(r.name);
    for (const SkillSpec& s : kitchenSkills(scene)) skills << toQString(skillLabel(scene, s));
    panel_->setChoices(objects, regions, skills);
}

void AuthoringController::startOver() {
    if (!confirmDiscard()) return;
    begin(freshState(), tr("New demonstration"));
    panel_->showResult(tr("A new demonstration in %1.").arg(toQString(state_.scene.name)), true);
}

void AuthoringController::startFromSelectedDemo() {
    const Dataset* data = host_.dataset();
    const std::vector<int> selected = data_.panel()->selectedDemos();
    if (!data || selected.empty()) {
        panel_->showResult(tr("Select a demonstration in the Demonstrations dock first."), false);
        return;
    }
    if (!confirmDiscard()) return;
    const Demonstration& demo = data->demos[static_cast<std::size_t>(selected.front())];
    AuthorState state;
    try {
        state.scene = loadScene(demoSceneOrDefault(demo.source));
        const EeTrajectory recorded =
            trajectoryFromMatrix(demo.time * (demo.duration > 0 ? demo.duration : 1.0), demo.values,
                                 data->channels, &data->poseMap);
        std::string label = groundTruthBeside(demo.source).value_or("");
        if (!parseSkillLabel(state.scene, label)) label.clear();
        const AuthoredDemo keys = keysFromDemonstration(state.scene, recorded, label);
        state.keys = keys.keys;
        state.label = keys.label;
    } catch (const Error& e) {
        panel_->showResult(
            tr("No keys from %1: %2").arg(toQString(demo.id), QString::fromUtf8(e.what())), false);
        return;
    }
    const WorldState start = initialState(state.scene);
    state.target = keyPose(state.scene, start, state.keys.front());
    state.gripper = state.keys.front().gripper;
    begin(std::move(state), tr("Keys from %1").arg(toQString(demo.id)));
    savedKeys_ = state_.keys;  // nothing new to lose yet
    panel_->showResult(tr("%n key(s) from %1; Preview plays them, Make variations varies them.",
                          nullptr, static_cast<int>(state_.keys.size()))
                           .arg(toQString(demo.id)),
                       true);
}

bool AuthoringController::confirmDiscard() {
    if (state_.keys.empty() || state_.keys == savedKeys_) return true;
    if (discardPrompt_) return discardPrompt_();
    const auto answer = QMessageBox::question(
        panel_, tr("Unsaved demonstration"),
        tr("The demonstration being authored (%n key(s)) is not saved. Discard it?", nullptr,
           static_cast<int>(state_.keys.size())),
        QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel);
    return answer == QMessageBox::Discard;
}

void AuthoringController::apply(const AuthorState& state) {
    if (!fixtures_ || !sameFixtures(*fixtures_, state.scene)) reset(state.scene);
    state_ = state;
    // Rebuilt only when objects moved, not for every step of the target.
    if (!world_ || !samePlacements(*worldScene_, state_.scene)) placeObjectsInWorld();
    follow(true);
    refreshPanel();
    draw();
}

// The objects as placed, for the gripper's collisions (a held one hangs from it).
void AuthoringController::placeObjectsInWorld() {
    world_.reset();
    worldScene_ = std::make_unique<KitchenScene>(state_.scene);
    world_ = std::make_unique<CollisionWorld>(*worldScene_);
    const WorldState start = initialState(*worldScene_);
    for (std::size_t i = 0; i < worldScene_->objects.size(); ++i) {
        if (start.objects[i].status == ObjectStatus::Placed)
            world_->setObject(static_cast<int>(i), &start.objects[i].pose);
    }
}

void AuthoringController::edit(AuthorState after, const QString& text, int merge) {
    undo_->push(new AuthorCommand([this](const AuthorState& s) { apply(s); }, state_,
                                  std::move(after), text, merge));
}

void AuthoringController::follow(bool jump) {
    if (!follower_) {
        follow_ = {true, {}, {}};
        why_.clear();
        return;
    }
    follow_ = follower_->moveTo(state_.target, world_.get(), jump);
    why_ = toQString(follow_.reason);
}

void AuthoringController::draw() {
    const WorldState start = initialState(state_.scene);
    SceneDescription d = describeKitchen(state_.scene, start);
    if (follower_ && robot_) {
        std::vector<LinkVisual> links = robotLinkVisuals(
            *robot_,
            armJointValues(*robot_, *chain_, follow_.joints, state_.scene.gripper, state_.gripper),
            state_.scene.baseToWorld());
        if (!follow_.ok) paintBlocked(links);
        addRobotLinks(d, links);
    }
    if (!follower_ || !follow_.ok) addGripper(d, state_.scene, state_.target, state_.gripper);
    addHandles(d, state_.target, handle_);
    std::vector<Eigen::Vector3d> keys;
    for (const Keyframe& k : state_.keys)
        keys.push_back(keyPose(state_.scene, start, k).translation());
    addKeyMarks(d, keys, state_.selected);
    view_.show()->showDescription(std::move(d));
}

void AuthoringController::refreshPanel() {
    panel_->keys()->setKeys(state_.keys);
    if (state_.selected >= 0) {
        const QSignalBlocker block(panel_->keyTable()->selectionModel());
        panel_->keyTable()->selectRow(state_.selected);
    }
    panel_->showTarget(poseText(state_.target, state_.gripper), follow_.ok, why_);
    panel_->setLabel(toQString(state_.label));
}

void AuthoringController::moveTarget(int axis, int sign, bool fine) {
    ensureStarted();
    AuthorState after = state_;
    after.target.translation()[axis] += sign * (fine ? kFineStep : kStep);
    edit(std::move(after), tr("Move the gripper"), AuthorCommand::kMoveTarget);
}

void AuthoringController::turnTarget(int axis, int sign, bool fine) {
    ensureStarted();
    AuthorState after = state_;
    const double angle = sign * (fine ? kFineTurn : kTurn) * M_PI / 180.0;
    after.target.linear() =
        after.target.linear() * Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)).matrix();
    edit(std::move(after), tr("Turn the gripper"), AuthorCommand::kMoveTarget);
}

void AuthoringController::toggleGripper() {
    ensureStarted();
    AuthorState after = state_;
    after.gripper = state_.gripper < 0.5 ? 1.0 : 0.0;
    edit(std::move(after), after.gripper < 0.5 ? tr("Close the gripper") : tr("Open the gripper"));
}

void AuthoringController::addKey() {
    ensureStarted();
    if (!follow_.ok) {
        panel_->showResult(tr("No key added: the arm cannot reach the target (%1).").arg(why_),
                           false);
        return;
    }
    AuthorState after = state_;
    Keyframe key;
    key.orientation = Eigen::Quaterniond(state_.target.linear()).normalized();
    key.gripper = state_.gripper;
    key.position = state_.target.translation();
    followNearObject(state_.scene, initialState(state_.scene), key);
    // After the chosen key (halfway to the next), else at the end.
    const int at = state_.selected >= 0 ? state_.selected + 1 : static_cast<int>(after.keys.size());
    const std::size_t i = static_cast<std::size_t>(at);
    if (after.keys.empty()) {
        key.time = 0.0;
    } else if (i >= after.keys.size()) {
        key.time = after.keys.back().time + kKeyGap;
    } else {
        key.time = 0.5 * (after.keys[i - 1].time + after.keys[i].time);
    }
    after.keys.insert(after.keys.begin() + at, key);
    after.selected = at;
    edit(std::move(after), tr("Add key %1").arg(at + 1));
    panel_->showResult(
        tr("Key %1 at %2 s%3.")
            .arg(at + 1)
            .arg(key.time, 0, 'f', 2)
            .arg(key.object.empty() ? QString()
                                    : tr(", relative to %1").arg(toQString(key.object))),
        true);
}

void AuthoringController::deleteKey() {
    if (state_.keys.empty()) return;
    AuthorState after = state_;
    const int row =
        state_.selected >= 0 ? state_.selected : static_cast<int>(after.keys.size()) - 1;
    after.keys.erase(after.keys.begin() + row);
    // The first key stays at 0 s.
    if (row == 0 && !after.keys.empty()) {
        const double shift = after.keys.front().time;
        for (Keyframe& k : after.keys) k.time -= shift;
    }
    after.selected = std::min(row, static_cast<int>(after.keys.size()) - 1);
    edit(std::move(after), tr("Delete key %1").arg(row + 1));
}

void AuthoringController::moveKey(int by) {
    const int row = state_.selected, other = row + by;
    if (row < 0 || other < 0 || other >= static_cast<int>(state_.keys.size())) return;
    AuthorState after = state_;
    Keyframe& a = after.keys[static_cast<std::size_t>(row)];
    Keyframe& b = after.keys[static_cast<std::size_t>(other)];
    std::swap(a, b);
    std::swap(a.time, b.time);  // the times stay in order: only what the keys hold moves
    after.selected = other;
    edit(std::move(after), tr("Move key %1").arg(row + 1));
}

void AuthoringController::selectKey(int row) {
    if (row == state_.selected) return;
    state_.selected = row;
    draw();
}

void AuthoringController::editTime(int row, double time) {
    const std::size_t i = static_cast<std::size_t>(row);
    const double before = state_.keys[i - 1].time;
    const double next = i + 1 < state_.keys.size() ? state_.keys[i + 1].time : 1e9;
    if (!(time > before && time < next && time <= 600.0)) {
        panel_->showResult(tr("Key %1 must come after key %2 (%3 s) and before the next.")
                               .arg(row + 1)
                               .arg(row)
                               .arg(before, 0, 'f', 2),
                           false);
        return;
    }
    AuthorState after = state_;
    after.keys[i].time = time;
    edit(std::move(after), tr("Set the time of key %1").arg(row + 1));
}

void AuthoringController::editGripper(int row, double gripper) {
    AuthorState after = state_;
    after.keys[static_cast<std::size_t>(row)].gripper = gripper;
    edit(std::move(after), tr("Set the gripper of key %1").arg(row + 1));
}

void AuthoringController::setLabel(const QString& label) {
    ensureStarted();
    if (label.toStdString() == state_.label) return;
    AuthorState after = state_;
    after.label = label.toStdString();
    edit(std::move(after), tr("Label the demonstration"));
}

void AuthoringController::place(int object, int region) {
    ensureStarted();
    if (object < 0) return;
    AuthorState after = state_;
    try {
        after.scene = placeObject(state_.scene, object, region);
    } catch (const Error& e) {
        panel_->showResult(QString::fromUtf8(e.what()), false);
        return;
    }
    const QString name = toQString(state_.scene.objects[static_cast<std::size_t>(object)].name);
    edit(std::move(after),
         region < 0
             ? tr("Hold %1").arg(name)
             : tr("Place %1 in %2")
                   .arg(name,
                        toQString(state_.scene.regions[static_cast<std::size_t>(region)].name)));
}

bool AuthoringController::pressHandle(const Ray& ray) {
    // Only while the view shows the handles, not another dock's replay.
    if (!started_ || !view_.panel()) return false;
    const std::vector<Drawable>& shown = view_.panel()->shownScene().drawables;
    if (std::none_of(shown.begin(), shown.end(),
                     [](const Drawable& d) { return d.id == "handle/move-x"; }))
        return false;
    handle_ = handleAt(ray, state_.target);
    if (handle_ == Handle::None) return false;
    dragFrom_ = ray;
    dragBefore_ = state_;
    draw();
    return true;
}

void AuthoringController::dragHandle(const Ray& ray) {
    if (handle_ == Handle::None) return;
    state_.target = draggedTarget(handle_, dragBefore_.target, dragFrom_, ray);
    follow(false);
    panel_->showTarget(poseText(state_.target, state_.gripper), follow_.ok, why_);
    draw();
}

void AuthoringController::releaseHandle() {
    if (handle_ == Handle::None) return;
    handle_ = Handle::None;
    AuthorState after = state_;
    state_ = dragBefore_;
    edit(std::move(after), tr("Drag the gripper"));
    panel_->pad()->setFocus();  // the keys go on from where the drag left the target
}

}  // namespace sb
