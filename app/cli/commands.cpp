// The subcommand table: to add one, write cmd_<name>.cpp with its run function, declare it
// here, and add one line to the table.
#include "app/cli/commands.h"

namespace sb::cli {

int runImport(const std::vector<std::string>& args);
int runInfo(const std::vector<std::string>& args);

const std::vector<Command>& commands() {
    static const std::vector<Command> table = {
        {"import", "read demonstrations and save them as a project", runImport},
        {"info", "print one line per demonstration of a dataset or project", runInfo},
    };
    return table;
}

const Command* findCommand(const std::string& name) {
    for (const Command& c : commands()) {
        if (name == c.name) return &c;
    }
    return nullptr;
}

}  // namespace sb::cli
