// The Gemini client: POST {base}/models/{model}:generateContent with the key in the
// x-goog-api-key header (never in the URL, which ends up in logs) and images as inline_data.
#include "core/vlm/base64.h"
#include "core/vlm/provider_base.h"

namespace sb {
namespace {

using nlohmann::json;

class GeminiClient : public ProviderBase {
public:
    using ProviderBase::ProviderBase;

    VlmAnswer ask(const VlmRequest& request, std::stop_token stop) override {
        json parts = json::array({{{"text", request.user}}});
        for (const std::string& png : request.images) {
            parts.push_back(
                {{"inline_data", {{"mime_type", "image/png"}, {"data", base64Encode(png)}}}});
        }
        json payload = {{"contents", json::array({{{"role", "user"}, {"parts", parts}}})}};
        if (!request.system.empty()) {
            payload["systemInstruction"] = {{"parts", json::array({{{"text", request.system}}})}};
        }
        HttpRequest http;
        http.body = payload.dump();
        if (!config_.apiKey.empty()) http.headers.emplace_back("x-goog-api-key", config_.apiKey);
        std::string model = config_.model;
        if (model.rfind("models/", 0) == 0) model.erase(0, 7);
        const json body = postJson(config_.baseUrl + "/models/" + model + ":generateContent",
                                   std::move(http), stop);
        return answerFrom(body);
    }

protected:
    bool isAuthFailure(const HttpResponse& response) const override {
        if (ProviderBase::isAuthFailure(response)) return true;
        if (response.status != 400) return false;
        const json body = json::parse(response.body, nullptr, false);
        if (!body.is_object() || !body.contains("error") || !body["error"].is_object())
            return false;
        const json& details = body["error"].value("details", json::array());
        if (!details.is_array()) return false;
        for (const json& detail : details) {
            if (detail.is_object() && detail.value("reason", json()) == "API_KEY_INVALID")
                return true;
        }
        return false;
    }

private:
    VlmAnswer answerFrom(const json& body) const {
        if (body.contains("promptFeedback") && body["promptFeedback"].is_object() &&
            body["promptFeedback"].contains("blockReason")) {
            badAnswer("the model refused the prompt (" +
                      clean(body["promptFeedback"]["blockReason"].dump()) + ")");
        }
        if (!body.contains("candidates") || !body["candidates"].is_array() ||
            body["candidates"].empty()) {
            badAnswer("the answer has no candidates");
        }
        const json& candidate = body["candidates"][0];
        const json reason =
            candidate.is_object() ? candidate.value("finishReason", json()) : json();
        if (reason == "SAFETY" || reason == "PROHIBITED_CONTENT" || reason == "BLOCKLIST") {
            badAnswer("the model refused to answer (finishReason " + reason.get<std::string>() +
                      ")");
        }
        std::string text;
        if (candidate.is_object() && candidate.contains("content") &&
            candidate["content"].is_object() && candidate["content"].contains("parts") &&
            candidate["content"]["parts"].is_array()) {
            for (const json& part : candidate["content"]["parts"]) {
                if (part.is_object() && part.contains("text") && part["text"].is_string()) {
                    text += part["text"].get<std::string>();
                }
            }
        }
        if (text.empty()) badAnswer("candidates[0].content has no text");
        VlmAnswer answer;
        answer.text = text;
        answer.model = body.contains("modelVersion") && body["modelVersion"].is_string()
                           ? body["modelVersion"].get<std::string>()
                           : config_.model;
        return answer;
    }
};

}  // namespace

std::unique_ptr<VlmClient> makeGeminiClient(ProviderConfig config) {
    return std::make_unique<GeminiClient>(std::move(config));
}

}  // namespace sb
