// A project save killed with SIGKILL at 300 random moments: after every kill the project loads,
// as exactly the version saved last or the one that was being saved (its backup loads too), and
// the next save leaves no temp file behind.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "core/project/project.h"
#include "tests/support/child_process.h"
#include "tests/support/temp_dir.h"

namespace sb {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kKills = 300;
constexpr int kLabels = 300;  // tens of kilobytes, so a kill often lands inside the write

Project versionOf(long v, const fs::path& dir) {
    Project p;
    p.datasetSource = dir / "data";
    for (int i = 0; i < kLabels; ++i) {
        SkillLabel label;
        label.skillId = i;
        label.text = "version " + std::to_string(v);
        p.labels.push_back(labelToJson(label));
    }
    return p;
}

// The version a project holds; fails the test if its labels disagree (a torn file).
long versionIn(const Project& p) {
    EXPECT_EQ(p.labels.size(), size_t(kLabels));
    const std::string text = p.labels.at(0).at("label");
    for (const nlohmann::json& label : p.labels) EXPECT_EQ(label.at("label"), text);
    return std::stol(text.substr(std::string("version ").size()));
}

TEST(ProjectKill, ASaveKilledAnywhereLeavesTheOldOrTheNewProject) {
    test::TempDir dir;
    const fs::path file = dir / "kill.sbproj";
    const auto start = Clock::now();
    saveProject(versionOf(0, dir.path()), file);
    const auto oneSave =
        std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - start);
    long next = 1;
    int old = 0, fresh = 0, midSave = 0;
    for (const auto delay : test::killDelays(kKills, oneSave, 20)) {
        const test::Killed k = test::killWriterAfter(
            next, delay, [&](long v) { saveProject(versionOf(v, dir.path()), file); });
        const long v = versionIn(loadProject(file));
        ASSERT_TRUE(v == k.lastSaved || v == k.lastSaved + 1)
            << "version " << v << " after the child finished " << k.lastSaved;
        (v == k.lastSaved ? old : fresh) += 1;
        midSave += test::tempFilesIn(dir.path()).empty() ? 0 : 1;
        if (fs::exists(file.string() + ".bak")) {
            EXPECT_LE(versionIn(loadProject(file.string() + ".bak")), v);
        }
        next = k.lastSaved + 2;
        saveProject(versionOf(next, dir.path()), file);
        EXPECT_EQ(test::tempFilesIn(dir.path()), std::vector<fs::path>{}) << "after kill " << next;
        ++next;
    }
    // Kills that left a temp file behind landed inside a save.
    EXPECT_GT(midSave, kKills / 10);
    std::printf("%d kills, %d inside a save: %d left the old version, %d the new one\n", kKills,
                midSave, old, fresh);
}

}  // namespace
}  // namespace sb
