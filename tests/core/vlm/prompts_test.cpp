// Tests of the prompt files: the shipped ones load and keep the paper's output tags, edited
// files with typos are reported with file and line, fields are filled.
#include "core/vlm/prompts.h"

#include <gtest/gtest.h>

#include "core/util/diagnostic.h"
#include "tests/support/temp_dir.h"

namespace sb {
namespace {

using test::TempDir;

TEST(Prompts, ShippedPromptsLoadAndAskForThePapersTags) {
    const VlmPrompts prompts = loadPrompts();
    for (const char* tag : {"<analysis>", "<environment>"}) {
        EXPECT_NE(prompts.environment.system.find(tag), std::string::npos) << tag;
    }
    for (const char* tag : {"<analysis>", "<skill>", "<confidence>"}) {
        EXPECT_NE(prompts.skill.system.find(tag), std::string::npos) << tag;
    }
    for (const char* tag : {"<explanation>", "<decision>", "<confidence>"}) {
        EXPECT_NE(prompts.validator.system.find(tag), std::string::npos) << tag;
    }
    EXPECT_NE(prompts.skill.user.find("{schema}"), std::string::npos);
    EXPECT_NE(prompts.skill.user.find("{environment}"), std::string::npos);
    EXPECT_NE(prompts.validator.user.find("{prediction}"), std::string::npos);
    EXPECT_FALSE(prompts.environment.user.empty());
}

TEST(Prompts, SplitsSystemAndUserText) {
    TempDir dir;
    const auto file = dir.write("p.txt", "Be brief.\n\n### user\nList {schema}.\n");
    const PromptTemplate prompt = loadPromptTemplate(file, {"schema"});
    EXPECT_EQ(prompt.system, "Be brief.");
    EXPECT_EQ(prompt.user, "List {schema}.");
    EXPECT_EQ(prompt.file, file);
}

TEST(Prompts, UnknownFieldNamesFileLineAndTheKnownOnes) {
    TempDir dir;
    const auto file = dir.write("skill.txt", "Look.\n### user\nPlaces: {shema}\n");
    try {
        loadPromptTemplate(file, {"schema", "environment"});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().file, file);
        EXPECT_EQ(e.diagnostic().line, 3);
        const std::string text = e.what();
        EXPECT_NE(text.find("{shema}"), std::string::npos) << text;
        EXPECT_NE(text.find("{schema}, {environment}"), std::string::npos) << text;
    }
}

TEST(Prompts, MissingMarkerOrUserTextIsAnError) {
    TempDir dir;
    EXPECT_THROW(loadPromptTemplate(dir.write("a.txt", "only a system text\n"), {}), InputError);
    EXPECT_THROW(loadPromptTemplate(dir.write("b.txt", "system\n### user\n  \n"), {}), InputError);
    EXPECT_THROW(loadPrompts(dir.path()), InputError);  // no environment.txt there
}

TEST(Prompts, FillReplacesKnownFieldsAndLeavesOtherBraces) {
    EXPECT_EQ(fillPrompt("{a} and {b} but {c}, {\"json\": 1} {}", {{"a", "x"}, {"b", "{a}"}}),
              "x and {a} but {c}, {\"json\": 1} {}");
}

}  // namespace
}  // namespace sb
