// libcurl easy handle per request; the global init happens once per process.
#include "core/vlm/http.h"

#include <curl/curl.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <ctime>
#include <memory>
#include <mutex>

#include "core/util/number_text.h"
#include "core/vlm/vlm_error.h"

namespace sb {
namespace {

void initCurlOnce() {
    static std::once_flag once;
    std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

// The answer as it arrives, up to a limit; returning less than given makes libcurl stop.
struct BodySink {
    std::string& body;
    std::size_t limit;
    bool overflow = false;
};

size_t appendBody(char* data, size_t size, size_t count, void* user) {
    auto& sink = *static_cast<BodySink*>(user);
    if (sink.body.size() + size * count > sink.limit) {
        sink.overflow = true;
        return 0;
    }
    sink.body.append(data, size * count);
    return size * count;
}

std::string trim(std::string s) {
    const auto space = [](unsigned char c) { return std::isspace(c) != 0; };
    s.erase(s.begin(), std::find_if_not(s.begin(), s.end(), space));
    s.erase(std::find_if_not(s.rbegin(), s.rend(), space).base(), s.end());
    return s;
}

size_t storeHeader(char* data, size_t size, size_t count, void* user) {
    auto& headers = *static_cast<std::map<std::string, std::string>*>(user);
    const std::string line(data, size * count);
    // A new status line starts a new header block (after a 100 Continue, say): keep the last.
    if (line.rfind("HTTP/", 0) == 0) headers.clear();
    const size_t colon = line.find(':');
    if (colon != std::string::npos) {
        std::string name = line.substr(0, colon);
        std::transform(name.begin(), name.end(), name.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        headers[name] = trim(line.substr(colon + 1));
    }
    return size * count;
}

int checkStop(void* user, curl_off_t, curl_off_t, curl_off_t, curl_off_t) {
    return static_cast<std::stop_token*>(user)->stop_requested() ? 1 : 0;
}

// Turns a transfer that went wrong into a VlmError that says how.
void checkTransfer(CURLcode code, const HttpRequest& request, const std::string& host,
                   const BodySink& sink, const char* error) {
    if (code == CURLE_OK) return;
    if (code == CURLE_ABORTED_BY_CALLBACK)
        throw VlmError(VlmErrorKind::Cancelled, "request to " + host + " cancelled");
    const std::string seconds = numberText("%g", request.timeoutSeconds) + " s";
    const std::string bytes = std::to_string(sink.body.size()) + " bytes";
    if (code == CURLE_OPERATION_TIMEDOUT && sink.body.empty())
        throw VlmError(VlmErrorKind::Timeout,
                       host + " did not answer within " + seconds + " (timeout)");
    if (code == CURLE_OPERATION_TIMEDOUT)
        throw VlmError(VlmErrorKind::Timeout, host + " did not finish its answer within " +
                                                  seconds + " (timeout; " + bytes + " came)");
    if (sink.overflow)
        throw VlmError(VlmErrorKind::BadAnswer,
                       host + " sent more than " + std::to_string(request.maxResponseBytes >> 20) +
                           " MB: stopped reading (an answer is a few kilobytes)");
    const std::string detail = error[0] ? error : curl_easy_strerror(code);
    if (code == CURLE_PARTIAL_FILE || code == CURLE_RECV_ERROR)
        throw VlmError(VlmErrorKind::Network,
                       host + " closed the connection in the middle of its answer (" + bytes +
                           " came: " + detail + ")");
    throw VlmError(VlmErrorKind::Network, "cannot reach " + host + ": " + detail);
}

}  // namespace

std::string urlHost(const std::string& url) {
    const size_t scheme = url.find("://");
    const size_t start = scheme == std::string::npos ? 0 : scheme + 3;
    const size_t end = url.find_first_of(":/?#", start);
    return url.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

HttpResponse httpPost(const HttpRequest& request, std::stop_token stop) {
    initCurlOnce();
    const std::string host = urlHost(request.url);
    std::unique_ptr<CURL, decltype(&curl_easy_cleanup)> curl(curl_easy_init(), curl_easy_cleanup);
    if (!curl) throw VlmError(VlmErrorKind::Network, "cannot start an HTTP request to " + host);
    std::unique_ptr<curl_slist, decltype(&curl_slist_free_all)> headers(nullptr,
                                                                        curl_slist_free_all);
    const auto addHeader = [&headers](const std::string& line) {
        // On failure curl_slist_append returns null and leaves the list as it was.
        if (curl_slist* list = curl_slist_append(headers.get(), line.c_str())) {
            static_cast<void>(headers.release());
            headers.reset(list);
        }
    };
    for (const auto& [name, value] : request.headers) addHeader(name + ": " + value);
    // No "Expect: 100-continue" round trip for large bodies (images); servers answer directly.
    addHeader("Expect:");

    HttpResponse response;
    char error[CURL_ERROR_SIZE] = {};
    const long timeoutMs = std::max(1L, std::lround(request.timeoutSeconds * 1000.0));
    CURL* h = curl.get();
    curl_easy_setopt(h, CURLOPT_URL, request.url.c_str());
    curl_easy_setopt(h, CURLOPT_PROTOCOLS_STR, "http,https");
    curl_easy_setopt(h, CURLOPT_HTTPHEADER, headers.get());
    curl_easy_setopt(h, CURLOPT_POST, 1L);
    curl_easy_setopt(h, CURLOPT_POSTFIELDS, request.body.data());
    curl_easy_setopt(h, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(request.body.size()));
    curl_easy_setopt(h, CURLOPT_TIMEOUT_MS, timeoutMs);
    curl_easy_setopt(h, CURLOPT_NOSIGNAL, 1L);  // we run on worker threads
    curl_easy_setopt(h, CURLOPT_ACCEPT_ENCODING, "");
    curl_easy_setopt(h, CURLOPT_ERRORBUFFER, error);
    curl_easy_setopt(h, CURLOPT_WRITEFUNCTION, appendBody);
    BodySink sink{response.body, request.maxResponseBytes};
    curl_easy_setopt(h, CURLOPT_WRITEDATA, &sink);
    curl_easy_setopt(h, CURLOPT_HEADERFUNCTION, storeHeader);
    curl_easy_setopt(h, CURLOPT_HEADERDATA, &response.headers);
    curl_easy_setopt(h, CURLOPT_NOPROGRESS, 0L);
    curl_easy_setopt(h, CURLOPT_XFERINFOFUNCTION, checkStop);
    curl_easy_setopt(h, CURLOPT_XFERINFODATA, &stop);

    checkTransfer(curl_easy_perform(h), request, host, sink, error);
    curl_easy_getinfo(h, CURLINFO_RESPONSE_CODE, &response.status);
    return response;
}

bool sleepUnlessStopped(double seconds, std::stop_token stop) {
    std::mutex mutex;
    std::condition_variable_any wake;
    std::unique_lock lock(mutex);
    wake.wait_for(lock, stop, std::chrono::duration<double>(std::max(0.0, seconds)),
                  [] { return false; });
    return !stop.stop_requested();
}

double RetryPolicy::delaySeconds(int retry, std::optional<double> retryAfter) const {
    double delay = baseDelaySeconds * std::pow(2.0, std::max(0, retry));
    if (retryAfter) delay = std::max(delay, *retryAfter);
    return std::clamp(delay, 0.0, maxDelaySeconds);
}

bool isRetryableStatus(long status) { return status == 429 || (status >= 500 && status <= 599); }

std::optional<double> retryAfterSeconds(const HttpResponse& response) {
    const auto it = response.headers.find("retry-after");
    if (it == response.headers.end() || it->second.empty()) return std::nullopt;
    if (std::all_of(it->second.begin(), it->second.end(),
                    [](unsigned char c) { return std::isdigit(c) != 0; })) {
        return std::stod(it->second);
    }
    // An HTTP date ("Wed, 21 Oct 2015 07:28:00 GMT"): the wait until then, none once it passed.
    const std::time_t when = curl_getdate(it->second.c_str(), nullptr);
    if (when == -1) return std::nullopt;
    return std::max(0.0, std::difftime(when, std::time(nullptr)));
}

HttpResponse httpPostWithRetry(const HttpRequest& request, const RetryPolicy& policy,
                               std::stop_token stop,
                               const std::function<void(const std::string&)>& log) {
    const int attempts = std::max(1, policy.maxAttempts);
    for (int attempt = 1;; ++attempt) {
        HttpResponse response = httpPost(request, stop);
        if (!isRetryableStatus(response.status) || attempt == attempts) return response;
        const double delay = policy.delaySeconds(attempt - 1, retryAfterSeconds(response));
        if (log) {
            char text[160];
            std::snprintf(text, sizeof text, "%s answered HTTP %ld; asking again in %.2f s (%d/%d)",
                          urlHost(request.url).c_str(), response.status, delay, attempt + 1,
                          attempts);
            log(text);
        }
        if (!sleepUnlessStopped(delay, stop)) {
            throw VlmError(VlmErrorKind::Cancelled,
                           "request to " + urlHost(request.url) + " cancelled");
        }
    }
}

}  // namespace sb
