// Tests of the authoring view's geometry: the camera ray, picking a handle, dragging it along
// or about its axis.
#include "core/render/authoring_view.h"

#include <gtest/gtest.h>

namespace sb {
namespace {

// A camera 1 m in front of the target (along -y), looking at it.
struct View {
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    Camera camera;
    View() {
        target.translation() = Eigen::Vector3d(0.5, 0.2, 1.1);
        camera.eye = target.translation() + Eigen::Vector3d(0.0, -1.0, 0.0);
        camera.center = target.translation();
        camera.up = Eigen::Vector3d::UnitZ();
        camera.fovDegrees = 45.0;
    }
    // The ray through the view point where `world` is drawn (aspect 1).
    Ray rayAt(const Eigen::Vector3d& world) const {
        Ray r;
        r.origin = camera.eye;
        r.direction = (world - camera.eye).normalized();
        return r;
    }
};

TEST(AuthoringView, TheCentreRayGoesThroughTheViewCentre) {
    const View s;
    const Ray r = cameraRay(s.camera, 1.6, Eigen::Vector2d::Zero());
    EXPECT_LT((r.direction - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12);
    // The top edge of the view is half the field of view up.
    const Ray top = cameraRay(s.camera, 1.6, Eigen::Vector2d(0.0, 1.0));
    EXPECT_NEAR(std::acos(top.direction.dot(r.direction)) * 180.0 / M_PI, 22.5, 1e-9);
    const Ray right = cameraRay(s.camera, 2.0, Eigen::Vector2d(1.0, 0.0));
    EXPECT_GT(right.direction.x(), 0.0);
}

TEST(AuthoringView, PicksTheHandleUnderThePointer) {
    const View s;
    const Eigen::Vector3d p = s.target.translation();
    EXPECT_EQ(handleAt(s.rayAt(p + Eigen::Vector3d(0.1, 0, 0)), s.target), Handle::MoveX);
    EXPECT_EQ(handleAt(s.rayAt(p + Eigen::Vector3d(0, 0, 0.1)), s.target), Handle::MoveZ);
    EXPECT_EQ(handleAt(s.rayAt(p + Eigen::Vector3d(0.09, 0, 0.3)), s.target), Handle::None);
    // A knob sits on the gripper's own axis: turn the target a quarter about z.
    Eigen::Isometry3d turned = s.target;
    turned.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    // Gripper x now points along world y; gripper y along world -x: its knob is 9 cm back
    // along it, at +x.
    EXPECT_EQ(handleAt(s.rayAt(p - 0.09 * Eigen::Vector3d::UnitZ()), s.target), Handle::TurnZ);
    EXPECT_EQ(handleAt(s.rayAt(p + Eigen::Vector3d(0.09, 0, 0)), turned), Handle::TurnY);
}

TEST(AuthoringView, DraggingAnArrowMovesAlongItsAxisOnly) {
    const View s;
    const Eigen::Vector3d p = s.target.translation();
    const Ray from = s.rayAt(p + Eigen::Vector3d(0.1, 0, 0));
    const Ray to = s.rayAt(p + Eigen::Vector3d(0.15, 0, 0.02));  // a little up as well
    const Eigen::Isometry3d moved = draggedTarget(Handle::MoveX, s.target, from, to);
    EXPECT_NEAR(moved.translation().x() - p.x(), 0.05, 1e-3);
    EXPECT_NEAR(moved.translation().z(), p.z(), 1e-12);
    EXPECT_TRUE(moved.linear().isApprox(s.target.linear()));
    // Along the view direction the axis is seen end-on: nothing moves.
    EXPECT_TRUE(draggedTarget(Handle::MoveY, s.target, from, to).isApprox(s.target));
}

TEST(AuthoringView, DraggingAKnobTurnsAboutItsAxis) {
    const View s;
    const Eigen::Vector3d p = s.target.translation();
    // Turning about gripper y (world y here, the view axis): from right of the target to above.
    const Ray from = s.rayAt(p + Eigen::Vector3d(0.1, 0, 0));
    const Ray to = s.rayAt(p + Eigen::Vector3d(0, 0, 0.1));
    const Eigen::Isometry3d turned = draggedTarget(Handle::TurnY, s.target, from, to);
    const Eigen::AngleAxisd r(turned.linear());
    EXPECT_NEAR(std::abs(r.angle()), M_PI / 2, 1e-9);
    EXPECT_NEAR(std::abs(r.axis().y()), 1.0, 1e-9);
    EXPECT_EQ(turned.translation(), p);
}

TEST(AuthoringView, HandlesAndKeysAreDrawn) {
    const View s;
    SceneDescription d;
    addHandles(d, s.target, Handle::MoveZ);
    EXPECT_EQ(d.drawables.size(), 9U);
    addKeyMarks(d, {Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()}, 1);
    EXPECT_EQ(d.drawables.size(), 11U);
    ASSERT_EQ(d.polylines.size(), 1U);
    EXPECT_GT(d.drawables.back().shape.size.x(), d.drawables[9].shape.size.x());
}

}  // namespace
}  // namespace sb
