// What an author is working on: the kitchen as set up, the keys, the label, and the gripper's
// target. Plain data: every edit replaces one state by the next, and undo puts the old back.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/sim/keyframes.h"
#include "core/sim/scene.h"

namespace sb {

struct AuthorState {
    KitchenScene scene;  // the objects where the author put them
    std::vector<Keyframe> keys;
    std::string label;                                         // empty: none
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();  // the gripper's, world frame
    double gripper = 1.0;                                      // of the target: 1 open, 0 closed
    int selected = -1;                                         // the key row chosen, -1 none
};

}  // namespace sb
