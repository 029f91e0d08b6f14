// Small lookups on Dataset and ImportResult.
#include "core/data/demonstration.h"

#include <algorithm>

namespace sb {

const Demonstration* Dataset::find(const std::string& id) const {
    auto it = std::find_if(demos.begin(), demos.end(),
                           [&](const Demonstration& d) { return d.id == id; });
    return it == demos.end() ? nullptr : &*it;
}

bool ImportResult::hasErrors() const {
    return std::any_of(problems.begin(), problems.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

}  // namespace sb
