// Tag extraction and the word-level matching of skill descriptions onto schema entries.
#include "core/vlm/answer.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <set>
#include <string_view>

namespace sb {
namespace {

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string trimmed(const std::string& s) {
    const size_t first = s.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

// Lower-case words; a plural "s" is dropped and a few synonyms fold onto the scene's words, so
// "cabinets" matches "cupboard".
std::vector<std::string> words(const std::string& text) {
    std::vector<std::string> out;
    std::string word;
    auto flush = [&] {
        if (word.empty()) return;
        if (word.size() > 3 && word.back() == 's' && word[word.size() - 2] != 's') word.pop_back();
        if (word == "cabinet") word = "cupboard";
        if (word == "cooker" || word == "hob") word = "stove";
        out.push_back(word);
        word.clear();
    };
    for (char c : text) {
        if (std::isalnum(static_cast<unsigned char>(c))) {
            word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        } else {
            flush();
        }
    }
    flush();
    return out;
}

bool isFiller(const std::string& w) {
    static const std::set<std::string> kFiller = {"of", "the",  "a",    "an", "to",  "on",
                                                  "in", "into", "from", "at", "side"};
    return kFiller.count(w) > 0;
}

// The schema action a word names, by its stem ("grasps" -> pick), or empty.
std::string actionOf(const std::string& w) {
    struct Stem {
        std::string_view prefix;
        std::string_view action;
    };
    static constexpr std::array kStems = {
        Stem{"pick", "pick"},     Stem{"grab", "pick"},   Stem{"grasp", "pick"},
        Stem{"take", "pick"},     Stem{"taking", "pick"}, Stem{"took", "pick"},
        Stem{"lift", "pick"},     Stem{"remov", "pick"},  Stem{"fetch", "pick"},
        Stem{"retriev", "pick"},  Stem{"plac", "place"},  Stem{"put", "place"},
        Stem{"set", "place"},     Stem{"drop", "place"},  Stem{"releas", "place"},
        Stem{"deposit", "place"}, Stem{"stor", "place"},  Stem{"insert", "place"},
        Stem{"pour", "pour"},
    };
    for (const Stem& s : kStems) {
        if (w.rfind(s.prefix, 0) == 0) return std::string(s.action);
    }
    return {};
}

struct Entry {
    std::string text;
    std::string action;
    std::string location;
};

std::vector<Entry> splitSchema(const std::vector<std::string>& schema) {
    std::vector<Entry> out;
    for (const std::string& e : schema) {
        const size_t open = e.find('(');
        if (open == std::string::npos || e.back() != ')') continue;
        out.push_back({e, e.substr(0, open), e.substr(open + 1, e.size() - open - 2)});
    }
    return out;
}

// Index of the first word of `text` where all words of `phrase` (fillers aside) occur in order
// within a short window, or npos.
size_t findPhrase(const std::vector<std::string>& text, const std::vector<std::string>& phrase) {
    std::vector<std::string> needed;
    for (const std::string& w : phrase) {
        if (!isFiller(w)) needed.push_back(w);
    }
    if (needed.empty()) return std::string::npos;
    for (size_t start = 0; start < text.size(); ++start) {
        if (text[start] != needed[0]) continue;
        size_t at = start + 1;
        size_t matched = 1;
        // Up to three words ("of the", "side of the") between the words of a place name.
        while (matched < needed.size() && at < text.size() && at - start <= 4 * matched) {
            if (text[at] == needed[matched]) ++matched;
            ++at;
        }
        if (matched == needed.size()) return start;
    }
    return std::string::npos;
}

// The actions a text names, in the order it names them.
std::vector<std::string> actionsNamed(const std::vector<std::string>& said) {
    std::vector<std::string> actions;
    for (const std::string& w : said) {
        const std::string a = actionOf(w);
        if (!a.empty() && std::find(actions.begin(), actions.end(), a) == actions.end()) {
            actions.push_back(a);
        }
    }
    return actions;
}

struct Place {
    size_t at;      // first word in the text
    size_t length;  // words in the name
    std::string name;
};

// The schema locations a text names in full, first in the text first.
std::vector<Place> placesNamed(const std::vector<std::string>& said,
                               const std::vector<Entry>& entries) {
    std::vector<Place> found;
    std::set<std::string> seen;
    for (const Entry& e : entries) {
        if (!seen.insert(e.location).second) continue;
        const std::vector<std::string> name = words(e.location);
        const size_t at = findPhrase(said, name);
        if (at != std::string::npos) found.push_back({at, name.size(), e.location});
    }
    // A place inside a longer one found ("stove" in "left of stove") is part of that name, not
    // a second place.
    std::vector<Place> places;
    for (const Place& p : found) {
        if (std::none_of(found.begin(), found.end(), [&](const Place& q) {
                return q.length > p.length && q.name.find(p.name) != std::string::npos;
            })) {
            places.push_back(p);
        }
    }
    std::sort(places.begin(), places.end(), [](const Place& a, const Place& b) {
        return a.at != b.at ? a.at < b.at : a.length > b.length;
    });
    return places;
}

}  // namespace

std::optional<std::string> extractTag(const std::string& answer, const std::string& tag) {
    const std::string text = lower(answer);
    const std::string open = "<" + lower(tag) + ">";
    const size_t start = text.find(open);
    if (start == std::string::npos) return std::nullopt;
    const size_t from = start + open.size();
    const size_t end = text.find("</" + lower(tag) + ">", from);
    return trimmed(answer.substr(from, end == std::string::npos ? std::string::npos : end - from));
}

std::optional<double> parseConfidence(const std::string& text) {
    for (const std::string& w : words(text)) {
        if (w == "high") return 0.9;
        if (w == "medium") return 0.6;
        if (w == "low") return 0.3;
    }
    const std::string t = trimmed(text);
    size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(t, &used);
    } catch (const std::exception&) {
        return std::nullopt;
    }
    if (used < t.size() && t[used] == '%') value /= 100.0;
    if (value < 0.0 || value > 1.0) return std::nullopt;
    return value;
}

SkillMatch matchSkill(const std::string& text, const std::vector<std::string>& schema) {
    const std::vector<Entry> entries = splitSchema(schema);
    const std::vector<std::string> said = words(text);
    for (const Entry& e : entries) {
        if (said == words(e.text)) return {e.text, e.action, e.location, 1.0};
    }
    const std::vector<std::string> actions = actionsNamed(said);
    const std::vector<Place> places = placesNamed(said, entries);
    if (actions.empty() || places.empty()) return {};
    const std::string entry = actions[0] + "(" + places[0].name + ")";
    if (std::none_of(entries.begin(), entries.end(),
                     [&](const Entry& e) { return e.text == entry; })) {
        return {};
    }
    double score = 0.8;
    if (actions.size() > 1) score *= 0.5;
    if (places.size() > 1) score *= 0.5;
    return {entry, actions[0], places[0].name, score};
}

SkillAnswer parseSkillAnswer(const std::string& answer, const std::vector<std::string>& schema) {
    SkillAnswer out;
    out.analysis = extractTag(answer, "analysis").value_or("");
    const std::optional<std::string> skill = extractTag(answer, "skill");
    out.skill = skill.value_or(trimmed(answer));
    out.match = matchSkill(out.skill, schema);
    if (out.match.entry.empty()) return out;
    if (!skill) out.match.score *= 0.5;
    out.confidence = out.match.score;
    if (const auto tag = extractTag(answer, "confidence")) {
        if (const auto stated = parseConfidence(*tag)) out.confidence *= *stated;
    }
    return out;
}

std::optional<Verdict> parseVerdict(const std::string& answer) {
    const std::optional<std::string> decision = extractTag(answer, "decision");
    if (!decision) return std::nullopt;
    const std::vector<std::string> said = words(*decision);
    const bool accept = std::find(said.begin(), said.end(), "accept") != said.end();
    const bool reject = std::find(said.begin(), said.end(), "reject") != said.end();
    if (accept == reject) return std::nullopt;
    Verdict v;
    v.accepted = accept;
    v.explanation = extractTag(answer, "explanation").value_or("");
    for (const std::string& w : words(extractTag(answer, "confidence").value_or(""))) {
        if (w == "high" || w == "medium" || w == "low") {
            v.confidence = std::string(1, static_cast<char>(std::toupper(w[0]))) + w.substr(1);
            break;
        }
    }
    return v;
}

}  // namespace sb
