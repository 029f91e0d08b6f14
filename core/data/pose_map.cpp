// The pose map's conversions (log units <-> pose channels) and its description; its names and
// JSON form are in pose_map_json.cpp.
#include "core/data/pose_map.h"
#include "core/data/pose_map_parts.h"

#include <algorithm>
#include <cmath>

#include "core/util/number_text.h"
#include "core/util/text_file.h"

namespace sb {

int formWidth(OrientationForm form) {
    switch (form) {
        case OrientationForm::None:
            return 0;
        case OrientationForm::QuatXyzw:
        case OrientationForm::QuatWxyz:
            return 4;
        default:
            return 3;
    }
}

Eigen::Quaterniond quat(const std::vector<double>& xyzw) {
    return Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
}

std::vector<double> xyzw(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }

namespace {

int columnIndex(const std::vector<std::string>& columns, const std::string& name) {
    return int(std::find(columns.begin(), columns.end(), name) - columns.begin());
}

// Fixed axes X, then Y, then Z (ROS's roll-pitch-yaw): R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Quaterniond fromRpy(double roll, double pitch, double yaw) {
    return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

Eigen::Vector3d toRpy(const Eigen::Quaterniond& q) {
    const Eigen::Matrix3d r = q.toRotationMatrix();
    const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

// The orientation of one sample in the data frame; `bad` names the column at fault.
std::optional<Eigen::Quaterniond> readOrientation(OrientationForm form, const double* v, int& bad) {
    for (int i = 0; i < formWidth(form); ++i) {
        if (!std::isfinite(v[i])) {
            bad = i;
            return std::nullopt;
        }
    }
    const double deg = M_PI / 180.0;
    switch (form) {
        case OrientationForm::QuatXyzw:
        case OrientationForm::QuatWxyz: {
            Eigen::Quaterniond q = form == OrientationForm::QuatXyzw
                                       ? Eigen::Quaterniond(v[3], v[0], v[1], v[2])
                                       : Eigen::Quaterniond(v[0], v[1], v[2], v[3]);
            if (q.norm() < 1e-9) {
                bad = form == OrientationForm::QuatXyzw ? 3 : 0;
                return std::nullopt;
            }
            return q.normalized();
        }
        case OrientationForm::RpyRad:
            return fromRpy(v[0], v[1], v[2]);
        case OrientationForm::RpyDeg:
            return fromRpy(v[0] * deg, v[1] * deg, v[2] * deg);
        case OrientationForm::RotationVector: {
            const Eigen::Vector3d r(v[0], v[1], v[2]);
            const double angle = r.norm();
            if (angle < 1e-12) return Eigen::Quaterniond::Identity();
            return Eigen::Quaterniond(Eigen::AngleAxisd(angle, r / angle));
        }
        case OrientationForm::None:
            break;
    }
    return Eigen::Quaterniond::Identity();
}

void writeOrientation(OrientationForm form, const Eigen::Quaterniond& q, double* out) {
    switch (form) {
        case OrientationForm::QuatXyzw:
            out[0] = q.x(), out[1] = q.y(), out[2] = q.z(), out[3] = q.w();
            return;
        case OrientationForm::QuatWxyz:
            out[0] = q.w(), out[1] = q.x(), out[2] = q.y(), out[3] = q.z();
            return;
        case OrientationForm::RpyRad:
        case OrientationForm::RpyDeg: {
            const Eigen::Vector3d rpy =
                toRpy(q) * (form == OrientationForm::RpyDeg ? 180.0 / M_PI : 1.0);
            for (int i = 0; i < 3; ++i) out[i] = rpy[i];
            return;
        }
        case OrientationForm::RotationVector: {
            const Eigen::AngleAxisd aa(q.w() < 0 ? Eigen::Quaterniond(-q.coeffs()) : q);
            const Eigen::Vector3d r = aa.axis() * aa.angle();
            for (int i = 0; i < 3; ++i) out[i] = r[i];
            return;
        }
        case OrientationForm::None:
            return;
    }
}

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ",") + n;
    return out;
}

// One warning when the gripper's values [lo, hi] leave [closed, open] by more than 10 % of its
// travel: the map's ends are likely wrong.
void warnGripperRange(const PoseMap& map, double lo, double hi, const std::filesystem::path& file,
                      std::vector<Diagnostic>& problems) {
    const double slack = 0.1 * std::abs(map.gripperOpen - map.gripperClosed);
    if (lo >= std::min(map.gripperOpen, map.gripperClosed) - slack &&
        hi <= std::max(map.gripperOpen, map.gripperClosed) + slack)
        return;
    Diagnostic w;
    w.severity = Severity::Warning;
    w.file = file;
    w.field = map.gripper;
    w.message = "gripper values " + formatNumber(lo) + ".." + formatNumber(hi) +
                " leave closed=" + formatNumber(map.gripperClosed) +
                " .. open=" + formatNumber(map.gripperOpen) + " by more than 10 %";
    problems.push_back(std::move(w));
}

}  // namespace

bool PoseMapSpec::empty() const { return poseMapSpecJson(*this).empty(); }

const std::vector<std::string>& poseChannelNames() {
    static const std::vector<std::string> kNames = {"x",  "y",  "z",  "qx",
                                                    "qy", "qz", "qw", "gripper"};
    return kNames;
}

PoseLayout poseLayout(const std::vector<std::string>& channels, const PoseMap* map) {
    PoseLayout layout;
    auto run = [&](std::size_t first, std::size_t count) {
        const int at = columnIndex(channels, poseChannelNames()[first]);
        if (at + int(count) > int(channels.size())) return -1;
        for (std::size_t k = 1; k < count; ++k)
            if (channels[std::size_t(at) + k] != poseChannelNames()[first + k]) return -1;
        return at;
    };
    layout.position = run(0, 3);
    layout.orientation = run(3, 4);
    layout.gripper = run(7, 1);
    if (map) layout.fixedOrientation = map->fixedOrientation;
    return layout;
}

std::vector<std::string> convertedChannels(const PoseMap& map) {
    const auto& names = poseChannelNames();
    std::vector<std::string> out;
    if (map.hasPosition()) out.insert(out.end(), names.begin(), names.begin() + 3);
    if (map.hasOrientation()) out.insert(out.end(), names.begin() + 3, names.begin() + 7);
    if (map.hasGripper()) out.push_back(names[7]);
    out.insert(out.end(), map.plain.begin(), map.plain.end());
    return out;
}

std::vector<std::string> sourceColumns(const PoseMap& map) {
    std::vector<std::string> out = map.position;
    out.insert(out.end(), map.orientation.begin(), map.orientation.end());
    if (map.hasGripper()) out.push_back(map.gripper);
    out.insert(out.end(), map.plain.begin(), map.plain.end());
    return out;
}

double secondsPer(TimeUnit unit) {
    switch (unit) {
        case TimeUnit::Millisecond:
            return 1e-3;
        case TimeUnit::Microsecond:
            return 1e-6;
        case TimeUnit::Nanosecond:
            return 1e-9;
        case TimeUnit::Second:
            break;
    }
    return 1.0;
}

double metresPer(LengthUnit unit) {
    switch (unit) {
        case LengthUnit::Centimetre:
            return 0.01;
        case LengthUnit::Millimetre:
            return 0.001;
        case LengthUnit::Metre:
            break;
    }
    return 1.0;
}

Eigen::MatrixXd toPoseChannels(const PoseMap& map, const std::vector<std::string>& columns,
                               const Eigen::MatrixXd& values, const std::filesystem::path& file,
                               const std::vector<int>& lines, std::vector<Diagnostic>& problems) {
    const std::vector<std::string> sources = sourceColumns(map);
    std::vector<int> from;
    for (const std::string& name : sources) from.push_back(columnIndex(columns, name));
    const Eigen::Index n = values.rows();
    Eigen::MatrixXd out(n, Eigen::Index(sources.size()) +
                               (map.hasOrientation() && formWidth(map.orientationForm) == 3));
    auto fail = [&](Eigen::Index row, int column, const std::string& what) {
        if (lines.empty()) {
            failAt(file, 0, 0, what + " at sample " + std::to_string(row + 1), sources[column]);
        }
        failAt(file, lines[std::size_t(row)], 0, what, sources[column]);
    };
    const double metres = metresPer(map.positionUnit);
    const double travel = map.gripperOpen - map.gripperClosed;
    double gripLo = INFINITY, gripHi = -INFINITY;
    Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
    for (Eigen::Index r = 0; r < n; ++r) {
        int in = 0, at = 0;
        if (map.hasPosition()) {
            const Eigen::Vector3d p(values(r, from[0]), values(r, from[1]), values(r, from[2]));
            out.row(r).segment<3>(0) = map.frameRotation * (p * metres) + map.frameTranslation;
            in = at = 3;
        }
        if (map.hasOrientation()) {
            const int width = formWidth(map.orientationForm);
            double v[4] = {0, 0, 0, 0};
            for (int k = 0; k < width; ++k) v[k] = values(r, from[std::size_t(in + k)]);
            int bad = 0;
            const auto local = readOrientation(map.orientationForm, v, bad);
            if (!local) {
                fail(r, in + bad,
                     std::isfinite(v[bad]) ? "zero-norm quaternion" : "non-finite angle");
            }
            Eigen::Quaterniond q = (map.frameRotation * *local).normalized();
            if (r > 0 ? q.dot(previous) < 0 : q.w() < 0) q.coeffs() *= -1;
            previous = q;
            out.row(r).segment<4>(at) = Eigen::Vector4d(q.x(), q.y(), q.z(), q.w());
            in += width;
            at += 4;
        }
        if (map.hasGripper()) {
            const double g = values(r, from[std::size_t(in)]);
            gripLo = std::min(gripLo, g);
            gripHi = std::max(gripHi, g);
            out(r, at) = travel != 0 ? (g - map.gripperClosed) / travel : 1.0;
            ++in, ++at;
        }
        for (; in < int(sources.size()); ++in, ++at) out(r, at) = values(r, from[std::size_t(in)]);
    }
    if (map.hasGripper() && n > 0) warnGripperRange(map, gripLo, gripHi, file, problems);
    return out;
}

Eigen::MatrixXd toSourceUnits(const PoseMap& map, const Eigen::MatrixXd& converted) {
    const std::vector<std::string> sources = sourceColumns(map);
    Eigen::MatrixXd out(converted.rows(), Eigen::Index(sources.size()));
    const double metres = metresPer(map.positionUnit);
    for (Eigen::Index r = 0; r < converted.rows(); ++r) {
        int in = 0, at = 0;
        if (map.hasPosition()) {
            const Eigen::Vector3d p = converted.row(r).segment<3>(0).transpose();
            out.row(r).segment<3>(0) =
                map.frameRotation.conjugate() * (p - map.frameTranslation) / metres;
            in = at = 3;
        }
        if (map.hasOrientation()) {
            const Eigen::Vector4d c = converted.row(r).segment<4>(in).transpose();
            Eigen::Quaterniond q(c[3], c[0], c[1], c[2]);
            q = q.norm() > 1e-9 ? q.normalized() : Eigen::Quaterniond::Identity();
            double v[4];
            writeOrientation(map.orientationForm, map.frameRotation.conjugate() * q, v);
            for (int k = 0; k < formWidth(map.orientationForm); ++k) out(r, at + k) = v[k];
            in += 4;
            at += formWidth(map.orientationForm);
        }
        if (map.hasGripper()) {
            out(r, at++) =
                map.gripperClosed + converted(r, in++) * (map.gripperOpen - map.gripperClosed);
        }
        for (; at < out.cols(); ++at, ++in) out(r, at) = converted(r, in);
    }
    return out;
}

std::string describePoseMap(const PoseMap& map) {
    std::string out = "pose map: position ";
    out +=
        map.hasPosition() ? joined(map.position) + " (" + nameOf(map.positionUnit) + ")" : "none";
    out += " · orientation " + nameOf(map.orientationForm);
    if (map.hasOrientation()) {
        out += " " + joined(map.orientation);
    } else if (map.fixedOrientation) {
        const Eigen::Quaterniond& q = *map.fixedOrientation;
        out += " (fixed " + numberText("%.3g", q.x()) + "," + numberText("%.3g", q.y()) + "," +
               numberText("%.3g", q.z()) + "," + numberText("%.3g", q.w()) + ")";
    } else {
        out += " (fixed: the kitchen's approach from above)";
    }
    out += " · gripper ";
    out += map.hasGripper() ? map.gripper + " open=" + formatNumber(map.gripperOpen) +
                                  " closed=" + formatNumber(map.gripperClosed)
                            : "none";
    out += " · time " + map.time + " (" + nameOf(map.timeUnit) + ") · frame ";
    if (map.frameTranslation.isZero() &&
        map.frameRotation.angularDistance(Eigen::Quaterniond::Identity()) < 1e-12) {
        out += "identity";
    } else {
        const Eigen::Vector3d& t = map.frameTranslation;
        const Eigen::Quaterniond& q = map.frameRotation;
        out += formatNumber(t.x()) + "," + formatNumber(t.y()) + "," + formatNumber(t.z()) + "," +
               formatNumber(q.x()) + "," + formatNumber(q.y()) + "," + formatNumber(q.z()) + "," +
               formatNumber(q.w());
    }
    if (!map.plain.empty()) out += " · plain " + joined(map.plain);
    std::vector<std::string> left = map.dropped;
    left.insert(left.end(), map.otherClocks.begin(), map.otherClocks.end());
    if (!left.empty()) out += " · dropped " + joined(left);
    out += map.detected.empty() ? " (as given)" : " (detected: " + joined(map.detected) + ")";
    return out;
}

}  // namespace sb
