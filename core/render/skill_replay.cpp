// Building the replay of a discovered skill from its decoded mean and member demos.
#include "core/render/skill_replay.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/sim/demonstrator.h"

namespace sb {

std::shared_ptr<const KitchenReplay> skillReplay(const KitchenScene& scene, const Dataset& dataset,
                                                 const DiscoveredSkill& skill,
                                                 const std::vector<std::string>& channels,
                                                 std::string& why,
                                                 std::shared_ptr<const RobotModel> robot) {
    auto has = [](const std::vector<std::string>& names, const std::string& name) {
        return std::find(names.begin(), names.end(), name) != names.end();
    };
    for (const std::string& column : trajectoryColumns()) {
        if (column != "t" && (!has(channels, column) || !has(dataset.channels, column))) {
            why = "the data has no '" + column + "' channel, so the gripper cannot be posed";
            return nullptr;
        }
    }
    if (skill.decoded.times.size() == 0) {
        why = "the skill has no decoded trajectory";
        return nullptr;
    }
    ReplayPaths paths;
    double duration = 0;
    int members = 0;
    for (const std::string& id : skill.members) {
        const Demonstration* demo = dataset.find(id);
        if (!demo) continue;
        const double seconds = demo->duration > 0 ? demo->duration : 1.0;
        paths.demos.push_back(
            trajectoryFromMatrix(demo->time * seconds, demo->values, dataset.channels));
        duration += seconds;
        ++members;
    }
    duration = members > 0 ? duration / members : 1.0;
    try {
        paths.mean =
            trajectoryFromMatrix(skill.decoded.times * duration, skill.decoded.mean, channels);
    } catch (const std::invalid_argument& e) {
        why = e.what();
        return nullptr;
    }
    // The band's radius: the positional sigma's length at each sample.
    std::vector<Eigen::Index> xyz;
    for (const char* name : {"x", "y", "z"})
        xyz.push_back(std::find(channels.begin(), channels.end(), name) - channels.begin());
    for (Eigen::Index i = 0; i < skill.decoded.sigma.rows(); ++i) {
        double sq = 0;
        for (Eigen::Index c : xyz) sq += skill.decoded.sigma(i, c) * skill.decoded.sigma(i, c);
        paths.sigma.push_back(std::sqrt(sq));
    }
    EeTrajectory played = paths.mean;
    const WorldState start = replayStart(scene, played);
    return std::make_shared<const KitchenReplay>(scene, start, std::move(played),
                                                 std::move(paths), std::move(robot));
}

EeTrajectory decodedSkillTrajectory(const VqCnmp& model, int code, int samples, double duration) {
    const std::vector<std::string>& channels = model.channels();
    for (const std::string& column : trajectoryColumns()) {
        if (column == "t" ||
            std::find(channels.begin(), channels.end(), column) != channels.end()) {
            continue;
        }
        std::string have;
        for (const std::string& c : channels) have += (have.empty() ? "" : ",") + c;
        throw std::invalid_argument("the model has no '" + column + "' channel (it has " + have +
                                    "); a replay needs x,y,z,qx,qy,qz,qw,gripper");
    }
    const Decoding decoded = model.decode(code, VqCnmp::evenTimes(samples));
    return trajectoryFromMatrix(decoded.times * duration, decoded.mean, channels);
}

}  // namespace sb
