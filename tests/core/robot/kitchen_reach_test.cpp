// The bundled UR10 reaches every pose the kitchen demonstrator writes, elbow up, continuously
// and with no link inside the counter or a cupboard.
#include <gtest/gtest.h>

#include "core/robot/arm_path.h"
#include "core/sim/demonstrator.h"

namespace sb {
namespace {

TEST(KitchenReach, EveryDemonstratorSampleIsReachableByTheUr10) {
    const KitchenScene scene = loadDefaultScene();
    const KinematicChain tool(loadUrdf(defaultRobotPath()), "base_link", "tcp");
    const ArmCollision world(tool, scene);
    const Eigen::VectorXd home = sceneHomePosture(tool, scene, world);
    ASSERT_FALSE(world.hit(home));
    std::size_t samples = 0;
    std::size_t unreachable = 0;
    double worstPosition = 0.0, worstAngle = 0.0;
    for (std::uint64_t seed : {1U, 7U}) {
        for (const GeneratedDemo& demo : generateDemos(scene, kitchenSkills(scene), 4, seed)) {
            const TrajectoryIk r = solveTrajectoryIk(tool, demo.trajectory, home, {}, &world);
            samples += demo.trajectory.size();
            unreachable += r.unreachable.size();
            EXPECT_TRUE(r.unreachable.empty())
                << demo.label << " seed " << seed << ": " << r.unreachable.size()
                << " unreachable, first at sample " << r.unreachable.front() << ": "
                << r.reasons.front();
            EXPECT_LE(r.maxJointStep, 0.5) << demo.label << " seed " << seed;
            worstPosition = std::max(worstPosition, r.maxPositionError);
            worstAngle = std::max(worstAngle, r.maxOrientationError);
        }
    }
    EXPECT_GT(samples, 10000U);
    EXPECT_EQ(unreachable, 0U);
    EXPECT_LT(worstPosition, 1e-3);
    EXPECT_LT(worstAngle, 0.5 * M_PI / 180.0);
}

}  // namespace
}  // namespace sb
