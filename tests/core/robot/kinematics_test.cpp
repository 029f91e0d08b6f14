// FK against the published UR10 DH kinematics, the Jacobian, IK round trips, trajectory IK.
#include "core/robot/arm_path.h"
#include "core/robot/kinematics.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core/util/diagnostic.h"
#include "core/util/rng.h"
#include "tests/support/temp_dir.h"

namespace sb {
namespace {

// The standard DH formula with the published UR10 table: T = prod Rz(q) Tz(d) Tx(a) Rx(alpha).
Eigen::Isometry3d ur10Dh(const Eigen::VectorXd& q) {
    const std::array<double, 6> d{0.1273, 0, 0, 0.163941, 0.1157, 0.0922};
    const std::array<double, 6> a{0, -0.612, -0.5723, 0, 0, 0};
    const std::array<double, 6> alpha{M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 6; ++i) {
        Eigen::Matrix4d m;
        const double ct = std::cos(q[i]), st = std::sin(q[i]);
        const double ca = std::cos(alpha[i]), sa = std::sin(alpha[i]);
        m << ct, -st * ca, st * sa, a[i] * ct, st, ct * ca, -ct * sa, a[i] * st, 0, sa, ca, d[i], 0,
            0, 0, 1;
        t = t * Eigen::Isometry3d(m);
    }
    return t;
}

const RobotModel& ur10() {
    static const RobotModel robot = loadUrdf(defaultRobotPath());
    return robot;
}

Eigen::VectorXd vec(std::initializer_list<double> v) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(v.size()));
    int i = 0;
    for (double x : v) q[i++] = x;
    return q;
}

TEST(Kinematics, Ur10ForwardMatchesPublishedDh) {
    const KinematicChain flange(ur10(), "base_link", "wrist_3_link");
    ASSERT_EQ(flange.dof(), 6);
    const std::vector<Eigen::VectorXd> configs = {
        vec({0, 0, 0, 0, 0, 0}), vec({0, -M_PI / 2, 0, -M_PI / 2, 0, 0}),
        vec({0.3, -1.2, 1.5, -0.9, 1.1, 0.4}), vec({-2.0, -0.5, -2.2, 1.3, -0.7, 3.0}),
        vec({1.57, -2.5, 2.0, 0.5, 2.5, -1.0})};
    for (const Eigen::VectorXd& q : configs) {
        const Eigen::Isometry3d got = flange.forward(q);
        const Eigen::Isometry3d want = ur10Dh(q);
        EXPECT_LT((got.translation() - want.translation()).norm(), 1e-6) << q.transpose();
        EXPECT_LT((got.linear() - want.linear()).norm(), 1e-6) << q.transpose();
    }
    // At zero the arm lies stretched along -x: a2 + a3 out, d4 + d6 sideways... (DH values).
    const Eigen::Vector3d zero = flange.forward(Eigen::VectorXd::Zero(6)).translation();
    EXPECT_NEAR(zero.x(), -1.1843, 1e-6);
    EXPECT_NEAR(zero.y(), -0.163941 - 0.0922, 1e-6);
    EXPECT_NEAR(zero.z(), 0.1273 - 0.1157, 1e-6);
}

TEST(Kinematics, ToolPointIsBetweenTheFingersAlongTheFlangeAxis) {
    const KinematicChain tool(ur10(), "base_link", "tcp");
    const Eigen::VectorXd q = vec({0.3, -1.2, 1.5, -0.9, 1.1, 0.4});
    const Eigen::Isometry3d f = ur10Dh(q);
    const Eigen::Isometry3d t = tool.forward(q);
    EXPECT_LT((t.translation() - (f * Eigen::Vector3d(0, 0, 0.09))).norm(), 1e-6);
    EXPECT_LT((t.linear() - f.linear()).norm(), 1e-6);
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
    const KinematicChain tool(ur10(), "base_link", "tcp");
    const Eigen::VectorXd q = vec({0.3, -1.2, 1.5, -0.9, 1.1, 0.4});
    const auto jac = tool.jacobian(q);
    const double h = 1e-7;
    for (int i = 0; i < 6; ++i) {
        Eigen::VectorXd qp = q;
        qp[i] += h;
        const Eigen::Isometry3d a = tool.forward(q), b = tool.forward(qp);
        const Eigen::Vector3d v = (b.translation() - a.translation()) / h;
        const Eigen::AngleAxisd w(b.linear() * a.linear().transpose());
        EXPECT_LT((jac.block<3, 1>(0, i) - v).norm(), 1e-5) << i;
        EXPECT_LT((jac.block<3, 1>(3, i) - w.angle() * w.axis() / h).norm(), 1e-5) << i;
    }
}

TEST(Kinematics, MimicJointFollowsItsMaster) {
    const KinematicChain left(ur10(), "gripper_palm", "left_finger");
    const KinematicChain right(ur10(), "gripper_palm", "right_finger");
    ASSERT_EQ(right.dof(), 0);  // its master is not in this chain: stays at the offset
    ASSERT_EQ(left.dof(), 1);
    EXPECT_NEAR(left.forward(vec({0.05})).translation().x(), 0.0575, 1e-12);
    EXPECT_NEAR(right.forward(Eigen::VectorXd()).translation().x(), -0.0075, 1e-12);
}

TEST(Kinematics, MimicJointInTheChainSharesItsMastersVariable) {
    test::TempDir dir;
    const auto file = dir.write("m.urdf", R"(<robot name="m">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <origin xyz="1 0 0"/></joint>
  <joint name="j2" type="continuous"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
    <origin xyz="1 0 0"/><mimic joint="j1" multiplier="2" offset="0.1"/></joint>
</robot>)");
    const KinematicChain chain(loadUrdf(file), "a", "c");
    ASSERT_EQ(chain.dof(), 1);
    const Eigen::VectorXd q = vec({0.3});
    const Eigen::Isometry3d t = chain.forward(q);
    EXPECT_NEAR(Eigen::AngleAxisd(t.linear()).angle(), 0.3 + 0.7, 1e-9);
    const auto jac = chain.jacobian(q);
    EXPECT_NEAR(jac(5, 0), 3.0, 1e-12);  // d(total yaw)/dq = 1 + multiplier
    const Eigen::VectorXd qp = vec({0.3 + 1e-7});
    const Eigen::Vector3d v = (chain.forward(qp).translation() - t.translation()) / 1e-7;
    EXPECT_LT((jac.block<3, 1>(0, 0) - v).norm(), 1e-5);
}

TEST(Kinematics, UnknownOrUnrelatedLinksAreErrors) {
    EXPECT_THROW(KinematicChain(ur10(), "base_link", "nope"), InputError);
    EXPECT_THROW(KinematicChain(ur10(), "tcp", "base_link"), InputError);
}

TEST(Kinematics, IkRoundTripOnRandomReachablePoses) {
    const KinematicChain tool(ur10(), "base_link", "tcp");
    Rng rng(42);
    const Eigen::VectorXd seed = homePosture(tool);
    int solved = 0;
    double worstPosition = 0.0, worstAngle = 0.0;
    const int n = 1000;
    for (int k = 0; k < n; ++k) {
        Eigen::VectorXd q(6);
        for (int i = 0; i < 6; ++i) q[i] = rng.uniform(-M_PI, M_PI);
        const Eigen::Isometry3d target = tool.forward(q);
        const IkResult r = solveIk(tool, target, seed);
        const Eigen::Isometry3d got = tool.forward(r.q);
        const double p = (got.translation() - target.translation()).norm();
        const double a = Eigen::AngleAxisd(got.linear() * target.linear().transpose()).angle();
        if (r.success && p < 1e-3 && a < 0.5 * M_PI / 180.0) {
            ++solved;
            worstPosition = std::max(worstPosition, p);
            worstAngle = std::max(worstAngle, a);
        }
    }
    EXPECT_GE(solved, 990) << "of " << n;
    RecordProperty("solved", solved);
    EXPECT_LT(worstPosition, 1e-3);
    EXPECT_LT(worstAngle, 0.5 * M_PI / 180.0);
}

TEST(Kinematics, TrajectoryIkReportsUnreachableSamples) {
    const KinematicChain tool(ur10(), "base_link", "tcp");
    const Eigen::VectorXd home = homePosture(tool);
    const Eigen::Isometry3d start = tool.forward(home);
    std::vector<Eigen::Isometry3d> path;
    for (int i = 0; i < 20; ++i) {
        Eigen::Isometry3d t = start;
        t.translation().x() += 0.01 * i;
        path.push_back(t);
    }
    path[7].translation() = Eigen::Vector3d(3.0, 0.0, 0.0);  // far beyond the 1.3 m reach
    ArmPathOptions options;
    options.restarts = 2;
    const TrajectoryIk r = solveTrajectoryIk(tool, path, home, options);
    ASSERT_EQ(r.joints.size(), path.size());
    EXPECT_EQ(r.unreachable, std::vector<int>{7});
    ASSERT_EQ(r.reasons.size(), 1U);
    EXPECT_NE(r.reasons[0].find("out of reach"), std::string::npos) << r.reasons[0];
    EXPECT_EQ(r.joints[7], r.joints[6]);  // an unreachable sample is drawn where the arm was
    // Seeded by the previous sample, neighbouring solutions stay close.
    EXPECT_LT((r.joints[3] - r.joints[2]).cwiseAbs().maxCoeff(), 0.1);
}

}  // namespace
}  // namespace sb
