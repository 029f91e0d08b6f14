// A discovery killed with SIGKILL at 300 random moments while it writes its folder run by run
// (run models, then report.json): after every kill the report loads, lists no fewer runs than
// before, and every run it lists has a model that loads; the next save leaves no temp file.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "core/discovery/discovery.h"
#include "core/model/checkpoint.h"
#include "tests/core/discovery/tiny_fold.h"
#include "tests/support/child_process.h"
#include "tests/support/temp_dir.h"

namespace sb {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kKills = 300;

TEST(DiscoveryKill, AFoldKilledAnywhereKeepsEveryRunItListed) {
    test::TempDir dir;
    const Dataset data = test::tinyData();
    FoldSettings settings = test::tinyFold({3}, 5000, 40);  // more runs than the kills finish
    settings.train.warmup = 10;
    settings.train.progressInterval = 20;
    const DiscoveryFiles files{dir.path()};
    // The parent's own next save: a resumed discovery stopped after one more finished run.
    auto oneMoreRun = [&] {
        std::stop_source stop;
        DiscoveryCallbacks callbacks;
        callbacks.fold.finished = [&](int, const RunResult&, const VqCnmp*) {
            stop.request_stop();
        };
        runDiscovery(data, settings, dir.path(), true, nullptr, callbacks, stop.get_token());
    };
    const auto start = Clock::now();
    oneMoreRun();
    const auto oneRun = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - start);
    size_t listed = loadReport(files.report()).runs.size();
    int midSave = 0;
    for (const auto delay : test::killDelays(kKills, oneRun, 22)) {
        test::killWriterAfter(
            0, delay, [&](long) { runDiscovery(data, settings, dir.path(), true, nullptr, {}); });
        const DiscoveryReport report = loadReport(files.report());
        ASSERT_GE(report.runs.size(), listed);
        for (size_t i = listed; i < report.runs.size(); ++i)
            ASSERT_NO_THROW(loadModel(files.run(report.runs[i].size, report.runs[i].seed)))
                << "run " << i;
        midSave += test::tempFilesIn(dir.path()).empty() ? 0 : 1;
        oneMoreRun();
        EXPECT_EQ(test::tempFilesIn(dir.path()), std::vector<fs::path>{});
        const size_t now = loadReport(files.report()).runs.size();
        EXPECT_EQ(now, report.runs.size() + 1);
        listed = now;
    }
    EXPECT_GT(midSave, kKills / 10);  // kills that left a temp file landed inside a save
    std::printf("%d kills, %d inside a save; %zu runs listed, each with its model\n", kKills,
                midSave, listed);
}

}  // namespace
}  // namespace sb
