// A report.json (or any JSON) without what differs between two trainings of the same runs: the
// measured wall time ("seconds") and the software that wrote it.
#pragma once

#include <nlohmann/json.hpp>

namespace sb::test {

inline nlohmann::json withoutSeconds(nlohmann::json j) {
    if (j.is_object()) {
        j.erase("seconds");
        j.erase("software");
        for (auto& [key, value] : j.items()) value = withoutSeconds(value);
    } else if (j.is_array()) {
        for (auto& value : j) value = withoutSeconds(value);
    }
    return j;
}

}  // namespace sb::test
