// What the 3D view, the snapshot grids and plan runs show of the arm is believable: for every
// skill of a default discovery of the built-in kitchen and every task of the suite, no frame
// drawn has an arm link inside the counter or a cupboard, and no joint jumps more than 0.5 rad
// from one sample to the next.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/data/importer.h"
#include "core/discovery/discovery.h"
#include "core/plan/executor.h"
#include "core/plan/symbolic_planner.h"
#include "core/plan/task_suite.h"
#include "core/render/skill_replay.h"
#include "core/robot/arm_path.h"
#include "core/sim/demonstrator.h"
#include "tests/core/plan/kitchen_model.h"
#include "tests/support/temp_dir.h"

namespace sb {
namespace {

constexpr double kMaxJointStep = 0.5;  // rad between samples

class ArmClearance : public ::testing::Test {
protected:
    ArmClearance()
        : scene_(loadDefaultScene()),
          robot_(loadUrdf(defaultRobotPath())),
          chain_(robot_, robot_.root, defaultTipLink(robot_)),
          world_(chain_, scene_) {}

    Eigen::VectorXd joints(const JointValues& values) const {
        Eigen::VectorXd q(chain_.dof());
        for (int k = 0; k < chain_.dof(); ++k)
            q[k] = values.at(chain_.jointNames()[std::size_t(k)]);
        return q;
    }

    // Every drawn frame clear and continuous; returns the frames the arm cannot follow.
    std::size_t checkReplay(const KitchenReplay& replay, const std::string& what) const {
        EXPECT_TRUE(replay.hasRobot()) << replay.armProblem();
        for (std::size_t i = 0; i < replay.samples(); ++i) {
            const Eigen::VectorXd q = joints(replay.jointsAt(i));
            const std::optional<ArmHit> hit = world_.hit(q);
            EXPECT_FALSE(hit) << what << " frame " << i << ": " << hit->link << " in "
                              << hit->fixture;
            if (i == 0) continue;
            const double step = (q - joints(replay.jointsAt(i - 1))).cwiseAbs().maxCoeff();
            EXPECT_LE(step, kMaxJointStep) << what << " frame " << i;
        }
        for (int i : replay.unreachableSamples())
            std::printf("%s: frame %d unreachable: %s\n", what.c_str(), i,
                        replay.unreachableReason(std::size_t(i)).c_str());
        return replay.unreachableSamples().size();
    }

    KitchenScene scene_;
    RobotModel robot_;
    KinematicChain chain_;
    ArmCollision world_;
};

TEST_F(ArmClearance, EverySkillOfADefaultDiscoveryReplaysClear) {
    test::TempDir dir;
    writeKitchenDataset(dir.path() / "data", 4, 1);  // as File > New from built-in kitchen
    const Dataset data = importDataset(dir.path() / "data").dataset;
    FoldSettings settings;
    settings.jobs = 2;
    const DiscoveryReport report =
        runDiscovery(data, settings, dir.path() / "discovery", false, nullptr, {});
    ASSERT_FALSE(report.skills.empty());
    std::size_t unreachable = 0, frames = 0;
    for (const DiscoveredSkill& skill : report.skills) {
        const auto replay = skillReplay(scene_, data, skill, data.channels);
        unreachable += checkReplay(*replay, "skill " + std::to_string(skill.id));
        frames += replay->samples();
    }
    std::printf("discovery: %zu skills, %zu of %zu frames unreachable\n", report.skills.size(),
                unreachable, frames);
    EXPECT_EQ(unreachable, 0U);
}

TEST_F(ArmClearance, EveryTaskOfTheSuiteRunsClear) {
    const VqCnmp& model = test::kitchenPlanningModel();
    std::vector<SkillLabel> labels;
    const std::vector<SkillSpec> skills = kitchenSkills(scene_);
    for (int k = 0; k < int(skills.size()); ++k) {
        SkillLabel l;
        l.skillId = k;
        l.text = skillLabel(scene_, skills[std::size_t(k)]);
        labels.push_back(l);
    }
    int runs = 0, succeeded = 0, steps = 0, reconfigurations = 0;
    for (const Task& task : loadTaskSuite(defaultTaskDir(), scene_)) {
        const KitchenScene kitchen = variationScene(scene_, task, 0);
        const SkillLibrary library(kitchen, model, labels, {});
        const WorldState start = initialState(kitchen);
        const PlanResult plan = planSymbolic(kitchen, start, taskGoal(kitchen, task));
        ASSERT_TRUE(plan.found) << task.id << ": " << plan.failure;
        PlanExecutor executor(kitchen, model, library, chain_);
        const PlanRun run = executor.run(start, plan.plan);
        ++runs;
        succeeded += run.success ? 1 : 0;
        for (const StepResult& s : run.steps) {
            for (std::size_t i = 0; i < s.joints.size(); ++i) {
                const std::string where = task.id + " " + s.text + " sample " + std::to_string(i);
                EXPECT_FALSE(world_.hit(s.joints[i])) << where;
                if (i > 0) {
                    const double step = (s.joints[i] - s.joints[i - 1]).cwiseAbs().maxCoeff();
                    EXPECT_LE(step, kMaxJointStep) << where;
                }
            }
            ++steps;
        }
        // Between steps the arm may change configuration at home (ExecutorOptions::ik).
        for (std::size_t k = 1; k < run.steps.size(); ++k) {
            const StepResult& before = run.steps[k - 1];
            const StepResult& after = run.steps[k];
            if (before.joints.empty() || after.joints.empty()) continue;
            if ((after.joints.front() - before.joints.back()).cwiseAbs().maxCoeff() > kMaxJointStep)
                ++reconfigurations;
        }
        if (!run.success) std::printf("%s: %s\n", task.id.c_str(), run.failure.c_str());
    }
    std::printf(
        "suite: %d of %d tasks ran to the goal (%d steps, %d changes of configuration "
        "between steps)\n",
        succeeded, runs, steps, reconfigurations);
    // Measured: 15 of 20 (89 steps of fewest-side-effect plans); the five others fail on the
    // gripper touching a cupboard wall, which the execution checks, not the arm. This test's
    // model is trained in seconds; `eval tasks` measures a discovery's.
    EXPECT_GE(succeeded, 15);
}

}  // namespace
}  // namespace sb
