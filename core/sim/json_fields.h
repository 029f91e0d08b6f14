// Scene-specific JSON fields (colours, shapes, poses) on top of the shared JsonFields.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "core/sim/scene.h"
#include "core/util/json_fields.h"

namespace sb {

// "#rrggbb" or [r, g, b] in [0, 1]; fallback when the field is absent.
Color colorField(const JsonFields& f, const std::string& key, Color fallback);
// "shape": "box" with "size", or "cylinder" with "radius" and "height".
Shape shapeField(const JsonFields& f);
// "position" plus either "orientation" [x, y, z, w] or "yaw" in degrees (default 0).
Pose poseField(const JsonFields& f);

Eigen::Quaterniond yawRotation(double degrees);

}  // namespace sb
