// Tests of the two-step labeling flow and the validator call, end to end through the real
// OpenAI-compatible client and a loopback server that replays the model's answers.
#include "core/vlm/vlm_labeler.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/project/label_schema.h"
#include "tests/support/http_test_server.h"
#include "tests/support/vlm_replies.h"

namespace sb {
namespace {

using nlohmann::json;
using test::HttpTestServer;
using test::jsonReply;
using test::noisePng;
using test::ReceivedRequest;

std::string chatAnswer(const std::string& text) {
    return test::chatCompletion(text, "gpt-replay");
}

// Replays `answers` in order, one per request.
class Replay {
public:
    explicit Replay(std::vector<std::string> answers)
        : answers_(std::move(answers)), server_([this](const ReceivedRequest&) {
              const size_t i = std::min(next_++, answers_.size() - 1);
              return jsonReply(200, chatAnswer(answers_[i]));
          }) {}

    std::unique_ptr<VlmClient> client() const {
        ProviderConfig config;
        config.baseUrl = server_.url() + "/v1";
        config.model = "gpt-asked";
        config.timeoutSeconds = 5;
        return makeVlmClient(config);
    }
    // The text parts and the decoded image sizes of request i.
    json body(size_t i) const { return json::parse(server_.requests().at(i).body); }
    size_t requests() const { return server_.requests().size(); }

private:
    std::vector<std::string> answers_;
    size_t next_ = 0;
    HttpTestServer server_;
};

cv::Size imageSize(const json& part) {
    const std::string url = part["image_url"]["url"];
    const std::string png = test::base64Decode(url.substr(url.find(',') + 1));
    return cv::imdecode(std::vector<uchar>(png.begin(), png.end()), cv::IMREAD_COLOR).size();
}

TEST(VlmLabeler, AnalysesTheEnvironmentThenAsksForTheSkillWithThatAnalysis) {
    Replay replay(
        {"<analysis>A white cupboard on each side, a stove with a pot.</analysis>\n"
         "<environment>A small kitchen.</environment>",
         "<analysis>The gripper closes on a cup inside the left cupboard and lifts "
         "it.</analysis>\n<skill>pick(left cupboard)</skill>\n<confidence>High"
         "</confidence>"});
    const std::vector<std::string>& schema = defaultLabelSchema();
    const VlmProposal p =
        labelWithVlm(*replay.client(), noisePng(80, 60), noisePng(320, 120), schema, loadPrompts(), {});
    EXPECT_EQ(p.label, "pick(left cupboard)");
    EXPECT_EQ(p.action, "pick");
    EXPECT_EQ(p.location, "left cupboard");
    EXPECT_DOUBLE_EQ(p.confidence, 0.9);
    EXPECT_EQ(p.environment,
              "A white cupboard on each side, a stove with a pot.\nA small kitchen.");
    EXPECT_NE(p.analysis.find("lifts it"), std::string::npos);
    EXPECT_NE(p.rawAnswer.find("<skill>"), std::string::npos);
    EXPECT_EQ(p.provider, "openai");
    EXPECT_EQ(p.model, "gpt-replay");

    ASSERT_EQ(replay.requests(), 2u);
    const json first = replay.body(0)["messages"];
    EXPECT_NE(first[0]["content"].get<std::string>().find("<environment>"), std::string::npos);
    ASSERT_EQ(first[1]["content"].size(), 2u);
    EXPECT_EQ(imageSize(first[1]["content"][1]), cv::Size(80, 60));

    const json second = replay.body(1)["messages"];
    EXPECT_NE(second[0]["content"].get<std::string>().find("<skill>"), std::string::npos);
    const std::string user = second[1]["content"][0]["text"];
    EXPECT_NE(user.find("A small kitchen."), std::string::npos) << user;
    for (const std::string& entry : schema) {
        EXPECT_NE(user.find(entry), std::string::npos) << entry;
    }
    ASSERT_EQ(second[1]["content"].size(), 2u);
    EXPECT_EQ(imageSize(second[1]["content"][1]), cv::Size(320, 120));
}

TEST(VlmLabeler, UnmappableAnswerKeepsTheRawTextAndLabelsNothing) {
    Replay replay({"no tags at all, just a kitchen", "<skill>the robot waves its gripper</skill>"});
    const VlmProposal p = labelWithVlm(*replay.client(), noisePng(8, 8), noisePng(8, 8),
                                       defaultLabelSchema(), loadPrompts(), {});
    EXPECT_EQ(p.label, "");
    EXPECT_EQ(p.action, "");
    EXPECT_EQ(p.confidence, 0.0);
    EXPECT_EQ(p.environment, "no tags at all, just a kitchen");
    EXPECT_EQ(p.rawAnswer, "<skill>the robot waves its gripper</skill>");
}

TEST(VlmLabeler, ValidatorDecisionIsRead) {
    Replay replay(
        {"<explanation>Both pick from the left cupboard.</explanation>"
         "<decision>Accept</decision><confidence>Medium</confidence>",
         "I think they match."});
    const VlmPrompts prompts = loadPrompts();
    const Verdict v = validateWithVlm(*replay.client(), "grabs a cup from the left cupboard",
                                      "pick(left cupboard)", prompts, {});
    EXPECT_TRUE(v.accepted);
    EXPECT_EQ(v.confidence, "Medium");
    const std::string user = replay.body(0)["messages"][1]["content"][0]["text"];
    EXPECT_NE(user.find("grabs a cup from the left cupboard"), std::string::npos) << user;
    EXPECT_NE(user.find("pick(left cupboard)"), std::string::npos) << user;
    EXPECT_EQ(replay.body(0)["messages"][1]["content"].size(), 1u);  // no images
    try {
        validateWithVlm(*replay.client(), "x", "y", prompts, {});
        FAIL() << "no error for an answer without a decision";
    } catch (const VlmError& e) {
        EXPECT_EQ(e.kind(), VlmErrorKind::BadAnswer);
    }
}

}  // namespace
}  // namespace sb
