// The latent planner on a small model trained here on kitchen demos: targets inside
// and a few cm beyond the demonstrated area, weights untouched, honest residuals, bad channels.
#include "core/plan/latent_planner.h"
#include "core/util/diagnostic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "core/sim/collision.h"
#include "tests/core/plan/kitchen_model.h"

namespace sb {
namespace {

class LatentPlannerTest : public ::testing::Test {
protected:
    // The plan tests' model of the ten kitchen skills (kitchen_model.h). A model of only pick,
    // place and pour at one region planned well with -march=native but not without it (the
    // sanitizer build): its training ended elsewhere.
    static void SetUpTestSuite() {
        scene_ = std::make_unique<KitchenScene>(loadDefaultScene());
        const std::vector<SkillSpec> skills = kitchenSkills(*scene_);
        const int region = scene_->findRegion("left of stove");
        pick_ = codeOf(skills, {SkillAction::Pick, region});
        place_ = codeOf(skills, {SkillAction::Place, region});
        model_ = &test::kitchenPlanningModel();
    }
    static int codeOf(const std::vector<SkillSpec>& skills, const SkillSpec& skill) {
        return static_cast<int>(std::find(skills.begin(), skills.end(), skill) - skills.begin());
    }
    static void TearDownTestSuite() {
        model_ = nullptr;
        scene_.reset();
    }

    // Where a new pick demo at the left of the stove grasps, in the base frame, moved by `shift`
    // (world metres).
    static Eigen::Vector3d pickTarget(std::uint64_t seed, const Eigen::Vector3d& shift) {
        const GeneratedDemo d =
            generateDemo(*scene_, {SkillAction::Pick, scene_->findRegion("left of stove")}, seed);
        return scene_->baseToWorld().inverse() * (d.target + shift);
    }

    // The planned trajectory's position at the reported contact time.
    static Eigen::Vector3d contactPoint(const LatentPlan& plan) {
        const auto i =
            std::size_t(std::lround(plan.contactTime * double(plan.trajectory.size() - 1)));
        return plan.trajectory.samples.at(i).position;
    }

    inline static std::unique_ptr<KitchenScene> scene_;
    inline static const VqCnmp* model_ = nullptr;
    inline static int pick_ = 0;   // the code of pick(left of stove)
    inline static int place_ = 0;  // the code of place(left of stove)
};

TEST_F(LatentPlannerTest, ReachesTargetsInsideTheDemonstratedArea) {
    for (std::uint64_t seed : {101, 102, 103}) {
        const Eigen::Vector3d target = pickTarget(seed, Eigen::Vector3d::Zero());
        const LatentPlan plan = planLatent(*model_, model_->code(pick_), SkillAction::Pick, target);
        EXPECT_TRUE(plan.reached) << "seed " << seed << ": residual " << plan.residual;
        EXPECT_LE(plan.residual, 0.02);
        EXPECT_NEAR((contactPoint(plan) - target).norm(), plan.residual, 1e-9);
        EXPECT_EQ(plan.trajectory.size(), 100u);
        EXPECT_NEAR(plan.trajectory.samples.back().t, 10.0, 1e-9);
        // The contact is where the decoded gripper first closes.
        const auto i = std::size_t(std::lround(plan.contactTime * 99.0));
        EXPECT_LT(plan.trajectory.samples[i].gripper, 0.5);
        EXPECT_GE(plan.trajectory.samples[i - 1].gripper, 0.5);
    }
}

TEST_F(LatentPlannerTest, ReachesTargetsAFewCentimetresBeyondTheDemonstratedArea) {
    const Region& r = scene_->regions[scene_->findRegion("left of stove")];
    // 3 cm past the demo area's edge, sideways and in depth.
    const double side = 0.5 * r.demoSize.y() + 0.03, depth = 0.5 * r.demoSize.x() + 0.03;
    for (const Eigen::Vector3d& shift :
         {Eigen::Vector3d(0, side, 0), Eigen::Vector3d(depth, 0, 0)}) {
        const GeneratedDemo d =
            generateDemo(*scene_, {SkillAction::Pick, scene_->findRegion("left of stove")}, 7);
        Eigen::Vector3d world = d.target;
        world.head<2>() = r.demoCenter + shift.head<2>();
        const Eigen::Vector3d target = scene_->baseToWorld().inverse() * world;
        const LatentPlan plan = planLatent(*model_, model_->code(pick_), SkillAction::Pick, target);
        EXPECT_GT(plan.initialResidual, 0.03);
        EXPECT_TRUE(plan.reached) << "shift " << shift.transpose() << ": residual "
                                  << plan.residual;
        EXPECT_NEAR((contactPoint(plan) - target).norm(), plan.residual, 1e-9);
    }
}

TEST_F(LatentPlannerTest, PlacesAtTheReleasePoint) {
    const GeneratedDemo d =
        generateDemo(*scene_, {SkillAction::Place, scene_->findRegion("left of stove")}, 55);
    const Eigen::Vector3d target =
        scene_->baseToWorld().inverse() * (d.target + scene_->objects[d.object].grasp);
    const LatentPlan plan = planLatent(*model_, model_->code(place_), SkillAction::Place, target);
    EXPECT_TRUE(plan.reached) << plan.residual;
    const auto i = std::size_t(std::lround(plan.contactTime * 99.0));
    EXPECT_GE(plan.trajectory.samples[i].gripper, 0.5);  // the first open sample
    EXPECT_LT(plan.trajectory.samples[i - 1].gripper, 0.5);
}

TEST_F(LatentPlannerTest, NeverTouchesTheWeightsAndKeepsTheEndsNearHome) {
    const std::vector<float> before = model_->parameters();
    const Eigen::VectorXd code = model_->code(pick_);
    const Eigen::Vector3d target = pickTarget(104, Eigen::Vector3d(0.0, 0.04, 0.0));
    const LatentPlan plan = planLatent(*model_, code, SkillAction::Pick, target);
    EXPECT_EQ(model_->parameters(), before);
    EXPECT_EQ(model_->code(pick_), code);
    EXPECT_LT(plan.residual, 0.5 * plan.initialResidual);
    EXPECT_NE(plan.z, code);
    // The contact term alone (the paper's loss) drags home along; the path and end terms keep
    // the first and last positions within 5 cm of the skill's own.
    LatentPlanOptions contactOnly;
    contactOnly.pathWeight = contactOnly.endWeight = 0.0;
    const LatentPlan loose = planLatent(*model_, code, SkillAction::Pick, target, contactOnly);
    const Decoding start = model_->decode(code, VqCnmp::evenTimes(100));
    for (std::size_t i : {std::size_t(0), std::size_t(99)}) {
        const Eigen::Vector3d was = start.mean.row(Eigen::Index(i)).head<3>().transpose();
        const double kept = (plan.trajectory.samples[i].position - was).norm();
        EXPECT_LT(kept, 0.05) << i;
        EXPECT_LT(kept, (loose.trajectory.samples[i].position - was).norm()) << i;
    }
}

TEST_F(LatentPlannerTest, KeepsTheApproachOverTheObject) {
    // Across the direction the gripper arrives from, the path around the contact keeps the
    // skill's own shape relative to its contact point: the fingers come down over the object.
    const Eigen::VectorXd code = model_->code(pick_);
    const Eigen::Vector3d target = pickTarget(105, Eigen::Vector3d(0.02, 0.04, 0.0));
    // To 5 mm, as the executor plans: at the paper's 2 cm the plan stops after a few iterations,
    // before the approach term has acted.
    LatentPlanOptions with;
    with.tolerance = 0.005;
    LatentPlanOptions without = with;
    without.approachWeight = 0.0;
    const Decoding own = model_->decode(code, VqCnmp::evenTimes(100));
    auto drift = [&](const LatentPlanOptions& options) {
        const LatentPlan plan = planLatent(*model_, code, SkillAction::Pick, target, options);
        EXPECT_TRUE(plan.reached) << plan.residual;
        const auto c = std::size_t(std::lround(plan.contactTime * 99.0));
        const auto from = c - std::size_t(with.approachWindow * 99.0);
        const Eigen::Vector3d ownContact = own.mean.row(Eigen::Index(c)).head<3>().transpose();
        const Eigen::Vector3d arrive =
            (ownContact - own.mean.row(Eigen::Index(from)).head<3>().transpose()).normalized();
        double worst = 0.0;
        for (std::size_t i = from; i <= c; ++i) {
            const Eigen::Vector3d want =
                own.mean.row(Eigen::Index(i)).head<3>().transpose() - ownContact;
            const Eigen::Vector3d got =
                plan.trajectory.samples[i].position - plan.trajectory.samples[c].position;
            const Eigen::Vector3d off = got - want;
            worst = std::max(worst, (off - off.dot(arrive) * arrive).norm());
        }
        return worst;
    };
    const double kept = drift(with), loose = drift(without);
    EXPECT_LT(kept, 0.015) << "without the approach term: " << loose;
    EXPECT_LT(kept, 0.75 * loose);
}

TEST_F(LatentPlannerTest, KeepsTheGripperClearOfAnObstacleOnItsWay) {
    // A 3 cm block beside the outer finger's tip where the gripper hovers over the object before
    // it comes down: the plain plan clips it all the way down, the plan that knows the scene
    // less. (Ten times the weight kept it out entirely in the Release build, but under the
    // sanitizer build's arithmetic missed the target: the lagged gradient overshoots.)
    const Eigen::VectorXd code = model_->code(pick_);
    const Eigen::Vector3d target = pickTarget(106, Eigen::Vector3d::Zero());
    LatentPlanOptions options;
    options.tolerance = 0.005;
    const LatentPlan plain = planLatent(*model_, code, SkillAction::Pick, target, options);
    const Eigen::Isometry3d toWorld = scene_->baseToWorld();
    const Eigen::Matrix3d tool = scene_->robot.home.orientation.toRotationMatrix();
    const GripperSpec& g = scene_->gripper;
    const double fingerX = 0.5 * (g.opening + g.finger.x());
    const std::size_t at = plain.trajectory.size() / 3;
    KitchenScene blocked = *scene_;
    Fixture block;
    block.name = "block";
    block.shape.size = Eigen::Vector3d::Constant(0.03);
    block.pose.position = toWorld * plain.trajectory.samples[at].position +
                          tool * Eigen::Vector3d(fingerX + 0.015, 0.0, 0.5 * g.finger.z());
    blocked.fixtures.push_back(block);
    const CollisionWorld world(blocked);
    auto hits = [&](const LatentPlan& plan) {
        int n = 0;
        for (const EeSample& s : plan.trajectory.samples) {
            Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
            tcp.linear() = s.orientation.normalized().toRotationMatrix();
            tcp.translation() = s.position;
            const auto hit = world.gripperHit(toWorld * tcp);
            n += hit && hit->name == "block";
        }
        return n;
    };
    ASSERT_GT(hits(plain), 0);
    WorldState empty = initialState(blocked);
    for (ObjectState& o : empty.objects) o.status = ObjectStatus::Absent;
    const PlanScene planned = planScene(blocked, empty);
    EXPECT_EQ(planned.obstacles.size(), blocked.fixtures.size());
    const LatentPlan clear =
        planLatent(*model_, code, SkillAction::Pick, target, options, &planned);
    EXPECT_TRUE(clear.reached) << clear.residual;
    EXPECT_LT(hits(clear), hits(plain));
}

TEST_F(LatentPlannerTest, ReportsTheResidualHonestlyWhenUnreachable) {
    LatentPlanOptions options;
    options.maxIterations = 40;
    const Eigen::Vector3d target(5.0, 5.0, 5.0);
    const LatentPlan plan =
        planLatent(*model_, model_->code(pick_), SkillAction::Pick, target, options);
    EXPECT_FALSE(plan.reached);
    EXPECT_EQ(plan.iterations, 40);
    EXPECT_GT(plan.residual, 4.0);
    EXPECT_LE(plan.residual, plan.initialResidual);
    EXPECT_NEAR((contactPoint(plan) - target).norm(), plan.residual, 1e-9);
}

TEST_F(LatentPlannerTest, BadChannelsAndLatentsAreClearErrors) {
    std::vector<std::string> channels = model_->channels();
    std::replace(channels.begin(), channels.end(), std::string("gripper"), std::string("grip"));
    const VqCnmp renamed(model_->config(), channels, model_->standardization(),
                         model_->sigmaFloor(), model_->parameters());
    try {
        planLatent(renamed, renamed.code(pick_), SkillAction::Pick, Eigen::Vector3d::Zero());
        FAIL() << "no error";
    } catch (const sb::Error& e) {
        EXPECT_NE(std::string(e.what()).find("needs the position and the gripper"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("grip"), std::string::npos);
    }
    try {
        planLatent(*model_, Eigen::VectorXd::Zero(3), SkillAction::Pick, Eigen::Vector3d::Zero());
        FAIL() << "no error";
    } catch (const sb::Error& e) {
        EXPECT_NE(std::string(e.what()).find("3 entries"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace sb
