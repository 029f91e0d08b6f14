// skillbench-cli: finds the subcommand and hands it the rest of the command line.
#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/commands.h"

namespace {

void printUsage(std::ostream& out) {
    out << "usage: skillbench-cli COMMAND [options]\n"
           "       skillbench-cli COMMAND --help\n\n"
           "Robot learning from demonstration with VQ-CNMP models, headless.\n\n"
           "commands:\n";
    for (const sb::cli::Command& c : sb::cli::commands()) {
        const std::string name = c.name;
        out << "  " << name << std::string(name.size() < 12 ? 12 - name.size() : 1, ' ')
            << c.summary << '\n';
    }
    out << "\n  --help, help [COMMAND]   show this help, or a command's\n"
           "  --version                print the version\n";
}

}  // namespace

int main(int argc, char** argv) {
    using namespace sb::cli;
    // Past a file size limit a write then fails (EFBIG) and the save says so, keeping the old
    // file; by default the signal would end the program with nothing said.
    std::signal(SIGXFSZ, SIG_IGN);
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        printUsage(std::cerr);
        return kExitUsage;
    }
    const std::string& first = args[0];
    if (first == "--help" || first == "-h" || (first == "help" && args.size() == 1)) {
        printUsage(std::cout);
        return kExitOk;
    }
    if (first == "--version") {
        std::cout << "skillbench-cli " << SKILLBENCH_VERSION << '\n';
        return kExitOk;
    }
    const bool helpFor = first == "help";
    const std::string& name = helpFor ? args[1] : first;
    const Command* command = findCommand(name);
    if (!command) {
        std::cerr << "skillbench-cli: unknown command '" << name << "'\n"
                  << "try 'skillbench-cli --help'\n";
        return kExitUsage;
    }
    try {
        if (helpFor) return command->run({"--help"});
        return command->run(std::vector<std::string>(args.begin() + 1, args.end()));
    } catch (const std::exception& e) {
        // Commands report their own errors; this only guards against a crash on a slip.
        std::cerr << "skillbench-cli " << name << ": " << e.what() << '\n';
        return kExitFailure;
    }
}
