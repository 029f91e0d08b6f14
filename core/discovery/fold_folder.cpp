// fold.json and runs/I.json: a fold that many processes, on many machines, run one run each.
#include "core/discovery/fold_folder.h"

#include <limits>
#include <system_error>

#include "core/discovery/discovery.h"
#include "core/model/checkpoint.h"
#include "core/util/atomic_file.h"
#include "core/util/diagnostic.h"
#include "core/util/resources.h"
#include "core/util/text_file.h"

namespace sb {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kFormat = "skillbench-fold";
constexpr int kFoldVersion = 1;

json specJson(const FoldSpec& spec, const fs::path& dir) {
    return {{"format", kFormat},
            {"version", kFoldVersion},
            {"software", softwareVersion()},
            {"dataset", datasetBlockToJson(spec.dataset, dir)},
            {"demoIds", spec.demoIds},
            {"channels", spec.channels},
            {"settings", foldSettingsToJson(spec.settings)}};
}

}  // namespace

fs::path FoldFolder::result(int index) const {
    return dir / "runs" / (std::to_string(index) + ".json");
}

int FoldFolder::resultsOnDisk(int runs) const {
    int n = 0;
    for (int i = 0; i < runs; ++i) n += fs::exists(result(i)) ? 1 : 0;
    return n;
}

FoldSpec foldSpecOf(const Dataset& dataset, const FoldSettings& settings) {
    FoldSpec spec;
    // Absolute: the tasks may run in another folder, on another machine of the cluster.
    spec.dataset = {fs::absolute(dataset.source), dataset.options};
    if (!spec.dataset.options.timeFile.empty())
        spec.dataset.options.timeFile = fs::absolute(spec.dataset.options.timeFile);
    for (const Demonstration& demo : dataset.demos) spec.demoIds.push_back(demo.id);
    spec.channels = dataset.channels;
    spec.settings = settings;
    spec.settings.jobs = 0;
    return spec;
}

void writeFoldSpec(const FoldSpec& spec, const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir / "runs", ec);
    if (ec) throw std::runtime_error("cannot create " + (dir / "runs").string() + ": " + ec.message());
    writeFileAtomically(FoldFolder{dir}.spec(), specJson(spec, dir).dump(1) + "\n");
}

FoldSpec loadFoldSpec(const fs::path& dir) {
    const fs::path file = FoldFolder{dir}.spec();
    const json doc = parseJson(readWholeFile(file), file);
    const JsonFields f(doc, "", file);
    if (const std::string format = f.text("format"); format != kFormat)
        f.fail("format", "is '" + format + "', expected '" + kFormat + "'");
    const long long version = f.integer("version", 0, std::numeric_limits<int>::max());
    if (version < 1 || version > kFoldVersion)
        f.fail("version", "version " + std::to_string(version) +
                              " is not supported (this build reads 1 to " +
                              std::to_string(kFoldVersion) + ")");
    FoldSpec spec;
    spec.dataset = datasetBlockFromJson(doc, file);
    spec.demoIds = f.texts("demoIds");
    spec.channels = f.texts("channels");
    spec.settings = foldSettingsFromJson(f.child("settings"));
    if (const std::string e = validateFoldSettings(spec.settings, int(spec.demoIds.size()));
        !e.empty())
        f.fail("settings", e);
    return spec;
}

std::optional<JsonDifference> foldSpecDifference(const FoldSpec& old, const FoldSpec& now) {
    // Both as the same folder would store them, so relative paths compare equal.
    return jsonDifference(specJson(old, "/"), specJson(now, "/"), "", {"software"});
}

void checkFoldData(const FoldSpec& spec, const Dataset& dataset, const fs::path& dir) {
    const FoldSpec found = foldSpecOf(dataset, spec.settings);
    auto fail = [&](const std::string& field, const std::string& what) {
        failAt(FoldFolder{dir}.spec(), 0, 0,
               "the data at " + spec.dataset.source.string() + " is not the fold's: " + what,
               field);
    };
    if (found.demoIds != spec.demoIds) {
        size_t d = 0;
        while (d < found.demoIds.size() && d < spec.demoIds.size() &&
               found.demoIds[d] == spec.demoIds[d])
            ++d;
        fail("demoIds", std::to_string(found.demoIds.size()) + " demonstrations where the fold has " +
                            std::to_string(spec.demoIds.size()) +
                            (d < spec.demoIds.size() ? ", the first different at position " +
                                                           std::to_string(d) + " ('" +
                                                           spec.demoIds[d] + "')"
                                                     : ""));
    }
    if (found.channels != spec.channels)
        fail("channels", "its channels differ from the fold's");
}

std::optional<RunResult> loadRunResult(const FoldSpec& spec, const fs::path& dir, int index,
                                       std::string* problem) {
    const fs::path file = FoldFolder{dir}.result(index);
    std::error_code ec;
    if (!fs::exists(file, ec)) return std::nullopt;
    try {
        const json doc = parseJson(readWholeFile(file), file);
        RunResult r = runFromJson(JsonFields(doc, "", file), spec.demoIds);
        const std::vector<RunKey> keys = foldRuns(spec.settings);
        if (index < 0 || size_t(index) >= keys.size() ||
            !(keys[size_t(index)] == RunKey{r.size, r.seed}))
            failAt(file, 0, 0,
                   "holds run K=" + std::to_string(r.size) + " seed=" + std::to_string(r.seed) +
                       ", not run " + std::to_string(index) + " of the fold");
        if (!r.failed() && !fs::exists(DiscoveryFiles{dir}.run(r.size, r.seed), ec))
            failAt(file, 0, 0, "its model file is missing");
        return r;
    } catch (const InputError& e) {
        if (problem) *problem = e.what();
        return std::nullopt;
    }
}

FoldTaskOutcome runFoldTask(const Dataset& dataset, const FoldSpec& spec, const fs::path& dir,
                            int index, const TrainProgressFn& progress, std::stop_token stop) {
    if (loadRunResult(spec, dir, index)) return FoldTaskOutcome::AlreadyDone;
    std::optional<TrainedRun> run = trainFoldRun(dataset, spec.settings, index, progress, stop);
    if (!run) return FoldTaskOutcome::Stopped;
    const RunResult& r = run->result;
    // The model first: a result file that is there always has its model.
    if (run->model) saveModel(*run->model, DiscoveryFiles{dir}.run(r.size, r.seed));
    writeFileAtomically(FoldFolder{dir}.result(index), runToJson(r, spec.demoIds).dump(1) + "\n");
    return FoldTaskOutcome::Trained;
}

}  // namespace sb
