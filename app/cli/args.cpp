// Option parsing and the error-to-exit-code wrapper shared by every subcommand.
#include "app/cli/args.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <iostream>
#include <sstream>

#include "app/cli/commands.h"
#include "core/util/diagnostic.h"

namespace sb::cli {
namespace {

const OptionSpec* findOption(const CommandSpec& spec, const std::string& name) {
    for (const OptionSpec& o : spec.options) {
        if (o.name == name) return &o;
    }
    return nullptr;
}

// Handles one "--name" or "--name=value" at args[i]; may consume args[i + 1] as the value.
void parseOption(const CommandSpec& spec, const std::vector<std::string>& args, size_t& i,
                 std::map<std::string, std::vector<std::string>>& values) {
    const std::string& arg = args[i];
    const size_t eq = arg.find('=');
    const std::string name = arg.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
    const OptionSpec* opt = findOption(spec, name);
    if (!opt) throw UsageError("unknown option --" + name);
    std::string value;
    if (opt->valueName.empty()) {
        if (eq != std::string::npos) throw UsageError("option --" + name + " takes no value");
    } else if (eq != std::string::npos) {
        value = arg.substr(eq + 1);
    } else if (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) {
        value = args[++i];
    } else {
        throw UsageError("option --" + name + " needs a value (" + opt->valueName + ")");
    }
    auto& slot = values[name];
    if (!slot.empty() && !opt->repeatable) throw UsageError("option --" + name + " given twice");
    slot.push_back(std::move(value));
}

}  // namespace

std::optional<std::string> ParsedArgs::value(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end() || it->second.empty()) return std::nullopt;
    return it->second.back();
}

std::string ParsedArgs::valueOr(const std::string& name, const std::string& fallback) const {
    return value(name).value_or(fallback);
}

std::string ParsedArgs::required(const std::string& name) const {
    auto v = value(name);
    if (!v) throw UsageError("missing required option --" + name);
    return *v;
}

std::vector<std::string> ParsedArgs::values(const std::string& name) const {
    auto it = values_.find(name);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::vector<std::string> ParsedArgs::list(const std::string& name) const {
    std::vector<std::string> items;
    for (const std::string& v : values(name)) {
        std::stringstream in(v);
        std::string item;
        while (std::getline(in, item, ',')) {
            if (!item.empty()) items.push_back(item);
        }
    }
    return items;
}

std::vector<int> ParsedArgs::positiveList(const std::string& name) const {
    std::vector<int> out;
    for (const std::string& item : list(name)) {
        int n = 0;
        const char* end = item.data() + item.size();
        const auto [ptr, ec] = std::from_chars(item.data(), end, n);
        if (ec != std::errc() || ptr != end || n < 1)
            throw UsageError("option --" + name + ": '" + item + "' is not a positive integer");
        out.push_back(n);
    }
    if (has(name) && out.empty()) throw UsageError("option --" + name + " is empty");
    return out;
}

int ParsedArgs::intValue(const std::string& name, int fallback, int min, int max) const {
    auto v = value(name);
    if (!v) return fallback;
    int n = 0;
    const char* end = v->data() + v->size();
    auto [ptr, ec] = std::from_chars(v->data(), end, n);
    if (ec != std::errc() || ptr != end || n < min || n > max) {
        throw UsageError("option --" + name + " wants an integer from " + std::to_string(min) +
                         " to " + std::to_string(max) + ", got '" + *v + "'");
    }
    return n;
}

double ParsedArgs::positiveValue(const std::string& name, double fallback) const {
    auto v = value(name);
    if (!v) return fallback;
    std::size_t used = 0;
    double d = 0;
    try {
        d = std::stod(*v, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != v->size() || !(d > 0))
        throw UsageError("option --" + name + " wants a number greater than 0, got '" + *v + "'");
    return d;
}

std::uint64_t ParsedArgs::seedValue(const std::string& name, std::uint64_t fallback) const {
    auto v = value(name);
    if (!v) return fallback;
    std::uint64_t seed = 0;
    const char* end = v->data() + v->size();
    auto [ptr, ec] = std::from_chars(v->data(), end, seed);
    if (v->empty() || ec != std::errc() || ptr != end) {
        throw UsageError("--" + name + " expects a non-negative integer, got '" + *v + "'");
    }
    return seed;
}

double ParsedArgs::noiseValue(const std::string& name) const {
    const std::string text = valueOr(name, "0");
    std::size_t used = 0;
    double sigma = -1.0;
    try {
        sigma = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || !(sigma >= 0.0) || sigma > 0.1) {
        throw UsageError("--" + name + " expects metres in [0, 0.1], got '" + text + "'");
    }
    return sigma;
}

ParsedArgs parseArgs(const CommandSpec& spec, const std::vector<std::string>& args) {
    ParsedArgs parsed;
    bool optionsEnded = false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (!optionsEnded && (arg == "--help" || arg == "-h")) {
            parsed.help_ = true;
        } else if (!optionsEnded && arg == "--") {
            optionsEnded = true;
        } else if (!optionsEnded && arg.rfind("--", 0) == 0) {
            parseOption(spec, args, i, parsed.values_);
        } else if (!optionsEnded && arg.size() > 1 && arg[0] == '-') {
            throw UsageError("unknown option " + arg);
        } else {
            parsed.positionals_.push_back(arg);
        }
    }
    if (parsed.help_) return parsed;  // "cmd --help" with other mistakes still shows help
    const int count = static_cast<int>(parsed.positionals_.size());
    if (spec.maxPositionals >= 0 && count > spec.maxPositionals) {
        throw UsageError("unexpected argument '" + parsed.positionals_[spec.maxPositionals] + "'");
    }
    if (count < spec.minPositionals) {
        throw UsageError("missing argument " + spec.positionalName);
    }
    return parsed;
}

std::string usageText(const CommandSpec& spec) {
    std::ostringstream out;
    out << "usage: skillbench-cli " << spec.name;
    if (!spec.synopsis.empty()) out << ' ' << spec.synopsis;
    out << '\n';
    if (const Command* c = findCommand(spec.name); c && *c->summary) {
        std::string summary = c->summary;
        summary[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(summary[0])));
        out << '\n' << summary << ".\n";
    }
    if (!spec.description.empty()) out << '\n' << spec.description << '\n';
    out << "\noptions:\n";
    size_t width = 6;  // "--help"
    for (const OptionSpec& o : spec.options) {
        width =
            std::max(width, o.name.size() + 2 + (o.valueName.empty() ? 0 : o.valueName.size() + 1));
    }
    auto line = [&](const std::string& left, const std::string& help) {
        out << "  " << left << std::string(width - left.size() + 2, ' ') << help << '\n';
    };
    for (const OptionSpec& o : spec.options) {
        std::string left = "--" + o.name + (o.valueName.empty() ? "" : " " + o.valueName);
        line(left, o.help + (o.repeatable ? " (repeatable)" : ""));
    }
    line("--help", "show this help and exit");
    return out.str();
}

int runCommand(const CommandSpec& spec, const std::vector<std::string>& args,
               const std::function<int(const ParsedArgs&)>& body) {
    try {
        const ParsedArgs parsed = parseArgs(spec, args);
        if (parsed.helpRequested()) {
            std::cout << usageText(spec);
            return kExitOk;
        }
        return body(parsed);
    } catch (const UsageError& e) {
        std::cerr << "skillbench-cli " << spec.name << ": " << e.what() << '\n'
                  << "try 'skillbench-cli " << spec.name << " --help'\n";
        return kExitUsage;
    } catch (const InputError& e) {
        // The diagnostic already starts with the file and place at fault.
        std::cerr << e.diagnostic().text() << '\n';
        return kExitFailure;
    } catch (const std::exception& e) {
        std::cerr << "skillbench-cli " << spec.name << ": " << e.what() << '\n';
        return kExitFailure;
    }
}

}  // namespace sb::cli
