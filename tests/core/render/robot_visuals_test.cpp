// Tests of posing a robot's link visuals: every visual drawn, the tool link where FK puts it,
// fingers off the arm's chain following their joints, and stand-in boxes in a warning colour.
#include "core/render/robot_visuals.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/robot/kinematics.h"

namespace sb {
namespace {

const RobotModel& ur10() {
    static const RobotModel robot = loadUrdf(defaultRobotPath());
    return robot;
}

const LinkVisual* find(const std::vector<LinkVisual>& v, const std::string& name) {
    const auto it =
        std::find_if(v.begin(), v.end(), [&](const LinkVisual& x) { return x.name == name; });
    return it == v.end() ? nullptr : &*it;
}

TEST(RobotVisuals, EveryVisualOfEveryLinkIsDrawn) {
    std::size_t expected = 0;
    for (const Link& l : ur10().links) expected += l.visuals.size();
    const auto visuals = robotLinkVisuals(ur10(), {}, Eigen::Isometry3d::Identity());
    EXPECT_EQ(visuals.size(), expected);
    EXPECT_GE(visuals.size(), 10U);  // base, shoulder x2, upper arm x2, ..., palm, two fingers
    const LinkVisual* base = find(visuals, "base_link/0");
    ASSERT_NE(base, nullptr);
    EXPECT_EQ(base->shape.kind, DrawShapeKind::Cylinder);
    EXPECT_TRUE(base->shape.size.isApprox(Eigen::Vector3d(0.18, 0.18, 0.08)));
}

TEST(RobotVisuals, ToolLinkFrameEqualsForwardKinematicsInTheWorld) {
    const RobotModel& robot = ur10();
    const KinematicChain chain(robot, "base_link", "tcp");
    Eigen::VectorXd q(6);
    q << 0.3, -1.2, 1.4, -1.7, -1.5, 0.6;
    JointValues values;
    for (int k = 0; k < chain.dof(); ++k) values[chain.jointNames()[k]] = q[k];
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translate(Eigen::Vector3d(0.5, -0.2, 0.9))
        .rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));

    const auto frames = robotLinkFrames(robot, values);
    ASSERT_EQ(frames.size(), robot.links.size());
    const auto tcp = static_cast<std::size_t>(robot.findLink("tcp"));
    EXPECT_TRUE(frames[tcp].isApprox(chain.forward(q), 1e-12));

    // The palm visual sits at base * palm frame * its origin; the palm is fixed 9 cm behind
    // the TCP along the approach axis.
    const auto visuals = robotLinkVisuals(robot, values, base);
    const LinkVisual* palm = find(visuals, "gripper_palm/0");
    ASSERT_NE(palm, nullptr);
    const auto palmLink = static_cast<std::size_t>(robot.findLink("gripper_palm"));
    EXPECT_TRUE(palm->pose.isApprox(
        base * frames[palmLink] * robot.links[palmLink].visuals[0].origin, 1e-12));
    const Eigen::Isometry3d tcpWorld = base * chain.forward(q);
    EXPECT_NEAR((base * frames[palmLink]).translation().dot(tcpWorld.linear().col(2)) -
                    tcpWorld.translation().dot(tcpWorld.linear().col(2)),
                -0.09, 1e-9);
}

TEST(RobotVisuals, FingersFollowTheirJointAndTheMimic) {
    const RobotModel& robot = ur10();
    const auto left = static_cast<std::size_t>(robot.findLink("left_finger"));
    const auto right = static_cast<std::size_t>(robot.findLink("right_finger"));
    auto gap = [&](double value) {
        const auto f = robotLinkFrames(robot, {{"left_finger_joint", value}});
        return (f[left].translation() - f[right].translation()).norm();
    };
    // Finger origins are 1.5 cm apart (one thickness); each moves out by the joint value.
    EXPECT_NEAR(gap(0.0), 0.015, 1e-12);
    EXPECT_NEAR(gap(0.04), 0.015 + 0.08, 1e-12);
}

TEST(RobotVisuals, MeshThatFailedToLoadIsAStandInBoxInAWarningColour) {
    const std::string urdf = R"(<robot name="r">
  <link name="a"><visual><geometry><mesh filename="missing.stl"/></geometry></visual></link>
  <link name="b"><visual><geometry><sphere radius="0.1"/></geometry></visual></link>
  <joint name="j" type="continuous"><parent link="a"/><child link="b"/>
    <origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint>
</robot>)";
    const RobotModel robot = parseUrdf(urdf, "/tmp/r.urdf");
    const auto visuals = robotLinkVisuals(robot, {{"j", 1.0}}, Eigen::Isometry3d::Identity());
    ASSERT_EQ(visuals.size(), 2U);
    const LinkVisual* a = find(visuals, "a/0");
    const LinkVisual* b = find(visuals, "b/0");
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->shape.kind, DrawShapeKind::Mesh);
    ASSERT_NE(a->shape.mesh, nullptr);
    EXPECT_GT(a->color[0], 0.9F);  // orange, unlike the default grey
    EXPECT_LT(a->color[2], 0.1F);
    EXPECT_EQ(b->shape.kind, DrawShapeKind::Sphere);
    EXPECT_DOUBLE_EQ(b->shape.size.x(), 0.2);
    EXPECT_TRUE(b->pose.translation().isApprox(Eigen::Vector3d(1, 0, 0)));
}

}  // namespace
}  // namespace sb
