// The Author dock and authoring in the 3D view: the kitchen set up, the gripper's target moved
// by keys or handles with the arm following it live (red, with the reason, where it cannot),
// keys, Preview in the kitchen simulator, Save as demonstration into the data folder, and
// variations on a worker thread. Every edit is a step on the window's undo stack.
#pragma once

#include <QObject>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

#include "core/render/authoring_view.h"
#include "core/robot/pose_follower.h"
#include "core/sim/variations.h"
#include "widgets/authoring/author_state.h"
#include "widgets/shell/background_work.h"

class QUndoStack;
class QWidget;

namespace sb {

class AuthorPanel;
class DataController;
class ProjectHost;
struct RobotModel;
class RobotViewController;

class AuthoringController : public QObject {
    Q_OBJECT

public:
    AuthoringController(ProjectHost& host, RobotViewController& view, DataController& data,
                        QUndoStack* undo, QWidget* parent);
    ~AuthoringController() override;

    AuthorPanel* panel() const { return panel_; }
    const AuthorState& state() const { return state_; }
    // Whether the arm reaches the target, and why not.
    bool follows() const { return follow_.ok; }
    const QString& why() const { return why_; }

    // A new demonstration in the built-in kitchen with the robot the view draws (asks first
    // when the one being authored is not saved).
    void startOver();
    // The keys of the demonstration selected in the Demonstrations dock (keysFromDemonstration),
    // in its own kitchen (its .scene.json) when it has one, labeled as labels.json beside it says.
    void startFromSelectedDemo();
    // False when the user keeps an unsaved authored demonstration (closing the window).
    bool confirmDiscard();
    void setRobot(std::shared_ptr<const RobotModel> robot);

    // The edits the panel asks for; public for tests and the 3D view's handles.
    void moveTarget(int axis, int sign, bool fine);
    void turnTarget(int axis, int sign, bool fine);
    void toggleGripper();
    void addKey();
    void deleteKey();
    void moveKey(int by);
    void place(int object, int region);
    void preview();
    void save();
    void makeVariations(int count);
    // Tests answer "discard the unsaved demonstration?" without a modal box.
    void setDiscardPrompt(std::function<bool()> prompt) { discardPrompt_ = std::move(prompt); }
    // The folder saved demonstrations go to; empty asks the user.
    void setFolder(const std::filesystem::path& folder) { folder_ = folder; }

signals:
    void saved(const QString& folder, const QStringList& names);
    void variationsFinished(const QString& summary);

private:
    void ensureStarted();
    void reset(const KitchenScene& scene);
    void begin(AuthorState state, const QString& text);
    AuthorState freshState() const;
    void fillChoices(const KitchenScene& scene);
    void apply(const AuthorState& state);  // undo and redo land here
    void edit(AuthorState after, const QString& text, int merge = -1);
    void placeObjectsInWorld();
    void follow(bool jump);
    void draw();
    void refreshPanel();
    void selectKey(int row);
    void editTime(int row, double time);
    void editGripper(int row, double gripper);
    void setLabel(const QString& label);
    bool pressHandle(const Ray& ray);
    void dragHandle(const Ray& ray);
    void releaseHandle();
    // The authored demo and its run, or nullopt with the reason shown.
    std::optional<AuthoredRun> run(const QString& what);
    std::filesystem::path folder();
    void addToData(const std::vector<SceneDemo>& demos, const QString& what);
    void finishVariations(const VariationReport& report, const std::string& error);

    ProjectHost& host_;
    RobotViewController& view_;
    DataController& data_;
    QUndoStack* undo_;
    AuthorPanel* panel_;
    AuthorState state_;
    bool started_ = false;
    std::shared_ptr<const RobotModel> robot_;
    std::unique_ptr<KinematicChain> chain_;
    std::unique_ptr<KitchenScene> fixtures_;  // the scene the follower was built for
    std::unique_ptr<PoseFollower> follower_;
    std::unique_ptr<KitchenScene> worldScene_;  // world_ holds a reference to it
    std::unique_ptr<CollisionWorld> world_;     // the gripper against the objects as placed
    FollowResult follow_;
    QString why_;
    Handle handle_ = Handle::None;
    Ray dragFrom_;
    AuthorState dragBefore_;
    std::vector<Keyframe> savedKeys_;
    std::filesystem::path folder_;
    std::function<bool()> discardPrompt_;
    std::uint64_t variationRuns_ = 0;
    BackgroundWork work_{this};  // last: stopped first when the controller goes
};

}  // namespace sb
