// Shared helpers for the core/sim tests: the default scene, edited scenes, hand-made motions.
#pragma once

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/util/text_file.h"
#include "core/sim/motion.h"
#include "core/sim/scene.h"

namespace sb::test {

inline const KitchenScene& kitchen() {
    static const KitchenScene scene = loadDefaultScene();
    return scene;
}

inline nlohmann::json kitchenJson() {
    return nlohmann::json::parse(readWholeFile(defaultScenePath()));
}

inline KitchenScene parseEdited(const nlohmann::json& doc) {
    return parseScene(doc.dump(2), "edited.json");
}

// A motion through world-frame keys (home orientation), written in the base frame.
inline EeTrajectory worldMotion(const KitchenScene& scene, std::vector<MotionKey> keys,
                                int samples = 200) {
    for (MotionKey& k : keys) {
        if (k.orientation.norm() == 0.0) k.orientation = scene.robot.home.orientation;
    }
    EeTrajectory t = sampleMotion(keys, samples, 20.0);
    const Eigen::Isometry3d toBase = scene.baseToWorld().inverse();
    for (EeSample& s : t.samples) {
        s.position = toBase * s.position;
        s.orientation = Eigen::Quaterniond(toBase.linear()) * s.orientation;
    }
    return t;
}

inline MotionKey key(const Eigen::Vector3d& p, double gripper, double duration,
                     const Eigen::Quaterniond& q = Eigen::Quaterniond(0, 0, 0, 0)) {
    return {p, q, gripper, duration};
}

}  // namespace sb::test
