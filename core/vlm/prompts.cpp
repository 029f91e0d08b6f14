// Prompt files: split at the "### user" marker, fields checked at load time so that a typo
// in an edited prompt is reported before anything is sent.
#include "core/vlm/prompts.h"

#include <algorithm>
#include <cctype>

#include "core/util/diagnostic.h"
#include "core/util/resources.h"
#include "core/util/text_file.h"

namespace sb {
namespace {

constexpr std::string_view kUserMarker = "### user";

bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Calls fn(name, offset) for each "{name}" in text.
template <typename Fn>
void forEachField(const std::string& text, Fn fn) {
    for (size_t open = text.find('{'); open != std::string::npos; open = text.find('{', open + 1)) {
        size_t end = open + 1;
        while (end < text.size() && isNameChar(text[end])) ++end;
        if (end > open + 1 && end < text.size() && text[end] == '}') {
            fn(text.substr(open + 1, end - open - 1), open);
        }
    }
}

std::string trimmed(const std::string& s) {
    const size_t first = s.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

}  // namespace

PromptTemplate loadPromptTemplate(const std::filesystem::path& file,
                                  const std::vector<std::string>& fields) {
    const std::string text = readWholeFile(file);
    forEachField(text, [&](const std::string& name, size_t offset) {
        if (std::find(fields.begin(), fields.end(), name) == fields.end()) {
            std::string known;
            for (const std::string& p : fields) known += (known.empty() ? "{" : ", {") + p + "}";
            const TextPosition at = positionAt(text, offset);
            failAt(file, at.line, at.column,
                   "unknown field {" + name + "}; this prompt knows " +
                       (known.empty() ? std::string("none") : known));
        }
    });
    size_t marker = std::string::npos;
    for (size_t line = 0; line < text.size();) {
        const size_t end = std::min(text.find('\n', line), text.size());
        if (trimmed(text.substr(line, end - line)) == kUserMarker) {
            marker = line;
            break;
        }
        line = end + 1;
    }
    if (marker == std::string::npos) {
        failAt(file, 0, 0, "no line \"### user\" separating the system text from the user text");
    }
    PromptTemplate prompt;
    prompt.file = file;
    prompt.system = trimmed(text.substr(0, marker));
    const size_t userStart = text.find('\n', marker);
    prompt.user = userStart == std::string::npos ? "" : trimmed(text.substr(userStart + 1));
    if (prompt.user.empty()) {
        const TextPosition at = positionAt(text, marker);
        failAt(file, at.line, 0, "the user text after \"### user\" is empty");
    }
    return prompt;
}

VlmPrompts loadPrompts(const std::filesystem::path& dir) {
    VlmPrompts prompts;
    prompts.environment = loadPromptTemplate(dir / "environment.txt", {});
    prompts.skill = loadPromptTemplate(dir / "skill.txt", {"schema", "environment"});
    prompts.validator = loadPromptTemplate(dir / "validator.txt", {"ground_truth", "prediction"});
    return prompts;
}

VlmPrompts loadPrompts() { return loadPrompts(resourcePath("prompts")); }

std::string fillPrompt(const std::string& text, const std::map<std::string, std::string>& values) {
    std::string out;
    size_t copied = 0;
    forEachField(text, [&](const std::string& name, size_t offset) {
        const auto it = values.find(name);
        if (it == values.end() || offset < copied) return;
        out.append(text, copied, offset - copied);
        out += it->second;
        copied = offset + name.size() + 2;
    });
    return out + text.substr(copied);
}

}  // namespace sb
