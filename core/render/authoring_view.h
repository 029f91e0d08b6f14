// What the 3D view shows while a demonstration is authored: the kitchen, the arm where it
// follows the target (red when it cannot), the gripper at the target, the keys, and the handles
// that move the target; and the geometry of picking and dragging those handles.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/render/scene_description.h"

namespace sb {

// Move along a world axis, or turn about one of the gripper's own axes (x roll, y pitch,
// z yaw: the approach axis).
enum class Handle { None, MoveX, MoveY, MoveZ, TurnX, TurnY, TurnZ };

struct Ray {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit
};

// The ray through a point of the view, in normalized device coordinates (x right, y up, both
// -1 ... 1), for a perspective camera with this width / height.
Ray cameraRay(const Camera& camera, double aspect, const Eigen::Vector2d& ndc);

// The handle the ray meets first, None if it misses them all.
Handle handleAt(const Ray& ray, const Eigen::Isometry3d& target);

// The target after dragging `handle` from where `from` met it to where `to` points: along the
// axis by the distance between their nearest points on it, or about the axis by the angle
// between their hits on the plane across it. `start` unchanged when the view is edge-on.
Eigen::Isometry3d draggedTarget(Handle handle, const Eigen::Isometry3d& start, const Ray& from,
                                const Ray& to);

// The handles as drawables "handle/<name>" at the target: an arrow per world axis, and a knob
// per gripper axis on its negative side; `active` drawn brighter.
void addHandles(SceneDescription& description, const Eigen::Isometry3d& target,
                Handle active = Handle::None);

// The keys as small spheres "key/<i>" (the selected one larger) and a line through them.
void addKeyMarks(SceneDescription& description, const std::vector<Eigen::Vector3d>& keys,
                 int selected);

// Every link drawn in the colour the authoring view uses for an arm that cannot follow.
void paintBlocked(std::vector<LinkVisual>& links);

}  // namespace sb
