// Choosing a model from a fold, and estimating how many skills the demonstrations contain.
#pragma once

#include <string>
#include <vector>

#include "core/discovery/fold.h"

namespace sb {

enum class SelectionRule {
    LowestLoss,  // the paper's: lowest final total loss
    Consensus,   // ours: the run whose partition agrees best with the other runs of its size
};

struct Selection {
    SelectionRule rule = SelectionRule::Consensus;
    int run = -1;            // index into the runs given; -1 when there were none
    double agreement = 0.0;  // mean ARI of that run's partition against the other runs
    std::string reason;      // one sentence for the report
};

// Considers only runs of `size`.
Selection selectRun(const std::vector<RunResult>& runs, int size, SelectionRule rule);

// What the runs of one size say.
struct SizeEvidence {
    int size = 0;
    int runs = 0;
    double meanTotal = 0.0, meanNll = 0.0, meanVq = 0.0;
    double meanCodesUsed = 0.0;
    double agreement = 0.0;  // mean pairwise ARI between the runs' partitions (1 = all equal)
};

struct SkillCountEstimate {
    int skills = 0;       // the estimate
    int size = 0;         // the size whose runs give it (discovery selects among these)
    int paperSkills = 0;  // what the paper's rule (comparing VQ losses over sizes) would say
    bool thin = false;    // no size had two runs: the estimate follows the paper's rule
    std::vector<SizeEvidence> evidence;  // one per size, ascending
    std::string reason;
};

// The largest size whose runs agree (mean pairwise ARI >= 0.9; a collapsed run agrees with
// nothing), else the best-agreeing size; sizes with a single run take no part, and when no size
// has two runs the paper's rule chooses (thin evidence, said in the reason).
SkillCountEstimate estimateSkillCount(const std::vector<RunResult>& runs);

const char* selectionRuleName(SelectionRule rule);  // "lowest-loss", "consensus"

}  // namespace sb
