// Colours, shapes and poses in scene files.
#include "core/sim/json_fields.h"

#include <cmath>

namespace sb {

using nlohmann::json;

Color colorField(const JsonFields& f, const std::string& key, Color fallback) {
    if (!f.has(key)) return fallback;
    const json& v = f.at(key);
    Color c{};
    if (v.is_string()) {
        const std::string s = v.get<std::string>();
        const bool ok = s.size() == 7 && s[0] == '#' &&
                        s.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos;
        if (!ok) f.fail(key, "expected \"#rrggbb\" or [r, g, b], found \"" + s + "\"");
        for (int i = 0; i < 3; ++i) {
            c[i] = static_cast<float>(std::stoi(s.substr(1 + 2 * i, 2), nullptr, 16)) / 255.0F;
        }
        return c;
    }
    const std::vector<double> rgb = f.numbers(key, 3);
    for (int i = 0; i < 3; ++i) {
        if (rgb[i] < 0.0 || rgb[i] > 1.0) f.fail(key, "components must be in [0, 1]");
        c[i] = static_cast<float>(rgb[i]);
    }
    return c;
}

Shape shapeField(const JsonFields& f) {
    const std::string kind = f.text("shape");
    Shape s;
    if (kind == "box") {
        s.kind = ShapeKind::Box;
        s.size = f.positiveVec3("size");
    } else if (kind == "cylinder") {
        s.kind = ShapeKind::Cylinder;
        const double r = f.positive("radius");
        s.size = Eigen::Vector3d(2.0 * r, 2.0 * r, f.positive("height"));
    } else {
        f.fail("shape", "unknown shape '" + kind + "' (known: box, cylinder)");
    }
    return s;
}

Eigen::Quaterniond yawRotation(double degrees) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
}

Pose poseField(const JsonFields& f) {
    Pose p;
    p.position = f.vec3("position");
    if (f.has("orientation")) {
        const std::vector<double> q = f.numbers("orientation", 4);
        if (std::abs(q[0]) + std::abs(q[1]) + std::abs(q[2]) + std::abs(q[3]) < 1e-9)
            f.fail("orientation", "quaternion [x, y, z, w] must not be zero");
        p.orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
    } else {
        p.orientation = yawRotation(f.numberOr("yaw", 0.0));
    }
    return p;
}

}  // namespace sb
