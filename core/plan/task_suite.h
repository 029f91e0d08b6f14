// The task suite (resources/tasks/): the paper's twenty planning tasks, each a goal with ten
// initial kitchens, and building the scene and world of each variation.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/plan/goal.h"
#include "core/sim/scene.h"
#include "core/sim/world_state.h"

namespace sb {

// Where one object starts: at a named slot of a region, or at [x, y] inside it.
struct TaskPlacement {
    std::string object;
    std::string region;
    std::string slot;  // empty when placed by position
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
};

// One initial kitchen: the objects it has and where they stand. Objects of the scene not listed
// are left out of it.
struct TaskVariation {
    std::vector<TaskPlacement> placement;
};

struct Task {
    std::filesystem::path file;
    std::string id;           // file stem, e.g. "14_pourables_to_right_cupboard"
    std::string name;         // "Place all pourable objects in the right cupboard"
    std::string instruction;  // the goal in natural language, as given to the LLM planner
    std::string goal;         // the goal in the goal language (docs/goals.md)
    std::vector<TaskVariation> variations;
};

// Reads one task file and checks it against `scene`: every name known, every variation a valid
// kitchen and different from the others, the goal parseable. Throws InputError naming the file
// and the field ("variations[3].placement[1].slot").
Task loadTask(const std::filesystem::path& file, const KitchenScene& scene);
// Every *.json of `dir`, sorted by file name.
std::vector<Task> loadTaskSuite(const std::filesystem::path& dir, const KitchenScene& scene);
std::filesystem::path defaultTaskDir();

// The kitchen of one variation: `scene` with only the variation's objects, placed as it says.
// Throws InputError naming the task file and the variation when the objects overlap or stand on
// nothing.
KitchenScene variationScene(const KitchenScene& scene, const Task& task, int variation);
// The task's goal for a scene made by variationScene (throws InputError naming the task file
// when the goal names an object the variation left out).
Goal taskGoal(const KitchenScene& scene, const Task& task);

// The paper's plan length classes: short <= 2 actions, medium 3-7, long > 7.
enum class LengthClass { Short, Medium, Long };
LengthClass lengthClass(int actions);
const char* lengthClassName(LengthClass c);  // "short", "medium", "long"

}  // namespace sb
