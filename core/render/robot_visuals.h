// A robot model's visuals posed at given joint values, as world-frame LinkVisuals to draw.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "core/render/scene_description.h"
#include "core/robot/robot_model.h"

namespace sb {

// Joint name -> value (rad or m). Joints not named are at zero; a mimic joint follows its master.
using JointValues = std::map<std::string, double>;

// The frame of every link (same order as robot.links) in the frame of the root link. Walks the
// whole tree, so links off any one chain (fingers) are posed too.
std::vector<Eigen::Isometry3d> robotLinkFrames(const RobotModel& robot, const JointValues& values);

// Every visual of every link, named "<link>/<visual index>", at base * link frame * visual
// origin. A mesh that failed to load is drawn as its stand-in box in a warning colour.
std::vector<LinkVisual> robotLinkVisuals(const RobotModel& robot, const JointValues& values,
                                         const Eigen::Isometry3d& base);

}  // namespace sb
