// Tests of the arm following a dragged tool pose: small moves follow, an unreachable pose or a
// collision leaves the arm at its last valid pose and says why.
#include "core/robot/pose_follower.h"

#include <gtest/gtest.h>

#include "core/sim/world_state.h"

namespace sb {
namespace {

class PoseFollowerTest : public ::testing::Test {
protected:
    const KitchenScene scene = loadDefaultScene();
    const RobotModel robot = loadUrdf(defaultRobotPath());
    const KinematicChain chain{robot, "base_link", "tcp"};
    PoseFollower follower{chain, scene};

    Eigen::Isometry3d home() const { return scene.robot.home.isometry(); }
    Eigen::Isometry3d tcpOf(const Eigen::VectorXd& q) const {
        return scene.baseToWorld() * chain.forward(q);
    }
};

TEST_F(PoseFollowerTest, SmallMovesFollowTheTarget) {
    Eigen::Isometry3d target = home();
    for (int i = 0; i < 50; ++i) {
        target.translation() += Eigen::Vector3d(0.002, 0.004, -0.003);
        const FollowResult r = follower.moveTo(target);
        ASSERT_TRUE(r.ok) << i << ": " << r.reason;
        EXPECT_LT((tcpOf(r.joints).translation() - target.translation()).norm(), 1e-4);
    }
    follower.reset();
    EXPECT_LT((tcpOf(follower.joints()).translation() - home().translation()).norm(), 1e-4);
}

TEST_F(PoseFollowerTest, AnUnreachablePoseKeepsTheLastValidOneAndSaysWhy) {
    Eigen::Isometry3d target = home();
    target.translation() += Eigen::Vector3d(0.05, 0.0, 0.0);
    ASSERT_TRUE(follower.moveTo(target).ok);
    const Eigen::VectorXd valid = follower.joints();
    Eigen::Isometry3d far = target;
    far.translation() = Eigen::Vector3d(0.3, 0.0, 2.6);  // 1.7 m above the base
    const FollowResult r = follower.moveTo(far);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.joints, valid);
    EXPECT_EQ(follower.joints(), valid);
    EXPECT_NE(r.reason.find("out of reach"), std::string::npos) << r.reason;
    EXPECT_NE(r.reason.find("from the base"), std::string::npos) << r.reason;
}

TEST_F(PoseFollowerTest, TheGripperInsideAnObjectIsRefused) {
    CollisionWorld world(scene);
    const WorldState start = initialState(scene);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        world.setObject(static_cast<int>(i), &start.objects[i].pose);
    }
    // Down beside the tomato at its grasp height, a finger through its middle: the fingers open
    // along the world's y at home orientation, half the opening plus half a finger off the TCP.
    const int tomato = scene.findObject("tomato");
    const Eigen::Vector3d grasp = start.objects[tomato].pose.position + scene.objects[tomato].grasp;
    const double finger = 0.5 * (scene.gripper.opening + scene.gripper.finger.x());
    const Eigen::Vector3d below = grasp + Eigen::Vector3d(0.0, finger, 0.0);
    Eigen::Isometry3d target = home();
    const Eigen::Vector3d from = target.translation();
    const Eigen::Vector3d above = below + Eigen::Vector3d(0.0, 0.0, 0.15);
    for (int i = 1; i <= 60; ++i) {  // 1 cm steps or less, as a drag moves
        target.translation() = from + (above - from) * (i / 60.0);
        ASSERT_TRUE(follower.moveTo(target, &world).ok) << i;
    }
    FollowResult r;
    for (int i = 1; i <= 15 && (i == 1 || r.ok); ++i) {
        target.translation() = above + (below - above) * (i / 15.0);
        r = follower.moveTo(target, &world);
    }
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.reason, "the gripper would be inside the tomato");
    EXPECT_EQ(r.joints, follower.joints());
    // The arm alone can go there.
    EXPECT_TRUE(follower.moveTo(target).ok);
}

}  // namespace
}  // namespace sb
