// Reading a VLM's answer: the tagged sections (<analysis>, <skill>, <confidence>, ...), the
// skill text mapped onto a label schema entry with a confidence, and the validator's verdict.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace sb {

// The trimmed text between <tag> and </tag> (tag names in any case), or nothing when the answer
// has no such section. A missing closing tag takes the rest of the answer.
std::optional<std::string> extractTag(const std::string& answer, const std::string& tag);

// "High" 0.9, "Medium" 0.6, "Low" 0.3 (the first such word), else a number in [0, 1] or a
// percentage; nothing when the text holds none of these.
std::optional<double> parseConfidence(const std::string& text);

// A schema entry for a skill description. entry is empty when the text names no entry.
struct SkillMatch {
    std::string entry;  // e.g. "pick(left cupboard)"
    std::string action;
    std::string location;
    double score = 0.0;  // 1 for the entry itself; less for free text, halved when ambiguous
};

// Maps "pick(left cupboard)", "Pick (Left Cupboard)" or free text such as "grasps the cup and
// lifts it out of the left cupboard" onto the schema. Free text needs one action verb (pick,
// place or pour and their synonyms) and every word of one location; when it names several
// actions or places, the first in the text is taken at half the score.
SkillMatch matchSkill(const std::string& text, const std::vector<std::string>& schema);

struct SkillAnswer {
    std::string analysis;  // the <analysis> section, may be empty
    std::string skill;     // the <skill> section, else the whole answer
    SkillMatch match;
    double confidence = 0.0;  // match score x the <confidence> tag when present; 0 unmapped
};

// An answer without a <skill> section is matched as a whole at half the score.
SkillAnswer parseSkillAnswer(const std::string& answer, const std::vector<std::string>& schema);

// The validator's <decision> and <confidence>, as used in evaluation.
struct Verdict {
    bool accepted = false;
    std::string confidence;  // "High", "Medium", "Low", or empty when not given
    std::string explanation;
};

// Nothing when the answer has no <decision> reading Accept or Reject.
std::optional<Verdict> parseVerdict(const std::string& answer);

}  // namespace sb
