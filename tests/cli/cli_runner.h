// Runs the real skillbench-cli binary with arguments and captures exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/support/temp_dir.h"

namespace sb::test {

struct CliResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};

// Single quotes keep every argument literal in /bin/sh.
inline std::string shellQuote(const std::string& arg) {
    std::string q = "'";
    for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

inline CliResult runCli(const std::vector<std::string>& args) {
    static std::atomic<int> counter{0};
    // Appends, not "literal" + std::string: gcc 12 gives a false -Wrestrict on the latter.
    std::string name = "sb-cli-run-";
    name += std::to_string(::getpid()) + "-" + std::to_string(counter++);
    const std::string base = (std::filesystem::temp_directory_path() / name).string();
    std::string command = shellQuote(SKILLBENCH_CLI);
    for (const std::string& a : args) {
        command += ' ';
        command += shellQuote(a);
    }
    command += " >";
    command += shellQuote(base + ".out");
    command += " 2>";
    command += shellQuote(base + ".err");
    const int status = std::system(command.c_str());
    CliResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = readFile(base + ".out");
    r.err = readFile(base + ".err");
    std::filesystem::remove(base + ".out");
    std::filesystem::remove(base + ".err");
    return r;
}

inline std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        out.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return out;
}

inline bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

}  // namespace sb::test
