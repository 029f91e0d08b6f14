// Tests of the OpenAI-compatible client against a loopback server that checks each request's
// shape and replays answers: success, 429 then success, 401, malformed and empty answers,
// refusals, timeouts; and that the key never shows in an error, a log line or a dump.
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/util/diagnostic.h"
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

const std::string kKey = "sk-test-0123456789abcdefSECRET";

std::string chatAnswer(const std::string& text) {
    return test::chatCompletion(text, "gpt-test-2026");
}

ProviderConfig configFor(const HttpTestServer& server) {
    ProviderConfig config;
    config.kind = ProviderKind::OpenAi;
    config.baseUrl = server.url() + "/v1/";
    config.model = "gpt-test";
    config.apiKey = kKey;
    config.timeoutSeconds = 5;
    config.retry.baseDelaySeconds = 0.001;
    config.retry.maxDelaySeconds = 0.2;
    return config;
}

VlmRequest twoImages() {
    return {"You label skills.", "What is this?", {noisePng(64, 48), noisePng(32, 16)}};
}

VlmError errorOf(VlmClient& client, const VlmRequest& request = twoImages()) {
    try {
        client.ask(request, {});
    } catch (const VlmError& e) {
        EXPECT_EQ(std::string(e.what()).find(kKey), std::string::npos) << e.what();
        return e;
    }
    ADD_FAILURE() << "no error";
    return VlmError(VlmErrorKind::BadAnswer, "");
}

TEST(OpenAiClient, SendsModelMessagesAndPngImagesAndReadsTheAnswer) {
    HttpTestServer server([](const ReceivedRequest&) {
        return jsonReply(200, chatAnswer("<skill>pick(pot)</skill>"));
    });
    auto client = makeVlmClient(configFor(server));
    const VlmAnswer answer = client->ask(twoImages(), {});
    const ReceivedRequest got = server.requests().at(0);
    EXPECT_EQ(got.target, "/v1/chat/completions");
    EXPECT_EQ(got.headers.at("authorization"), "Bearer " + kKey);
    EXPECT_EQ(got.headers.at("content-type"), "application/json");
    EXPECT_EQ(answer.text, "<skill>pick(pot)</skill>");
    EXPECT_EQ(answer.model, "gpt-test-2026");
    EXPECT_EQ(client->provider(), "openai");

    const json body = json::parse(got.body);
    EXPECT_EQ(body["model"], "gpt-test");
    ASSERT_EQ(body["messages"].size(), 2u);
    EXPECT_EQ(body["messages"][0]["role"], "system");
    EXPECT_EQ(body["messages"][0]["content"], "You label skills.");
    const json& content = body["messages"][1]["content"];
    EXPECT_EQ(body["messages"][1]["role"], "user");
    ASSERT_EQ(content.size(), 3u);
    EXPECT_EQ(content[0]["type"], "text");
    EXPECT_EQ(content[0]["text"], "What is this?");
    const std::vector<cv::Size> sizes = {{64, 48}, {32, 16}};
    for (size_t i = 0; i < 2; ++i) {
        const json& part = content[i + 1];
        EXPECT_EQ(part["type"], "image_url");
        const std::string url = part["image_url"]["url"];
        const std::string prefix = "data:image/png;base64,";
        ASSERT_EQ(url.rfind(prefix, 0), 0u) << url.substr(0, 40);
        const std::string png = test::base64Decode(url.substr(prefix.size()));
        const cv::Mat image =
            cv::imdecode(std::vector<uchar>(png.begin(), png.end()), cv::IMREAD_UNCHANGED);
        ASSERT_FALSE(image.empty()) << "image " << i << " is not a PNG";
        EXPECT_EQ(image.size(), sizes[i]);
    }
}

TEST(OpenAiClient, LocalServersNeedNoKey) {
    HttpTestServer server([](const ReceivedRequest&) { return jsonReply(200, chatAnswer("hi")); });
    ProviderConfig config = configFor(server);
    config.apiKey.clear();
    makeVlmClient(config)->ask(twoImages(), {});
    EXPECT_EQ(server.requests().at(0).headers.count("authorization"), 0u);
}

TEST(OpenAiClient, WaitsForRetryAfterOn429ThenSucceeds) {
    int calls = 0;
    HttpTestServer server([&](const ReceivedRequest&) {
        if (++calls == 1) {
            return Reply{
                429, {{"Retry-After", "1"}}, R"({"error":{"message":"slow down"}})", false};
        }
        return jsonReply(200, chatAnswer("fine"));
    });
    auto client = makeVlmClient(configFor(server));  // Retry-After capped at 0.2 s
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(client->ask(twoImages(), {}).text, "fine");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(server.requests().size(), 2u);
    EXPECT_GE(seconds, 0.2);  // the base delay alone would be 1 ms
    EXPECT_LT(seconds, 1.0);
}

TEST(OpenAiClient, RateLimitThatPersistsIsARateLimitError) {
    HttpTestServer server([](const ReceivedRequest&) {
        return Reply{429, {}, R"({"error":{"message":"quota exceeded"}})", false};
    });
    ProviderConfig config = configFor(server);
    config.retry.maxAttempts = 2;
    auto client = makeVlmClient(config);
    const VlmError e = errorOf(*client);
    EXPECT_EQ(e.kind(), VlmErrorKind::RateLimit);
    EXPECT_NE(std::string(e.what()).find("HTTP 429"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("quota exceeded"), std::string::npos) << e.what();
}

TEST(OpenAiClient, RejectedKeyIsAnAuthErrorThatNamesHostAndStatusButNotTheKey) {
    // OpenAI's own 401 text quotes the key back; none of it may reach the user.
    HttpTestServer server([](const ReceivedRequest&) {
        return jsonReply(401, R"({"error":{"message":"Incorrect API key provided: )" + kKey +
                                  R"(","code":"invalid_api_key"}})");
    });
    auto client = makeVlmClient(configFor(server));
    const VlmError e = errorOf(*client);
    EXPECT_EQ(e.kind(), VlmErrorKind::Auth);
    const std::string text = e.what();
    EXPECT_NE(text.find("127.0.0.1"), std::string::npos) << text;
    EXPECT_NE(text.find("HTTP 401"), std::string::npos) << text;
    EXPECT_NE(text.find("OPENAI_API_KEY"), std::string::npos) << text;
    EXPECT_EQ(text.find("SECRET"), std::string::npos) << text;
    EXPECT_EQ(server.requests().size(), 1u);  // no retry on 401
}

TEST(OpenAiClient, ForbiddenIsAnAuthErrorToo) {
    HttpTestServer server([](const ReceivedRequest&) {
        return jsonReply(403, R"({"error":{"message":"project has no access to this model"}})");
    });
    const VlmError e = errorOf(*makeVlmClient(configFor(server)));
    EXPECT_EQ(e.kind(), VlmErrorKind::Auth);
    EXPECT_NE(std::string(e.what()).find("HTTP 403"), std::string::npos) << e.what();
}

TEST(OpenAiClient, ServerErrorsEchoingTheKeyAreScrubbed) {
    HttpTestServer server([](const ReceivedRequest&) {
        return jsonReply(500, R"({"error":{"message":"internal error for key )" + kKey + "\"}}");
    });
    ProviderConfig config = configFor(server);
    config.retry.maxAttempts = 1;
    const VlmError e = errorOf(*makeVlmClient(config));
    EXPECT_EQ(e.kind(), VlmErrorKind::Server);
    EXPECT_NE(std::string(e.what()).find("HTTP 500"), std::string::npos) << e.what();
}

TEST(OpenAiClient, MalformedEmptyAndRefusedAnswersAreBadAnswers) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"{\"choices\": [", "not a JSON object"},
        {R"({"choices": []})", "no choices"},
        {R"({"choices": [{"message": {"role": "assistant", "content": null,
             "refusal": "I can't help with that."}}]})",
         "refused"},
        {R"({"choices": [{"message": {"role": "assistant", "content": ""}}]})", "empty"},
    };
    for (const auto& [reply, expected] : cases) {
        const std::string body = reply;  // clang 14 cannot capture a structured binding
        HttpTestServer server([&](const ReceivedRequest&) { return jsonReply(200, body); });
        const VlmError e = errorOf(*makeVlmClient(configFor(server)));
        EXPECT_EQ(e.kind(), VlmErrorKind::BadAnswer) << reply;
        EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("gpt-test"), std::string::npos) << e.what();
    }
}

TEST(OpenAiClient, SilentServerTimesOut) {
    HttpTestServer server([](const ReceivedRequest&) { return Reply{200, {}, "", true}; });
    ProviderConfig config = configFor(server);
    config.timeoutSeconds = 0.2;
    EXPECT_EQ(errorOf(*makeVlmClient(config)).kind(), VlmErrorKind::Timeout);
}

TEST(OpenAiClient, LogAndRequestDumpLeaveOutKeyAndImageBytes) {
    int calls = 0;
    HttpTestServer server([&](const ReceivedRequest&) {
        return ++calls == 1 ? Reply{503, {}, "down for " + kKey, false}
                            : jsonReply(200, chatAnswer("ok"));
    });
    ProviderConfig config = configFor(server);
    std::vector<std::string> log;
    config.log = [&](const std::string& line) { log.push_back(line); };
    makeVlmClient(config)->ask(twoImages(), {});
    ASSERT_GE(log.size(), 3u);  // request, retry, answer
    for (const std::string& line : log) {
        EXPECT_EQ(line.find(kKey), std::string::npos) << line;
        EXPECT_LT(line.size(), 2000u) << "image data in the log";
    }
    EXPECT_NE(log[0].find("Authorization: [redacted]"), std::string::npos) << log[0];
    EXPECT_NE(log[0].find("base64 chars]"), std::string::npos) << log[0];

    HttpRequest request;
    request.url = "https://example.invalid/v1";
    request.headers = {{"x-goog-api-key", kKey}, {"Authorization", "Bearer " + kKey}};
    request.body = "{\"key\":\"none\"}";
    const std::string dump = redactedRequestDump(request);
    EXPECT_EQ(dump.find(kKey), std::string::npos) << dump;
    EXPECT_NE(dump.find("{\"key\":\"none\"}"), std::string::npos) << dump;
}

TEST(OpenAiClient, KeyComesFromSettingsFirstThenTheEnvironment) {
    ::setenv("OPENAI_API_KEY", "from-env", 1);
    EXPECT_EQ(resolveApiKey(ProviderKind::OpenAi, "from-settings"), "from-settings");
    EXPECT_EQ(resolveApiKey(ProviderKind::OpenAi, ""), "from-env");
    EXPECT_EQ(resolveApiKey(ProviderKind::OpenAi, " pasted-key\n"), "pasted-key");
    ::unsetenv("OPENAI_API_KEY");
    EXPECT_EQ(resolveApiKey(ProviderKind::OpenAi, ""), "");
    EXPECT_EQ(providerFromName("gemini"), ProviderKind::Gemini);
    EXPECT_THROW(providerFromName("claude-ish"), sb::Error);
}

}  // namespace
}  // namespace sb
