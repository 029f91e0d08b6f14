// Building the low-level evaluation's random trials in the default kitchen.
#include "core/eval/low_level_trials.h"

#include <algorithm>
#include <string>

#include "core/sim/demonstrator.h"

namespace sb {
namespace {

// Trial positions keep this much room between an object's footprint and its region's sides,
// so that the open fingers fit beside it.
constexpr double kSideRoom = 0.05;

std::vector<int> regionsWhere(const KitchenScene& scene, bool (*keep)(const Region&)) {
    std::vector<int> out;
    for (std::size_t r = 0; r < scene.regions.size(); ++r)
        if (keep(scene.regions[r])) out.push_back(int(r));
    return out;
}

std::vector<int> objectsWhere(const KitchenScene& scene, bool (*keep)(const SceneObject&)) {
    std::vector<int> out;
    for (std::size_t o = 0; o < scene.objects.size(); ++o)
        if (keep(scene.objects[o])) out.push_back(int(o));
    return out;
}

int pickOne(Rng& rng, const std::vector<int>& from) { return from[rng.belowInt(int(from.size()))]; }

// A base position for `object` inside the region's whole area (not only its demo area).
Eigen::Vector2d sampleXy(Rng& rng, const KitchenScene& scene, int region, int object) {
    const Region& r = scene.regions[region];
    const double room = scene.objects[object].footprintRadius() + kSideRoom;
    const Eigen::Vector2d half = (0.5 * r.size.array() - room).max(0.0).matrix();
    return {r.center.x() + rng.uniform(-1, 1) * half.x(),
            r.center.y() + rng.uniform(-1, 1) * half.y()};
}

void clearRegion(const KitchenScene& scene, WorldState& s, int region) {
    for (std::size_t o = 0; o < s.objects.size(); ++o)
        if (regionOf(scene, s, int(o)) == region) s.objects[o].status = ObjectStatus::Absent;
}

// Stands the object upright at xy on the region's support; returns its grasp point.
Eigen::Vector3d standAt(const KitchenScene& scene, WorldState& s, int object, int region,
                        const Eigen::Vector2d& xy) {
    ObjectState& o = s.objects[object];
    o.status = ObjectStatus::Placed;
    o.pose = Pose();
    o.pose.position = Eigen::Vector3d(xy.x(), xy.y(), scene.regions[region].support);
    return o.pose.position + scene.objects[object].grasp;
}

TrialStep placeStep(const KitchenScene& scene, int object, int region, const Eigen::Vector2d& xy) {
    const Region& r = scene.regions[region];
    return {{SkillAction::Place, region},
            object,
            Eigen::Vector3d(xy.x(), xy.y(), releaseBottom(scene, r)) + scene.objects[object].grasp};
}

// The tool point while pouring with the object's mouth over xy, as the demonstrator holds it.
TrialStep pourStep(const KitchenScene& scene, int object, const Eigen::Vector2d& xy) {
    const SceneObject& obj = scene.objects[object];
    const Eigen::AngleAxisd tilt(kPourDegreesMean * M_PI / 180.0,
                                 scene.robot.home.orientation * Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d mouth = tilt * Eigen::Vector3d(0, 0, obj.shape.height() - obj.grasp.z());
    Eigen::Vector3d tcp =
        Eigen::Vector3d(xy.x(), xy.y(), releaseBottom(scene, scene.regions[scene.potRegion()])) +
        obj.grasp;
    tcp.head<2>() -= mouth.head<2>();
    tcp.z() += 0.01;
    return {{SkillAction::Pour, scene.potRegion()}, object, tcp};
}

// A pick from a random position of a random non-container region, in a world where that region
// holds only the object.
TrialStep pickFromAnywhere(Rng& rng, const KitchenScene& scene, WorldState& s, int object) {
    const int region =
        pickOne(rng, regionsWhere(scene, [](const Region& r) { return !r.container; }));
    clearRegion(scene, s, region);
    const Eigen::Vector3d grasp =
        standAt(scene, s, object, region, sampleXy(rng, scene, region, object));
    return {{SkillAction::Pick, region}, object, grasp};
}

// The back object of a cupboard, behind another one: move the front one onto a counter first.
void addRetrieve(const KitchenScene& scene, Rng& rng, const std::vector<int>& all, Trial& t) {
    const int cupboard = pickOne(
        rng, regionsWhere(scene, [](const Region& r) { return r.approach == Approach::Front; }));
    const int counter = pickOne(rng, regionsWhere(scene, [](const Region& r) {
                                    return !r.container && r.approach == Approach::Above;
                                }));
    const int back = pickOne(rng, all);
    std::vector<int> others = all;
    others.erase(std::find(others.begin(), others.end(), back));
    const int front = pickOne(rng, others);
    const Region& r = scene.regions[cupboard];
    clearRegion(scene, t.start, cupboard);
    clearRegion(scene, t.start, counter);
    const Eigen::Vector2d side(-r.inward.y(), r.inward.x());
    const double shift = rng.uniform(-0.02, 0.02);
    const Eigen::Vector2d backXy =
        r.slotPositions.at("back") + shift * side + rng.uniform(-0.01, 0.01) * r.inward;
    const Eigen::Vector2d frontXy =
        r.slotPositions.at("front") + shift * side + rng.uniform(-0.01, 0.01) * r.inward;
    const Eigen::Vector3d backGrasp = standAt(scene, t.start, back, cupboard, backXy);
    const Eigen::Vector3d frontGrasp = standAt(scene, t.start, front, cupboard, frontXy);
    t.steps.push_back({{SkillAction::Pick, cupboard}, front, frontGrasp});
    t.steps.push_back(placeStep(scene, front, counter, sampleXy(rng, scene, counter, front)));
    t.steps.push_back({{SkillAction::Pick, cupboard}, back, backGrasp});
}

// Alternately an ingredient into the pot and a pourable poured into it.
void addCook(const KitchenScene& scene, Rng& rng, int index, Trial& t) {
    const bool pour = index % 2 == 1;
    const std::vector<int> objects =
        pour ? objectsWhere(scene, [](const SceneObject& o) { return o.has("pourable"); })
             : objectsWhere(scene, [](const SceneObject& o) {
                   return o.has("ingredient") && !o.has("pourable");
               });
    const int object = pickOne(rng, objects);
    t.steps.push_back(pickFromAnywhere(rng, scene, t.start, object));
    const int pot = scene.potRegion();
    const Eigen::Vector2d xy = sampleXy(rng, scene, pot, object);
    t.steps.push_back(pour ? pourStep(scene, object, xy) : placeStep(scene, object, pot, xy));
}

}  // namespace

Trial makeTrial(const KitchenScene& scene, LowLevelTask task, Rng& rng, int index) {
    Trial t;
    t.start = initialState(scene);
    const std::vector<int> all = objectsWhere(scene, [](const SceneObject&) { return true; });
    switch (task) {
        case LowLevelTask::PickUp:
            t.steps.push_back(pickFromAnywhere(rng, scene, t.start, pickOne(rng, all)));
            break;
        case LowLevelTask::Place: {
            const int region =
                pickOne(rng, regionsWhere(scene, [](const Region& r) { return !r.container; }));
            const int object = pickOne(rng, all);
            clearRegion(scene, t.start, region);
            holdAtHome(scene, t.start, object);
            t.steps.push_back(
                placeStep(scene, object, region, sampleXy(rng, scene, region, object)));
            break;
        }
        case LowLevelTask::Retrieve:
            addRetrieve(scene, rng, all, t);
            break;
        case LowLevelTask::Cook:
            addCook(scene, rng, index, t);
            break;
    }
    return t;
}

}  // namespace sb
