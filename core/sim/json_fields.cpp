// Typed JSON field access for the scene reader.
#include "core/sim/json_fields.h"

#include <cmath>

#include "core/data/diagnostic.h"
#include "core/data/text_file.h"

namespace sb {

using nlohmann::json;

JsonFields::JsonFields(const json& obj, std::string path, const std::filesystem::path& file)
    : obj_(obj), path_(std::move(path)), file_(file) {
    if (!obj_.is_object()) fail("", "expected an object, found " + jsonTypeName(obj_));
}

void JsonFields::fail(const std::string& key, const std::string& message) const {
    failAt(file_, 0, 0, message, where(key));
}

std::string JsonFields::where(const std::string& key) const {
    if (key.empty()) return path_;
    return path_.empty() ? key : path_ + "." + key;
}

std::string JsonFields::jsonTypeNameOf(const json& v) { return jsonTypeName(v); }

const json& JsonFields::at(const std::string& key) const {
    if (!obj_.contains(key)) fail(key, "missing field");
    return obj_.at(key);
}

JsonFields JsonFields::child(const std::string& key) const {
    return JsonFields(at(key), where(key), file_);
}

std::string JsonFields::text(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_string()) fail(key, "expected a string, found " + jsonTypeName(v));
    return v.get<std::string>();
}

double JsonFields::number(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_number()) fail(key, "expected a number, found " + jsonTypeName(v));
    return v.get<double>();
}

double JsonFields::numberOr(const std::string& key, double fallback) const {
    return has(key) ? number(key) : fallback;
}

double JsonFields::positive(const std::string& key) const {
    const double d = number(key);
    if (d <= 0.0) fail(key, "must be greater than 0");
    return d;
}

bool JsonFields::flagOr(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    const json& v = at(key);
    if (!v.is_boolean()) fail(key, "expected true or false, found " + jsonTypeName(v));
    return v.get<bool>();
}

std::vector<double> JsonFields::numbers(const std::string& key, int n) const {
    const json& v = at(key);
    const std::string expected = "expected an array of " + std::to_string(n) + " numbers";
    if (!v.is_array() || static_cast<int>(v.size()) != n) fail(key, expected);
    std::vector<double> out;
    for (int i = 0; i < n; ++i) {
        if (!v[i].is_number()) fail(key, expected);
        out.push_back(v[i].get<double>());
    }
    return out;
}

Eigen::Vector2d JsonFields::vec2(const std::string& key) const {
    const std::vector<double> v = numbers(key, 2);
    return {v[0], v[1]};
}

Eigen::Vector3d JsonFields::vec3(const std::string& key) const {
    const std::vector<double> v = numbers(key, 3);
    return {v[0], v[1], v[2]};
}

Eigen::Vector3d JsonFields::positiveVec3(const std::string& key) const {
    const Eigen::Vector3d v = vec3(key);
    if (v.minCoeff() <= 0.0) fail(key, "every extent must be greater than 0");
    return v;
}

Color JsonFields::color(const std::string& key, Color fallback) const {
    if (!has(key)) return fallback;
    const json& v = at(key);
    Color c{};
    if (v.is_string()) {
        const std::string s = v.get<std::string>();
        const bool ok = s.size() == 7 && s[0] == '#' &&
                        s.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos;
        if (!ok) fail(key, "expected \"#rrggbb\" or [r, g, b], found \"" + s + "\"");
        for (int i = 0; i < 3; ++i) {
            c[i] = static_cast<float>(std::stoi(s.substr(1 + 2 * i, 2), nullptr, 16)) / 255.0F;
        }
        return c;
    }
    const std::vector<double> rgb = numbers(key, 3);
    for (int i = 0; i < 3; ++i) {
        if (rgb[i] < 0.0 || rgb[i] > 1.0) fail(key, "components must be in [0, 1]");
        c[i] = static_cast<float>(rgb[i]);
    }
    return c;
}

Shape JsonFields::shape() const {
    const std::string kind = text("shape");
    Shape s;
    if (kind == "box") {
        s.kind = ShapeKind::Box;
        s.size = positiveVec3("size");
    } else if (kind == "cylinder") {
        s.kind = ShapeKind::Cylinder;
        const double r = positive("radius");
        s.size = Eigen::Vector3d(2.0 * r, 2.0 * r, positive("height"));
    } else {
        fail("shape", "unknown shape '" + kind + "' (known: box, cylinder)");
    }
    return s;
}

Eigen::Quaterniond yawRotation(double degrees) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
}

Pose JsonFields::pose() const {
    Pose p;
    p.position = vec3("position");
    if (has("orientation")) {
        const std::vector<double> q = numbers("orientation", 4);
        if (std::abs(q[0]) + std::abs(q[1]) + std::abs(q[2]) + std::abs(q[3]) < 1e-9)
            fail("orientation", "quaternion [x, y, z, w] must not be zero");
        p.orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
    } else {
        p.orientation = yawRotation(numberOr("yaw", 0.0));
    }
    return p;
}

}  // namespace sb
