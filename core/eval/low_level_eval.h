// The low-level evaluation (the paper's low-level planning table): per number of demos per
// skill, discover and label the kitchen's skills, then run random pick-up, place, retrieve and
// cook trials with latent planning, IK on the bundled UR10 and execution in the kitchen.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <stop_token>
#include <string>
#include <vector>

#include "core/plan/executor.h"

namespace sb {

enum class LowLevelTask { PickUp, Place, Retrieve, Cook };
enum class SkillModelMode { Unsupervised, SelfSupervised };

const std::vector<LowLevelTask>& lowLevelTasks();     // in the paper's row order
const char* lowLevelTaskName(LowLevelTask task);      // "pick-up", "place", "retrieve", "cook"
const char* skillModelModeName(SkillModelMode mode);  // "unsupervised", "self-supervised"

struct LowLevelEvalSettings {
    std::vector<int> demosPerSkill{1, 2, 4, 10};
    int trials = 20;  // per task, n and mode
    std::vector<SkillModelMode> modes{SkillModelMode::Unsupervised, SkillModelMode::SelfSupervised};
    std::uint64_t seed = 1;  // of the demos, the discovery runs and the trials
    int discoverySeeds = 2;  // runs of the discovery fold (K = the kitchen's ten skills)
    int iterations = 6000;   // per discovery run and for the self-supervised retrain
    int jobs = 0;            // discovery runs side by side; 0 = one per core
    // The unsupervised mode plans on a discovery model, of the same fold as the discovery but
    // with this many time features in its decoders (ModelConfig::timeFeatures), trained
    // separately so the self-supervised model still comes from the discovery `discover` runs
    // (the time features would break its skill count; docs/discovery.md). 0: the discovery's
    // selected model itself, whose decoder sees t alone.
    int unsupervisedTimeFeatures = 8;
    // How each step is planned and checked: the executor's candidates, IK and execution.
    ExecutorOptions step = [] {
        ExecutorOptions o;
        o.latent.tolerance = 0.01;  // half the grasp tolerance: the executed grasp keeps a margin
        return o;
    }();
    std::filesystem::path workDir;  // datasets and discoveries are written under it (required)
};

// One (n, mode, task) cell of the table.
struct LowLevelCell {
    int demosPerSkill = 0;
    SkillModelMode mode = SkillModelMode::SelfSupervised;
    LowLevelTask task = LowLevelTask::PickUp;
    int trials = 0;
    int successes = 0;
    int plans = 0;                      // latent plans made (a multi-step trial makes several)
    double residualSum = 0.0;           // m, over the plans
    std::vector<std::string> failures;  // the first few reasons, "trial 3: ..."

    double successRate() const { return trials > 0 ? double(successes) / trials : 0.0; }
    double meanResidual() const { return plans > 0 ? residualSum / plans : 0.0; }
};

struct LowLevelEvalReport {
    std::vector<LowLevelCell> cells;
    std::vector<std::string> notes;  // per n: the labels the offline labeler gave
    bool stopped = false;            // a stop request ended it early; cells hold what ran
};

// Progress lines (calling thread).
using LowLevelLog = std::function<void(const std::string&)>;

// Throws sb::Error for unusable settings, std::runtime_error for disk errors.
LowLevelEvalReport runLowLevelEval(const LowLevelEvalSettings& settings, const LowLevelLog& log,
                                   std::stop_token stop = {});

// Per mode, rows task types and columns n (success %), then the mean residuals.
std::string formatLowLevelTable(const LowLevelEvalReport& report);

}  // namespace sb
