// A lab's own logs end to end through the CLI: Baxter-style CSVs (padded headers, a millisecond
// counter beside the ROS stamps, a 55..96 gripper, joint columns, a data frame that is not the
// robot's base) are imported with --frame, trained, decoded in their own units, replayed on the
// bundled UR10, rendered and labeled offline, without renaming a column.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <regex>

#include "tests/cli/cli_runner.h"
#include "tests/support/foreign_demos.h"

namespace sb::test {
namespace {

const std::vector<std::string> kSkills = {"pick(left of stove)", "place(right of stove)",
                                          "pour(pot)"};

class ForeignLogCli : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = std::make_unique<TempDir>();
        writeForeignDemos(data(), ForeignStyle::Baxter, 4, 3, kSkills);
        const CliResult t =
            runCli({"train", "--data", data(), "--frame", baxterFrameArgument(), "--codes", "3",
                    "--iterations", "6000", "--seed", "1", "--out", model()});
        ASSERT_EQ(t.exitCode, 0) << t.err;
        // Each code's skill, from the demos it encodes (the model's own map reads the folder).
        const CliResult e = runCli({"encode", "--model", model(), "--data", data()});
        ASSERT_EQ(e.exitCode, 0) << e.err;
        const nlohmann::json truth = nlohmann::json::parse(readFile(data() + "/labels.json"));
        for (const std::string& line : lines(e.out)) {
            const std::size_t space = line.find(' ');
            skillOfCode_[std::stoi(line.substr(space + 1))] = truth[line.substr(0, space)];
        }
    }
    static void TearDownTestSuite() { dir_.reset(); }
    static std::string path(const std::string& name) { return (*dir_ / name).string(); }
    static std::string data() { return path("logs"); }
    static std::string model() { return path("b.model"); }

    inline static std::unique_ptr<TempDir> dir_;
    inline static std::map<int, std::string> skillOfCode_;
};

TEST_F(ForeignLogCli, InfoReportsTheDetectedMapFirst) {
    const CliResult r = runCli({"info", "--data", data(), "--frame", baxterFrameArgument()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string first = lines(r.out).front();
    EXPECT_TRUE(contains(first,
                         "pose map: position ________p_x________,________p_y________,"
                         "________p_z________ (m)"))
        << first;
    EXPECT_TRUE(contains(first, "orientation quat-xyzw ________o_x________")) << first;
    EXPECT_TRUE(contains(first, "gripper gripper_position open=9")) << first;  // ~96
    EXPECT_TRUE(contains(first, "time ROS secs+ROS nsecs (s)")) << first;
    EXPECT_TRUE(contains(first, "dropped Time")) << first;
    EXPECT_TRUE(contains(first, "plain gripper_force,right_s0")) << first;
    // 8..12 s demos, not the millisecond counter's thousands.
    const std::regex duration("duration=([0-9.]+)s");
    std::smatch m;
    const std::string demo = lines(r.out)[1];
    ASSERT_TRUE(std::regex_search(demo, m, duration)) << demo;
    EXPECT_GT(std::stod(m[1]), 7.5);
    EXPECT_LT(std::stod(m[1]), 12.5);
}

TEST_F(ForeignLogCli, EveryCodeIsOneSkill) { ASSERT_EQ(skillOfCode_.size(), 3u); }

TEST_F(ForeignLogCli, DecodeWritesTheLogsOwnColumnsAndFrame) {
    const CliResult r = runCli({"decode", "--model", model(), "--code", "0", "--samples", "5"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string header = lines(r.out).front();
    EXPECT_EQ(header.rfind("t,________p_x________,________p_y________,________p_z________,"
                           "________o_x________",
                           0),
              0u)
        << header;
    EXPECT_TRUE(contains(header, ",gripper_position,gripper_force,right_s0")) << header;
    EXPECT_TRUE(contains(header, ",sigma_x,sigma_y,sigma_z,")) << header;
    // The gripper in its own 55..96 scale; z in the data frame sits 0.93 m above the base's.
    const std::string row = lines(r.out)[1];
    std::vector<double> v;
    for (std::size_t at = 0; at < row.size();) {
        const std::size_t comma = std::min(row.find(',', at), row.size());
        v.push_back(std::stod(row.substr(at, comma - at)));
        at = comma + 1;
    }
    EXPECT_GT(v[8], 45.0) << row;
    EXPECT_LT(v[8], 106.0) << row;
    EXPECT_GT(v[3], 0.93) << row;
}

TEST_F(ForeignLogCli, ReplaysOnTheUr10RendersAndLabelsEachActionRight) {
    for (const auto& [code, skill] : skillOfCode_) {
        SCOPED_TRACE(skill);
        const std::string k = std::to_string(code);
        const CliResult replay = runCli({"replay", "--model", model(), "--skill", k});
        EXPECT_EQ(replay.exitCode, 0) << replay.out.substr(replay.out.size() - 80) << replay.err;
        EXPECT_TRUE(contains(replay.out, "unreachable: 0 of 100 samples"));
        const CliResult grid = runCli({"render-grid", "--model", model(), "--skill", k, "--grid",
                                       "2x2", "--size", "80x60", "--out", path("g" + k + ".png")});
        ASSERT_EQ(grid.exitCode, 0) << grid.err;
        EXPECT_EQ(cv::imread(path("g" + k + ".png")).size(), cv::Size(160, 120));
    }
    const CliResult label = runCli({"label", "--model", model(), "--out", path("labels.json")});
    ASSERT_EQ(label.exitCode, 0) << label.err;
    const auto out = lines(label.out);
    for (const auto& [code, skill] : skillOfCode_) {
        const std::string action = skill.substr(0, skill.find('('));
        ASSERT_LT(std::size_t(code), out.size());
        EXPECT_EQ(out[std::size_t(code)].rfind(std::to_string(code) + " " + action + "(", 0), 0u)
            << out[std::size_t(code)] << " for " << skill;
    }
}

TEST_F(ForeignLogCli, AMapNamingAMissingColumnListsTheColumns) {
    const CliResult r = runCli({"info", "--data", data(), "--gripper", "grip"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "'grip'")) << r.err;
    EXPECT_TRUE(contains(r.err, "gripper_position")) << r.err;
    const CliResult bad = runCli({"info", "--data", data(), "--orientation", "euler:a,b,c"});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_TRUE(contains(bad.err, "quat-xyzw")) << bad.err;
    const CliResult frame = runCli({"info", "--data", data(), "--frame", "0,0,0,0,0,0,2"});
    EXPECT_EQ(frame.exitCode, 2);
    EXPECT_TRUE(contains(frame.err, "unit quaternion")) << frame.err;
}

}  // namespace
}  // namespace sb::test
