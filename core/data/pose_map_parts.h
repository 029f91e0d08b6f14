// Helpers shared by pose_map.cpp (conversions) and pose_map_json.cpp (names, JSON); not for
// other files.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/data/pose_map.h"

namespace sb {

// Columns an orientation form takes: 0, 3 or 4.
int formWidth(OrientationForm form);
// A quaternion (x, y, z, w order in the array) as Eigen's, and back.
Eigen::Quaterniond quat(const std::vector<double>& xyzw);
std::vector<double> xyzw(const Eigen::Quaterniond& q);

}  // namespace sb
