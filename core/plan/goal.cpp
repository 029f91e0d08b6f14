// The goal language: a small hand-written parser for the text form, the JSON form, and the text
// written back. The checks of world states against a goal are in goal_check.cpp.
#include "core/plan/goal.h"

#include <algorithm>
#include <cctype>

#include "core/util/diagnostic.h"
#include "core/util/json_fields.h"

namespace sb {
namespace {

struct PredicateName {
    GoalPredicate predicate;
    const char* name;
};

constexpr PredicateName kPredicates[] = {
    {GoalPredicate::At, "at"},           {GoalPredicate::In, "in"},
    {GoalPredicate::Poured, "poured"},   {GoalPredicate::Empty, "empty"},
    {GoalPredicate::Holding, "holding"}, {GoalPredicate::HandEmpty, "hand-empty"},
};

const char* predicateName(GoalPredicate p) {
    for (const PredicateName& n : kPredicates) {
        if (n.predicate == p) return n.name;
    }
    return "?";
}

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

template <typename T>
int findByName(const std::vector<T>& items, const std::string& name) {
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (lower(items[i].name) == lower(name)) return static_cast<int>(i);
    }
    return -1;
}

template <typename T>
std::string nameList(const std::vector<T>& items) {
    std::string out;
    for (const T& item : items) out += (out.empty() ? "" : ", ") + item.name;
    return out;
}

std::string propertyList() {
    std::string out = "object";
    for (const std::string& p : knownProperties()) out += ", " + p;
    return out;
}

bool knownProperty(const std::string& p) {
    const auto& known = knownProperties();
    return p == "object" || std::find(known.begin(), known.end(), p) != known.end();
}

// What is wrong with a (predicate, location) pair, or empty: in and poured go with the pot only,
// at never does.
std::string locationMismatch(const KitchenScene& scene, GoalPredicate p, int region) {
    const bool container = scene.regions[region].container;
    const std::string& name = scene.regions[region].name;
    if ((p == GoalPredicate::In || p == GoalPredicate::Poured) && !container) {
        return std::string(predicateName(p)) + " takes the pot, not '" + name + "'";
    }
    if (p == GoalPredicate::At && container) return "use in(object, " + name + ") for the pot";
    return {};
}

class TextParser {
public:
    TextParser(const KitchenScene& scene, std::string_view text, std::filesystem::path source)
        : scene_(scene), text_(text), source_(std::move(source)) {}

    Goal parse() {
        Goal goal;
        skipSpace();
        if (atEnd()) fail(pos_, "empty goal: expected a condition such as in(tomato, pot)");
        while (true) {
            const GoalCondition c = condition();
            if (peekWord() == "before") {
                word();
                goal.orders.push_back({c, condition()});
            } else {
                goal.conditions.push_back(c);
            }
            skipSpace();
            if (atEnd()) return goal;
            if (peekWord() != "and") {
                fail(pos_,
                     "expected 'and', 'before' or the end of the goal, found '" + found() + "'");
            }
            word();
        }
    }

private:
    [[noreturn]] void fail(std::size_t at, const std::string& message) const {
        int line = 1;
        std::size_t lineStart = 0;
        for (std::size_t i = 0; i < at && i < text_.size(); ++i) {
            if (text_[i] == '\n') {
                ++line;
                lineStart = i + 1;
            }
        }
        failAt(source_, line, static_cast<int>(at - lineStart) + 1, message);
    }

    bool atEnd() const { return pos_ >= text_.size(); }
    static bool isWordChar(char c) {
        return !std::isspace(static_cast<unsigned char>(c)) && c != '(' && c != ')' && c != ',';
    }
    void skipSpace() {
        while (!atEnd() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    }
    std::string found() const {
        if (atEnd()) return "the end";
        std::size_t end = pos_;
        while (end < text_.size() && isWordChar(text_[end])) ++end;
        return std::string(text_.substr(pos_, std::max<std::size_t>(end - pos_, 1)));
    }
    std::string peekWord() {
        skipSpace();
        std::size_t end = pos_;
        while (end < text_.size() && isWordChar(text_[end])) ++end;
        return lower(text_.substr(pos_, end - pos_));
    }
    std::string word() {
        std::string w = peekWord();
        pos_ += w.size();
        return w;
    }
    void expect(char c, const std::string& what) {
        skipSpace();
        if (atEnd() || text_[pos_] != c) {
            fail(pos_,
                 "expected '" + std::string(1, c) + "' " + what + ", found '" + found() + "'");
        }
        ++pos_;
    }

    GoalCondition condition() {
        skipSpace();
        const std::size_t start = pos_;
        const std::string w = word();
        if (w == "not") {
            skipSpace();
            const std::size_t inner = pos_;
            // Before recursing: a long run of "not"s would otherwise overflow the stack.
            if (peekWord() == "not") fail(inner, "'not not' is not allowed");
            GoalCondition c = condition();
            if (!c.property.empty()) fail(inner, "'not' cannot go before 'every'");
            c.negated = true;
            return c;
        }
        if (w == "every") return quantified();
        if (w == "hand-empty") return {};
        GoalCondition c;
        const auto it = std::find_if(std::begin(kPredicates), std::end(kPredicates),
                                     [&](const PredicateName& n) { return w == n.name; });
        if (w.empty() || it == std::end(kPredicates)) {
            fail(start,
                 "expected a condition (at, in, poured, empty, holding, hand-empty, "
                 "every, not), found '" +
                     (w.empty() ? found() : w) + "'");
        }
        c.predicate = it->predicate;
        expect('(', "after '" + w + "'");
        if (c.predicate != GoalPredicate::Empty) {
            c.object = objectArg();
            if (c.predicate != GoalPredicate::Holding) expect(',', "between the arguments");
        }
        if (c.predicate != GoalPredicate::Holding) {
            skipSpace();
            const std::size_t at = pos_;
            c.region = regionByName(argument("a location"), at);
            const std::string bad = locationMismatch(scene_, c.predicate, c.region);
            if (!bad.empty() && c.predicate != GoalPredicate::Empty) fail(at, bad);
        }
        expect(')', "to close '" + w + "('");
        return c;
    }

    // "every <property> [object|objects] at <loc> | in <pot> | poured [into|in] <pot>"
    GoalCondition quantified() {
        GoalCondition c;
        skipSpace();
        std::size_t at = pos_;
        c.property = word();
        if (c.property.empty())
            fail(at, "expected a property after 'every', found '" + found() + "'");
        if (!knownProperty(c.property)) {
            fail(at, "unknown property '" + c.property + "' (known: " + propertyList() + ")");
        }
        if (peekWord() == "object" || peekWord() == "objects") word();
        skipSpace();
        at = pos_;
        const std::string p = word();
        if (p == "at") {
            c.predicate = GoalPredicate::At;
        } else if (p == "in") {
            c.predicate = GoalPredicate::In;
        } else if (p == "poured") {
            c.predicate = GoalPredicate::Poured;
            if (peekWord() == "into" || peekWord() == "in") word();
        } else {
            fail(at, "expected 'at', 'in' or 'poured' after 'every " + c.property + "', found '" +
                         (p.empty() ? found() : p) + "'");
        }
        skipSpace();
        at = pos_;
        std::string location;
        while (!atEnd() && isWordChar(text_[pos_])) {
            const std::string w = peekWord();
            if (w == "and" || w == "before") break;
            location += (location.empty() ? "" : " ") + word();
            skipSpace();
        }
        if (location.empty()) fail(at, "expected a location, found '" + found() + "'");
        c.region = regionByName(location, at);
        const std::string bad = locationMismatch(scene_, c.predicate, c.region);
        if (!bad.empty()) fail(at, bad);
        return c;
    }

    // Text up to the next ',' or ')', spaces trimmed and runs of spaces made one.
    std::string argument(const std::string& what) {
        skipSpace();
        const std::size_t start = pos_;
        std::string out;
        while (!atEnd() && text_[pos_] != ',' && text_[pos_] != ')' && text_[pos_] != '(') {
            const bool space = std::isspace(static_cast<unsigned char>(text_[pos_]));
            if (!space || (!out.empty() && out.back() != ' ')) out += space ? ' ' : text_[pos_];
            ++pos_;
        }
        while (!out.empty() && out.back() == ' ') out.pop_back();
        if (out.empty()) fail(start, "expected " + what + ", found '" + found() + "'");
        return out;
    }

    int objectArg() {
        skipSpace();
        const std::size_t at = pos_;
        const std::string name = argument("an object");
        const int o = findByName(scene_.objects, name);
        if (o < 0) {
            fail(at, "unknown object '" + name + "' (objects: " + nameList(scene_.objects) + ")");
        }
        return o;
    }

    int regionByName(const std::string& name, std::size_t at) const {
        const int r = findByName(scene_.regions, name);
        if (r < 0) {
            fail(at,
                 "unknown location '" + name + "' (locations: " + nameList(scene_.regions) + ")");
        }
        return r;
    }

    const KitchenScene& scene_;
    std::string_view text_;
    std::filesystem::path source_;
    std::size_t pos_ = 0;
};

GoalCondition conditionFromJson(const KitchenScene& scene, const JsonFields& f) {
    GoalCondition c;
    const std::string p = f.text("predicate");
    const auto it = std::find_if(std::begin(kPredicates), std::end(kPredicates),
                                 [&](const PredicateName& n) { return p == n.name; });
    if (it == std::end(kPredicates)) {
        f.fail("predicate",
               "unknown predicate '" + p + "' (known: at, in, poured, empty, holding, hand-empty)");
    }
    c.predicate = it->predicate;
    const bool needsObject =
        c.predicate != GoalPredicate::Empty && c.predicate != GoalPredicate::HandEmpty;
    if (f.has("every")) {
        if (c.predicate != GoalPredicate::At && c.predicate != GoalPredicate::In &&
            c.predicate != GoalPredicate::Poured) {
            f.fail("every", "only at, in and poured can be quantified");
        }
        c.property = f.text("every");
        if (!knownProperty(c.property)) {
            f.fail("every",
                   "unknown property '" + c.property + "' (known: " + propertyList() + ")");
        }
    } else if (needsObject) {
        const std::string name = f.text("object");
        c.object = findByName(scene.objects, name);
        if (c.object < 0) {
            f.fail("object",
                   "unknown object '" + name + "' (objects: " + nameList(scene.objects) + ")");
        }
    }
    if (c.predicate != GoalPredicate::Holding && c.predicate != GoalPredicate::HandEmpty) {
        const std::string name = f.text("location");
        c.region = findByName(scene.regions, name);
        if (c.region < 0) {
            f.fail("location",
                   "unknown location '" + name + "' (locations: " + nameList(scene.regions) + ")");
        }
        const std::string bad = locationMismatch(scene, c.predicate, c.region);
        if (!bad.empty() && c.predicate != GoalPredicate::Empty) f.fail("location", bad);
    }
    c.negated = f.flagOr("not", false);
    if (c.negated && !c.property.empty()) f.fail("not", "a quantified condition cannot be negated");
    return c;
}

nlohmann::json conditionToJson(const KitchenScene& scene, const GoalCondition& c) {
    nlohmann::json j;
    j["predicate"] = predicateName(c.predicate);
    if (!c.property.empty()) j["every"] = c.property;
    if (c.object >= 0) j["object"] = scene.objects[c.object].name;
    if (c.region >= 0) j["location"] = scene.regions[c.region].name;
    if (c.negated) j["not"] = true;
    return j;
}

}  // namespace

Goal parseGoal(const KitchenScene& scene, std::string_view text,
               const std::filesystem::path& source) {
    return TextParser(scene, text, source).parse();
}

Goal goalFromJson(const KitchenScene& scene, const nlohmann::json& json,
                  const std::filesystem::path& file, const std::string& field) {
    if (json.is_string()) {
        try {
            return parseGoal(scene, json.get<std::string>(), file);
        } catch (const InputError& e) {
            const Diagnostic& d = e.diagnostic();
            failAt(file, 0, 0, "column " + std::to_string(d.column) + ": " + d.message, field);
        }
    }
    const JsonFields f(json, field, file);
    Goal goal;
    f.forEach("conditions",
              [&](const JsonFields& c) { goal.conditions.push_back(conditionFromJson(scene, c)); });
    if (f.has("orders")) {
        f.forEach("orders", [&](const JsonFields& o) {
            goal.orders.push_back({conditionFromJson(scene, o.child("first")),
                                   conditionFromJson(scene, o.child("then"))});
        });
    }
    if (goal.conditions.empty() && goal.orders.empty()) f.fail("conditions", "the goal is empty");
    return goal;
}

nlohmann::json goalToJson(const KitchenScene& scene, const Goal& goal) {
    nlohmann::json conditions = nlohmann::json::array();
    for (const GoalCondition& c : goal.conditions) conditions.push_back(conditionToJson(scene, c));
    nlohmann::json j;
    j["conditions"] = conditions;
    if (!goal.orders.empty()) {
        nlohmann::json orders = nlohmann::json::array();
        for (const GoalOrder& o : goal.orders) {
            orders.push_back({{"first", conditionToJson(scene, o.first)},
                              {"then", conditionToJson(scene, o.then)}});
        }
        j["orders"] = orders;
    }
    return j;
}

std::string conditionText(const KitchenScene& scene, const GoalCondition& c) {
    const std::string loc = c.region >= 0 ? scene.regions[c.region].name : "?";
    if (!c.property.empty()) {
        const char* verb = c.predicate == GoalPredicate::At   ? " at "
                           : c.predicate == GoalPredicate::In ? " in "
                                                              : " poured into ";
        return "every " + c.property + verb + loc;
    }
    const std::string obj = c.object >= 0 ? scene.objects[c.object].name : "?";
    std::string body;
    switch (c.predicate) {
        case GoalPredicate::At:
        case GoalPredicate::In:
        case GoalPredicate::Poured:
            body = std::string(predicateName(c.predicate)) + "(" + obj + ", " + loc + ")";
            break;
        case GoalPredicate::Empty:
            body = "empty(" + loc + ")";
            break;
        case GoalPredicate::Holding:
            body = "holding(" + obj + ")";
            break;
        case GoalPredicate::HandEmpty:
            body = "hand-empty";
            break;
    }
    return c.negated ? "not " + body : body;
}

std::string goalText(const KitchenScene& scene, const Goal& goal) {
    std::string out;
    const auto add = [&](const std::string& s) { out += (out.empty() ? "" : " and ") + s; };
    for (const GoalCondition& c : goal.conditions) add(conditionText(scene, c));
    for (const GoalOrder& o : goal.orders)
        add(conditionText(scene, o.first) + " before " + conditionText(scene, o.then));
    return out;
}

}  // namespace sb
