// Ground-truth labels file: demo id -> skill name; errors name the file and field.
#include "core/data/ground_truth.h"

#include <gtest/gtest.h>

#include "data_test_util.h"

namespace sb {
namespace {

using test::errorText;
using test::TempDir;

TEST(GroundTruth, ReadsIdToSkill) {
    TempDir dir;
    const auto file = dir.write(
        "labels.json", R"j({"demo_000": "pick(left cupboard)", "demo_001": "pour(pot)"})j");
    const GroundTruth gt = loadGroundTruth(file);
    EXPECT_EQ(gt.source, file);
    ASSERT_EQ(gt.skillOf.size(), 2u);
    EXPECT_EQ(gt.skillOf.at("demo_000"), "pick(left cupboard)");
    EXPECT_EQ(gt.skillOf.at("demo_001"), "pour(pot)");
}

TEST(GroundTruth, ErrorsNameFileAndField) {
    TempDir dir;
    auto errorFor = [&](const std::string& text) {
        const auto file = dir.write("gt.json", text);
        return errorText([&] { loadGroundTruth(file); });
    };
    const std::string f = (dir / "gt.json").string();
    EXPECT_EQ(errorFor(R"({"demo_000": "pick", "demo_001": 3})"),
              f + ": error: expected a skill name string, got number (field 'demo_001')");
    EXPECT_EQ(errorFor(R"({"demo_000": "  "})"),
              f + ": error: empty skill name (field 'demo_000')");
    EXPECT_EQ(errorFor(R"(["pick"])"),
              f + ": error: expected an object mapping demo ids to skill names, got array");
    const std::string syntax = errorFor("{\n  \"demo_000\": \"pick\"\n  \"demo_001\": \"x\"\n}");
    EXPECT_EQ(syntax.rfind(f + ":3:12: error: invalid JSON: ", 0), 0u) << syntax;
    EXPECT_EQ(
        errorText([&] { loadGroundTruth(dir / "none.json"); }),
        (dir / "none.json").string() + ": error: cannot open file: No such file or directory");
}

}  // namespace
}  // namespace sb
