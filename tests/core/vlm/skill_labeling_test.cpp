// Tests of proposeLabel: the offline path gives the offline labeler's answer as a
// proposal; the VLM path sends the environment frame, then the grid, and keeps the model's name.
#include "core/vlm/skill_labeling.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/sim/demonstrator.h"
#include "core/sim/offline_labeler.h"
#include "tests/support/http_test_server.h"
#include "tests/support/vlm_replies.h"

namespace sb {
namespace {

using nlohmann::json;

EeTrajectory pickDemo(const KitchenScene& scene) {
    const std::optional<SkillSpec> skill = parseSkillLabel(scene, "pick(left cupboard)");
    DemoOptions options;
    options.samples = 40;
    return generateDemo(scene, *skill, 3, options).trajectory;
}

TEST(SkillLabeling, OfflineProposalIsTheOfflineLabelersAnswer) {
    const KitchenScene scene = loadDefaultScene();
    const EeTrajectory played = pickDemo(scene);
    const LabelProposal p = proposeLabel(scene, 5, played, LabelingOptions{});
    const OfflineLabel expected = labelOffline(scene, played);
    EXPECT_EQ(p.skillId, 5);
    EXPECT_EQ(p.text, expected.label);
    EXPECT_EQ(p.text, "pick(left cupboard)");
    EXPECT_EQ(p.action, "pick");
    EXPECT_EQ(p.location, "left cupboard");
    EXPECT_DOUBLE_EQ(p.confidence, expected.confidence);
    EXPECT_EQ(p.provider, "offline");
    EXPECT_TRUE(p.model.empty());
    EXPECT_EQ(p.reason, expected.reason);
    ASSERT_EQ(p.time.size(), 20u) << p.time;
    EXPECT_EQ(p.time.back(), 'Z');
}

cv::Size imageSize(const json& part) {
    const std::string url = part["image_url"]["url"];
    const std::string png = test::base64Decode(url.substr(url.find(',') + 1));
    return cv::imdecode(std::vector<uchar>(png.begin(), png.end()), cv::IMREAD_COLOR).size();
}

TEST(SkillLabeling, VlmProposalComesFromTheGridAndNamesTheModel) {
    test::HttpTestServer server([](const test::ReceivedRequest& request) {
        const bool skill = request.body.find("<skill>") != std::string::npos;
        const std::string text = skill ? "<analysis>It closes in the cupboard.</analysis>"
                                         "<skill>pick(left cupboard)</skill>"
                                       : "<environment>A kitchen.</environment>";
        return test::jsonReply(200, test::chatCompletion(text, "vlm-x"));
    });
    const KitchenScene scene = loadDefaultScene();
    LabelingOptions options;
    options.vlm = ProviderConfig{};
    options.vlm->baseUrl = server.url() + "/v1";
    options.vlm->model = "asked";
    options.vlm->timeoutSeconds = 10;
    options.grid.rows = 1;
    options.grid.cols = 2;
    options.grid.cellSize = cv::Size(40, 30);
    options.grid.environmentSize = cv::Size(64, 48);
    options.grid.supersample = 1;
    const LabelProposal p = proposeLabel(scene, 2, pickDemo(scene), options);
    EXPECT_EQ(p.skillId, 2);
    EXPECT_EQ(p.text, "pick(left cupboard)");
    EXPECT_EQ(p.action, "pick");
    EXPECT_EQ(p.provider, "openai");
    EXPECT_EQ(p.model, "vlm-x");
    EXPECT_EQ(p.analysis, "It closes in the cupboard.");

    const auto requests = server.requests();
    ASSERT_EQ(requests.size(), 2u);
    const json first = json::parse(requests[0].body)["messages"][1]["content"];
    ASSERT_EQ(first.size(), 2u);
    EXPECT_EQ(imageSize(first[1]), cv::Size(64, 48));
    const json second = json::parse(requests[1].body)["messages"][1]["content"];
    ASSERT_EQ(second.size(), 2u);
    EXPECT_EQ(imageSize(second[1]), cv::Size(80, 30));
}

}  // namespace
}  // namespace sb
