// Talking to a vision-language model: one interface over the OpenAI-compatible Chat Completions
// API (OpenAI, Ollama, llama.cpp server, vLLM) and Google's Gemini generateContent.
#pragma once

#include <functional>
#include <memory>
#include <stop_token>
#include <string>
#include <vector>

#include "core/vlm/http.h"
#include "core/vlm/vlm_error.h"

namespace sb {

enum class ProviderKind { OpenAi, Gemini };

// "openai" / "gemini", as settings and the CLI spell them.
std::string providerName(ProviderKind kind);
// Throws sb::Error naming the accepted values.
ProviderKind providerFromName(const std::string& name);

struct ProviderConfig {
    ProviderKind kind = ProviderKind::OpenAi;
    std::string baseUrl;  // empty: the provider's public endpoint
    std::string model;
    std::string apiKey;  // may be empty for local servers (Ollama, llama.cpp)
    double timeoutSeconds = 120.0;
    RetryPolicy retry;
    // Hears one line per request and per retry, with the key and image data left out.
    std::function<void(const std::string&)> log;
};

// "https://api.openai.com/v1" or "https://generativelanguage.googleapis.com/v1beta".
std::string defaultBaseUrl(ProviderKind kind);
// The key from settings when set, else from OPENAI_API_KEY / GEMINI_API_KEY, else empty;
// surrounding white space removed.
std::string resolveApiKey(ProviderKind kind, const std::string& fromSettings);

struct VlmRequest {
    std::string system;
    std::string user;
    std::vector<std::string> images;  // PNG files' bytes, sent after the user text
};

struct VlmAnswer {
    std::string text;
    std::string model;  // as the server names it, else the configured one
};

class VlmClient {
public:
    virtual ~VlmClient() = default;
    // Throws VlmError; its message names the host and the HTTP status, never the key.
    virtual VlmAnswer ask(const VlmRequest& request, std::stop_token stop) = 0;
    virtual std::string provider() const = 0;
    virtual std::string model() const = 0;
};

std::unique_ptr<VlmClient> makeVlmClient(ProviderConfig config);

// A one-line description of an HTTP request for logs: URL, header names with the values of
// credential headers replaced, and the body with base64 image data shortened.
std::string redactedRequestDump(const HttpRequest& request);

}  // namespace sb
