// Task files: reading and checking them, and the kitchen of each variation.
#include "core/plan/task_suite.h"

#include <algorithm>

#include "core/util/diagnostic.h"
#include "core/util/text_file.h"
#include "core/sim/scene_validate.h"
#include "core/util/json_fields.h"
#include "core/util/resources.h"

namespace sb {
namespace {

TaskPlacement readPlacement(const JsonFields& f, const KitchenScene& scene) {
    TaskPlacement p;
    p.object = f.text("object");
    if (scene.findObject(p.object) < 0) f.fail("object", "unknown object '" + p.object + "'");
    p.region = f.text("region");
    const int r = scene.findRegion(p.region);
    if (r < 0) f.fail("region", "unknown region '" + p.region + "'");
    const Region& region = scene.regions[r];
    if (f.has("slot")) {
        p.slot = f.text("slot");
        if (!region.slotPositions.contains(p.slot))
            f.fail("slot", "region '" + region.name + "' has no slot '" + p.slot + "'");
    } else {
        p.position = f.vec2("position");
        if (!region.containsXy(p.position))
            f.fail("position", "lies outside region '" + region.name + "'");
    }
    return p;
}

bool samePlacement(const TaskVariation& a, const TaskVariation& b) {
    const auto key = [](const TaskVariation& v) {
        std::vector<std::string> out;
        for (const TaskPlacement& p : v.placement) {
            out.push_back(p.object + "|" + p.region + "|" + p.slot + "|" +
                          std::to_string(p.position.x()) + "," + std::to_string(p.position.y()));
        }
        std::sort(out.begin(), out.end());
        return out;
    };
    return key(a) == key(b);
}

std::string variationField(int v) { return "variations[" + std::to_string(v) + "]"; }

}  // namespace

Task loadTask(const std::filesystem::path& file, const KitchenScene& scene) {
    const nlohmann::json doc = parseJson(readWholeFile(file), file);
    const JsonFields root(doc, "", file);
    if (root.text("format") != "skillbench-task")
        root.fail("format", "expected \"skillbench-task\"");
    if (root.number("version") != 1) root.fail("version", "unsupported version (this reads 1)");
    Task task;
    task.file = file;
    task.id = file.stem().string();
    task.name = root.text("name");
    task.instruction = root.text("instruction");
    task.goal = root.text("goal");
    goalFromJson(scene, root.at("goal"), file, "goal");
    root.forEach("variations", [&](const JsonFields& vf) {
        TaskVariation v;
        std::vector<std::string> seen;
        vf.forEach("placement", [&](const JsonFields& pf) {
            TaskPlacement p = readPlacement(pf, scene);
            if (std::find(seen.begin(), seen.end(), p.object) != seen.end())
                pf.fail("object", "'" + p.object + "' is placed twice");
            seen.push_back(p.object);
            v.placement.push_back(std::move(p));
        });
        task.variations.push_back(std::move(v));
    });
    if (task.variations.empty()) root.fail("variations", "a task needs at least one variation");
    for (std::size_t i = 0; i < task.variations.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            if (samePlacement(task.variations[i], task.variations[j]))
                root.fail(variationField(int(i)), "repeats " + variationField(int(j)));
        }
        const KitchenScene kitchen = variationScene(scene, task, static_cast<int>(i));
        try {
            taskGoal(kitchen, task);
        } catch (const InputError& e) {
            root.fail(variationField(int(i)),
                      "the goal does not fit this variation: " + e.diagnostic().message);
        }
    }
    return task;
}

std::vector<Task> loadTaskSuite(const std::filesystem::path& dir, const KitchenScene& scene) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        if (entry.path().extension() == ".json") files.push_back(entry.path());
    }
    if (ec) failAt(dir, 0, 0, "cannot read the task folder: " + ec.message());
    std::sort(files.begin(), files.end());
    std::vector<Task> tasks;
    for (const auto& f : files) tasks.push_back(loadTask(f, scene));
    return tasks;
}

std::filesystem::path defaultTaskDir() { return resourcePath("tasks"); }

KitchenScene variationScene(const KitchenScene& scene, const Task& task, int variation) {
    const TaskVariation& v = task.variations.at(static_cast<std::size_t>(variation));
    KitchenScene out = scene;
    out.objects.clear();
    out.initial.clear();
    // Keep the scene's object order, so object lists read the same in every variation.
    for (const SceneObject& object : scene.objects) {
        const auto p =
            std::find_if(v.placement.begin(), v.placement.end(),
                         [&](const TaskPlacement& t) { return t.object == object.name; });
        if (p == v.placement.end()) continue;
        const int r = scene.findRegion(p->region);
        const Region& region = scene.regions[r];
        const Eigen::Vector2d xy = p->slot.empty() ? p->position : region.slotPositions.at(p->slot);
        Placement placement;
        placement.object = static_cast<int>(out.objects.size());
        placement.region = r;
        placement.pose.position = Eigen::Vector3d(xy.x(), xy.y(), region.support);
        out.objects.push_back(object);
        out.initial.push_back(placement);
    }
    try {
        validateScene(out);
    } catch (const InputError& e) {
        failAt(task.file, 0, 0, e.diagnostic().message + " (" + e.diagnostic().field + ")",
               variationField(variation));
    }
    return out;
}

Goal taskGoal(const KitchenScene& scene, const Task& task) {
    return goalFromJson(scene, nlohmann::json(task.goal), task.file, "goal");
}

LengthClass lengthClass(int actions) {
    if (actions <= 2) return LengthClass::Short;
    return actions <= 7 ? LengthClass::Medium : LengthClass::Long;
}

const char* lengthClassName(LengthClass c) {
    switch (c) {
        case LengthClass::Short:
            return "short";
        case LengthClass::Medium:
            return "medium";
        case LengthClass::Long:
            return "long";
    }
    return "?";
}

}  // namespace sb
