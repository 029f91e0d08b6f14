// Tests of the LLM planner: the answer parser on well-formed and broken answers, the
// symbolic check of parsed plans, the prompt's fields, and whole requests to a loopback server.
#include "core/plan/llm_planner.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/util/diagnostic.h"
#include "tests/support/http_test_server.h"
#include "tests/support/temp_dir.h"
#include "tests/support/vlm_replies.h"

namespace sb {
namespace {

using nlohmann::json;

const KitchenScene& kitchen() {
    static const KitchenScene scene = loadDefaultScene();
    return scene;
}

PlanStep step(const std::string& action, const std::string& object, const std::string& region) {
    PlanStep s;
    s.skill = *parseSkillLabel(kitchen(), action + "(" + region + ")");
    s.object = kitchen().findObject(object);
    return s;
}

TEST(ParsePlanAnswer, ReadsTheTaggedPlanWithItsLines) {
    const ParsedPlan p = parsePlanAnswer(kitchen(),
                                         "<analysis>\nSalt stands in front.\n</analysis>\n"
                                         "<plan>\n"
                                         "Steps:\n"
                                         "1. pick(tomato, left of stove)\n"
                                         "2. place(tomato, pot)\n"
                                         "3. Done!\n"
                                         "</plan>\n");
    ASSERT_TRUE(p.ok()) << p.error;
    EXPECT_EQ(p.plan,
              (Plan{step("pick", "tomato", "left of stove"), step("place", "tomato", "pot")}));
    EXPECT_EQ(p.lines, (std::vector<int>{6, 7}));
    EXPECT_TRUE(p.done);
}

TEST(ParsePlanAnswer, ToleratesCaseSpacingBulletsArticlesAndPickUp) {
    const ParsedPlan p = parsePlanAnswer(kitchen(),
                                         "Here is my plan (short):\n"
                                         "- **1. Pick up (The Salt , Left_Cupboard)**\n"
                                         "2) PLACE( salt,  left of the stove ).\n"
                                         "* Step 3: `pick(oil-bottle, left cupboard)` - now free\n"
                                         "4. pour(oil bottle, POT)\n"
                                         "That is all.\n");
    ASSERT_TRUE(p.ok()) << p.error;
    EXPECT_EQ(
        p.plan,
        (Plan{step("pick", "salt", "left cupboard"), step("place", "salt", "left of stove"),
              step("pick", "oil bottle", "left cupboard"), step("pour", "oil bottle", "pot")}));
    EXPECT_EQ(p.lines, (std::vector<int>{2, 3, 4, 5}));
    EXPECT_FALSE(p.done);
}

TEST(ParsePlanAnswer, StopsAtDoneAndAcceptsAnEmptyPlan) {
    const ParsedPlan after = parsePlanAnswer(
        kitchen(), "<plan>\n1. pick(lemon, left of stove)\n2. Done.\n3. fly(lemon, moon)\n</plan>");
    ASSERT_TRUE(after.ok()) << after.error;
    EXPECT_EQ(after.plan.size(), 1u);
    EXPECT_TRUE(after.done);

    const ParsedPlan empty = parsePlanAnswer(kitchen(), "<plan>\n1. **Done**\n</plan>");
    ASSERT_TRUE(empty.ok()) << empty.error;
    EXPECT_TRUE(empty.plan.empty());
    EXPECT_TRUE(empty.done);
}

// The error of a one-step plan whose step is `line`, on the answer's line 3.
ParsedPlan brokenStep(const std::string& line) {
    return parsePlanAnswer(kitchen(), "<analysis>x</analysis>\n<plan>\n" + line + "\n</plan>");
}

TEST(ParsePlanAnswer, UnknownObjectNamesTheLineAndListsTheObjects) {
    const ParsedPlan p = parsePlanAnswer(
        kitchen(), "<plan>\n1. pick(salt, left cupboard)\n2. place(banana, pot)\n</plan>");
    EXPECT_FALSE(p.ok());
    EXPECT_EQ(p.errorLine, 3);
    EXPECT_EQ(p.plan.size(), 1u);  // the steps before the bad line are kept
    EXPECT_NE(p.error.find("line 3: unknown object \"banana\""), std::string::npos) << p.error;
    EXPECT_NE(p.error.find("tomato"), std::string::npos) << p.error;
    EXPECT_NE(p.error.find("oil bottle"), std::string::npos) << p.error;
}

TEST(ParsePlanAnswer, UnknownLocationAndActionListWhatExists) {
    const ParsedPlan location = brokenStep("1. pick(salt, fridge)");
    EXPECT_EQ(location.errorLine, 3);
    EXPECT_NE(location.error.find("unknown location \"fridge\""), std::string::npos)
        << location.error;
    EXPECT_NE(location.error.find("left cupboard, right cupboard"), std::string::npos)
        << location.error;

    const ParsedPlan action = brokenStep("1. grab(salt, left cupboard)");
    EXPECT_NE(action.error.find("line 3: unknown action \"grab\"; the actions are pick, place, "
                                "pour"),
              std::string::npos)
        << action.error;
}

TEST(ParsePlanAnswer, RejectsPicksFromThePotAndPoursElsewhere) {
    const ParsedPlan pick = brokenStep("1. pick(tomato, pot)");
    EXPECT_NE(pick.error.find("nothing can be picked from pot"), std::string::npos) << pick.error;
    const ParsedPlan pour = brokenStep("1. pour(milk, left of stove)");
    EXPECT_NE(pour.error.find("pouring goes only into pot, not left of stove"), std::string::npos)
        << pour.error;
}

TEST(ParsePlanAnswer, RejectsLinesThatAreNotSteps) {
    const ParsedPlan words = brokenStep("1. Pick up the tomato from the left of the stove");
    EXPECT_NE(words.error.find("line 3: expected a step such as pick("), std::string::npos)
        << words.error;
    const ParsedPlan args = brokenStep("1. pour(oil bottle)");
    EXPECT_NE(args.error.find("pour takes (object, location), not 1 argument"), std::string::npos)
        << args.error;
    const ParsedPlan open = brokenStep("1. pick(salt, left cupboard");
    EXPECT_NE(open.error.find("missing ')'"), std::string::npos) << open.error;
    const ParsedPlan tail = brokenStep("1. pick(salt, left cupboard) and place it in the pot");
    EXPECT_NE(tail.error.find("unexpected text after the step"), std::string::npos) << tail.error;
}

TEST(ParsePlanAnswer, AnAnswerWithoutStepsIsAnError) {
    EXPECT_EQ(parsePlanAnswer(kitchen(), "I cannot help with that.").error,
              "the answer has no <plan> section and no numbered steps");
    EXPECT_EQ(parsePlanAnswer(kitchen(), "<plan>\n</plan>").error,
              "the <plan> section holds no steps");
}

TEST(CheckPlan, NamesTheFirstStepWhosePreconditionFails) {
    const WorldState start = initialState(kitchen());
    const Goal goal = parseGoal(kitchen(), "poured(oil bottle, pot)");
    const PlanCheck check = checkPlan(
        kitchen(), start,
        {step("pick", "oil bottle", "left cupboard"), step("pour", "oil bottle", "pot")}, goal);
    EXPECT_FALSE(check.valid);
    EXPECT_EQ(check.failedStep, 0);
    EXPECT_EQ(check.reason,
              "step 1 pick(oil bottle, left cupboard): oil bottle is blocked by salt");
}

TEST(CheckPlan, RunsTheStepsInTurnAndChecksTheGoalAtTheEnd) {
    const WorldState start = initialState(kitchen());
    const Goal goal = parseGoal(kitchen(), "in(tomato, pot)");
    const Plan twoSteps = {step("pick", "tomato", "left of stove"), step("place", "tomato", "pot")};
    const PlanCheck good = checkPlan(kitchen(), start, twoSteps, goal);
    EXPECT_TRUE(good.valid) << good.reason;
    EXPECT_EQ(good.failedStep, -1);
    EXPECT_TRUE(goalSatisfied(kitchen(), good.end, goal));

    // Placing the tomato twice: the second place needs it held.
    Plan twice = twoSteps;
    twice.push_back(step("place", "tomato", "pot"));
    EXPECT_EQ(checkPlan(kitchen(), start, twice, goal).failedStep, 2);

    const PlanCheck shortPlan = checkPlan(kitchen(), start, {twoSteps[0]}, goal);
    EXPECT_FALSE(shortPlan.valid);
    EXPECT_EQ(shortPlan.failedStep, -1);
    EXPECT_TRUE(shortPlan.reason.starts_with("after the plan the goal is not met: "))
        << shortPlan.reason;
}

TEST(PlanPrompt, FieldsListPresentObjectsWithWhereTheyAreAndTheAllowedActions) {
    WorldState state = initialState(kitchen());
    state.objects[kitchen().findObject("pepper")].status = ObjectStatus::Absent;
    state = applyStep(kitchen(), state, step("pick", "tomato", "left of stove"));
    const auto values = planPromptValues(kitchen(), state, "Make a stew.");
    const std::string& objects = values.at("objects");
    EXPECT_NE(objects.find("- salt (pourable, spice, ingredient): at left cupboard\n"),
              std::string::npos)
        << objects;
    EXPECT_NE(objects.find("- oil bottle (pourable, liquid, ingredient): at left cupboard, "
                           "blocked by salt standing in front of it"),
              std::string::npos)
        << objects;
    EXPECT_NE(objects.find("- tomato (ingredient, vegetable, sour): held by the gripper"),
              std::string::npos)
        << objects;
    EXPECT_EQ(objects.find("pepper"), std::string::npos) << objects;
    EXPECT_EQ(values.at("hand"), "holding tomato");
    EXPECT_NE(values.at("locations").find("- pot (a container"), std::string::npos);
    const std::string& actions = values.at("actions");
    EXPECT_NE(actions.find("- pick(object, left cupboard)"), std::string::npos) << actions;
    EXPECT_NE(actions.find("- pour(object, pot)"), std::string::npos) << actions;
    EXPECT_EQ(actions.find("pick(object, pot)"), std::string::npos) << actions;
    EXPECT_EQ(values.at("goal"), "Make a stew.");
}

TEST(PlanPrompt, TheShippedFileLoadsAndATypoNamesItsLine) {
    const PromptTemplate shipped = loadPlanPrompt();
    EXPECT_NE(shipped.user.find("{objects}"), std::string::npos);
    EXPECT_NE(shipped.system.find("<plan>"), std::string::npos);

    test::TempDir dir;
    test::writeFile(dir.path() / "plan.txt", "Plan.\n### user\n{goal}\nObjects: {objets}\n");
    try {
        loadPlanPrompt(dir.path());
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().line, 4);
        EXPECT_NE(e.diagnostic().message.find("unknown field {objets}"), std::string::npos);
    }
}

// A loopback model that always gives `answer`.
struct FakeModel {
    explicit FakeModel(std::string answer)
        : server([answer](const test::ReceivedRequest&) {
              return test::jsonReply(200, test::chatCompletion(answer, "planner-9"));
          }) {}

    LlmPlanOptions options() const {
        LlmPlanOptions o;
        o.provider.baseUrl = server.url() + "/v1";
        o.provider.model = "planner";
        o.provider.timeoutSeconds = 10;
        o.imageWidth = 64;
        o.imageHeight = 48;
        o.supersample = 1;
        return o;
    }

    test::HttpTestServer server;
};

LlmPlanResult plan(const FakeModel& model, const std::string& goal) {
    return planWithLlm(kitchen(), initialState(kitchen()), "Put the tomato into the pot.",
                       parseGoal(kitchen(), goal), model.options());
}

TEST(PlanWithLlm, SendsImageAndObjectListAndReturnsTheCheckedPlan) {
    const FakeModel model(
        "<analysis>The tomato is free to take.</analysis>\n"
        "<plan>\n1. pick(tomato, left of stove)\n2. place(tomato, pot)\n3. Done\n</plan>");
    const LlmPlanResult r = plan(model, "in(tomato, pot)");
    EXPECT_TRUE(r.valid) << r.reason;
    EXPECT_EQ(r.invalidStep, -1);
    EXPECT_TRUE(r.reason.empty());
    EXPECT_EQ(r.plan,
              (Plan{step("pick", "tomato", "left of stove"), step("place", "tomato", "pot")}));
    EXPECT_EQ(r.planText, "1. pick(tomato, left of stove)\n2. place(tomato, pot)\n3. Done\n");
    EXPECT_EQ(r.reasoning, "The tomato is free to take.");
    EXPECT_EQ(r.provider, "openai");
    EXPECT_EQ(r.model, "planner-9");

    const auto requests = model.server.requests();
    ASSERT_EQ(requests.size(), 1u);
    const json body = json::parse(requests[0].body);
    EXPECT_EQ(body["model"], "planner");
    const std::string system = body["messages"][0]["content"];
    EXPECT_NE(system.find("pour(object, location)"), std::string::npos);
    const json& content = body["messages"][1]["content"];
    ASSERT_EQ(content.size(), 2u);
    const std::string user = content[0]["text"];
    EXPECT_NE(user.find("- lemon (ingredient, fruit, sour): at left of stove"), std::string::npos)
        << user;
    EXPECT_NE(user.find("- milk (pourable, liquid, ingredient): at right cupboard, blocked by "
                        "bean can"),
              std::string::npos)
        << user;
    EXPECT_NE(user.find("Gripper: empty"), std::string::npos) << user;
    EXPECT_NE(user.find("Goal: Put the tomato into the pot."), std::string::npos) << user;
    EXPECT_EQ(user.find('{'), std::string::npos) << "a field was left unfilled:\n" << user;
    const std::string url = content[1]["image_url"]["url"];
    ASSERT_TRUE(url.starts_with("data:image/png;base64,")) << url.substr(0, 40);
    const std::string png = test::base64Decode(url.substr(url.find(',') + 1));
    const cv::Mat image =
        cv::imdecode(std::vector<uchar>(png.begin(), png.end()), cv::IMREAD_COLOR);
    EXPECT_EQ(image.size(), cv::Size(64, 48));
}

TEST(PlanWithLlm, AStepWhosePreconditionFailsMakesThePlanInvalid) {
    const FakeModel model(
        "<plan>\n1. pick(oil bottle, left cupboard)\n2. pour(oil bottle, pot)\n3. Done\n</plan>");
    const LlmPlanResult r = plan(model, "poured(oil bottle, pot)");
    EXPECT_FALSE(r.valid);
    EXPECT_TRUE(r.parsed.ok());
    EXPECT_EQ(r.plan.size(), 2u);
    EXPECT_EQ(r.invalidStep, 0);
    EXPECT_EQ(r.reason, "step 1 pick(oil bottle, left cupboard): oil bottle is blocked by salt");
}

TEST(PlanWithLlm, AnUnknownObjectIsReportedWithTheAnswersLine) {
    const FakeModel model(
        "<analysis>Oil first.</analysis>\n<plan>\n1. pick(salt, left cupboard)\n"
        "2. pick(olive oil, left cupboard)\n</plan>");
    const LlmPlanResult r = plan(model, "poured(oil bottle, pot)");
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.invalidStep, 1);
    EXPECT_EQ(r.parsed.errorLine, 4);
    EXPECT_TRUE(r.reason.starts_with("line 4: unknown object \"olive oil\"; the scene has "))
        << r.reason;
    EXPECT_EQ(r.check.failedStep, -1);  // nothing was checked
    EXPECT_EQ(r.reasoning, "Oil first.");
}

TEST(PlanWithLlm, AStopRequestedBeforeAskingSendsNothing) {
    const FakeModel model("<plan>\n1. Done\n</plan>");
    std::stop_source stop;
    stop.request_stop();
    try {
        planWithLlm(kitchen(), initialState(kitchen()), "Nothing.", Goal{}, model.options(),
                    stop.get_token());
        ADD_FAILURE() << "no error";
    } catch (const VlmError& e) {
        EXPECT_EQ(e.kind(), VlmErrorKind::Cancelled);
    }
    EXPECT_TRUE(model.server.requests().empty());
}

}  // namespace
}  // namespace sb
