// What the OpenAI-compatible and the Gemini clients share: one POST with logging and retries,
// HTTP status to VlmError, JSON body parsing, and keeping the key out of every message.
// Internal to core/vlm.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/vlm/vlm_client.h"

namespace sb {

class ProviderBase : public VlmClient {
public:
    explicit ProviderBase(ProviderConfig config);
    std::string provider() const override { return providerName(config_.kind); }
    std::string model() const override { return config_.model; }

protected:
    // POSTs JSON to `url` and returns the parsed body of a 2xx answer; throws VlmError otherwise.
    nlohmann::json postJson(const std::string& url, HttpRequest request, std::stop_token stop);
    // A 401 or 403 by default; Gemini also answers 400 API_KEY_INVALID for a bad key.
    virtual bool isAuthFailure(const HttpResponse& response) const;
    [[noreturn]] void badAnswer(const std::string& what) const;
    // The text with every copy of the key replaced, shortened to `limit` characters.
    std::string clean(const std::string& text, size_t limit = 300) const;

    ProviderConfig config_;
    std::string host_;

private:
    [[noreturn]] void throwForStatus(const HttpResponse& response) const;
};

std::unique_ptr<VlmClient> makeOpenAiClient(ProviderConfig config);
std::unique_ptr<VlmClient> makeGeminiClient(ProviderConfig config);

// The "message" of a {"error": {"message": ...}} body, which both APIs send, else the body.
std::string serverMessage(const std::string& body);

}  // namespace sb
