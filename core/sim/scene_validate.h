// Consistency checks of a parsed scene, and where objects can rest.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/sim/scene.h"

namespace sb {

// Throws InputError naming the scene file and the field for: objects overlapping each other or
// a fixture, objects standing on no support, regions or home outside the robot workspace box
// or reach, grasp points outside their object, objects wider than the open gripper.
void validateScene(const KitchenScene& scene);

// z of the highest support surface (a support fixture's top face) whose footprint contains xy
// and that lies at most `tolerance` above z; nullopt when there is none.
std::optional<double> supportBelow(const KitchenScene& scene, const Eigen::Vector2d& xy, double z,
                                   double tolerance = 0.005);

// True when xy lies over the opening of the container region's fixture (the pot), at least
// `margin` inside its rim.
bool overContainer(const KitchenScene& scene, const Region& container, const Eigen::Vector2d& xy,
                   double margin = 0.0);

}  // namespace sb
