// The table of skillbench-cli subcommands and the exit codes they share.
#pragma once

#include <string>
#include <vector>

namespace sb::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // runtime error: bad input file, disk error, ...
inline constexpr int kExitUsage = 2;    // the command line itself is wrong

// One subcommand. run gets the arguments after the subcommand name and returns the exit code.
struct Command {
    const char* name;
    const char* summary;
    int (*run)(const std::vector<std::string>& args);
};

// Every subcommand, in the order `skillbench-cli --help` lists them.
const std::vector<Command>& commands();

// nullptr when there is no subcommand of that name.
const Command* findCommand(const std::string& name);

}  // namespace sb::cli
