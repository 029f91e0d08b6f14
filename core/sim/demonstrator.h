// The scripted kitchen demonstrator: seeded demonstrations of the ten skills, and writing them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/sim/execution.h"
#include "core/sim/scene.h"
#include "core/sim/trajectory.h"
#include "core/sim/world_state.h"

namespace sb {

enum class SkillAction { Pick, Place, Pour };

// A skill is an action at a region; skills are not object-specific.
struct SkillSpec {
    SkillAction action = SkillAction::Pick;
    int region = -1;

    bool operator==(const SkillSpec&) const = default;
};

// "pick", "place", "pour".
const char* actionName(SkillAction action);
// "pick(left cupboard)", "place(pot)", "pour(pot)".
std::string skillLabel(const KitchenScene& scene, const SkillSpec& skill);
// The inverse of skillLabel; nullopt for unknown actions or regions, or pick/pour where the
// scene cannot do them (pick from the pot, pour anywhere but the pot).
std::optional<SkillSpec> parseSkillLabel(const KitchenScene& scene, const std::string& label);
// The labels of kitchenSkills, comma-separated: what an error about an unknown skill lists.
std::string skillList(const KitchenScene& scene);
// Pick from and place at every non-container region, then pour into and place into the pot:
// the paper's ten skills for the default kitchen.
std::vector<SkillSpec> kitchenSkills(const KitchenScene& scene);

struct DemoOptions {
    int samples = 200;   // per demonstration
    double rate = 20.0;  // samples per second
    double noise = 0.0;  // standard deviation (m) of Gaussian noise added to x, y, z
};

struct GeneratedDemo {
    SkillSpec skill;
    std::string label;
    int object = -1;          // the object picked, placed or poured
    Eigen::Vector3d target;   // world: grasp point (pick) or object base position (place, pour)
    WorldState start;         // the world the demo was generated for
    EeTrajectory trajectory;  // base frame, home to home
};

// One demonstration; the same (scene, skill, seed, options) always gives the same demo. The
// object and its position (pick) or the target position (place, pour) are sampled inside the
// region's demo area. Throws sb::Error for a skill the scene cannot do.
GeneratedDemo generateDemo(const KitchenScene& scene, const SkillSpec& skill, std::uint64_t seed,
                           const DemoOptions& options = {});

// perSkill demos of each skill, in skill order. Demo k of a skill depends only on the seed, the
// skill's label and k, so asking for fewer skills leaves the others' demos unchanged.
std::vector<GeneratedDemo> generateDemos(const KitchenScene& scene,
                                         const std::vector<SkillSpec>& skills, int perSkill,
                                         std::uint64_t seed, const DemoOptions& options = {});

// Writes dir/demo_000.csv ... (demos in an order shuffled by the seed, so names reveal nothing),
// each with its scene beside it (demo_000.scene.json: `scene` with the objects where that demo's
// world had them), and dir/labels.json (file stem -> skill label, for evaluation only). Creates
// dir. Returns the file stem given to each demo, in the order of `demos`. Throws
// std::runtime_error on disk errors.
std::vector<std::string> writeDemoDataset(const std::filesystem::path& dir,
                                          const KitchenScene& scene,
                                          const std::vector<GeneratedDemo>& demos,
                                          std::uint64_t seed);

// A demonstration with the scene it was made in (the objects where it found them).
struct SceneDemo {
    KitchenScene scene;
    EeTrajectory trajectory;
};

// Adds the demos to the dataset folder `dir` (created if missing) under the next free names
// (demo_NNN.csv and demo_NNN.scene.json), and, with a label, records it for them in
// dir/labels.json. Returns the new names. Throws std::runtime_error on disk errors, InputError
// for a labels.json there that cannot be read.
std::vector<std::string> addDemosToDataset(const std::filesystem::path& dir,
                                           const std::vector<SceneDemo>& demos,
                                           const std::string& label);

// Where a demonstration's scene is kept: demo_000.csv -> demo_000.scene.json.
std::filesystem::path demoScenePath(const std::filesystem::path& trajectory);
// The scene a demonstration (or a keyframes file) runs in: its own when it has one, else the
// built-in kitchen.
std::filesystem::path demoSceneOrDefault(const std::filesystem::path& trajectory);

// The built-in dataset a new user starts from: perSkill demos of each skill of the default
// kitchen, written by writeDemoDataset. Throws InputError (bad scene) or std::runtime_error.
void writeKitchenDataset(const std::filesystem::path& dir, int perSkill, std::uint64_t seed);

// Facts that must hold after a skill ran on `object`: pick -> holding; place -> at the region
// (in the pot for the container) and hand-empty; pour -> poured and still holding.
std::vector<Fact> skillEffect(const KitchenScene& scene, const SkillSpec& skill, int object);

// What keeps a run from `before` to `after` from having the skill's effect, one line per fact
// that does not hold ("holding(salt)"); empty when it had it. The object is the one held after a
// pick, the one held before a place or a pour.
std::vector<std::string> missingEffect(const KitchenScene& scene, const SkillSpec& skill,
                                       const WorldState& before, const WorldState& after);

// Fails a successful trace whose run lacks the skill's effect ("after the last sample: pick(left
// cupboard) did not happen: holding(salt) does not hold"), so it does not read as a success.
void requireEffect(const KitchenScene& scene, const SkillSpec& skill, ExecutionTrace& trace);

// Where the demonstrator lets go: z of a held object's bottom when a place at (or a pour into)
// region r releases (or tips) it, just above the support or above the pot's rim. Planners aim
// their place and pour targets the same way.
double releaseBottom(const KitchenScene& scene, const Region& r);
// The middle of the demonstrator's pour tilts (degrees about the gripper's approach axis).
constexpr double kPourDegreesMean = 107.5;

// The world a replay of this trajectory (base frame, as the demonstrator writes it) starts from.
// A trajectory that starts with the gripper open starts from the initial world. One that starts
// closed is a place or a pour, so it starts holding an object at home as the demonstrator's do:
// the first object a place at the region where the gripper opens can use, or, when it never
// opens, the first object a pour can use; the region it places at is cleared first.
WorldState replayStart(const KitchenScene& scene, const EeTrajectory& trajectory);

}  // namespace sb
