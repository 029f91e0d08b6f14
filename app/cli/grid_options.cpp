// The grid, scene and robot options of `render-grid` and `label`, parsed once for both.
#include "app/cli/grid_options.h"

#include <climits>
#include <memory>
#include <stdexcept>

#include "app/cli/robot_options.h"
#include "core/render/skill_replay.h"

namespace sb::cli {
namespace {

// "4x4" -> {4, 4}; UsageError naming the option otherwise.
std::pair<int, int> dimensions(const ParsedArgs& args, const std::string& name, int first,
                               int second, int max) {
    const std::string text =
        args.valueOr(name, std::to_string(first) + "x" + std::to_string(second));
    const size_t x = text.find('x');
    try {
        size_t used = 0;
        const int a = std::stoi(text.substr(0, x), &used);
        if (x == std::string::npos || used != x) throw std::invalid_argument(text);
        const std::string rest = text.substr(x + 1);
        const int b = std::stoi(rest, &used);
        if (used != rest.size() || a < 1 || b < 1 || a > max || b > max)
            throw std::invalid_argument(text);
        return {a, b};
    } catch (const std::logic_error&) {
        throw UsageError("--" + name + " " + text + ": expected AxB with whole numbers from 1 to " +
                         std::to_string(max) + ", e.g. " + std::to_string(first) + "x" +
                         std::to_string(second));
    }
}

CameraPreset viewPreset(const std::string& name) {
    if (name == "front") return CameraPreset::Front;
    if (name == "top") return CameraPreset::Top;
    if (name == "left") return CameraPreset::Left;
    if (name == "right") return CameraPreset::Right;
    if (name == "reset") return CameraPreset::Reset;
    throw UsageError("--view " + name + ": expected front, top, left, right or reset");
}

}  // namespace

std::vector<OptionSpec> sharedGridOptions() {
    return {{"scene", "FILE", "scene file (default: the built-in kitchen)"},
            {"robot", "URDF", "robot drawn (default: the bundled UR10)"},
            packagePathOption(),
            {"grid", "RxC", "rows x columns of the grid (default 4x4)"},
            {"view", "V", "front, top, left, right or reset (default)"},
            {"size", "WxH", "pixels of one cell (default 320x240)"},
            {"duration", "S", "seconds the skill is played over (default 1)"}};
}

SkillRenderSettings sharedGridSettings(const ParsedArgs& args) {
    SkillRenderSettings s;
    const auto [rows, cols] = dimensions(args, "grid", 4, 4, 16);
    const auto [width, height] = dimensions(args, "size", 320, 240, 4096);
    s.grid.rows = rows;
    s.grid.cols = cols;
    s.grid.cellSize = cv::Size(width, height);
    s.grid.view = viewPreset(args.valueOr("view", "reset"));
    s.duration = args.positiveValue("duration", 1.0);
    const PackagePaths packages = packagePaths(args);
    s.scene = args.has("scene") ? loadScene(args.required("scene")) : loadDefaultScene();
    if (args.has("robot"))
        s.robot = std::make_shared<const RobotModel>(loadUrdf(args.required("robot"), packages));
    return s;
}

int skillArgument(const ParsedArgs& args, const VqCnmp& model, const std::string& file) {
    int skill = -1;
    try {
        skill = args.intValue("skill", -1, 0, INT_MAX);
    } catch (const UsageError&) {
        skill = -1;  // not a count: reported with the model's range below
    }
    if (skill < 0 || skill >= model.codes()) {
        throw UsageError("--skill " + args.required("skill") + ": " + file + " has skills 0 to " +
                         std::to_string(model.codes() - 1));
    }
    return skill;
}

EeTrajectory decodedSkill(const VqCnmp& model, const std::string& file, int skill, double duration,
                          int samples) {
    try {
        return decodedSkillTrajectory(model, skill, samples, duration);
    } catch (const Error& e) {
        throw std::runtime_error(file + ": " + e.what());
    }
}

}  // namespace sb::cli
