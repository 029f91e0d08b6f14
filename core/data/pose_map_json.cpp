// The pose map's names (units, orientation forms) and its JSON form: written, parsed, loaded.
#include "core/data/pose_map.h"
#include "core/data/pose_map_parts.h"
#include "core/util/json_fields.h"
#include "core/util/text_file.h"

namespace sb {
namespace {

using nlohmann::json;

template <typename E>
struct Named {
    E value;
    const char* name;
};

constexpr Named<LengthUnit> kLengthUnits[] = {
    {LengthUnit::Metre, "m"}, {LengthUnit::Centimetre, "cm"}, {LengthUnit::Millimetre, "mm"}};
constexpr Named<TimeUnit> kTimeUnits[] = {{TimeUnit::Second, "s"},
                                          {TimeUnit::Millisecond, "ms"},
                                          {TimeUnit::Microsecond, "us"},
                                          {TimeUnit::Nanosecond, "ns"}};
constexpr Named<OrientationForm> kForms[] = {
    {OrientationForm::None, "none"},          {OrientationForm::QuatXyzw, "quat-xyzw"},
    {OrientationForm::QuatWxyz, "quat-wxyz"}, {OrientationForm::RpyRad, "rpy-rad"},
    {OrientationForm::RpyDeg, "rpy-deg"},     {OrientationForm::RotationVector, "rotvec"}};

template <typename E, std::size_t N>
std::optional<E> valueNamed(const Named<E> (&table)[N], const std::string& name) {
    for (const Named<E>& n : table)
        if (name == n.name) return n.value;
    return std::nullopt;
}

template <typename E, std::size_t N>
std::string nameIn(const Named<E> (&table)[N], E value) {
    for (const Named<E>& n : table)
        if (n.value == value) return n.name;
    return "?";
}

template <typename E, std::size_t N>
std::string choices(const Named<E> (&table)[N]) {
    std::string out;
    for (const Named<E>& n : table) out += (out.empty() ? "" : ", ") + std::string(n.name);
    return out;
}

}  // namespace

std::optional<LengthUnit> lengthUnitNamed(const std::string& name) {
    return valueNamed(kLengthUnits, name);
}
std::optional<TimeUnit> timeUnitNamed(const std::string& name) {
    return valueNamed(kTimeUnits, name);
}
std::optional<OrientationForm> orientationFormNamed(const std::string& name) {
    return valueNamed(kForms, name);
}
std::string nameOf(LengthUnit unit) { return nameIn(kLengthUnits, unit); }
std::string nameOf(TimeUnit unit) { return nameIn(kTimeUnits, unit); }
std::string nameOf(OrientationForm form) { return nameIn(kForms, form); }

json poseMapSpecJson(const PoseMapSpec& spec) {
    json j = json::object();
    if (!spec.position.empty() || spec.positionUnit) {
        json& p = j["position"] = json::object();
        if (!spec.position.empty()) p["columns"] = spec.position;
        if (spec.positionUnit) p["unit"] = nameOf(*spec.positionUnit);
    }
    if (spec.orientationForm || !spec.orientation.empty() || spec.fixedOrientation) {
        json& o = j["orientation"] = json::object();
        if (spec.orientationForm) o["form"] = nameOf(*spec.orientationForm);
        if (!spec.orientation.empty()) o["columns"] = spec.orientation;
        if (spec.fixedOrientation) o["fixed"] = xyzw(*spec.fixedOrientation);
    }
    if (spec.gripper && spec.gripper->empty()) {
        j["gripper"] = nullptr;
    } else if (spec.gripper || spec.gripperOpen || spec.gripperClosed) {
        json& g = j["gripper"] = json::object();
        if (spec.gripper) g["column"] = *spec.gripper;
        if (spec.gripperOpen) g["open"] = *spec.gripperOpen;
        if (spec.gripperClosed) g["closed"] = *spec.gripperClosed;
    }
    if (spec.timeUnit) j["time"] = {{"unit", nameOf(*spec.timeUnit)}};
    if (spec.frameTranslation || spec.frameRotation) {
        json& f = j["frame"] = json::object();
        if (spec.frameTranslation) {
            const Eigen::Vector3d& t = *spec.frameTranslation;
            f["translation"] = {t.x(), t.y(), t.z()};
        }
        if (spec.frameRotation) f["rotation"] = xyzw(*spec.frameRotation);
    }
    if (!spec.drop.empty()) j["drop"] = spec.drop;
    return j;
}

PoseMapSpec poseMapSpecOf(const PoseMap& map) {
    PoseMapSpec spec;
    spec.position = map.position;
    spec.positionUnit = map.positionUnit;
    spec.orientationForm = map.orientationForm;
    spec.orientation = map.orientation;
    if (!map.hasOrientation()) spec.fixedOrientation = map.fixedOrientation;
    spec.gripper = map.gripper;
    if (map.hasGripper())
        spec.gripperOpen = map.gripperOpen, spec.gripperClosed = map.gripperClosed;
    spec.timeUnit = map.timeUnit;
    spec.frameTranslation = map.frameTranslation;
    spec.frameRotation = map.frameRotation;
    spec.drop = map.dropped;
    return spec;
}

json poseMapJson(const PoseMap& map) {
    json j = poseMapSpecJson(poseMapSpecOf(map));
    j["time"]["columns"] = map.time;
    j["time"]["otherClocks"] = map.otherClocks;
    j["plain"] = map.plain;
    j["detected"] = map.detected;
    return j;
}

namespace {

std::vector<std::string> names(const JsonFields& f, const std::string& key, std::size_t n1,
                               std::size_t n2) {
    std::vector<std::string> out = f.texts(key);
    if (out.size() != n1 && out.size() != n2) {
        f.fail(key, "expected " + std::to_string(n1) +
                        (n2 != n1 ? " or " + std::to_string(n2) : std::string()) +
                        " column names, found " + std::to_string(out.size()));
    }
    return out;
}

Eigen::Quaterniond unitQuaternion(const JsonFields& f, const std::string& key) {
    const Eigen::Quaterniond q = quat(f.numbers(key, 4));
    if (std::abs(q.norm() - 1.0) > 1e-3) {
        f.fail(key, "not a unit quaternion (norm " + formatNumber(q.norm()) +
                        "); give x, y, z, w with x^2 + y^2 + z^2 + w^2 = 1");
    }
    return q.normalized();
}

template <typename E, std::size_t N>
E word(const JsonFields& f, const std::string& key, const Named<E> (&table)[N]) {
    const std::string text = f.text(key);
    const auto v = valueNamed(table, text);
    if (!v) f.fail(key, "unknown value '" + text + "'; expected one of " + choices(table));
    return *v;
}

}  // namespace

PoseMapSpec parsePoseMapSpec(const json& j, const std::filesystem::path& file,
                             const std::string& path) {
    const JsonFields f(j, path, file);
    PoseMapSpec spec;
    if (f.has("position")) {
        const JsonFields p = f.child("position");
        if (p.has("columns")) spec.position = names(p, "columns", 3, 3);
        if (p.has("unit")) spec.positionUnit = word(p, "unit", kLengthUnits);
    }
    if (f.has("orientation")) {
        const JsonFields o = f.child("orientation");
        if (o.has("form")) spec.orientationForm = word(o, "form", kForms);
        if (o.has("columns")) {
            spec.orientation = names(o, "columns", 3, 4);
            const int want = formWidth(spec.orientationForm.value_or(OrientationForm::QuatXyzw));
            if (int(spec.orientation.size()) != want)
                o.fail("columns",
                       "the form " +
                           nameOf(spec.orientationForm.value_or(OrientationForm::QuatXyzw)) +
                           " takes " + std::to_string(want) + " columns");
        }
        if (o.has("fixed")) spec.fixedOrientation = unitQuaternion(o, "fixed");
    }
    if (f.has("gripper")) {
        if (f.at("gripper").is_null()) {
            spec.gripper = "";
        } else {
            const JsonFields g = f.child("gripper");
            if (g.has("column")) spec.gripper = g.text("column");
            if (g.has("open")) spec.gripperOpen = g.number("open");
            if (g.has("closed")) spec.gripperClosed = g.number("closed");
            if (spec.gripperOpen && spec.gripperClosed && *spec.gripperOpen == *spec.gripperClosed)
                g.fail("open", "open and closed must differ");
        }
    }
    if (f.has("time")) {
        const JsonFields t = f.child("time");
        if (t.has("unit")) spec.timeUnit = word(t, "unit", kTimeUnits);
    }
    if (f.has("frame")) {
        const JsonFields fr = f.child("frame");
        if (fr.has("translation")) spec.frameTranslation = fr.vec3("translation");
        if (fr.has("rotation")) spec.frameRotation = unitQuaternion(fr, "rotation");
    }
    if (f.has("drop")) spec.drop = f.texts("drop");
    return spec;
}

PoseMap parsePoseMap(const json& j, const std::filesystem::path& file, const std::string& path) {
    const PoseMapSpec spec = parsePoseMapSpec(j, file, path);
    const JsonFields f(j, path, file);
    PoseMap map;
    map.position = spec.position;
    map.positionUnit = spec.positionUnit.value_or(LengthUnit::Metre);
    map.orientationForm = spec.orientationForm.value_or(OrientationForm::None);
    map.orientation = spec.orientation;
    map.fixedOrientation = spec.fixedOrientation;
    map.gripper = spec.gripper.value_or("");
    map.gripperOpen = spec.gripperOpen.value_or(1.0);
    map.gripperClosed = spec.gripperClosed.value_or(0.0);
    map.timeUnit = spec.timeUnit.value_or(TimeUnit::Second);
    if (f.has("time")) {
        const JsonFields t = f.child("time");
        map.time = t.text("columns");
        if (t.has("otherClocks")) map.otherClocks = t.texts("otherClocks");
    }
    map.frameTranslation = spec.frameTranslation.value_or(Eigen::Vector3d::Zero());
    map.frameRotation = spec.frameRotation.value_or(Eigen::Quaterniond::Identity());
    map.dropped = spec.drop;
    if (f.has("plain")) map.plain = f.texts("plain");
    if (f.has("detected")) map.detected = f.texts("detected");
    if (int(map.orientation.size()) != formWidth(map.orientationForm))
        f.fail("orientation", "the columns do not match the form " + nameOf(map.orientationForm));
    return map;
}

PoseMapSpec loadPoseMapSpec(const std::filesystem::path& file) {
    return parsePoseMapSpec(parseJson(readWholeFile(file), file), file);
}

}  // namespace sb
