// What a loopback server replays as a vision-language model would answer, and the small PNGs
// the tests send it.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

namespace sb::test {

// Random pixels, so the PNG is kilobytes long like a real snapshot and a leaked image would show
// in a log line.
inline std::string noisePng(int width, int height) {
    cv::Mat image(height, width, CV_8UC3);
    cv::randu(image, 0, 255);
    std::vector<uchar> bytes;
    cv::imencode(".png", image, bytes);
    return std::string(bytes.begin(), bytes.end());
}

// An OpenAI-compatible Chat Completions body with one choice.
inline std::string chatCompletion(const std::string& text, const std::string& model) {
    using nlohmann::json;
    return json{{"model", model},
                {"choices", json::array({{{"index", 0},
                                          {"message", {{"role", "assistant"}, {"content", text}}},
                                          {"finish_reason", "stop"}}})}}
        .dump();
}

// A Gemini generateContent body with one candidate made of these text parts.
inline std::string geminiCompletion(const std::vector<std::string>& parts,
                                    const std::string& model) {
    using nlohmann::json;
    json p = json::array();
    for (const std::string& text : parts) p.push_back({{"text", text}});
    return json{
        {"candidates",
         json::array({{{"content", {{"role", "model"}, {"parts", p}}}, {"finishReason", "STOP"}}})},
        {"modelVersion", model}}
        .dump();
}

}  // namespace sb::test
