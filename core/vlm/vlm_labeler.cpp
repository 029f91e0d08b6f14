// The two-step labeling flow and the validator call.
#include "core/vlm/vlm_labeler.h"

namespace sb {
namespace {

// The environment answer's sections, or the whole answer when the model ignored the format.
std::string environmentSummary(const std::string& answer) {
    const auto analysis = extractTag(answer, "analysis");
    const auto environment = extractTag(answer, "environment");
    if (!analysis && !environment) return answer;
    std::string out = analysis.value_or("");
    if (environment) out += (out.empty() ? "" : "\n") + *environment;
    return out;
}

std::string schemaLines(const std::vector<std::string>& schema) {
    std::string out;
    for (const std::string& entry : schema) out += (out.empty() ? "" : "\n") + entry;
    return out;
}

}  // namespace

VlmProposal labelWithVlm(VlmClient& client, const std::string& environmentPng,
                         const std::string& gridPng, const std::vector<std::string>& schema,
                         const VlmPrompts& prompts, std::stop_token stop) {
    VlmRequest first;
    first.system = prompts.environment.system;
    first.user = prompts.environment.user;
    first.images = {environmentPng};
    VlmProposal proposal;
    proposal.provider = client.provider();
    proposal.environment = environmentSummary(client.ask(first, stop).text);
    if (stop.stop_requested()) throw VlmError(VlmErrorKind::Cancelled, "labeling cancelled");

    const std::map<std::string, std::string> values = {{"schema", schemaLines(schema)},
                                                       {"environment", proposal.environment}};
    VlmRequest second;
    second.system = fillPrompt(prompts.skill.system, values);
    second.user = fillPrompt(prompts.skill.user, values);
    second.images = {gridPng};
    const VlmAnswer answer = client.ask(second, stop);
    const SkillAnswer parsed = parseSkillAnswer(answer.text, schema);
    proposal.label = parsed.match.entry;
    proposal.action = parsed.match.action;
    proposal.location = parsed.match.location;
    proposal.confidence = parsed.confidence;
    proposal.analysis = parsed.analysis;
    proposal.rawAnswer = answer.text;
    proposal.model = answer.model;
    return proposal;
}

Verdict validateWithVlm(VlmClient& client, const std::string& prediction,
                        const std::string& groundTruth, const VlmPrompts& prompts,
                        std::stop_token stop) {
    const std::map<std::string, std::string> values = {{"ground_truth", groundTruth},
                                                       {"prediction", prediction}};
    VlmRequest request;
    request.system = fillPrompt(prompts.validator.system, values);
    request.user = fillPrompt(prompts.validator.user, values);
    const VlmAnswer answer = client.ask(request, stop);
    const std::optional<Verdict> verdict = parseVerdict(answer.text);
    if (!verdict) {
        throw VlmError(VlmErrorKind::BadAnswer, "the validator (" + client.provider() + ", " +
                                                    answer.model +
                                                    ") gave no Accept/Reject decision");
    }
    return *verdict;
}

}  // namespace sb
