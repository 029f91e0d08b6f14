// One planning model of the ten kitchen skills for the plan tests: 4 demos per skill (100
// samples at 10 Hz, demonstrator seed 5), code k = skill k of kitchenSkills as the
// self-supervised retraining assigns them, the planning model's settings, 6000 iterations.
// Trained once per test binary build, on first use, and kept next to the binary: ctest runs each
// test in its own process, and under the sanitizers the training costs about 50 s each time. A
// kept model older than the binary (the code was rebuilt) is trained again.
#pragma once

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "core/data/importer.h"
#include "core/model/checkpoint.h"
#include "core/model/trainer.h"
#include "core/sim/demonstrator.h"
#include "tests/support/temp_dir.h"

namespace sb::test {

inline VqCnmp trainKitchenPlanningModel() {
    const KitchenScene scene = loadDefaultScene();
    const std::vector<SkillSpec> skills = kitchenSkills(scene);
    DemoOptions demo;
    demo.samples = 100;
    demo.rate = 10.0;
    const std::vector<GeneratedDemo> demos = generateDemos(scene, skills, 4, 5, demo);
    TempDir dir;
    const std::vector<std::string> ids = writeDemoDataset(dir.path(), scene, demos, 5);
    const Dataset data = importDataset(dir.path()).dataset;
    ModelConfig config;
    config.codes = static_cast<int>(skills.size());
    TrainConfig train;
    train.iterations = 6000;
    for (const Demonstration& d : data.demos) {
        const auto at = std::find(ids.begin(), ids.end(), d.id) - ids.begin();
        train.assignment.push_back(static_cast<int>(at) / 4);
    }
    usePlanningModel(config, train);
    return sb::train(data, config, train, 1).model;
}

inline const VqCnmp& kitchenPlanningModel() {
    static const VqCnmp model = [] {
        namespace fs = std::filesystem;
        std::error_code error;
        const fs::path binary = fs::read_symlink("/proc/self/exe", error);
        const fs::path kept = binary.string() + ".kitchen-model.sbm";
        if (!error && fs::exists(kept, error) &&
            fs::last_write_time(kept, error) >= fs::last_write_time(binary, error) && !error) {
            try {
                return loadModel(kept);
            } catch (const CheckpointError&) {
                // Trained again below.
            }
        }
        VqCnmp trained = trainKitchenPlanningModel();
        try {
            saveModel(trained, kept);  // atomic, so tests running in parallel may race here
        } catch (const std::exception&) {
            // A build folder we cannot write to only costs the next test the training.
        }
        return trained;
    }();
    return model;
}

}  // namespace sb::test
