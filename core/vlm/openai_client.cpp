// The OpenAI-compatible Chat Completions client: POST {base}/chat/completions with a bearer key
// and images as data URLs. Ollama, llama.cpp server and vLLM speak the same API.
#include "core/vlm/base64.h"
#include "core/vlm/provider_base.h"

namespace sb {
namespace {

using nlohmann::json;

class OpenAiClient : public ProviderBase {
public:
    using ProviderBase::ProviderBase;

    VlmAnswer ask(const VlmRequest& request, std::stop_token stop) override {
        json content = json::array({{{"type", "text"}, {"text", request.user}}});
        for (const std::string& png : request.images) {
            content.push_back(
                {{"type", "image_url"},
                 {"image_url", {{"url", "data:image/png;base64," + base64Encode(png)}}}});
        }
        json messages = json::array();
        if (!request.system.empty()) {
            messages.push_back({{"role", "system"}, {"content", request.system}});
        }
        messages.push_back({{"role", "user"}, {"content", content}});
        HttpRequest http;
        http.body = json{{"model", config_.model}, {"messages", messages}}.dump();
        if (!config_.apiKey.empty()) {
            http.headers.emplace_back("Authorization", "Bearer " + config_.apiKey);
        }
        const json body = postJson(config_.baseUrl + "/chat/completions", std::move(http), stop);
        return answerFrom(body);
    }

private:
    VlmAnswer answerFrom(const json& body) const {
        if (!body.contains("choices") || !body["choices"].is_array() || body["choices"].empty()) {
            badAnswer("the answer has no choices");
        }
        const json& choice = body["choices"][0];
        if (!choice.is_object() || !choice.contains("message") || !choice["message"].is_object()) {
            badAnswer("choices[0] has no message");
        }
        const json& message = choice["message"];
        if (message.contains("refusal") && message["refusal"].is_string()) {
            badAnswer("the model refused: " + clean(message["refusal"].get<std::string>()));
        }
        if (choice.value("finish_reason", json()) == "content_filter") {
            badAnswer("the answer was withheld by the content filter");
        }
        if (!message.contains("content") || !message["content"].is_string() ||
            message["content"].get<std::string>().empty()) {
            badAnswer("choices[0].message.content is empty or not text");
        }
        VlmAnswer answer;
        answer.text = message["content"].get<std::string>();
        answer.model = body.contains("model") && body["model"].is_string()
                           ? body["model"].get<std::string>()
                           : config_.model;
        return answer;
    }
};

}  // namespace

std::unique_ptr<VlmClient> makeOpenAiClient(ProviderConfig config) {
    return std::make_unique<OpenAiClient>(std::move(config));
}

}  // namespace sb
