// A small option parser for skillbench-cli subcommands, and the wrapper that turns their errors
// into exit codes.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sb::cli {

// One option of a subcommand, written --name VALUE or --name=VALUE (or --name for a flag).
struct OptionSpec {
    std::string name;       // without the leading "--"
    std::string valueName;  // shown in the usage, e.g. "PATH"; empty = a flag without value
    std::string help;
    bool repeatable = false;  // values accumulate instead of "given twice" being an error
};

// What a subcommand accepts. --help (and -h) is always accepted and need not be listed.
struct CommandSpec {
    std::string name;         // the subcommand, e.g. "import"
    std::string synopsis;     // after "skillbench-cli NAME", e.g. "--data PATH --out FILE"
    std::string description;  // optional paragraph printed under the usage line
    std::vector<OptionSpec> options;
    std::string positionalName;  // e.g. "FILE"; shown in the usage when positionals allowed
    int minPositionals = 0;
    int maxPositionals = 0;  // -1 = no limit
};

// The command line is wrong; the message says how (exit code 2).
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class ParsedArgs {
public:
    bool helpRequested() const { return help_; }
    bool has(const std::string& name) const { return values_.count(name) > 0; }
    // The value of a single-valued option (the last one given), if any.
    std::optional<std::string> value(const std::string& name) const;
    std::string valueOr(const std::string& name, const std::string& fallback) const;
    // Throws UsageError "missing required option --name".
    std::string required(const std::string& name) const;
    // Every value of a repeatable option, in order; empty when not given.
    std::vector<std::string> values(const std::string& name) const;
    // Every value split at commas, empty items dropped: "--channels a,b --channels c" -> a,b,c.
    std::vector<std::string> list(const std::string& name) const;
    // list() as positive integers ("3,5,10"); throws UsageError naming the option and the bad
    // item, or when the option is given with no item. Empty when not given.
    std::vector<int> positiveList(const std::string& name) const;
    // Throws UsageError when the value is not an integer within [min, max].
    int intValue(const std::string& name, int fallback, int min, int max) const;
    // Throws UsageError when the value is not a number greater than 0.
    double positiveValue(const std::string& name, double fallback) const;
    // A random seed: a non-negative integer (throws UsageError otherwise).
    std::uint64_t seedValue(const std::string& name, std::uint64_t fallback) const;
    // Gaussian noise in metres, from 0 to 0.1 (throws UsageError otherwise).
    double noiseValue(const std::string& name) const;
    const std::vector<std::string>& positionals() const { return positionals_; }

private:
    friend ParsedArgs parseArgs(const CommandSpec&, const std::vector<std::string>&);
    bool help_ = false;
    std::map<std::string, std::vector<std::string>> values_;  // a flag holds one empty value
    std::vector<std::string> positionals_;
};

// Throws UsageError naming the offending argument. "--" ends the options.
ParsedArgs parseArgs(const CommandSpec& spec, const std::vector<std::string>& args);

// The --help text of a subcommand.
std::string usageText(const CommandSpec& spec);

// Parses args and calls body. --help prints the usage to stdout (0); a UsageError goes to
// stderr with a hint (2); any other exception goes to stderr as "skillbench-cli NAME: what" (1).
int runCommand(const CommandSpec& spec, const std::vector<std::string>& args,
               const std::function<int(const ParsedArgs&)>& body);

}  // namespace sb::cli
