// A model server that misbehaves, from a loopback server the test starts: it accepts and never
// answers, answers one byte a second, closes in the middle of the body, sends 10 MB of garbage,
// or returns a proxy's HTML 502 page. Each request ends within its timeout with an error that
// says which of these happened, and a Cancel ends a hanging one at once.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <random>
#include <thread>

#include "core/vlm/vlm_client.h"
#include "tests/support/http_test_server.h"
#include "tests/support/vlm_replies.h"

namespace sb {
namespace {

using Clock = std::chrono::steady_clock;
using test::HttpTestServer;
using test::ReceivedRequest;
using test::Reply;

constexpr double kTimeout = 1.5;
// Generous: "ends within the timeout" on a loaded 2-core machine under the sanitizers.
constexpr double kSlack = 5.0;

struct Outcome {
    VlmErrorKind kind = VlmErrorKind::BadAnswer;
    std::string message;
    double seconds = 0;
};

Outcome ask(const HttpTestServer& server, std::stop_token stop = {}) {
    ProviderConfig config;
    config.kind = ProviderKind::OpenAi;
    config.baseUrl = server.url() + "/v1";
    config.model = "gpt-test";
    config.timeoutSeconds = kTimeout;
    config.retry.maxAttempts = 2;
    config.retry.baseDelaySeconds = 0.01;
    const auto start = Clock::now();
    Outcome out;
    try {
        makeVlmClient(config)->ask({"You label skills.", "What is this?", {}}, stop);
        ADD_FAILURE() << "the request succeeded";
    } catch (const VlmError& e) {
        out.kind = e.kind();
        out.message = e.what();
    }
    out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    std::printf("after %.2f s: %s\n", out.seconds, out.message.c_str());
    return out;
}

bool says(const Outcome& o, const std::string& text) {
    return o.message.find(text) != std::string::npos;
}

TEST(NetworkFaults, AServerThatAcceptsAndNeverAnswersTimesOut) {
    HttpTestServer server([](const ReceivedRequest&) { return Reply{200, {}, "", true}; });
    const Outcome o = ask(server);
    EXPECT_EQ(o.kind, VlmErrorKind::Timeout);
    EXPECT_TRUE(says(o, "127.0.0.1 did not answer within 1.5 s")) << o.message;
    EXPECT_LT(o.seconds, kTimeout + kSlack);
}

TEST(NetworkFaults, AnAnswerTricklingInEndsAtTheTimeout) {
    HttpTestServer server([](const ReceivedRequest&) {
        Reply r = test::jsonReply(200, test::chatCompletion("pick(left cupboard)", "gpt-test"));
        r.dripMs = 1000;  // one byte a second: never idle long enough for an idle timeout
        return r;
    });
    const Outcome o = ask(server);
    EXPECT_EQ(o.kind, VlmErrorKind::Timeout);
    EXPECT_TRUE(says(o, "within 1.5 s")) << o.message;
    EXPECT_LT(o.seconds, kTimeout + kSlack);
}

TEST(NetworkFaults, AConnectionClosedMidBodyIsSaidSo) {
    HttpTestServer server([](const ReceivedRequest&) {
        Reply r = test::jsonReply(200, test::chatCompletion(std::string(2000, 'x'), "gpt-test"));
        r.closeAfter = 400;  // the head announces the whole body
        return r;
    });
    const Outcome o = ask(server);
    EXPECT_EQ(o.kind, VlmErrorKind::Network);
    EXPECT_TRUE(says(o, "closed the connection in the middle of its answer")) << o.message;
    EXPECT_LT(o.seconds, kTimeout + kSlack);
}

TEST(NetworkFaults, TenMegabytesOfGarbageAreCutOffAtTheCap) {
    std::string garbage(10 << 20, '\0');
    std::mt19937 rng(5);
    for (char& c : garbage) c = char(rng());
    HttpTestServer server([&](const ReceivedRequest&) { return Reply{200, {}, garbage}; });
    const Outcome o = ask(server);
    EXPECT_EQ(o.kind, VlmErrorKind::BadAnswer);
    EXPECT_TRUE(says(o, "sent more than 4 MB")) << o.message;
    EXPECT_LT(o.message.size(), 300u);  // none of the garbage is repeated to the user
}

TEST(NetworkFaults, AProxysHtml502PageIsNamedByItsTitle) {
    HttpTestServer server([](const ReceivedRequest&) {
        return Reply{502,
                     {{"Content-Type", "text/html"}},
                     "<!DOCTYPE html>\n<html><head><title>502 Bad Gateway</title></head><body>"
                     "<center><h1>502 Bad Gateway</h1></center><hr><center>nginx</center>"
                     "</body></html>\n"};
    });
    const Outcome o = ask(server);
    EXPECT_EQ(o.kind, VlmErrorKind::Server);
    EXPECT_TRUE(says(o, "HTTP 502")) << o.message;
    EXPECT_TRUE(says(o, "an HTML page: 502 Bad Gateway")) << o.message;
    EXPECT_FALSE(says(o, "<center>")) << o.message;
    EXPECT_EQ(server.requests().size(), 2u);  // a 5xx is asked again, then reported
}

TEST(NetworkFaults, CancelEndsAHangingRequestAtOnce) {
    HttpTestServer server([](const ReceivedRequest&) { return Reply{200, {}, "", true}; });
    std::stop_source stop;
    std::jthread cancel([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        stop.request_stop();
    });
    const Outcome o = ask(server, stop.get_token());
    EXPECT_EQ(o.kind, VlmErrorKind::Cancelled);
    EXPECT_LT(o.seconds, 0.2 + kSlack);
}

}  // namespace
}  // namespace sb
