// `skillbench-cli label`: offline proposals for every skill of a model trained on
// generated kitchen demos, the labels export they are written to, and the VLM path against a
// loopback server.
#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <regex>

#include "core/project/labels.h"
#include "tests/cli/cli_runner.h"
#include "tests/cli/kitchen_model.h"
#include "tests/support/http_test_server.h"
#include "tests/support/vlm_replies.h"

namespace sb::test {
namespace {

using nlohmann::json;

class LabelCli : public KitchenModelTest {};

TEST_F(LabelCli, OfflinePrintsOneLinePerSkillAndWritesTheProposals) {
    const CliResult r = runCli({"label", "--model", model(), "--out", path("labels.json")});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto out = lines(r.out);
    ASSERT_EQ(out.size(), 3u) << r.out;
    const std::regex line(R"((\d) (.+) (\d\.\d\d) offline)");
    for (int i = 0; i < 2; ++i) {
        std::smatch m;
        ASSERT_TRUE(std::regex_match(out[size_t(i)], m, line)) << out[size_t(i)];
        EXPECT_EQ(m[1].str(), std::to_string(i));
    }
    EXPECT_EQ(out[2], "wrote " + path("labels.json"));

    const json exported = json::parse(readFile(path("labels.json")));
    EXPECT_TRUE(exported["human"].empty());
    const std::vector<LabelProposal> proposals =
        proposalsFromJson(exported["proposals"], path("labels.json"));
    ASSERT_EQ(proposals.size(), 2u);
    for (int i = 0; i < 2; ++i) {
        const LabelProposal& p = proposals[size_t(i)];
        EXPECT_EQ(p.skillId, i);
        EXPECT_EQ(p.provider, "offline");
        EXPECT_FALSE(p.reason.empty());
        EXPECT_EQ(p.time.size(), 20u) << p.time;  // 2026-12-13T20:15:00Z
        EXPECT_NE(out[size_t(i)].find(p.text.empty() ? std::string(" - ") : " " + p.text + " "),
                  std::string::npos)
            << out[size_t(i)];
    }
}

TEST_F(LabelCli, BadProviderIsAUsageError) {
    const CliResult r = runCli({"label", "--model", model(), "--provider", "oracle"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "--provider oracle")) << r.err;
}

std::string chatAnswer(const std::string& text) {
    return test::chatCompletion(text, "gpt-loopback");
}

cv::Size imageSize(const json& part) {
    const std::string url = part["image_url"]["url"];
    const std::string png = base64Decode(url.substr(url.find(',') + 1));
    return cv::imdecode(std::vector<uchar>(png.begin(), png.end()), cv::IMREAD_COLOR).size();
}

TEST_F(LabelCli, OpenAiSendsTheEnvironmentThenTheGridAndKeepsTheModelsName) {
    HttpTestServer server([](const ReceivedRequest& request) {
        const bool skill = request.body.find("<skill>") != std::string::npos;
        return jsonReply(200, chatAnswer(skill ? "<analysis>It lifts a cup.</analysis>\n"
                                                 "<skill>pick(left of stove)</skill>\n"
                                                 "<confidence>High</confidence>"
                                               : "<environment>A kitchen.</environment>"));
    });
    const CliResult r = runCli({"label", "--model", model(), "--provider", "openai", "--base-url",
                                server.url() + "/v1", "--vlm-model", "gpt-asked", "--grid", "2x2",
                                "--size", "80x60", "--timeout", "10", "--out", path("vlm.json")});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto out = lines(r.out);
    ASSERT_EQ(out.size(), 3u) << r.out;
    EXPECT_EQ(out[0], "0 pick(left of stove) 0.90 openai:gpt-loopback");
    EXPECT_EQ(out[1], "1 pick(left of stove) 0.90 openai:gpt-loopback");

    const auto requests = server.requests();
    ASSERT_EQ(requests.size(), 4u);  // environment then skill, per skill
    const json first = json::parse(requests[0].body)["messages"][1]["content"];
    ASSERT_EQ(first.size(), 2u);
    EXPECT_EQ(imageSize(first[1]), cv::Size(640, 480));
    const json second = json::parse(requests[1].body)["messages"][1]["content"];
    ASSERT_EQ(second.size(), 2u);
    EXPECT_EQ(imageSize(second[1]), cv::Size(160, 120));

    const json exported = json::parse(readFile(path("vlm.json")));
    const std::vector<LabelProposal> proposals =
        proposalsFromJson(exported["proposals"], path("vlm.json"));
    ASSERT_EQ(proposals.size(), 2u);
    EXPECT_EQ(proposals[0].provider, "openai");
    EXPECT_EQ(proposals[0].model, "gpt-loopback");
    EXPECT_EQ(proposals[0].action, "pick");
    EXPECT_EQ(proposals[0].location, "left of stove");
    EXPECT_EQ(proposals[0].analysis, "It lifts a cup.");
}

TEST_F(LabelCli, ABadAnswerCostsOneSkillAndARefusedKeyEndsTheRun) {
    int skillRequests = 0;
    HttpTestServer server([&skillRequests](const ReceivedRequest& request) {
        if (request.body.find("<skill>") == std::string::npos)
            return jsonReply(200, chatAnswer("<environment>A kitchen.</environment>"));
        if (++skillRequests == 1) return jsonReply(200, "{\"choices\": [");
        return jsonReply(200, chatAnswer("<skill>place(pot)</skill>"));
    });
    const std::vector<std::string> vlm = {"--provider", "openai", "--base-url",
                                          server.url() + "/v1", "--grid", "1x2", "--size",
                                          "40x30", "--timeout", "10"};
    std::vector<std::string> command = {"label", "--model", model(), "--out", path("part.json")};
    command.insert(command.end(), vlm.begin(), vlm.end());
    const CliResult r = runCli(command);
    EXPECT_EQ(r.exitCode, 1);
    const auto out = lines(r.out);
    ASSERT_EQ(out.size(), 2u) << r.out;
    EXPECT_EQ(out[0], "1 place(pot) 1.00 openai:gpt-loopback");
    EXPECT_TRUE(contains(r.err, "skill 0: ")) << r.err;
    EXPECT_TRUE(contains(r.err, "no proposal for 1 of 2 skills")) << r.err;
    const json exported = json::parse(readFile(path("part.json")));
    EXPECT_EQ(exported["proposals"].size(), 1u);

    HttpTestServer refusing(
        [](const ReceivedRequest&) { return jsonReply(401, R"({"error": {"message": "bad key"}})"); });
    const CliResult denied =
        runCli({"label", "--model", model(), "--provider", "openai", "--base-url",
                refusing.url() + "/v1", "--out", path("none.json")});
    EXPECT_EQ(denied.exitCode, 1);
    EXPECT_EQ(refusing.requests().size(), 1u);  // not asked again for the second skill
    EXPECT_TRUE(contains(denied.err, "skill 0: ")) << denied.err;
    EXPECT_FALSE(std::filesystem::exists(path("none.json")));
}

}  // namespace
}  // namespace sb::test
