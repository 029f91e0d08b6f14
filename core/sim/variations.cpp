// Making variations of an authored demonstration and keeping those that still work.
#include "core/sim/variations.h"

#include <algorithm>
#include <cmath>

#include "core/sim/demonstrator.h"
#include "core/util/diagnostic.h"
#include "core/util/rng.h"

namespace sb {
namespace {

constexpr int kPlacementTries = 30;  // samples for a free spot before a try gives up

// The objects keys are relative to, in scene order.
std::vector<int> movedObjects(const KitchenScene& scene, const AuthoredDemo& demo) {
    std::vector<int> out;
    for (const Keyframe& k : demo.keys) {
        const int o = k.object.empty() ? -1 : scene.findObject(k.object);
        if (o >= 0 && std::find(out.begin(), out.end(), o) == out.end()) out.push_back(o);
    }
    std::sort(out.begin(), out.end());
    return out;
}

// The scene with every moved object at a new free spot in its region's demo area; false when
// one found no spot (`why` says which).
bool placeObjects(const KitchenScene& scene, const std::vector<int>& moved, Rng& rng,
                  KitchenScene& out, std::string& why) {
    out = scene;
    CollisionWorld world(out);
    for (const Placement& p : out.initial) {
        const bool moving = std::find(moved.begin(), moved.end(), p.object) != moved.end();
        if (!moving && !p.held) world.setObject(p.object, &p.pose);
    }
    const WorldState start = initialState(scene);
    for (const int o : moved) {
        const int r = regionOf(scene, start, o);
        if (r < 0) {
            why = "'" + scene.objects[o].name + "' stands in no region, so it is not moved";
            return false;
        }
        const Region& region = scene.regions[r];
        Placement& p = out.initial[static_cast<std::size_t>(o)];
        bool placed = false;
        for (int k = 0; k < kPlacementTries && !placed; ++k) {
            p.pose.position.x() =
                region.demoCenter.x() + rng.uniform(-0.5, 0.5) * region.demoSize.x();
            p.pose.position.y() =
                region.demoCenter.y() + rng.uniform(-0.5, 0.5) * region.demoSize.y();
            placed = !world.objectHit(o, p.pose.isometry());
        }
        if (!placed) {
            why = "no free spot for " + scene.objects[o].name + " in " + region.name;
            return false;
        }
        world.setObject(o, &p.pose);
    }
    return true;
}

// What keeps the run from the authored effect, or "" when it has it.
std::string effectMiss(const KitchenScene& scene, const ExecutionTrace& authored,
                       const ExecutionTrace& run) {
    if (!run.success) {  // "t=4.00 step 80: gripper collides with potato": the what, not when
        const std::size_t colon = run.failure.find(": ");
        return colon == std::string::npos ? run.failure : run.failure.substr(colon + 2);
    }
    const auto keep = [](const Fact& f) { return f.predicate != Predicate::Blocked; };
    const SymbolicState after = symbolicState(scene, run.after);
    for (const Fact& f : authored.diff.added) {
        if (keep(f) && !after.holds(f)) return factText(scene, f) + " did not happen";
    }
    for (const Fact& f : authored.diff.removed) {
        if (keep(f) && after.holds(f)) return factText(scene, f) + " still holds";
    }
    return "";
}

}  // namespace

std::string VariationReport::summary() const {
    std::string out = "kept " + std::to_string(kept.size()) + " of " + std::to_string(tries) +
                      (tries == 1 ? " try" : " tries");
    std::vector<std::pair<std::string, int>> reasons(rejected.begin(), rejected.end());
    std::stable_sort(reasons.begin(), reasons.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    for (std::size_t i = 0; i < reasons.size(); ++i) {
        out += (i == 0 ? "; rejected: " : ", ") + std::to_string(reasons[i].second) + " " +
               reasons[i].first;
    }
    if (stopped) out += " (stopped)";
    return out;
}

VariationReport makeVariations(const KitchenScene& scene, const AuthoredDemo& demo,
                               const ExecutionTrace& authored, const VariationOptions& options,
                               const VariationProgress& progress, std::stop_token stop) {
    if (!authored.success) throw Error("the authored demonstration fails: " + authored.failure);
    VariationReport report;
    const std::vector<int> moved = movedObjects(scene, demo);
    for (const int o : moved) report.moved.push_back(scene.objects[o].name);
    if (moved.empty() && options.noise <= 0.0) {
        throw Error("nothing to vary: no key is relative to an object, and there is no noise");
    }
    const int tries = options.tries > 0 ? options.tries : 5 * options.count;
    Rng rng(options.seed);
    while (static_cast<int>(report.kept.size()) < options.count && report.tries < tries) {
        if (stop.stop_requested()) {
            report.stopped = true;
            break;
        }
        ++report.tries;
        SceneDemo variation;
        std::string why;
        if (placeObjects(scene, moved, rng, variation.scene, why)) {
            CollisionWorld world(variation.scene);
            const WorldState start = initialState(variation.scene);
            variation.trajectory = authoredTrajectory(variation.scene, start, demo);
            for (EeSample& s : variation.trajectory.samples) {
                for (int a = 0; a < 3; ++a) s.position[a] += options.noise * rng.normal();
            }
            ExecutionTrace run = execute(variation.scene, world, start, variation.trajectory);
            if (!demo.label.empty()) {
                requireEffect(variation.scene, *parseSkillLabel(scene, demo.label), run);
            }
            why = effectMiss(variation.scene, authored, run);
        }
        if (why.empty()) {
            report.kept.push_back(std::move(variation));
        } else {
            ++report.rejected[why];
        }
        if (progress) progress(report.tries, static_cast<int>(report.kept.size()));
    }
    return report;
}

}  // namespace sb
