// Labeling a discovered skill with a VLM, as in the paper: the environment frame is analysed
// first, then the snapshot grid is sent with that analysis and the schema, asking for the skill.
#pragma once

#include <stop_token>
#include <string>
#include <vector>

#include "core/vlm/answer.h"
#include "core/vlm/prompts.h"
#include "core/vlm/vlm_client.h"

namespace sb {

struct VlmProposal {
    std::string label;  // a schema entry, or empty when the answer names none
    std::string action;
    std::string location;
    double confidence = 0.0;
    std::string environment;  // the first answer's analysis, as passed to the second request
    std::string analysis;     // the <analysis> of the skill answer
    std::string rawAnswer;    // the whole skill answer, shown when nothing could be mapped
    std::string provider;
    std::string model;
};

// Two requests to `client`; throws VlmError (Cancelled when stop is requested in between).
VlmProposal labelWithVlm(VlmClient& client, const std::string& environmentPng,
                         const std::string& gridPng, const std::vector<std::string>& schema,
                         const VlmPrompts& prompts, std::stop_token stop);

// Asks the validator prompt whether `prediction` means `groundTruth` (evaluation only). Throws
// VlmError::BadAnswer when the answer holds no Accept/Reject decision.
Verdict validateWithVlm(VlmClient& client, const std::string& prediction,
                        const std::string& groundTruth, const VlmPrompts& prompts,
                        std::stop_token stop);

}  // namespace sb
