// A fixture for CLI tests that need labeled skills: three kitchen skills trained into a model
// once per suite, and a labels file naming each code as a person would.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_runner.h"

namespace sb::test {

// Three kitchen skills (4 demos each) trained into a 3-code model once per suite, and a labels
// file that names each code after the skill of its demos, as a person would label them.
class LabeledKitchenTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = std::make_unique<TempDir>();
        const std::string data = path("kitchen");
        const CliResult g =
            runCli({"generate", "--per-skill", "4", "--seed", "1", "--skills",
                    "pick(left cupboard),pick(left of stove),place(pot)", "--out", data});
        ASSERT_EQ(g.exitCode, 0) << g.err;
        const CliResult t = runCli({"train", "--data", data, "--codes", "3", "--iterations", "6000",
                                    "--seed", "1", "--out", model()});
        ASSERT_EQ(t.exitCode, 0) << t.err;
        const CliResult e = runCli({"encode", "--model", model(), "--data", data});
        ASSERT_EQ(e.exitCode, 0) << e.err;
        const nlohmann::json truth = nlohmann::json::parse(readFile(data + "/labels.json"));
        std::map<int, std::string> skillOfCode;
        for (const std::string& line : lines(e.out)) {
            const std::size_t space = line.find(' ');
            skillOfCode[std::stoi(line.substr(space + 1))] = truth[line.substr(0, space)];
        }
        ASSERT_EQ(skillOfCode.size(), 3u) << e.out;
        nlohmann::json labels = nlohmann::json::array();
        for (const auto& [code, skill] : skillOfCode)
            labels.push_back({{"skill", code}, {"label", skill}});
        writeFile(labelsFile(), labels.dump());
    }
    static void TearDownTestSuite() { dir_.reset(); }
    static std::string path(const std::string& name) { return (*dir_ / name).string(); }
    static std::string model() { return path("k.model"); }
    static std::string labelsFile() { return path("labels.json"); }

    inline static std::unique_ptr<TempDir> dir_;
};

}  // namespace sb::test
