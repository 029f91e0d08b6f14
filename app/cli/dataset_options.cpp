// Reading the dataset options from the command line and reporting import problems.
#include "app/cli/dataset_options.h"

#include <algorithm>
#include <iostream>
#include <stdexcept>

#include "core/data/importer.h"

namespace sb::cli {

std::vector<OptionSpec> importOptionSpecs() {
    return {
        {"channels", "A,B,...", "channels to keep, in this order (default: every numeric one)",
         true},
        {"demo-column", "COLUMN", "split one CSV file into demonstrations by this column"},
        {"time-column", "COLUMN", "the time column (default: detected from the header)"},
        {"time-file", "FILE", "npy only: time vector, shape (T,) or (N, T)"},
        {"resample", "N", "resample every demonstration to N samples"},
    };
}

bool hasImportOptions(const ParsedArgs& args) {
    for (const OptionSpec& o : importOptionSpecs()) {
        if (args.has(o.name)) return true;
    }
    return false;
}

ImportOptions importOptionsFrom(const ParsedArgs& args) {
    ImportOptions options;
    options.channels = args.list("channels");
    options.demoColumn = args.valueOr("demo-column", "");
    options.timeColumn = args.valueOr("time-column", "");
    if (auto f = args.value("time-file")) options.timeFile = std::filesystem::absolute(*f);
    options.resample = args.intValue("resample", 0, 2, 1000000);
    return options;
}

int printProblems(const std::vector<Diagnostic>& problems, std::ostream& out) {
    int errors = 0;
    std::vector<std::filesystem::path> skipped;
    for (const Diagnostic& d : problems) {
        out << d.text() << '\n';
        if (d.severity != Severity::Error) continue;
        ++errors;
        if (std::find(skipped.begin(), skipped.end(), d.file) == skipped.end()) {
            skipped.push_back(d.file);
        }
    }
    if (!skipped.empty()) {
        out << "skipped " << skipped.size() << (skipped.size() == 1 ? " file:" : " files:");
        for (const auto& f : skipped) out << ' ' << f.string();
        out << '\n';
    }
    return errors;
}

ImportResult importAndReport(const std::filesystem::path& path, const ImportOptions& options) {
    ImportResult result = importDataset(path, options);
    printProblems(result.problems, std::cerr);
    if (result.dataset.demos.empty()) {
        throw std::runtime_error("no demonstration could be loaded from " + path.string());
    }
    return result;
}

}  // namespace sb::cli
