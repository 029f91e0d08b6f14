// Tests of answer parsing: tags, confidence words, the mapping of exact and free-text skill
// descriptions onto the kitchen's label schema, unmappable answers and the validator verdict.
#include "core/vlm/answer.h"

#include <gtest/gtest.h>

#include "core/project/label_schema.h"

namespace sb {
namespace {

const std::vector<std::string>& schema() { return defaultLabelSchema(); }

std::string entryFor(const std::string& text) { return matchSkill(text, schema()).entry; }

TEST(Answer, ExtractsTagsInAnyCaseAndTrimmed) {
    const std::string answer = "<Analysis>\n  the arm moves\n</ANALYSIS>\n<skill>pick(pot)";
    EXPECT_EQ(extractTag(answer, "analysis"), "the arm moves");
    EXPECT_EQ(extractTag(answer, "skill"), "pick(pot)");  // unclosed: the rest
    EXPECT_FALSE(extractTag(answer, "confidence"));
}

TEST(Answer, ReadsConfidenceWordsNumbersAndPercentages) {
    EXPECT_EQ(parseConfidence("High"), 0.9);
    EXPECT_EQ(parseConfidence(" medium "), 0.6);
    EXPECT_EQ(parseConfidence("Low: hard to see"), 0.3);
    EXPECT_EQ(parseConfidence("0.75"), 0.75);
    EXPECT_EQ(parseConfidence("80%"), 0.8);
    EXPECT_FALSE(parseConfidence("7"));
    EXPECT_FALSE(parseConfidence("sure"));
}

TEST(Answer, SchemaEntryMapsExactlyWhateverTheCaseAndSpacing) {
    ASSERT_NE(std::find(schema().begin(), schema().end(), "pick(left cupboard)"), schema().end());
    const SkillMatch m = matchSkill("Pick ( Left  Cupboard ).", schema());
    EXPECT_EQ(m.entry, "pick(left cupboard)");
    EXPECT_EQ(m.action, "pick");
    EXPECT_EQ(m.location, "left cupboard");
    EXPECT_EQ(m.score, 1.0);
}

TEST(Answer, FreeTextMapsOntoTheBestEntry) {
    EXPECT_EQ(entryFor("The robot picks up the cup from the left cupboard"), "pick(left cupboard)");
    EXPECT_EQ(entryFor("grasps the bowl and lifts it out of the right cabinet"),
              "pick(right cupboard)");
    EXPECT_EQ(entryFor("puts the tomato down to the left of the stove"), "place(left of stove)");
    EXPECT_EQ(entryFor("Placing an object on the right side of the stove"),
              "place(right of stove)");
    EXPECT_EQ(entryFor("drops the lemon into the pot"), "place(pot)");
    EXPECT_EQ(entryFor("pouring the cup into the pot"), "pour(pot)");
    const SkillMatch m = matchSkill("takes the cup from the right cupboard", schema());
    EXPECT_GT(m.score, 0.5);
    EXPECT_LT(m.score, 1.0);
}

TEST(Answer, AmbiguousTextTakesTheFirstAtLowerScore) {
    const SkillMatch clear = matchSkill("picks the cup from the left cupboard", schema());
    const SkillMatch two = matchSkill(
        "picks the cup from the left cupboard and places it right of the stove", schema());
    EXPECT_EQ(two.entry, "pick(left cupboard)");
    EXPECT_LT(two.score, clear.score);
}

TEST(Answer, TextThatNamesNoEntryIsNotMapped) {
    EXPECT_EQ(entryFor("The robot moves its arm around"), "");
    EXPECT_EQ(entryFor("picks something up"), "");         // no place
    EXPECT_EQ(entryFor("the left cupboard"), "");          // no action
    EXPECT_EQ(entryFor("picks the lid off the pot"), "");  // pick(pot) is not in the schema
    EXPECT_EQ(entryFor("moves toward the cupboard"), "");
}

TEST(Answer, SkillAnswerCombinesMatchAndStatedConfidence) {
    const SkillAnswer a = parseSkillAnswer(
        "<analysis>gripper closes at the cupboard</analysis>\n<skill>pick(left cupboard)</skill>\n"
        "<confidence>Medium</confidence>",
        schema());
    EXPECT_EQ(a.analysis, "gripper closes at the cupboard");
    EXPECT_EQ(a.match.entry, "pick(left cupboard)");
    EXPECT_DOUBLE_EQ(a.confidence, 0.6);

    const SkillAnswer untagged = parseSkillAnswer("It picks from the left cupboard.", schema());
    EXPECT_EQ(untagged.match.entry, "pick(left cupboard)");
    EXPECT_DOUBLE_EQ(untagged.confidence, 0.4);  // free text 0.8, no <skill> section: halved

    const SkillAnswer none = parseSkillAnswer("<skill>waving at the camera</skill>", schema());
    EXPECT_EQ(none.match.entry, "");
    EXPECT_EQ(none.skill, "waving at the camera");
    EXPECT_EQ(none.confidence, 0.0);
}

TEST(Answer, ReadsTheValidatorVerdict) {
    const auto v = parseVerdict(
        "<explanation>Same action and place.</explanation>\n<decision>\nAccept\n</decision>\n"
        "<confidence>high</confidence>");
    ASSERT_TRUE(v);
    EXPECT_TRUE(v->accepted);
    EXPECT_EQ(v->confidence, "High");
    EXPECT_EQ(v->explanation, "Same action and place.");
    const auto r = parseVerdict("<decision>Reject</decision>");
    ASSERT_TRUE(r);
    EXPECT_FALSE(r->accepted);
    EXPECT_EQ(r->confidence, "");
    EXPECT_FALSE(parseVerdict("<decision>Accept or Reject</decision>"));
    EXPECT_FALSE(parseVerdict("I accept."));
}

}  // namespace
}  // namespace sb
