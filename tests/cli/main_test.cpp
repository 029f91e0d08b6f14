// Tests of skillbench-cli's dispatch: help, version, unknown commands and options, exit codes.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/cli_runner.h"

namespace sb::test {
namespace {

TEST(CliMain, HelpListsCommandsOnStdout) {
    for (const char* flag : {"--help", "-h", "help"}) {
        const CliResult r = runCli({flag});
        EXPECT_EQ(r.exitCode, 0) << flag;
        EXPECT_TRUE(contains(r.out, "usage: skillbench-cli COMMAND")) << r.out;
        EXPECT_TRUE(contains(r.out, "  import ")) << r.out;
        EXPECT_TRUE(contains(r.out, "  info ")) << r.out;
        EXPECT_EQ(r.err, "");
    }
}

TEST(CliMain, NoCommandIsAUsageError) {
    const CliResult r = runCli({});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_TRUE(contains(r.err, "usage: skillbench-cli")) << r.err;
}

TEST(CliMain, VersionGoesToStdout) {
    const CliResult r = runCli({"--version"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.out.rfind("skillbench-cli ", 0), 0u) << r.out;
    EXPECT_TRUE(contains(r.out, ".")) << r.out;
}

TEST(CliMain, UnknownCommandIsNamed) {
    const CliResult r = runCli({"frobnicate", "--data", "x"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "unknown command 'frobnicate'")) << r.err;
    EXPECT_EQ(r.out, "");
}

// The commands as the top-level help lists them: the lines of its "commands:" block.
std::vector<std::string> listedCommands() {
    std::istringstream in(runCli({"--help"}).out);
    std::vector<std::string> names;
    bool inBlock = false;
    for (std::string line; std::getline(in, line);) {
        if (line == "commands:") {
            inBlock = true;
        } else if (inBlock && line.empty()) {
            break;
        } else if (inBlock) {
            std::istringstream words(line);
            names.emplace_back();
            words >> names.back();
        }
    }
    return names;
}

TEST(CliMain, EveryCommandHasHelp) {
    const std::vector<std::string> listed = listedCommands();
    const std::vector<std::string> expected = {
        "import",   "info",  "train",  "encode",      "decode", "generate", "simulate", "author",
        "discover", "robot", "replay", "render-grid", "label",  "plan",     "run",      "eval"};
    ASSERT_EQ(listed, expected);
    std::vector<std::string> all = listed;
    all.insert(all.end(), {"eval tasks", "eval low-level"});
    for (const std::string& command : all) {
        std::vector<std::string> args;
        std::istringstream words(command);
        for (std::string w; words >> w;) args.push_back(w);
        std::vector<std::string> asked = args;
        asked.push_back("--help");
        const CliResult r = runCli(asked);
        EXPECT_EQ(r.exitCode, 0) << command;
        EXPECT_TRUE(contains(r.out, "usage: skillbench-cli " + command)) << command << ":\n"
                                                                         << r.out;
        EXPECT_TRUE(contains(r.out, "--help")) << command << ":\n" << r.out;
        EXPECT_EQ(r.err, "") << command;
        if (args.size() == 1) {
            EXPECT_EQ(runCli({"help", command}).out, r.out) << command;
        }
    }
    for (const char* command : {"import", "info"}) {
        EXPECT_TRUE(contains(runCli({command, "--help"}).out, "--data PATH")) << command;
    }
}

TEST(CliMain, UnknownOptionIsNamed) {
    const CliResult r = runCli({"info", "--data", "x", "--bogus", "1"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "unknown option --bogus")) << r.err;
    EXPECT_TRUE(contains(r.err, "skillbench-cli info --help")) << r.err;
}

TEST(CliMain, OptionValueProblemsAreUsageErrors) {
    EXPECT_TRUE(contains(runCli({"info", "--data"}).err, "--data needs a value"));
    EXPECT_EQ(runCli({"info", "--data", "a", "--data", "b"}).exitCode, 2);
    EXPECT_EQ(runCli({"info", "--data", "a", "stray"}).exitCode, 2);
    const CliResult r = runCli({"info", "--data=a", "--resample=many"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "--resample")) << r.err;
}

}  // namespace
}  // namespace sb::test
