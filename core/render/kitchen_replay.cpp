// Replaying a trajectory with the kitchen's execution semantics, sample by sample.
#include "core/render/kitchen_replay.h"

#include <algorithm>
#include <cmath>

#include "core/sim/collision.h"
#include "core/sim/execution.h"
#include "core/util/diagnostic.h"

namespace sb {
namespace {

constexpr double kMeanRadius = 0.006;  // m: the decoded mean as a tube thick enough to stand out
constexpr double kMinSigmaRadius = 0.002;

struct BundledRobot {
    std::shared_ptr<const RobotModel> robot;
    std::string error;  // why it did not load (resources missing)
};

// Loaded once per process: every replay of a session draws the same arm. Without it replays
// fall back to the gripper marker and say why (KitchenReplay::armProblem).
const BundledRobot& bundledRobot() {
    static const BundledRobot bundled = []() -> BundledRobot {
        try {
            return {std::make_shared<RobotModel>(loadUrdf(defaultRobotPath())), {}};
        } catch (const InputError& e) {
            return {nullptr, std::string("the bundled robot did not load: ") + e.what()};
        }
    }();
    return bundled;
}

}  // namespace

KitchenReplay::KitchenReplay(KitchenScene scene, const WorldState& start, EeTrajectory played,
                             ReplayPaths paths, std::shared_ptr<const RobotModel> robot)
    : scene_(std::move(scene)),
      played_(std::move(played)),
      paths_(std::move(paths)),
      start_(start),
      robot_(robot ? std::move(robot) : bundledRobot().robot) {
    if (!robot_) armProblem_ = bundledRobot().error;
    CollisionWorld world(scene_);
    ExecutionOptions options;
    options.checkCollisions = false;
    Execution execution(scene_, world, start_, options);
    states_.reserve(played_.size());
    for (const EeSample& s : played_.samples) {
        execution.step(s);
        states_.push_back(execution.state());
    }
    solveJoints();
}

void KitchenReplay::solveJoints() {
    if (!robot_) return;
    try {
        chain_.emplace(*robot_, robot_->root, defaultTipLink(*robot_));
    } catch (const InputError& e) {
        armProblem_ = std::string("the robot has no chain to its tip: ") + e.what();
        return;  // nothing to pose
    }
    const Eigen::VectorXd seed = homePosture(*chain_);
    home_ = jointValues(seed, 1.0);
    const TrajectoryIk ik = solveTrajectoryIk(*chain_, played_, seed);
    unreachable_ = ik.unreachable;
    joints_.reserve(played_.size());
    Eigen::VectorXd last = seed;
    auto next = unreachable_.begin();
    for (std::size_t i = 0; i < played_.size(); ++i) {
        if (next != unreachable_.end() && *next == static_cast<int>(i)) {
            ++next;
        } else {
            last = ik.joints[i];
        }
        joints_.push_back(jointValues(last, played_.samples[i].gripper));
    }
}

JointValues KitchenReplay::jointValues(const Eigen::VectorXd& q, double gripper) const {
    JointValues values;
    const std::vector<std::string>& names = chain_->jointNames();
    for (std::size_t k = 0; k < names.size(); ++k) values[names[k]] = q[static_cast<int>(k)];
    // Fingers are the free prismatic joints off the arm's chain, opened as the marker's are.
    const double gap = drawnFingerGap(scene_.gripper, gripper);
    for (const Joint& j : robot_->joints) {
        if (j.type != JointType::Prismatic || j.mimic || values.count(j.name) != 0) continue;
        values[j.name] = std::clamp(0.5 * gap, j.limits.lower, j.limits.upper);
    }
    return values;
}

double KitchenReplay::duration() const {
    return played_.size() < 2 ? 0.0 : played_.samples.back().t - played_.samples.front().t;
}

std::size_t KitchenReplay::sampleAt(double t) const {
    if (played_.size() < 2) return 0;
    const double first = played_.samples.front().t, last = played_.samples.back().t;
    const double time = first + std::clamp(t, 0.0, 1.0) * (last - first);
    const auto it = std::lower_bound(played_.samples.begin(), played_.samples.end(), time,
                                     [](const EeSample& s, double value) { return s.t < value; });
    std::size_t i = static_cast<std::size_t>(it - played_.samples.begin());
    if (i >= played_.size()) return played_.size() - 1;
    if (i > 0 && time - played_.samples[i - 1].t < played_.samples[i].t - time) --i;
    return i;
}

SceneDescription KitchenReplay::describe(double t) const {
    if (played_.size() == 0) {
        SceneDescription out = describeKitchen(scene_, start_);
        if (chain_) addRobotLinks(out, robotLinkVisuals(*robot_, home_, scene_.baseToWorld()));
        addPaths(out);
        return out;
    }
    const std::size_t i = sampleAt(t);
    SceneDescription out = describeKitchen(scene_, states_[i]);
    if (chain_) {
        addRobotLinks(out, robotLinkVisuals(*robot_, joints_[i], scene_.baseToWorld()));
    }
    const bool unreachable =
        std::binary_search(unreachable_.begin(), unreachable_.end(), static_cast<int>(i));
    if (!chain_ || unreachable) {
        const EeSample& s = played_.samples[i];
        addGripper(out, scene_, scene_.baseToWorld() * tcpPose(s), s.gripper);
    }
    addPaths(out);
    return out;
}

void KitchenReplay::addPaths(SceneDescription& out) const {
    for (std::size_t d = 0; d < paths_.demos.size(); ++d) {
        out.polylines.push_back({"demo/" + std::to_string(d),
                                 worldPath(scene_, paths_.demos[d]),
                                 {0.35F, 0.35F, 0.4F, 1.0F},
                                 1.0F});
    }
    if (paths_.mean.size() < 2) return;
    const std::vector<Eigen::Vector3d> mean = worldPath(scene_, paths_.mean);
    out.tubes.push_back(
        {"mean", mean, std::vector<double>(mean.size(), kMeanRadius), {0.9F, 0.35F, 0.1F, 1.0F}});
    if (paths_.sigma.size() == mean.size()) {
        std::vector<double> radii(paths_.sigma.size());
        std::transform(paths_.sigma.begin(), paths_.sigma.end(), radii.begin(),
                       [](double r) { return std::max(kMinSigmaRadius, std::abs(r)); });
        out.tubes.push_back({"sigma", mean, std::move(radii), {0.95F, 0.6F, 0.2F, 0.25F}});
    }
}

}  // namespace sb
