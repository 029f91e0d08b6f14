// Tests of skillbench-cli's dispatch: help, version, unknown commands and options, exit codes.
#include <gtest/gtest.h>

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

TEST(CliMain, EveryCommandHasHelp) {
    for (const char* command : {"import", "info"}) {
        const CliResult r = runCli({command, "--help"});
        EXPECT_EQ(r.exitCode, 0) << command;
        EXPECT_TRUE(contains(r.out, std::string("usage: skillbench-cli ") + command)) << r.out;
        EXPECT_TRUE(contains(r.out, "--data PATH")) << r.out;
        EXPECT_TRUE(contains(r.out, "--help")) << r.out;
        EXPECT_EQ(r.err, "");
        EXPECT_EQ(runCli({"help", command}).out, r.out);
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
