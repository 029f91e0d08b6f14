// JSON demonstrations (docs/formats.md): good files and errors naming the field path.
#include <gtest/gtest.h>

#include "core/data/importer.h"
#include "data_test_util.h"

namespace sb {
namespace {

using test::errorText;
using test::TempDir;

const char* kTwoDemos = R"({
  "channels": ["x", "y"],
  "demonstrations": [
    {"id": "d0", "time": [0, 0.5, 1], "values": [[1, 2], [3, 4], [5, 6]]},
    {"time": [10, 11], "values": [[0, 0], [1, -1]]}
  ]
})";

TEST(JsonImport, ManyDemonstrations) {
    TempDir dir;
    const auto file = dir.write("set.json", kTwoDemos);
    const ImportResult r = importDataset(file);
    EXPECT_TRUE(r.problems.empty());
    ASSERT_EQ(r.dataset.demos.size(), 2u);
    EXPECT_EQ(r.dataset.channels, (std::vector<std::string>{"x", "y"}));
    EXPECT_EQ(r.dataset.demos[0].id, "d0");
    EXPECT_EQ(r.dataset.demos[1].id, "set_001");  // no id: "<stem>_<index>"
    EXPECT_DOUBLE_EQ(r.dataset.demos[0].values(1, 1), 4.0);
    EXPECT_DOUBLE_EQ(r.dataset.demos[1].startTime, 10.0);
    EXPECT_DOUBLE_EQ(r.dataset.demos[1].time[1], 1.0);
}

TEST(JsonImport, SingleDemonstrationObjectAndChannelSelection) {
    TempDir dir;
    const auto file =
        dir.write("one.json",
                  R"({"channels": ["a", "b", "c"], "time": [1, 2], "values": [[1,2,3],[4,5,6]]})");
    ImportOptions o;
    o.channels = {"c", "a"};
    const ImportResult r = importDataset(file, o);
    ASSERT_EQ(r.dataset.demos.size(), 1u);
    EXPECT_EQ(r.dataset.demos[0].id, "one");
    EXPECT_EQ(r.dataset.channels, (std::vector<std::string>{"c", "a"}));
    EXPECT_DOUBLE_EQ(r.dataset.demos[0].values(1, 0), 6.0);
    EXPECT_DOUBLE_EQ(r.dataset.demos[0].values(1, 1), 4.0);
}

class JsonErrors : public ::testing::Test {
protected:
    std::string errorFor(const std::string& text, const ImportOptions& options = {}) {
        dir_.write("bad.json", text);
        return errorText([&] { importDataset(file_, options); });
    }
    std::string at(const std::string& rest) const { return file_.string() + rest; }

    TempDir dir_;
    std::filesystem::path file_ = dir_ / "bad.json";
};

TEST_F(JsonErrors, SyntaxErrorGivesLineAndColumn) {
    // nlohmann stops on the 'a' of "nan": the position is that of the last byte it read.
    const std::string text = errorFor("{\n  \"channels\": [\"x\"],\n  \"time\": [0, nan]\n}");
    EXPECT_EQ(text.rfind(at(":3:16: error: invalid JSON: "), 0), 0u) << text;
}

TEST_F(JsonErrors, WrongTypeNamesFieldPath) {
    // demonstrations[3] has 18 samples and values[17][2] is a string.
    std::string three, time, values;
    for (int i = 0; i < 3; ++i) three += R"({"time": [0, 1], "values": [[0,0,0], [1,1,1]]},)";
    for (int i = 0; i < 18; ++i) time += std::to_string(i) + ",";
    time.pop_back();
    for (int i = 0; i < 17; ++i) values += "[0, 0, 0],";
    const std::string bad = R"({"channels": ["x", "y", "z"], "demonstrations": [)" + three +
                            R"({"time": [)" + time + R"(], "values": [)" + values +
                            R"([0, 0, "abc"]]}]})";
    EXPECT_EQ(errorFor(bad), at(": error: expected a number, got string "
                                "(field 'demonstrations[3].values[17][2]')"));
}

TEST_F(JsonErrors, StructuralErrors) {
    EXPECT_EQ(errorFor("[1, 2]"),
              at(": error: expected an object with 'demonstrations', or one demonstration with "
                 "'time' and 'values'; got array"));
    EXPECT_EQ(errorFor(R"({"time": [0, 1], "values": [[0], [1]]})"),
              at(": error: missing field 'channels' (field 'channels')"));
    EXPECT_EQ(errorFor(R"({"channels": ["x"], "demonstrations": [{"values": [[0], [1]]}]})"),
              at(": error: missing field 'time' (field 'demonstrations[0].time')"));
    EXPECT_EQ(errorFor(R"({"channels": ["x", "y"], "time": [0, 1], "values": [[0, 1], [1]]})"),
              at(": error: sample has 1 numbers, channels has 2 (field 'values[1]')"));
    EXPECT_EQ(errorFor(R"({"channels": ["x"], "time": [0, 1, 2], "values": [[0], [1]]})"),
              at(": error: time has 3 entries, values has 2 samples (field 'time')"));
    EXPECT_EQ(errorFor(R"({"channels": ["x", 3], "time": [0, 1], "values": [[0], [1]]})"),
              at(": error: expected a channel name string, got number (field 'channels[1]')"));
    EXPECT_EQ(errorFor(R"({"channels": ["x"], "time": [0, null], "values": [[0], [1]]})"),
              at(": error: expected a number, got null (field 'time[1]')"));
    EXPECT_EQ(errorFor(R"({"channels": ["x"], "id": 7, "time": [0, 1], "values": [[0], [1]]})"),
              at(": error: expected an id string, got number (field 'id')"));
    EXPECT_EQ(errorFor(R"({"channels": ["x"], "demonstrations": []})"),
              at(": error: no demonstrations (field 'demonstrations')"));
}

TEST_F(JsonErrors, TimeProblemsNameBothEntries) {
    EXPECT_EQ(errorFor(R"({"channels": ["x"], "time": [0, 2, 1], "values": [[0], [1], [2]]})"),
              at(": error: time goes backwards: 1 at time[2] after 2 at time[1] in "
                 "demonstration 'bad' (field 'time[2]')"));
    EXPECT_EQ(errorFor(R"({"channels": ["x"], "time": [0], "values": [[0]]})"),
              at(": error: demonstration 'bad' has 1 sample(s); at least 2 are needed "
                 "(field 'time[0]')"));
}

TEST_F(JsonErrors, MissingRequestedChannel) {
    ImportOptions o;
    o.channels = {"z"};
    EXPECT_EQ(errorFor(kTwoDemos, o),
              at(": error: requested channel 'z' not found; available: x, y (field 'channels')"));
}

TEST_F(JsonErrors, HugeNumberIsRejected) {
    const std::string text =
        errorFor(R"({"channels": ["x"], "time": [0, 1], "values": [[0], [1e999]]})");
    EXPECT_EQ(text, at(":1:54: error: invalid JSON: number overflow parsing '1e999'"));
}

}  // namespace
}  // namespace sb
