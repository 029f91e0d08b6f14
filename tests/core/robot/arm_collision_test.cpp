// The arm against the kitchen's furniture: the home posture is clear, an arm lowered into the
// counter is not, and trajectory IK marks a sample it can only reach through the counter.
#include "core/robot/arm_collision.h"

#include <gtest/gtest.h>

#include "core/robot/arm_path.h"

namespace sb {
namespace {

class ArmCollisionTest : public ::testing::Test {
protected:
    ArmCollisionTest()
        : scene_(loadDefaultScene()),
          robot_(loadUrdf(defaultRobotPath())),
          chain_(robot_, robot_.root, defaultTipLink(robot_)),
          world_(chain_, scene_) {}

    KitchenScene scene_;
    RobotModel robot_;
    KinematicChain chain_;
    ArmCollision world_;
};

TEST_F(ArmCollisionTest, TheHomePostureIsClearAndElbowUp) {
    const Eigen::VectorXd home = sceneHomePosture(chain_, scene_, world_);
    EXPECT_FALSE(world_.hit(home));
    // Its tool is at the scene's home pose.
    const Eigen::Isometry3d tool = scene_.baseToWorld() * chain_.forward(home);
    EXPECT_LT((tool.translation() - scene_.robot.home.position).norm(), 1e-4);
    // Elbow up: the elbow (the forearm's frame) above the shoulder.
    Eigen::Vector3d shoulder, elbow;
    for (const auto& [name, pose] : chain_.linkPoses(home)) {
        if (name == "upper_arm_link") shoulder = pose.translation();
        if (name == "forearm_link") elbow = pose.translation();
    }
    EXPECT_GT(elbow.z(), shoulder.z() + 0.3);
}

TEST_F(ArmCollisionTest, AnArmLoweredIntoTheCounterHitsIt) {
    Eigen::VectorXd down = sceneHomePosture(chain_, scene_, world_);
    down[1] = 0.6;  // shoulder lift: the upper arm points below the horizontal
    const std::optional<ArmHit> hit = world_.hit(down);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->fixture, "counter");
    EXPECT_TRUE(hit->link == "upper_arm_link" || hit->link == "forearm_link" ||
                hit->link.rfind("wrist", 0) == 0)
        << hit->link;
}

TEST_F(ArmCollisionTest, ASampleReachableOnlyThroughTheCounterIsMarked) {
    const Eigen::VectorXd home = sceneHomePosture(chain_, scene_, world_);
    const Eigen::Isometry3d start = chain_.forward(home);
    std::vector<Eigen::Isometry3d> path;
    for (int i = 0; i < 6; ++i) {
        Eigen::Isometry3d t = start;
        t.translation().z() -= 0.02 * i;
        path.push_back(t);
    }
    // 5 cm below the counter top, within the arm's reach.
    path[3].translation().z() = -0.05;
    const TrajectoryIk ik = solveTrajectoryIk(chain_, path, home, {}, &world_);
    ASSERT_EQ(ik.unreachable, std::vector<int>{3});
    EXPECT_EQ(ik.collisions, 1);
    EXPECT_NE(ik.reasons[0].find("inside the counter"), std::string::npos) << ik.reasons[0];
    EXPECT_EQ(ik.joints[3], ik.joints[2]);  // drawn where the arm was last clear
    for (const Eigen::VectorXd& q : ik.joints) EXPECT_FALSE(world_.hit(q));
    EXPECT_LE(ik.maxJointStep, 0.5);
}

}  // namespace
}  // namespace sb
