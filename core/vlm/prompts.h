// The prompts sent to the VLM, loaded from editable text files in resources/prompts/: the
// environment analysis, the skill question and the validator used in evaluation.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sb {

// One prompt file: the system text, then a line "### user", then the user text. Fields
// are {name}; each prompt accepts its own set.
struct PromptTemplate {
    std::filesystem::path file;
    std::string system;
    std::string user;
};

struct VlmPrompts {
    PromptTemplate environment;  // no fields
    PromptTemplate skill;        // {schema}, {environment}
    PromptTemplate validator;    // {ground_truth}, {prediction}
};

// Throws InputError naming the file, and the line of a missing "### user" marker or of a
// field the prompt does not know.
PromptTemplate loadPromptTemplate(const std::filesystem::path& file,
                                  const std::vector<std::string>& fields);
// environment.txt, skill.txt and validator.txt from `dir` (by default resources/prompts).
VlmPrompts loadPrompts(const std::filesystem::path& dir);
VlmPrompts loadPrompts();

// Replaces each {name} of `values` in text; other braces are left alone.
std::string fillPrompt(const std::string& text, const std::map<std::string, std::string>& values);

}  // namespace sb
