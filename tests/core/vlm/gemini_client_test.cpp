// Tests of the Gemini generateContent client against a loopback server: request shape (key in
// the x-goog-api-key header, never the URL; images as inline_data PNGs), answers, the
// API_KEY_INVALID 400, blocked prompts and a 429 followed by success.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/vlm/vlm_client.h"
#include "tests/support/http_test_server.h"
#include "tests/support/vlm_replies.h"

namespace sb {
namespace {

using nlohmann::json;
using test::HttpTestServer;
using test::jsonReply;
using test::noisePng;
using test::ReceivedRequest;
using test::Reply;

const std::string kKey = "AIzaTestKey0123456789SECRET";

std::string geminiAnswer(const std::vector<std::string>& parts) {
    return test::geminiCompletion(parts, "gemini-test-001");
}

ProviderConfig configFor(const HttpTestServer& server) {
    ProviderConfig config;
    config.kind = ProviderKind::Gemini;
    config.baseUrl = server.url() + "/v1beta";
    config.model = "gemini-test";
    config.apiKey = kKey;
    config.timeoutSeconds = 5;
    config.retry.baseDelaySeconds = 0.001;
    config.retry.maxDelaySeconds = 0.05;
    return config;
}

VlmError errorOf(VlmClient& client) {
    try {
        client.ask({"system", "user", {noisePng(8, 8)}}, {});
    } catch (const VlmError& e) {
        EXPECT_EQ(std::string(e.what()).find(kKey), std::string::npos) << e.what();
        return e;
    }
    ADD_FAILURE() << "no error";
    return VlmError(VlmErrorKind::BadAnswer, "");
}

TEST(GeminiClient, SendsKeyInHeaderAndImagesAsInlineData) {
    HttpTestServer server([](const ReceivedRequest&) {
        return jsonReply(200, geminiAnswer({"<skill>place(pot)", "</skill>"}));
    });
    auto client = makeVlmClient(configFor(server));
    const VlmAnswer answer = client->ask({"Be exact.", "Which skill?", {noisePng(40, 30)}}, {});
    EXPECT_EQ(answer.text, "<skill>place(pot)</skill>");
    EXPECT_EQ(answer.model, "gemini-test-001");
    EXPECT_EQ(client->provider(), "gemini");

    const ReceivedRequest got = server.requests().at(0);
    EXPECT_EQ(got.target, "/v1beta/models/gemini-test:generateContent");
    EXPECT_EQ(got.target.find(kKey), std::string::npos);
    EXPECT_EQ(got.headers.at("x-goog-api-key"), kKey);
    EXPECT_EQ(got.headers.count("authorization"), 0u);
    const json body = json::parse(got.body);
    EXPECT_EQ(body["systemInstruction"]["parts"][0]["text"], "Be exact.");
    const json& parts = body["contents"][0]["parts"];
    EXPECT_EQ(body["contents"][0]["role"], "user");
    ASSERT_EQ(parts.size(), 2u);
    EXPECT_EQ(parts[0]["text"], "Which skill?");
    EXPECT_EQ(parts[1]["inline_data"]["mime_type"], "image/png");
    const std::string png = test::base64Decode(parts[1]["inline_data"]["data"]);
    const cv::Mat image =
        cv::imdecode(std::vector<uchar>(png.begin(), png.end()), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(image.empty());
    EXPECT_EQ(image.cols, 40);
    EXPECT_EQ(image.rows, 30);
}

TEST(GeminiClient, ModelsPrefixIsAccepted) {
    HttpTestServer server(
        [](const ReceivedRequest&) { return jsonReply(200, geminiAnswer({"ok"})); });
    ProviderConfig config = configFor(server);
    config.model = "models/gemini-test";
    makeVlmClient(config)->ask({"", "hi", {}}, {});
    EXPECT_EQ(server.requests().at(0).target, "/v1beta/models/gemini-test:generateContent");
    EXPECT_FALSE(json::parse(server.requests().at(0).body).contains("systemInstruction"));
}

TEST(GeminiClient, InvalidKey400IsAnAuthError) {
    HttpTestServer server([](const ReceivedRequest&) {
        return jsonReply(400, R"({"error": {"code": 400,
            "message": "API key not valid. Please pass a valid API key.",
            "status": "INVALID_ARGUMENT",
            "details": [{"@type": "type.googleapis.com/google.rpc.ErrorInfo",
                         "reason": "API_KEY_INVALID", "domain": "googleapis.com"}]}})");
    });
    const VlmError e = errorOf(*makeVlmClient(configFor(server)));
    EXPECT_EQ(e.kind(), VlmErrorKind::Auth);
    EXPECT_NE(std::string(e.what()).find("HTTP 400"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("GEMINI_API_KEY"), std::string::npos) << e.what();
    EXPECT_EQ(server.requests().size(), 1u);
}

TEST(GeminiClient, OtherBadRequestsAreNotAuthErrors) {
    HttpTestServer server([](const ReceivedRequest&) {
        return jsonReply(400, R"({"error": {"code": 400, "message": "Unsupported MIME type",
                                            "status": "INVALID_ARGUMENT"}})");
    });
    const VlmError e = errorOf(*makeVlmClient(configFor(server)));
    EXPECT_EQ(e.kind(), VlmErrorKind::Server);
    EXPECT_NE(std::string(e.what()).find("Unsupported MIME type"), std::string::npos);
}

TEST(GeminiClient, BlockedPromptAndEmptyCandidatesAreBadAnswers) {
    for (const std::string& reply :
         {std::string(R"({"promptFeedback": {"blockReason": "SAFETY"}})"),
          std::string(R"({"candidates": []})"),
          std::string(R"({"candidates": [{"finishReason": "SAFETY"}]})"),
          std::string("<html>502 Bad Gateway</html>")}) {
        HttpTestServer server([&](const ReceivedRequest&) { return jsonReply(200, reply); });
        EXPECT_EQ(errorOf(*makeVlmClient(configFor(server))).kind(), VlmErrorKind::BadAnswer)
            << reply;
    }
}

TEST(GeminiClient, RetriesAfter429) {
    int calls = 0;
    HttpTestServer server([&](const ReceivedRequest&) {
        if (++calls == 1) {
            return jsonReply(429, R"({"error": {"code": 429, "status": "RESOURCE_EXHAUSTED"}})");
        }
        return jsonReply(200, geminiAnswer({"done"}));
    });
    EXPECT_EQ(makeVlmClient(configFor(server))->ask({"", "hi", {}}, {}).text, "done");
    EXPECT_EQ(server.requests().size(), 2u);
}

}  // namespace
}  // namespace sb
