// Building the replay of a discovered skill from its decoded mean and member demos.
#include "core/render/skill_replay.h"
#include "core/util/diagnostic.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/sim/demonstrator.h"

namespace sb {
namespace {

double seconds(const Demonstration& demo) { return demo.duration > 0 ? demo.duration : 1.0; }

}  // namespace

EeTrajectory playedSkillTrajectory(const Dataset& dataset, const DiscoveredSkill& skill,
                                   const std::vector<std::string>& channels) {
    if (skill.decoded.times.size() == 0) throw Error("the skill has no decoded trajectory");
    double duration = 0;
    int members = 0;
    for (const std::string& id : skill.members) {
        if (const Demonstration* demo = dataset.find(id)) {
            duration += seconds(*demo);
            ++members;
        }
    }
    duration = members > 0 ? duration / members : 1.0;
    return trajectoryFromMatrix(skill.decoded.times * duration, skill.decoded.mean, channels,
                                &dataset.poseMap);
}

std::shared_ptr<const KitchenReplay> skillReplay(const KitchenScene& scene, const Dataset& dataset,
                                                 const DiscoveredSkill& skill,
                                                 const std::vector<std::string>& channels,
                                                 std::shared_ptr<const RobotModel> robot) {
    const PoseLayout pose = poseLayout(channels);
    if (pose.position < 0 || poseLayout(dataset.channels).position < 0)
        throw Error(
            "the data has no position channels, so the gripper cannot be posed (map them "
            "when importing: --position A,B,C)");
    ReplayPaths paths;
    paths.mean = playedSkillTrajectory(dataset, skill, channels);
    for (const std::string& id : skill.members) {
        if (const Demonstration* demo = dataset.find(id))
            paths.demos.push_back(trajectoryFromMatrix(demo->time * seconds(*demo), demo->values,
                                                       dataset.channels, &dataset.poseMap));
    }
    // The band's radius: the positional sigma's length at each sample.
    for (Eigen::Index i = 0; i < skill.decoded.sigma.rows(); ++i)
        paths.sigma.push_back(skill.decoded.sigma.row(i).segment<3>(pose.position).norm());
    EeTrajectory played = paths.mean;
    const WorldState start = replayStart(scene, played);
    return std::make_shared<const KitchenReplay>(scene, start, std::move(played), std::move(paths),
                                                 std::move(robot));
}

namespace {

// Every k-th sample, so at most `most` remain (the last one kept).
EeTrajectory thinned(const EeTrajectory& path, std::size_t most) {
    if (path.size() <= most || most < 2) return path;
    EeTrajectory out;
    out.hasGripper = path.hasGripper;
    const double step = double(path.size() - 1) / double(most - 1);
    for (std::size_t i = 0; i < most; ++i)
        out.samples.push_back(path.samples[std::size_t(std::lround(double(i) * step))]);
    return out;
}

}  // namespace

ReplayPaths demoPaths(const Dataset& dataset, const std::vector<int>& demos,
                      std::size_t maxSamples) {
    ReplayPaths paths;
    for (int d : demos) {
        const Demonstration& demo = dataset.demos.at(std::size_t(d));
        paths.demos.push_back(thinned(trajectoryFromMatrix(demo.time * seconds(demo), demo.values,
                                                           dataset.channels, &dataset.poseMap),
                                      maxSamples));
    }
    return paths;
}

std::shared_ptr<const KitchenReplay> demoReplay(const KitchenScene& scene, ReplayPaths paths,
                                                std::shared_ptr<const RobotModel> robot) {
    EeTrajectory played = paths.demos.empty() ? EeTrajectory{} : paths.demos.front();
    const WorldState start = replayStart(scene, played);
    return std::make_shared<const KitchenReplay>(scene, start, std::move(played), std::move(paths),
                                                 std::move(robot));
}

std::shared_ptr<const KitchenReplay> demoReplay(const KitchenScene& scene, const Dataset& dataset,
                                                const std::vector<int>& demos,
                                                std::size_t maxSamples,
                                                std::shared_ptr<const RobotModel> robot) {
    return demoReplay(scene, demoPaths(dataset, demos, maxSamples), std::move(robot));
}

EeTrajectory decodedSkillTrajectory(const VqCnmp& model, int code, int samples, double duration) {
    const Decoding decoded = model.decode(code, VqCnmp::evenTimes(samples));
    try {
        return trajectoryFromMatrix(decoded.times * duration, decoded.mean, model.channels(),
                                    &model.poseMap());
    } catch (const Error& e) {
        throw Error(std::string("the model cannot be replayed: ") + e.what());
    }
}

}  // namespace sb
