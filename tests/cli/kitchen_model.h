// A briefly trained 2-code model on kitchen demos (two skills, two demos each), shared by the CLI
// tests that replay, render or label skills: training is the slow part, so it runs once per suite.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "tests/cli/cli_runner.h"

namespace sb::test {

class KitchenModelTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = std::make_unique<TempDir>();
        const std::string data = (*dir_ / "kitchen").string();
        const CliResult g =
            runCli({"generate", "--per-skill", "2", "--seed", "1", "--skills",
                    "pick(left cupboard),place(pot)", "--samples", "40", "--out", data});
        ASSERT_EQ(g.exitCode, 0) << g.err;
        const CliResult t = runCli({"train", "--data", data, "--codes", "2", "--iterations", "1500",
                                    "--seed", "1", "--out", model()});
        ASSERT_EQ(t.exitCode, 0) << t.err;
    }
    static void TearDownTestSuite() { dir_.reset(); }
    static std::string model() { return (*dir_ / "k.model").string(); }
    static std::string path(const std::string& name) { return (*dir_ / name).string(); }

    inline static std::unique_ptr<TempDir> dir_;
};

}  // namespace sb::test
