// Replaying a trajectory with the kitchen's execution semantics, sample by sample.
#include "core/render/kitchen_replay.h"

#include <algorithm>
#include <cmath>

#include "core/render/demo_palette.h"
#include "core/robot/arm_path.h"
#include "core/sim/collision.h"
#include "core/sim/execution.h"
#include "core/util/diagnostic.h"

namespace sb {
namespace {

constexpr double kMeanRadius = 0.006;  // m: the decoded mean as a tube thick enough to stand out
constexpr double kMinSigmaRadius = 0.002;
constexpr Rgba kUnreachableColor{0.85F, 0.15F, 0.12F, 1.0F};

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
                             ReplayPaths paths, std::shared_ptr<const RobotModel> robot,
                             std::vector<std::size_t> segments)
    : scene_(std::move(scene)),
      played_(std::move(played)),
      paths_(std::move(paths)),
      segments_(std::move(segments)),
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
    std::sort(segments_.begin(), segments_.end());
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
    const ArmCollision world(*chain_, scene_);
    Eigen::VectorXd q = sceneHomePosture(*chain_, scene_, world);
    home_ = jointValues(q, 1.0);
    std::vector<std::size_t> bounds{0};
    for (std::size_t s : segments_)
        if (s > bounds.back() && s < played_.size()) bounds.push_back(s);
    bounds.push_back(played_.size());
    joints_.reserve(played_.size());
    for (std::size_t k = 0; k + 1 < bounds.size(); ++k) {
        std::vector<Eigen::Isometry3d> targets;
        for (std::size_t i = bounds[k]; i < bounds[k + 1]; ++i)
            targets.push_back(tcpPose(played_.samples[i]));
        const TrajectoryIk ik = solveTrajectoryIk(*chain_, targets, q, {}, &world);
        for (std::size_t u = 0; u < ik.unreachable.size(); ++u) {
            unreachable_.push_back(static_cast<int>(bounds[k]) + ik.unreachable[u]);
            reasons_.push_back(ik.reasons[u]);
        }
        collisions_ += ik.collisions;
        for (std::size_t i = 0; i < ik.joints.size(); ++i)
            joints_.push_back(jointValues(ik.joints[i], played_.samples[bounds[k] + i].gripper));
        if (!ik.joints.empty()) q = ik.joints.back();
    }
}

std::string KitchenReplay::unreachableReason(std::size_t sample) const {
    const auto it =
        std::lower_bound(unreachable_.begin(), unreachable_.end(), static_cast<int>(sample));
    if (it == unreachable_.end() || *it != static_cast<int>(sample)) return {};
    return reasons_[static_cast<std::size_t>(it - unreachable_.begin())];
}

JointValues KitchenReplay::jointValues(const Eigen::VectorXd& q, double gripper) const {
    return armJointValues(*robot_, *chain_, q, scene_.gripper, gripper);
}

JointValues armJointValues(const RobotModel& robot, const KinematicChain& chain,
                           const Eigen::VectorXd& q, const GripperSpec& spec, double gripper) {
    JointValues values;
    const std::vector<std::string>& names = chain.jointNames();
    for (std::size_t k = 0; k < names.size(); ++k) values[names[k]] = q[static_cast<int>(k)];
    // Fingers are the free prismatic joints off the arm's chain, opened as the marker's are.
    const double gap = drawnFingerGap(spec, gripper);
    for (const Joint& j : robot.joints) {
        if (j.type != JointType::Prismatic || j.mimic || values.count(j.name) != 0) continue;
        values[j.name] = std::clamp(0.5 * gap, j.limits.lower, j.limits.upper);
    }
    return values;
}

std::shared_ptr<const RobotModel> replayRobot(std::shared_ptr<const RobotModel> robot) {
    return robot ? robot : bundledRobot().robot;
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

std::vector<double> KitchenReplay::segmentStarts() const {
    std::vector<double> out;
    if (played_.samples.empty()) return out;
    const double span = duration();
    for (std::size_t s : segments_) {
        const std::size_t i = std::min(s, played_.size() - 1);
        out.push_back(span > 0.0 ? (played_.samples[i].t - played_.samples.front().t) / span : 0.0);
    }
    return out;
}

int KitchenReplay::segmentAt(double t) const {
    if (segments_.empty()) return -1;
    const auto it = std::upper_bound(segments_.begin(), segments_.end(), sampleAt(t));
    return std::max(0, static_cast<int>(it - segments_.begin()) - 1);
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
    const bool unreachable =
        std::binary_search(unreachable_.begin(), unreachable_.end(), static_cast<int>(i));
    if (chain_) {
        std::vector<LinkVisual> links = robotLinkVisuals(*robot_, joints_[i], scene_.baseToWorld());
        // Where the arm was last clear, in red: it cannot follow the trajectory here.
        if (unreachable) {
            for (LinkVisual& l : links) l.color = kUnreachableColor;
        }
        addRobotLinks(out, links);
    }
    if (!chain_ || unreachable) {
        const EeSample& s = played_.samples[i];
        addGripper(out, scene_, scene_.baseToWorld() * tcpPose(s), s.gripper);
    }
    addPaths(out);
    return out;
}

void KitchenReplay::addPaths(SceneDescription& out) const {
    // Beside a decoded mean the demos are its grey context; alone, each has its own colour.
    const bool alone = paths_.mean.size() < 2;
    for (std::size_t d = 0; d < paths_.demos.size(); ++d) {
        const Rgba colour = alone ? demoColour(d) : Rgba{0.35F, 0.35F, 0.4F, 1.0F};
        out.polylines.push_back({"demo/" + std::to_string(d), worldPath(scene_, paths_.demos[d]),
                                 colour, alone ? 2.0F : 1.0F});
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
