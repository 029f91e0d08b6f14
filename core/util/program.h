// Running another program (Slurm's sbatch, squeue, scancel) and reading what it printed.
#pragma once

#include <string>
#include <vector>

namespace sb {

struct ProgramRun {
    int exitCode = -1;  // -1 when a signal ended it
    int signal = 0;
    std::string out;  // its standard output
    std::string err;  // its standard error
    bool ok() const { return exitCode == 0; }
    // The error output, else the standard output, trimmed: what to quote to a user.
    std::string message() const;
};

// Runs argv[0] (looked up on PATH) with the rest as its arguments, no shell, and waits for it.
// Throws sb::Error naming the program when it cannot be started ("'sbatch' is not on PATH").
ProgramRun runProgram(const std::vector<std::string>& argv);

// `word` as one word of a POSIX shell command line: as it is when that is safe, else quoted.
std::string shellWord(const std::string& word);

}  // namespace sb
