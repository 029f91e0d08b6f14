// Runs core's importDataset for the GUI.
#include "widgets/data/import_task.h"

#include <chrono>
#include <exception>

#include "core/sim/demonstrator.h"

namespace sb {

ImportOutcome runImport(const std::filesystem::path& source, const ImportOptions& options,
                        const ImportProgressFn& progress, std::stop_token stop) {
    ImportOutcome outcome;
    outcome.source = source;
    const auto start = std::chrono::steady_clock::now();
    try {
        ImportResult result = importDataset(source, options, progress, stop);
        outcome.cancelled = result.cancelled;
        outcome.problems = std::move(result.problems);
        if (!result.cancelled)
            outcome.dataset = std::make_shared<const Dataset>(std::move(result.dataset));
    } catch (const InputError& e) {
        outcome.problems.push_back(e.diagnostic());
    } catch (const std::exception& e) {
        // Anything else (bad_alloc, filesystem_error...) still reaches the user as a message.
        Diagnostic d;
        d.file = source;
        d.message = e.what();
        outcome.problems.push_back(std::move(d));
    }
    outcome.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return outcome;
}

ImportOutcome runKitchenImport(const std::filesystem::path& dir, int perSkill, std::uint64_t seed,
                               const ImportProgressFn& progress, std::stop_token stop) {
    try {
        writeKitchenDataset(dir, perSkill, seed);
    } catch (const std::exception& e) {
        ImportOutcome failed;
        failed.source = dir;
        failed.problems.push_back(Diagnostic{Severity::Error, dir, 0, 0, {}, e.what()});
        return failed;
    }
    ImportOutcome outcome = runImport(dir, {}, progress, stop);
    outcome.groundTruth = dir / "labels.json";
    return outcome;
}

}  // namespace sb
