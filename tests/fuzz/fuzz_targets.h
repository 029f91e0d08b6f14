// The fuzz targets: one function per reader of outside data, shared by the libFuzzer programs
// (scripts/fuzz) and by the unit test that replays the seed and regression corpora.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace sb::fuzz {

struct Target {
    std::string name;   // fuzz_<name> is its program; tests/data/fuzz/<name>/ its corpus
    std::string seeds;  // a folder of valid inputs to start from, relative to tests/data
    void (*read)(std::string_view input);
};

const std::vector<Target>& targets();
const Target* findTarget(std::string_view name);

// Feeds one input to a target. A reader may reject it with sb::Error (a clear message naming
// the file and field: that is the wanted answer); any other exception, a crash or a sanitizer
// report is a finding. Returns the reader's message, empty when it accepted the input.
std::string feed(const Target& target, std::string_view input);

}  // namespace sb::fuzz
