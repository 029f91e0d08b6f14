// Replaying a trajectory with the kitchen's execution semantics, sample by sample.
#include "core/render/kitchen_replay.h"

#include <algorithm>
#include <cmath>

#include "core/sim/collision.h"
#include "core/sim/execution.h"

namespace sb {
namespace {

constexpr double kMeanRadius = 0.006;  // m: the decoded mean as a tube thick enough to stand out
constexpr double kMinSigmaRadius = 0.002;

Eigen::Isometry3d tcpWorld(const KitchenScene& scene, const EeSample& s) {
    Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
    tcp.linear() = s.orientation.normalized().toRotationMatrix();
    tcp.translation() = s.position;
    return scene.baseToWorld() * tcp;
}

}  // namespace

KitchenReplay::KitchenReplay(KitchenScene scene, const WorldState& start, EeTrajectory played,
                             ReplayPaths paths)
    : scene_(std::move(scene)),
      played_(std::move(played)),
      paths_(std::move(paths)),
      start_(start) {
    CollisionWorld world(scene_);
    ExecutionOptions options;
    options.checkCollisions = false;
    Execution execution(scene_, world, start_, options);
    states_.reserve(played_.size());
    for (const EeSample& s : played_.samples) {
        execution.step(s);
        states_.push_back(execution.state());
    }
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
        addPaths(out);
        return out;
    }
    const std::size_t i = sampleAt(t);
    SceneDescription out = describeKitchen(scene_, states_[i]);
    const EeSample& s = played_.samples[i];
    addGripper(out, scene_, tcpWorld(scene_, s), s.gripper);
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
