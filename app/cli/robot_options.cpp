// The robot options shared by the subcommands that load a URDF.
#include "app/cli/robot_options.h"

namespace sb::cli {

OptionSpec packagePathOption() {
    return {"package-path", "NAME=DIR", "folder of a package for package:// URIs", true};
}

PackagePaths packagePaths(const ParsedArgs& args) {
    PackagePaths packages;
    for (const std::string& p : args.values("package-path")) {
        const std::size_t eq = p.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == p.size())
            throw UsageError("--package-path wants NAME=DIR, got '" + p + "'");
        packages[p.substr(0, eq)] = p.substr(eq + 1);
    }
    return packages;
}

}  // namespace sb::cli
