// Tests of the libcurl POST against a loopback server: request and answer pass through intact,
// timeouts, cancellation, unreachable hosts, and the retry policy with Retry-After.
#include "core/vlm/http.h"

#include <gtest/gtest.h>

#include <ctime>

#include <chrono>
#include <thread>

#include "core/vlm/vlm_error.h"
#include "tests/support/http_test_server.h"

namespace sb {
namespace {

using test::HttpTestServer;
using test::ReceivedRequest;
using test::Reply;

VlmErrorKind kindOf(const HttpRequest& request, std::stop_token stop = {}) {
    try {
        httpPost(request, stop);
    } catch (const VlmError& e) {
        return e.kind();
    }
    ADD_FAILURE() << "no error for " << request.url;
    return VlmErrorKind::BadAnswer;
}

TEST(Http, PostsHeadersAndBodyAndReadsTheAnswer) {
    HttpTestServer server([](const ReceivedRequest&) {
        return Reply{201, {{"X-Answer", "yes"}}, "{\"ok\":true}", false};
    });
    HttpRequest request;
    request.url = server.url() + "/v1/thing";
    request.headers = {{"X-Test", "1"}};
    request.body = std::string(300000, 'a');  // large enough that curl would send Expect
    const HttpResponse response = httpPost(request, {});
    EXPECT_EQ(response.status, 201);
    EXPECT_EQ(response.body, "{\"ok\":true}");
    EXPECT_EQ(response.headers.at("x-answer"), "yes");
    ASSERT_EQ(server.requests().size(), 1u);
    const ReceivedRequest got = server.requests()[0];
    EXPECT_EQ(got.method, "POST");
    EXPECT_EQ(got.target, "/v1/thing");
    EXPECT_EQ(got.headers.at("x-test"), "1");
    EXPECT_EQ(got.headers.count("expect"), 0u);
    EXPECT_EQ(got.body, request.body);
}

TEST(Http, HostOfAUrl) {
    EXPECT_EQ(urlHost("https://api.openai.com/v1/chat/completions"), "api.openai.com");
    EXPECT_EQ(urlHost("http://127.0.0.1:8080/v1"), "127.0.0.1");
    EXPECT_EQ(urlHost("http://localhost?key=1"), "localhost");
}

TEST(Http, TimesOutOnAServerThatNeverAnswers) {
    HttpTestServer server([](const ReceivedRequest&) { return Reply{200, {}, "", true}; });
    HttpRequest request;
    request.url = server.url() + "/slow";
    request.timeoutSeconds = 0.2;
    try {
        httpPost(request, {});
        FAIL() << "no timeout";
    } catch (const VlmError& e) {
        EXPECT_EQ(e.kind(), VlmErrorKind::Timeout);
        EXPECT_NE(std::string(e.what()).find("127.0.0.1"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("0.2 s"), std::string::npos) << e.what();
    }
}

// A cancelled request reports Cancelled, not the Timeout its 10 s would give.
TEST(Http, StopTokenCancelsARequestInFlight) {
    HttpTestServer server([](const ReceivedRequest&) { return Reply{200, {}, "", true}; });
    HttpRequest request;
    request.url = server.url() + "/slow";
    request.timeoutSeconds = 10;
    std::stop_source stop;
    std::jthread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        stop.request_stop();
    });
    EXPECT_EQ(kindOf(request, stop.get_token()), VlmErrorKind::Cancelled);
}

TEST(Http, UnreachableHostIsANetworkError) {
    int port = 0;
    {
        HttpTestServer server([](const ReceivedRequest&) { return Reply{}; });
        port = server.port();
    }  // closed: nothing listens there now
    HttpRequest request;
    request.url = "http://127.0.0.1:" + std::to_string(port) + "/v1";
    request.timeoutSeconds = 2;
    EXPECT_EQ(kindOf(request), VlmErrorKind::Network);
}

TEST(RetryPolicy, DoublesTheDelayUpToTheCapAndHonoursRetryAfter) {
    RetryPolicy policy;
    policy.baseDelaySeconds = 1;
    policy.maxDelaySeconds = 5;
    EXPECT_DOUBLE_EQ(policy.delaySeconds(0, std::nullopt), 1);
    EXPECT_DOUBLE_EQ(policy.delaySeconds(1, std::nullopt), 2);
    EXPECT_DOUBLE_EQ(policy.delaySeconds(2, std::nullopt), 4);
    EXPECT_DOUBLE_EQ(policy.delaySeconds(3, std::nullopt), 5);
    EXPECT_DOUBLE_EQ(policy.delaySeconds(0, 3.0), 3);    // the server asks for longer
    EXPECT_DOUBLE_EQ(policy.delaySeconds(2, 3.0), 4);    // our backoff is longer already
    EXPECT_DOUBLE_EQ(policy.delaySeconds(0, 600.0), 5);  // capped
}

TEST(RetryPolicy, ReadsRetryAfterInSecondsAndAsAnHttpDate) {
    HttpResponse response;
    EXPECT_FALSE(retryAfterSeconds(response));
    response.headers["retry-after"] = "7";
    EXPECT_EQ(retryAfterSeconds(response), 7.0);
    response.headers["retry-after"] = "Wed, 21 Oct 2015 07:28:00 GMT";
    EXPECT_EQ(retryAfterSeconds(response), 0.0);  // passed long ago
    const std::time_t later = std::time(nullptr) + 20;
    char date[64];
    std::strftime(date, sizeof date, "%a, %d %b %Y %H:%M:%S GMT", std::gmtime(&later));
    response.headers["retry-after"] = date;
    const std::optional<double> wait = retryAfterSeconds(response);
    ASSERT_TRUE(wait);
    EXPECT_GE(*wait, 18.0);
    EXPECT_LE(*wait, 20.0);
    response.headers["retry-after"] = "soon";
    EXPECT_FALSE(retryAfterSeconds(response));
    EXPECT_TRUE(isRetryableStatus(429));
    EXPECT_TRUE(isRetryableStatus(503));
    EXPECT_FALSE(isRetryableStatus(400));
    EXPECT_FALSE(isRetryableStatus(401));
}

TEST(RetryPolicy, AsksAgainAfter503UntilSuccess) {
    int calls = 0;
    HttpTestServer server([&](const ReceivedRequest&) {
        return ++calls < 3 ? Reply{503, {}, "busy", false} : Reply{200, {}, "done", false};
    });
    HttpRequest request;
    request.url = server.url() + "/x";
    RetryPolicy policy;
    policy.baseDelaySeconds = 0.001;
    std::vector<std::string> log;
    const HttpResponse response = httpPostWithRetry(
        request, policy, {}, [&](const std::string& line) { log.push_back(line); });
    EXPECT_EQ(response.status, 200);
    EXPECT_EQ(response.body, "done");
    EXPECT_EQ(server.requests().size(), 3u);
    ASSERT_EQ(log.size(), 2u);
    EXPECT_NE(log[0].find("HTTP 503"), std::string::npos) << log[0];
}

TEST(RetryPolicy, GivesUpAfterMaxAttemptsWithTheLastAnswer) {
    HttpTestServer server([](const ReceivedRequest&) { return Reply{500, {}, "down", false}; });
    HttpRequest request;
    request.url = server.url() + "/x";
    RetryPolicy policy;
    policy.maxAttempts = 3;
    policy.baseDelaySeconds = 0.001;
    EXPECT_EQ(httpPostWithRetry(request, policy, {}).status, 500);
    EXPECT_EQ(server.requests().size(), 3u);
}

TEST(RetryPolicy, StopEndsTheWaitBetweenAttempts) {
    HttpTestServer server([](const ReceivedRequest&) {
        return Reply{429, {{"Retry-After", "30"}}, "", false};
    });
    HttpRequest request;
    request.url = server.url() + "/x";
    RetryPolicy policy;  // would wait 30 s
    std::stop_source stop;
    std::jthread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        stop.request_stop();
    });
    try {
        httpPostWithRetry(request, policy, stop.get_token());
        FAIL() << "no cancellation";
    } catch (const VlmError& e) {
        EXPECT_EQ(e.kind(), VlmErrorKind::Cancelled);
    }
    EXPECT_EQ(server.requests().size(), 1u);  // cancelled during the 30 s wait, not after it
}

}  // namespace
}  // namespace sb
