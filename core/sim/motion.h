// Keyframe motions with minimum-jerk segments, sampled at a fixed rate.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/sim/trajectory.h"

namespace sb {

// A pose and gripper value to reach, `duration` seconds after the previous key.
struct MotionKey {
    Eigen::Vector3d position;
    Eigen::Quaterniond orientation;
    double gripper = 1.0;
    double duration = 1.0;  // ignored for the first key
};

// Minimum-jerk profile 10s^3 - 15s^4 + 6s^5: zero velocity and acceleration at both ends.
double minimumJerk(double s);

// Samples the motion through the keys at t = 0, 1/rate, ... with `samples` samples; segment
// durations are scaled so the last sample lands on the last key. Position and gripper follow the
// profile linearly, orientation by slerp. Needs at least two keys and two samples.
EeTrajectory sampleMotion(const std::vector<MotionKey>& keys, int samples, double rate);

}  // namespace sb
