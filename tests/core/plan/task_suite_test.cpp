// Tests of the task suite: the files of resources/tasks load, every variation of every task has
// a plan the symbolic planner finds quickly and that reaches the goal, and bad task files are
// rejected with the file and the field.
#include "core/plan/task_suite.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/plan/side_effects.h"
#include "core/plan/symbolic_planner.h"
#include "core/util/diagnostic.h"
#include "tests/support/temp_dir.h"

namespace sb {
namespace {

const KitchenScene& kitchen() {
    static const KitchenScene scene = loadDefaultScene();
    return scene;
}

const std::vector<Task>& suite() {
    static const std::vector<Task> tasks = loadTaskSuite(defaultTaskDir(), kitchen());
    return tasks;
}

TEST(TaskSuite, HasThePapersTwentyTasksWithTenVariationsEach) {
    ASSERT_EQ(suite().size(), 20U);
    EXPECT_EQ(suite().front().id, "01_pick_oil_bottle");
    EXPECT_EQ(suite().front().name, "Pick up an oil bottle");
    for (const Task& t : suite()) {
        EXPECT_EQ(t.variations.size(), 10U) << t.id;
        EXPECT_FALSE(t.instruction.empty()) << t.id;
    }
}

TEST(TaskSuite, VariationSceneKeepsOnlyItsObjectsWherePlaced) {
    const Task& t = suite().front();
    const KitchenScene k = variationScene(kitchen(), t, 0);
    ASSERT_EQ(k.objects.size(), t.variations[0].placement.size());
    ASSERT_EQ(k.initial.size(), k.objects.size());
    for (const TaskPlacement& p : t.variations[0].placement) {
        const int o = k.findObject(p.object);
        ASSERT_GE(o, 0) << p.object;
        const Region& r = k.regions[k.findRegion(p.region)];
        EXPECT_TRUE(k.initial[o].pose.position.head<2>().isApprox(r.slotPositions.at(p.slot)));
        EXPECT_EQ(regionOf(k, initialState(k), o), k.findRegion(p.region));
    }
    // The scene itself is untouched and fixtures and regions are shared.
    EXPECT_EQ(kitchen().objects.size(), 8U);
    EXPECT_EQ(k.regions.size(), kitchen().regions.size());
}

TEST(TaskSuite, EveryVariationHasAShortPlanThatReachesTheGoal) {
    std::map<LengthClass, int> classes;
    for (const Task& t : suite()) {
        std::set<std::size_t> lengths;
        for (std::size_t v = 0; v < t.variations.size(); ++v) {
            const KitchenScene k = variationScene(kitchen(), t, int(v));
            const Goal g = taskGoal(k, t);
            const WorldState start = initialState(k);
            const PlanResult r = planSymbolic(k, start, g);
            ASSERT_TRUE(r.found) << t.id << " variation " << v << ": " << r.failure;
            EXPECT_FALSE(r.plan.empty()) << t.id << " variation " << v << " is solved already";
            EXPECT_EQ(runFailure(k, planRun(k, start, r.plan), g), "") << t.id << " " << v;
            EXPECT_EQ(planFailure(k, start, r.plan, g), "") << t.id << " " << v;
            ++classes[lengthClass(int(r.plan.size()))];
            lengths.insert(r.plan.size());
        }
        std::cout << t.id << ": " << *lengths.begin() << "-" << *lengths.rbegin() << " actions\n";
    }
    EXPECT_GT(classes[LengthClass::Short], 20);
    EXPECT_GT(classes[LengthClass::Medium], 20);
    EXPECT_GT(classes[LengthClass::Long], 10);
    std::cout << "plans: " << classes[LengthClass::Short] << " short, "
              << classes[LengthClass::Medium] << " medium, " << classes[LengthClass::Long]
              << " long\n";
}

// (weight, irreversible) of a plan's side effects, as the planner orders them.
std::pair<int, int> sideEffectCost(const KitchenScene& k, const Goal& g, const Plan& plan) {
    const WorldState start = initialState(k);
    int irreversible = 0;
    int moved = 0;
    for (const SideEffect& e : sideEffects(k, start, planRun(k, start, plan).back(), g))
        ++(e.kind == SideEffectKind::Moved ? moved : irreversible);
    return {2 * irreversible + moved, irreversible};
}

TEST(TaskSuite, PlansChangeNoMoreThanTheShortestPlans) {
    PlannerOptions fewestSteps;
    fewestSteps.avoidSideEffects = false;
    int effects = 0;
    int plansWithEffects = 0;
    int intoPot = 0;
    for (const Task& t : suite()) {
        for (std::size_t v = 0; v < t.variations.size(); ++v) {
            const KitchenScene k = variationScene(kitchen(), t, int(v));
            const Goal g = taskGoal(k, t);
            const WorldState start = initialState(k);
            const PlanResult tidy = planSymbolic(k, start, g);
            const PlanResult shortest = planSymbolic(k, start, g, fewestSteps);
            ASSERT_TRUE(tidy.found && shortest.found) << t.id << " " << v << tidy.failure;
            EXPECT_EQ(planFailure(k, start, tidy.plan, g), "") << t.id << " " << v;
            EXPECT_LE(sideEffectCost(k, g, tidy.plan), sideEffectCost(k, g, shortest.plan))
                << t.id << " " << v;
            effects += int(tidy.sideEffects.size());
            plansWithEffects += !tidy.sideEffects.empty();
            for (const SideEffect& e :
                 sideEffects(k, start, planRun(k, start, tidy.plan).back(), g))
                intoPot += e.kind == SideEffectKind::IntoPot;
        }
    }
    // The shortest plans leave 108 side effects in 95 of the 200 kitchens, 22 of them objects
    // put into the pot; what is left comes from kitchens too full to do without.
    EXPECT_EQ(effects, 23);
    EXPECT_EQ(plansWithEffects, 16);
    EXPECT_EQ(intoPot, 5);
}

TEST(TaskSuite, LengthClasses) {
    EXPECT_EQ(lengthClass(1), LengthClass::Short);
    EXPECT_EQ(lengthClass(2), LengthClass::Short);
    EXPECT_EQ(lengthClass(3), LengthClass::Medium);
    EXPECT_EQ(lengthClass(7), LengthClass::Medium);
    EXPECT_EQ(lengthClass(8), LengthClass::Long);
    EXPECT_STREQ(lengthClassName(LengthClass::Medium), "medium");
}

// The error loading a task file with this text gives, or "".
std::string loadError(const std::string& text) {
    test::TempDir dir;
    const auto file = dir.path() / "task.json";
    test::writeFile(file, text);
    try {
        loadTask(file, kitchen());
    } catch (const InputError& e) {
        std::string what = e.what();
        return what.substr(what.find("error: "));
    }
    return "";
}

std::string taskText(const std::string& goal, const std::string& variations) {
    return R"({"format": "skillbench-task", "version": 1, "name": "t", "instruction": "i", )"
           R"("goal": )" +
           goal + R"(, "variations": )" + variations + "}";
}

TEST(TaskSuite, BadFilesNameTheField) {
    const std::string one =
        R"([{"placement": [{"object": "tomato", "region": "pot", "slot": "a"}]}])";
    EXPECT_EQ(loadError(taskText(R"j("holding(tomato)")j", one)),
              "error: region 'pot' has no slot 'a' (field 'variations[0].placement[0].slot')");
    const std::string tomato =
        R"({"placement": [{"object": "tomato", "region": "left of stove", "slot": "a"}]})";
    EXPECT_EQ(loadError(taskText(R"j("holding(tomato)")j", "[" + tomato + "]")), "");
    EXPECT_EQ(loadError(taskText(R"j("holding(tomato)")j", "[" + tomato + ", " + tomato + "]")),
              "error: repeats variations[0] (field 'variations[1]')");
    EXPECT_EQ(loadError(taskText(R"j("holding(milk)")j", "[" + tomato + "]")),
              "error: the goal does not fit this variation: column 9: unknown object 'milk' "
              "(objects: tomato) (field 'variations[0]')");
    EXPECT_EQ(loadError(taskText(R"j("holding(tomatoe)")j", "[" + tomato + "]"))
                  .rfind("error: column 9: unknown object 'tomatoe'", 0),
              0U);
    const std::string sameSlot =
        R"({"placement": [{"object": "tomato", "region": "left of stove", "slot": "a"},)"
        R"(               {"object": "lemon", "region": "left of stove", "slot": "a"}]})";
    EXPECT_EQ(loadError(taskText(R"j("holding(tomato)")j", "[" + sameSlot + "]"))
                  .rfind("error: overlaps", 0),
              0U);
    EXPECT_EQ(loadError(R"({"format": "skillbench-task", "version": 1, "name": "t"})"),
              "error: missing field (field 'instruction')");
    EXPECT_EQ(loadError(taskText(R"j("holding(tomato)")j", "[]")),
              "error: a task needs at least one variation (field 'variations')");
}

}  // namespace
}  // namespace sb
