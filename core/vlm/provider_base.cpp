// Shared provider plumbing: retries, status mapping, key hygiene.
#include "core/vlm/provider_base.h"
#include "core/util/diagnostic.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <optional>
#include <stdexcept>

namespace sb {

using nlohmann::json;

std::string providerName(ProviderKind kind) {
    return kind == ProviderKind::Gemini ? "gemini" : "openai";
}

ProviderKind providerFromName(const std::string& name) {
    if (name == "openai") return ProviderKind::OpenAi;
    if (name == "gemini") return ProviderKind::Gemini;
    throw Error("unknown VLM provider '" + name +
                "'; expected 'openai' (any OpenAI-compatible server) or 'gemini'");
}

std::string defaultBaseUrl(ProviderKind kind) {
    return kind == ProviderKind::Gemini ? "https://generativelanguage.googleapis.com/v1beta"
                                        : "https://api.openai.com/v1";
}

std::string resolveApiKey(ProviderKind kind, const std::string& fromSettings) {
    const char* env =
        std::getenv(kind == ProviderKind::Gemini ? "GEMINI_API_KEY" : "OPENAI_API_KEY");
    std::string key = !fromSettings.empty() ? fromSettings : env ? env : "";
    // A key pasted with its newline would break the header line it goes into.
    const size_t first = key.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return {};
    return key.substr(first, key.find_last_not_of(" \t\r\n") - first + 1);
}

std::unique_ptr<VlmClient> makeVlmClient(ProviderConfig config) {
    return config.kind == ProviderKind::Gemini ? makeGeminiClient(std::move(config))
                                               : makeOpenAiClient(std::move(config));
}

std::string redactedRequestDump(const HttpRequest& request) {
    std::string out = "POST " + request.url;
    for (const auto& [name, value] : request.headers) {
        std::string lower = name;
        for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        const bool secret = lower == "authorization" || lower == "x-goog-api-key";
        out += " | " + name + ": " + (secret ? "[redacted]" : value);
    }
    // Long runs of base64 are images: keep their length, not their bytes.
    std::string body;
    for (size_t i = 0; i < request.body.size();) {
        size_t j = i;
        while (j < request.body.size() &&
               (std::isalnum(static_cast<unsigned char>(request.body[j])) ||
                request.body[j] == '+' || request.body[j] == '/' || request.body[j] == '=')) {
            ++j;
        }
        if (j - i > 200) {
            body += "[" + std::to_string(j - i) + " base64 chars]";
            i = j;
        } else if (j > i) {
            body.append(request.body, i, j - i);
            i = j;
        } else {
            body += request.body[i++];
        }
    }
    return out + " | " + body;
}

// The title of an HTML page (a proxy's "502 Bad Gateway"), or nothing when it is not one.
std::optional<std::string> htmlTitle(const std::string& body) {
    std::string lower = body.substr(0, 4096);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (lower.find("<html") == std::string::npos &&
        lower.find("<!doctype html") == std::string::npos)
        return std::nullopt;
    const size_t open = lower.find("<title>"), close = lower.find("</title>");
    if (open == std::string::npos || close == std::string::npos || close < open)
        return "an HTML page";
    return "an HTML page: " + body.substr(open + 7, close - open - 7);
}

std::string serverMessage(const std::string& body) {
    if (const std::optional<std::string> title = htmlTitle(body)) return *title;
    const json parsed = json::parse(body, nullptr, false);
    if (parsed.is_object() && parsed.contains("error")) {
        const json& error = parsed["error"];
        if (error.is_object() && error.contains("message") && error["message"].is_string()) {
            return error["message"].get<std::string>();
        }
        if (error.is_string()) return error.get<std::string>();  // llama.cpp and Ollama
    }
    return body;
}

ProviderBase::ProviderBase(ProviderConfig config) : config_(std::move(config)) {
    if (config_.baseUrl.empty()) config_.baseUrl = defaultBaseUrl(config_.kind);
    while (!config_.baseUrl.empty() && config_.baseUrl.back() == '/') config_.baseUrl.pop_back();
    host_ = urlHost(config_.baseUrl);
}

std::string ProviderBase::clean(const std::string& text, size_t limit) const {
    std::string out = text;
    if (!config_.apiKey.empty()) {
        for (size_t at = out.find(config_.apiKey); at != std::string::npos;
             at = out.find(config_.apiKey, at)) {
            out.replace(at, config_.apiKey.size(), "[key]");
        }
    }
    if (out.size() > limit) out = out.substr(0, limit) + "...";
    return out;
}

void ProviderBase::badAnswer(const std::string& what) const {
    throw VlmError(VlmErrorKind::BadAnswer, host_ + " (model " + config_.model + "): " + what);
}

bool ProviderBase::isAuthFailure(const HttpResponse& response) const {
    return response.status == 401 || response.status == 403;
}

void ProviderBase::throwForStatus(const HttpResponse& response) const {
    const std::string status = "HTTP " + std::to_string(response.status);
    if (isAuthFailure(response)) {
        // The server's own text is left out: OpenAI quotes part of a wrong key back.
        const char* env =
            config_.kind == ProviderKind::Gemini ? "GEMINI_API_KEY" : "OPENAI_API_KEY";
        throw VlmError(VlmErrorKind::Auth, host_ + " rejected the API key (" + status + "); set " +
                                               env + " or the key in Settings");
    }
    const std::string message = clean(serverMessage(response.body));
    if (response.status == 429) {
        throw VlmError(VlmErrorKind::RateLimit,
                       host_ + " is limiting requests (" + status + "): " + message);
    }
    if (response.status >= 500) {
        throw VlmError(VlmErrorKind::Server, host_ + " failed (" + status + "): " + message);
    }
    throw VlmError(VlmErrorKind::Server, host_ + " refused the request for model " + config_.model +
                                             " (" + status + "): " + message);
}

json ProviderBase::postJson(const std::string& url, HttpRequest request, std::stop_token stop) {
    request.url = url;
    request.timeoutSeconds = config_.timeoutSeconds;
    request.headers.emplace_back("Content-Type", "application/json");
    if (config_.log) config_.log(redactedRequestDump(request));
    const auto log = [this](const std::string& line) {
        if (config_.log) config_.log(clean(line));
    };
    const HttpResponse response = httpPostWithRetry(request, config_.retry, stop, log);
    if (config_.log) {
        config_.log(host_ + " answered HTTP " + std::to_string(response.status) + ", " +
                    std::to_string(response.body.size()) + " bytes");
    }
    if (response.status < 200 || response.status > 299) throwForStatus(response);
    json body = json::parse(response.body, nullptr, false);
    if (body.is_discarded() || !body.is_object()) {
        badAnswer("the answer (HTTP " + std::to_string(response.status) +
                  ") is not a JSON object: " + clean(response.body, 120));
    }
    return body;
}

}  // namespace sb
