// Replays every fuzz target's seed corpus (valid files, which its reader must accept) and its
// regression corpus (inputs that once crashed or hung a reader, or let a foreign exception out)
// in the ordinary test run, so a fixed finding stays fixed without a fuzzing build.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "tests/fuzz/fuzz_targets.h"

namespace sb::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kData = SKILLBENCH_TEST_DATA;

std::vector<fs::path> filesIn(const fs::path& dir) {
    std::vector<fs::path> files;
    if (fs::is_directory(dir))
        for (const fs::directory_entry& e : fs::directory_iterator(dir))
            if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

std::string contents(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

class FuzzCorpus : public testing::TestWithParam<Target> {};

TEST_P(FuzzCorpus, EverySeedIsAcceptedByItsReader) {
    const std::vector<fs::path> seeds = filesIn(kData / GetParam().seeds);
    ASSERT_FALSE(seeds.empty()) << "no seeds in " << (kData / GetParam().seeds);
    for (const fs::path& seed : seeds) EXPECT_EQ(feed(GetParam(), contents(seed)), "") << seed;
}

TEST_P(FuzzCorpus, EveryRegressionInputGetsAnAnswerAndNoCrash) {
    for (const fs::path& input : filesIn(kData / "fuzz" / GetParam().name)) {
        try {
            feed(GetParam(), contents(input));
        } catch (const std::exception& e) {
            ADD_FAILURE() << input << ": not an sb::Error: " << e.what();
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Readers, FuzzCorpus, testing::ValuesIn(targets()),
                         [](const testing::TestParamInfo<Target>& info) {
                             return info.param.name;
                         });

}  // namespace
}  // namespace sb::fuzz
