// Tests of the label schema: the scene's skills as labels, and human labels of them.
#include "core/project/label_schema.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace sb {
namespace {

TEST(LabelSchema, ComesFromTheScene) {
    const std::vector<std::string>& schema = defaultLabelSchema();
    // The paper's ten kitchen skills, each accepted by the scene's own parser.
    ASSERT_EQ(schema.size(), size_t(10));
    EXPECT_EQ(schema.front(), "pick(left cupboard)");
    EXPECT_EQ(schema.back(), "pour(pot)");
    EXPECT_TRUE(std::find(schema.begin(), schema.end(), "pick(pot)") == schema.end());
}

TEST(LabelSchema, HumanLabelOfASchemaEntryHasActionAndLocation) {
    const std::vector<std::string>& schema = defaultLabelSchema();
    const SkillLabel label = makeHumanLabel("place(right of stove)", schema);
    EXPECT_EQ(label.action, "place");
    EXPECT_EQ(label.location, "right of stove");
    EXPECT_TRUE(makeHumanLabel("wipe(table)", schema).action.empty());  // free text
}

}  // namespace
}  // namespace sb
