// A model save killed with SIGKILL at 300 random moments: after every kill the model file loads,
// bit for bit the version saved last or the one being saved, and the next save leaves no temp
// file behind.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "core/model/checkpoint.h"
#include "core/model/trainer.h"
#include "shapes.h"
#include "tests/support/child_process.h"
#include "tests/support/temp_dir.h"

namespace sb {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kKills = 300;

TEST(CheckpointKill, ASaveKilledAnywhereLeavesTheOldOrTheNewModel) {
    ModelConfig config = test::smallModel(4);
    config.latent = 64;  // about 100 kB of parameters: a kill often lands inside the write
    config.encoderHidden = config.decoderHidden = {96, 96};
    TrainConfig train;
    train.iterations = 20;
    train.warmup = 5;
    const VqCnmp trained = sb::train(test::threeShapes(2, 20), config, train, 3).model;
    // Version v is the trained model with v as its seed.
    auto versionOf = [&](long v) {
        TrainingRecord record = trained.record();
        record.seed = std::uint64_t(v);
        return VqCnmp(trained.config(), trained.channels(), trained.standardization(),
                      trained.sigmaFloor(), trained.parameters(), record);
    };
    test::TempDir dir;
    const fs::path file = dir / "kill.model";
    const auto start = Clock::now();
    saveModel(versionOf(0), file);
    const auto oneSave =
        std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - start);
    long next = 1;
    int midSave = 0;
    for (const auto delay : test::killDelays(kKills, oneSave, 21)) {
        const test::Killed k =
            test::killWriterAfter(next, delay, [&](long v) { saveModel(versionOf(v), file); });
        const VqCnmp loaded = loadModel(file);
        const long v = long(loaded.record().seed);
        ASSERT_TRUE(v == k.lastSaved || v == k.lastSaved + 1)
            << "version " << v << " after the child finished " << k.lastSaved;
        ASSERT_EQ(serializeModel(loaded), serializeModel(versionOf(v)));
        midSave += test::tempFilesIn(dir.path()).empty() ? 0 : 1;
        next = k.lastSaved + 2;
        saveModel(versionOf(next), file);
        EXPECT_EQ(test::tempFilesIn(dir.path()), std::vector<fs::path>{}) << "after kill " << next;
        ++next;
    }
    EXPECT_GT(midSave, kKills / 10);  // kills that left a temp file landed inside a save
    std::printf("%d kills, %d inside a save, every one left a whole model\n", kKills, midSave);
}

}  // namespace
}  // namespace sb
