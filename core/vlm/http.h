// HTTP POST through libcurl for the VLM providers: timeouts, cancellation by stop token, and a
// retry policy for 429 and 5xx answers that honours Retry-After.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <stop_token>
#include <string>
#include <utility>
#include <vector>

namespace sb {

struct HttpRequest {
    std::string url;
    std::vector<std::pair<std::string, std::string>> headers;
    std::string body;
    double timeoutSeconds = 60.0;  // the whole exchange, connect to last byte
    // A longer answer is refused as it arrives instead of being buffered: model answers are
    // kilobytes, and a server that streams garbage must not fill the memory.
    std::size_t maxResponseBytes = std::size_t(4) << 20;
};

struct HttpResponse {
    long status = 0;
    std::map<std::string, std::string> headers;  // names in lower case
    std::string body;
};

// POSTs the request. A status >= 400 is returned, not thrown; failures to get any answer throw
// VlmError naming the host: Timeout (also for an answer still trickling in at the deadline),
// Cancelled, Network (no connection, or one closed in the middle of the answer), BadAnswer (an
// answer over maxResponseBytes). The stop token is polled by libcurl's
// progress callback, so a stop ends the transfer within about a second even when the server
// sends nothing.
HttpResponse httpPost(const HttpRequest& request, std::stop_token stop);

// "api.openai.com" from "https://api.openai.com/v1/chat/completions": errors name the host only,
// never the full URL, which could carry a query.
std::string urlHost(const std::string& url);

// Waits, waking early when stop is requested; returns false if it was.
bool sleepUnlessStopped(double seconds, std::stop_token stop);

// How often and how long to wait before asking again after a 429 or 5xx answer.
struct RetryPolicy {
    int maxAttempts = 4;            // including the first
    double baseDelaySeconds = 1.0;  // doubled after each failed attempt
    double maxDelaySeconds = 30.0;  // cap on the backoff and on a server's Retry-After
    // Wait before attempt `retry` + 1 (retry counts from 0); a Retry-After in seconds wins over
    // the backoff when it is longer, both capped by maxDelaySeconds.
    double delaySeconds(int retry, std::optional<double> retryAfterSeconds) const;
};

bool isRetryableStatus(long status);
// The seconds a Retry-After header asks for, given in seconds or as an HTTP date (0 once the
// date has passed); garbage gives nothing.
std::optional<double> retryAfterSeconds(const HttpResponse& response);

// httpPost, again after a 429 or 5xx per the policy. Returns the last response (which may still
// be a 429 or 5xx when attempts ran out). `log` (may be empty) hears of each retry.
HttpResponse httpPostWithRetry(const HttpRequest& request, const RetryPolicy& policy,
                               std::stop_token stop,
                               const std::function<void(const std::string&)>& log = {});

}  // namespace sb
