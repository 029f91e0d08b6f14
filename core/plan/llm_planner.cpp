// The LLM planner: the prompt's fields from the symbolic state, the scene image, the answer's
// parser (lenient on form, strict on names) and the symbolic check of the parsed plan.
#include "core/plan/llm_planner.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <string_view>

#include "core/render/image_codec.h"
#include "core/render/kitchen_replay.h"
#include "core/render/offscreen_renderer.h"
#include "core/util/resources.h"
#include "core/vlm/answer.h"

namespace sb {
namespace {

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string trim(const std::string& s) {
    const size_t first = s.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

// Lower case, '_' and '-' as spaces, quotes dropped, articles dropped, single spaces: "The
// Oil_Bottle" and "oil bottle" compare equal, "left of the stove" and "left of stove" too.
std::string normalName(const std::string& s) {
    std::string spaced;
    for (char c : lower(s)) {
        if (c == '_' || c == '-') c = ' ';
        if (c == '"' || c == '\'') continue;
        spaced += c;
    }
    std::istringstream words(spaced);
    std::string out;
    for (std::string w; words >> w;) {
        if (w == "the" || w == "a" || w == "an") continue;
        out += (out.empty() ? "" : " ") + w;
    }
    return out;
}

template <typename Named>
int findNamed(const std::vector<Named>& items, const std::string& name) {
    const std::string wanted = normalName(name);
    for (size_t i = 0; i < items.size(); ++i) {
        if (normalName(items[i].name) == wanted) return static_cast<int>(i);
    }
    return -1;
}

template <typename Named>
std::string nameList(const std::vector<Named>& items) {
    std::string out;
    for (const Named& item : items) out += (out.empty() ? "" : ", ") + item.name;
    return out;
}

// Removes a leading bullet ("- ", "* ", "+ ", "\u2022"), the markdown emphasis and code marks
// anywhere, a number ("3.", "3)", "3:") or "Step 3:"; returns whether there was a bullet or
// number. Closing punctuation at the end goes too.
bool stripListMarker(std::string& line) {
    bool marked = false;
    for (const std::string_view bullet : {"- ", "* ", "+ ", "\u2022"}) {
        if (line.starts_with(bullet)) {
            line.erase(0, bullet.size());
            marked = true;
            break;
        }
    }
    std::erase_if(line, [](char c) { return c == '*' || c == '`'; });
    line = trim(line);
    if (lower(line).starts_with("step ")) line = trim(line.substr(5));
    size_t digits = 0;
    while (digits < line.size() && std::isdigit(static_cast<unsigned char>(line[digits]))) ++digits;
    if (digits > 0 && digits < line.size() &&
        (line[digits] == '.' || line[digits] == ')' || line[digits] == ':')) {
        line = trim(line.substr(digits + 1));
        marked = true;
    }
    while (!line.empty() && std::string_view(".;,!").find(line.back()) != std::string_view::npos) {
        line.pop_back();
    }
    line = trim(line);
    return marked;
}

std::optional<SkillAction> actionNamed(const std::string& text) {
    const std::string a = normalName(text);
    if (a == "pick" || a == "pick up" || a == "pickup") return SkillAction::Pick;
    if (a == "place") return SkillAction::Place;
    if (a == "pour") return SkillAction::Pour;
    return std::nullopt;
}

// Text after the closing parenthesis that is only a comment ("- frees the salt").
bool isComment(const std::string& rest) {
    const std::string t = trim(rest);
    if (t.empty()) return true;
    return t[0] == '-' || t[0] == ':' || t[0] == '#' || t[0] == '/' || t[0] == '(' ||
           t.starts_with("\u2013") || t.starts_with("\u2014");
}

// One step "action(object, location)"; an error message when it is not one.
std::string parseStep(const KitchenScene& scene, const std::string& text, PlanStep& step) {
    const size_t open = text.find('(');
    const size_t close = text.find(')', open);
    if (close == std::string::npos) return "missing ')' in \"" + text + "\"";
    if (!isComment(text.substr(close + 1))) {
        return "unexpected text after the step: \"" + trim(text.substr(close + 1)) + "\"";
    }
    const std::string actionText = trim(text.substr(0, open));
    const std::optional<SkillAction> action = actionNamed(actionText);
    if (!action) return "unknown action \"" + actionText + "\"; the actions are pick, place, pour";

    std::vector<std::string> args;
    std::istringstream in(text.substr(open + 1, close - open - 1));
    for (std::string arg; std::getline(in, arg, ',');) args.push_back(trim(arg));
    const std::string verb = lower(actionText);
    if (args.size() != 2) {
        return verb + " takes (object, location), not " + std::to_string(args.size()) +
               " argument" + (args.size() == 1 ? "" : "s");
    }
    step.object = findNamed(scene.objects, args[0]);
    if (step.object < 0) {
        return "unknown object \"" + args[0] + "\"; the scene has " + nameList(scene.objects);
    }
    step.skill.action = *action;
    step.skill.region = findNamed(scene.regions, args[1]);
    if (step.skill.region < 0) {
        return "unknown location \"" + args[1] + "\"; the locations are " + nameList(scene.regions);
    }
    const Region& region = scene.regions[static_cast<size_t>(step.skill.region)];
    if (*action == SkillAction::Pick && region.container) {
        return "nothing can be picked from " + region.name + "; objects placed there stay in it";
    }
    if (*action == SkillAction::Pour && !region.container) {
        const int pot = scene.potRegion();
        return "pouring goes only into " +
               (pot < 0 ? std::string("a container") : scene.regions[pot].name) + ", not " +
               region.name;
    }
    return {};
}

// "pick(tomato, left cupboard)" from the scene's own names, for error messages.
std::string exampleStep(const KitchenScene& scene) {
    const std::string object = scene.objects.empty() ? "object" : scene.objects.front().name;
    const std::string region = scene.regions.empty() ? "location" : scene.regions.front().name;
    return "pick(" + object + ", " + region + ")";
}

std::string lineError(int line, const std::string& message) {
    return "line " + std::to_string(line) + ": " + message;
}

// Where the object is, for the prompt: "at left cupboard, behind salt (blocked by it)".
std::string whereText(const KitchenScene& scene, const WorldState& state, int object) {
    const ObjectState& o = state.objects[static_cast<size_t>(object)];
    std::string where;
    if (o.status == ObjectStatus::Held) {
        where = "held by the gripper";
    } else if (o.status == ObjectStatus::InPot) {
        where = "in the pot";
    } else {
        const int region = regionOf(scene, state, object);
        where = region < 0 ? "not at any location" : "at " + scene.regions[region].name;
        const int front = blocker(scene, state, object);
        if (front >= 0) {
            where += ", blocked by " + scene.objects[front].name + " standing in front of it";
        }
    }
    if (o.poured) where += ", already poured into the pot";
    return where;
}

std::string joinLines(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& l : lines) out += (out.empty() ? "" : "\n") + l;
    return out;
}

}  // namespace

ParsedPlan parsePlanAnswer(const KitchenScene& scene, const std::string& answer) {
    ParsedPlan parsed;
    const std::string lowered = lower(answer);
    const bool tagged = lowered.find("<plan>") != std::string::npos;
    bool inside = !tagged;
    std::istringstream in(answer);
    int number = 0;
    for (std::string raw; std::getline(in, raw);) {
        ++number;
        std::string line = raw;
        const std::string low = lower(line);
        if (!inside) {
            const size_t at = low.find("<plan>");
            if (at == std::string::npos) continue;
            inside = true;
            line = line.substr(at + 6);
        }
        const size_t end = lower(line).find("</plan>");
        const bool last = end != std::string::npos;
        if (last) line = line.substr(0, end);
        line = trim(line);
        if (!line.empty()) {
            const bool marked = stripListMarker(line);
            // Outside a <plan> section only list items are steps; the rest is prose. Inside it,
            // unnumbered headings ("Plan:", "### Steps") are let through too.
            const bool heading = !marked && (line.starts_with('#') || line.ends_with(':'));
            if ((tagged || marked) && !heading && !line.empty()) {
                if (normalName(line) == "done") {
                    parsed.done = true;
                    return parsed;
                }
                PlanStep step;
                const std::string error = line.find('(') == std::string::npos
                                              ? "expected a step such as " + exampleStep(scene) +
                                                    " or Done, not \"" + line + "\""
                                              : parseStep(scene, line, step);
                if (!error.empty()) {
                    parsed.errorLine = number;
                    parsed.error = lineError(number, error);
                    return parsed;
                }
                parsed.plan.push_back(step);
                parsed.lines.push_back(number);
            }
        }
        if (last) break;
    }
    if (parsed.plan.empty()) {
        parsed.error = tagged ? "the <plan> section holds no steps"
                              : "the answer has no <plan> section and no numbered steps";
    }
    return parsed;
}

PlanCheck checkPlan(const KitchenScene& scene, const WorldState& start, const Plan& plan,
                    const Goal& goal) {
    PlanCheck check;
    std::vector<WorldState> run = {start};  // orders in the goal are checked over the whole run
    for (size_t i = 0; i < plan.size(); ++i) {
        const std::string failure = preconditionFailure(scene, run.back(), plan[i]);
        if (!failure.empty()) {
            check.failedStep = static_cast<int>(i);
            check.reason =
                "step " + std::to_string(i + 1) + " " + stepText(scene, plan[i]) + ": " + failure;
            check.end = run.back();
            return check;
        }
        run.push_back(applyStep(scene, run.back(), plan[i]));
    }
    check.end = run.back();
    const std::string failure = runFailure(scene, run, goal);
    if (!failure.empty()) {
        check.reason = "after the plan the goal is not met: " + failure;
        return check;
    }
    check.valid = true;
    return check;
}

PromptTemplate loadPlanPrompt(const std::filesystem::path& dir) {
    const std::filesystem::path folder = dir.empty() ? resourcePath("prompts") : dir;
    return loadPromptTemplate(folder / "plan.txt",
                              {"objects", "hand", "locations", "actions", "goal"});
}

std::map<std::string, std::string> planPromptValues(const KitchenScene& scene,
                                                    const WorldState& state,
                                                    const std::string& naturalGoal) {
    std::vector<std::string> objects;
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        if (state.objects[i].status == ObjectStatus::Absent) continue;
        const SceneObject& o = scene.objects[i];
        std::string kinds;
        for (const std::string& p : o.properties) kinds += (kinds.empty() ? "" : ", ") + p;
        objects.push_back("- " + o.name + (kinds.empty() ? "" : " (" + kinds + ")") + ": " +
                          whereText(scene, state, static_cast<int>(i)));
    }
    std::vector<std::string> locations;
    for (const Region& r : scene.regions) {
        locations.push_back(
            "- " + r.name +
            (r.container ? " (a container: what is placed there goes into it)" : ""));
    }
    std::vector<std::string> actions;
    for (const SkillSpec& skill : kitchenSkills(scene)) {
        const std::string label = skillLabel(scene, skill);  // "pick(left cupboard)"
        actions.push_back("- " + label.substr(0, label.find('(') + 1) + "object, " +
                          scene.regions[static_cast<size_t>(skill.region)].name + ")");
    }
    const std::string hand = state.handEmpty()
                                 ? "empty"
                                 : "holding " + scene.objects[static_cast<size_t>(state.held)].name;
    return {{"objects", joinLines(objects)},
            {"hand", hand},
            {"locations", joinLines(locations)},
            {"actions", joinLines(actions)},
            {"goal", naturalGoal}};
}

std::string renderPlanningImage(const KitchenScene& scene, const WorldState& state,
                                const LlmPlanOptions& options) {
    // One sample at home: the replay poses the arm there and keeps a held object in the hand.
    EeSample home;
    const Eigen::Isometry3d tcp = scene.baseToWorld().inverse() * scene.robot.home.isometry();
    home.position = tcp.translation();
    home.orientation = Eigen::Quaterniond(tcp.rotation());
    home.gripper = state.handEmpty() ? 1.0 : 0.0;
    const KitchenReplay replay(scene, state, EeTrajectory{{home}});
    const SceneDescription description = replay.describe(0.0);
    const Camera camera = presetCamera(options.view, framedBounds(description));
    OffscreenRenderer renderer;
    const cv::Mat image = renderer.render(
        description, camera,
        RenderOptions{options.imageWidth, options.imageHeight, options.supersample});
    return pngBytes(image);
}

LlmPlanResult planWithLlm(const KitchenScene& scene, const WorldState& state,
                          const std::string& naturalGoal, const Goal& goal,
                          const LlmPlanOptions& options, std::stop_token stop) {
    const PromptTemplate prompt = loadPlanPrompt(options.promptDir);
    const std::map<std::string, std::string> values = planPromptValues(scene, state, naturalGoal);
    VlmRequest request;
    request.system = fillPrompt(prompt.system, values);
    request.user = fillPrompt(prompt.user, values);
    request.images = {renderPlanningImage(scene, state, options)};
    if (stop.stop_requested()) throw VlmError(VlmErrorKind::Cancelled, "planning cancelled");

    const std::unique_ptr<VlmClient> client = makeVlmClient(options.provider);
    const VlmAnswer answer = client->ask(request, stop);
    LlmPlanResult result;
    result.rawAnswer = answer.text;
    result.reasoning = extractTag(answer.text, "analysis").value_or("");
    result.provider = client->provider();
    result.model = answer.model;
    result.parsed = parsePlanAnswer(scene, answer.text);
    result.plan = result.parsed.plan;
    result.planText = planText(scene, result.plan);
    if (!result.parsed.ok()) {
        result.invalidStep = static_cast<int>(result.plan.size());
        result.reason = result.parsed.error;
        return result;
    }
    result.check = checkPlan(scene, state, result.plan, goal);
    result.valid = result.check.valid;
    result.invalidStep = result.check.failedStep;
    result.reason = result.check.reason;
    return result;
}

}  // namespace sb
