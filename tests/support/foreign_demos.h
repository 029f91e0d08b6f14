// A second demonstration generator, for tests and evaluation: the kitchen's ten skills recorded
// the way other labs' loggers write them, with the nuisances real logs have. The kitchen
// demonstrator only supplies the key poses of each skill (where it starts, grasps, releases or
// tilts); everything about how the motion is recorded is this file's own:
// - via-point cubic splines (Catmull-Rom) through those key poses, each segment's time drawn at
//   random (0.75..1.25 of the mean), instead of the demonstrator's minimum-jerk segments;
// - 180..420 samples per demo at a jittered rate, absolute stamps;
// - the gripper held with a constant per-demo yaw of 5..10 degrees either way;
// - 1..2 mm position noise; positions in millimetres (Lab) or metres in a turned, shifted frame
//   (Baxter);
// - the gripper on another scale (0..100, closed 8 / open 95; Baxter 55 / 96) with a force
//   column, and unrelated columns (a motor temperature, a constant exposure; Baxter's joints).
// Lab style: t_stamp (s, Unix), pos_x..pos_z (mm), ori_x..ori_w, gripper_position, gripper_force,
// motor_temp, cam_exposure. Baxter style: Time (ms counter), ROS secs, ROS nsecs, padded
// ________p_x________.. and ________o_x________.. (m, quaternion x-y-z-w in kBaxterFrame),
// gripper_position, gripper_force, right_s0..right_w2.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/sim/demonstrator.h"

namespace sb::test {

enum class ForeignStyle { Lab, Baxter };

// The Baxter-style data frame in the robot base frame (p_base = R p_data + t): 0.93 m above the
// base's origin (Baxter's base sits lower than the UR10's), turned 90 degrees about z.
struct DataFrame {
    Eigen::Vector3d translation;
    Eigen::Quaterniond rotation;
};
inline DataFrame baxterFrame() {
    return {Eigen::Vector3d(0.0, 0.0, -0.93),
            Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))};
}
// The --frame argument that maps the Baxter-style logs back onto the kitchen's base frame.
inline std::string baxterFrameArgument() {
    const DataFrame f = baxterFrame();
    char text[256];  // seven %.17g fields of at most 24 characters each, six commas
    std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", f.translation.x(),
                  f.translation.y(), f.translation.z(), f.rotation.x(), f.rotation.y(),
                  f.rotation.z(), f.rotation.w());
    return text;
}

namespace foreign {

struct KeyPose {
    Eigen::Vector3d position;
    Eigen::Quaterniond orientation;
    double gripper;  // 0 closed .. 1 open
};

// The demonstrator's path reduced to key poses: evenly spaced ones plus every gripper event and
// the deepest tilt, each event kept with its neighbours so the grasp dwells.
inline std::vector<KeyPose> keyPoses(const EeTrajectory& path) {
    const int n = int(path.samples.size());
    std::vector<int> keep;
    for (int k = 0; k <= 10; ++k) keep.push_back(k * (n - 1) / 10);
    int tilt = 0;
    double deepest = -1;
    for (int i = 1; i < n; ++i) {
        const auto& a = path.samples[std::size_t(i - 1)];
        const auto& b = path.samples[std::size_t(i)];
        if ((a.gripper < 0.5) != (b.gripper < 0.5)) {
            for (int d : {-3, 0, 3}) keep.push_back(std::clamp(i + d, 0, n - 1));
        }
        const double angle = b.orientation.angularDistance(path.samples.front().orientation);
        if (angle > deepest) deepest = angle, tilt = i;
    }
    if (deepest > 0.5) keep.push_back(tilt);
    std::sort(keep.begin(), keep.end());
    keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
    std::vector<KeyPose> out;
    for (int i : keep) {
        const EeSample& s = path.samples[std::size_t(i)];
        out.push_back({s.position, s.orientation, s.gripper});
    }
    return out;
}

// Catmull-Rom through the key positions, slerp between key orientations, the gripper switching
// at the key where it changes.
inline KeyPose along(const std::vector<KeyPose>& keys, const std::vector<double>& at, double t) {
    const std::size_t last = keys.size() - 1;
    std::size_t k = 0;
    while (k + 1 < last && at[k + 1] <= t) ++k;
    const double u = std::clamp((t - at[k]) / (at[k + 1] - at[k]), 0.0, 1.0);
    const Eigen::Vector3d& p1 = keys[k].position;
    const Eigen::Vector3d& p2 = keys[k + 1].position;
    const Eigen::Vector3d p0 = k > 0 ? keys[k - 1].position : p1;
    const Eigen::Vector3d p3 = k + 2 <= last ? keys[k + 2].position : p2;
    const double u2 = u * u, u3 = u2 * u;
    KeyPose out;
    out.position = 0.5 * ((2 * p1) + (-p0 + p2) * u + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u2 +
                          (-p0 + 3 * p1 - 3 * p2 + p3) * u3);
    out.orientation = keys[k].orientation.slerp(u, keys[k + 1].orientation);
    out.gripper = u < 0.5 ? keys[k].gripper : keys[k + 1].gripper;
    return out;
}

inline void writeLabels(const std::filesystem::path& dir,
                        const std::vector<std::pair<std::string, std::string>>& labels) {
    std::ofstream out(dir / "labels.json");
    out << "{";
    for (std::size_t i = 0; i < labels.size(); ++i)
        out << (i ? ",\n " : "\n ") << '"' << labels[i].first << "\": \"" << labels[i].second
            << '"';
    out << "\n}\n";
}

}  // namespace foreign

// Writes perSkill demos of each of the default kitchen's ten skills (or of the skills labeled
// `only`) into dir (created), named rec_000.csv ... in a shuffled order, and dir/labels.json
// (file stem -> skill label, for evaluation only).
inline void writeForeignDemos(const std::filesystem::path& dir, ForeignStyle style, int perSkill,
                              std::uint64_t seed, const std::vector<std::string>& only = {}) {
    namespace fs = std::filesystem;
    fs::create_directories(dir);
    const KitchenScene scene = loadDefaultScene();
    std::vector<SkillSpec> skills = kitchenSkills(scene);
    if (!only.empty()) {
        skills.clear();
        for (const std::string& label : only) skills.push_back(*parseSkillLabel(scene, label));
    }
    const std::vector<GeneratedDemo> demos = generateDemos(scene, skills, perSkill, seed);
    std::mt19937_64 rng(seed * 7919 + (style == ForeignStyle::Baxter ? 1 : 0));
    std::vector<int> order(demos.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
    std::shuffle(order.begin(), order.end(), rng);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> gauss(0.0, 1.0);
    const DataFrame frame =
        style == ForeignStyle::Baxter
            ? baxterFrame()
            : DataFrame{Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()};
    std::vector<std::pair<std::string, std::string>> labels;
    for (std::size_t d = 0; d < demos.size(); ++d) {
        char name[32];
        std::snprintf(name, sizeof name, "rec_%03d", order[d]);
        labels.push_back({name, demos[d].label});
        const std::vector<foreign::KeyPose> keys = foreign::keyPoses(demos[d].trajectory);
        // Key times: each segment 0.75..1.25 of the mean, as a person's phases vary (0.5..1.5
        // defeats discovery's same-time comparison even on position and gripper alone).
        std::vector<double> at{0.0};
        for (std::size_t k = 1; k < keys.size(); ++k)
            at.push_back(at.back() + 0.75 + 0.5 * unit(rng));
        for (double& a : at) a /= at.back();
        const int samples = 180 + int(unit(rng) * 240);
        const double duration = 8.0 + 4.0 * unit(rng);
        const double yaw = (5.0 + 5.0 * unit(rng)) * (unit(rng) < 0.5 ? -1 : 1) * M_PI / 180.0;
        const Eigen::Quaterniond held(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
        const double noise = 0.001 + 0.001 * unit(rng);
        const double exposure = 8 + 4 * unit(rng);
        double temp = 35 + 5 * unit(rng), stamp = 1.7e9 + 1e5 * unit(rng) + 1000.0 * double(d);
        const double start = stamp;
        std::string text = style == ForeignStyle::Lab
                               ? "t_stamp,pos_x,pos_y,pos_z,ori_x,ori_y,ori_z,ori_w,"
                                 "gripper_position,gripper_force,motor_temp,cam_exposure\n"
                               : "Time,ROS secs,ROS nsecs,________p_x________,________p_y________,"
                                 "________p_z________,________o_x________,________o_y________,"
                                 "________o_z________,________o_w________,gripper_position,"
                                 "gripper_force,right_s0,right_s1,right_e0,right_e1,right_w0,"
                                 "right_w1,right_w2\n";
        char line[512];
        for (int i = 0; i < samples; ++i) {
            const double t = double(i) / (samples - 1);
            const foreign::KeyPose pose = foreign::along(keys, at, t);
            Eigen::Vector3d p = pose.position;
            for (int a = 0; a < 3; ++a) p[a] += noise * gauss(rng);
            p = frame.rotation.conjugate() * (p - frame.translation);
            Eigen::Quaterniond q = frame.rotation.conjugate() * (pose.orientation * held);
            if (q.w() < 0) q.coeffs() *= -1;
            const bool closed = pose.gripper < 0.5;
            if (i > 0) stamp += duration / (samples - 1) * (0.8 + 0.4 * unit(rng));
            temp += 0.05 * gauss(rng);
            const double force = closed ? 12 + gauss(rng) : 0.3 * std::abs(gauss(rng));
            if (style == ForeignStyle::Lab) {
                const double grip = (closed ? 8.0 : 95.0) + 0.5 * gauss(rng);
                std::snprintf(line, sizeof line,
                              "%.6f,%.2f,%.2f,%.2f,%.5f,%.5f,%.5f,%.5f,%.2f,%.3f,%.2f,%.2f\n",
                              stamp, 1000 * p.x(), 1000 * p.y(), 1000 * p.z(), q.x(), q.y(), q.z(),
                              q.w(), grip, force, temp, exposure);
            } else {
                const double grip = (closed ? 55.0 : 96.0) + 0.3 * gauss(rng);
                const double secs = std::floor(stamp);
                std::snprintf(line, sizeof line,
                              "%d,%.0f,%.0f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.2f,%.3f,%.4f,%.4f,"
                              "%.4f,%.4f,%.4f,%.4f,%.4f\n",
                              1 + int(std::lround(1000 * (stamp - start))), secs,
                              std::floor((stamp - secs) * 1e9), p.x(), p.y(), p.z(), q.x(), q.y(),
                              q.z(), q.w(), grip, force, 0.3 * std::sin(t * 3), -0.5 + 0.2 * t,
                              1.1 * t, 0.9 - t, 0.1 * gauss(rng), 1.2 * t,
                              -0.4 + 0.01 * gauss(rng));
            }
            text += line;
        }
        std::ofstream(dir / (std::string(name) + ".csv")) << text;
    }
    std::sort(labels.begin(), labels.end());
    foreign::writeLabels(dir, labels);
}

}  // namespace sb::test
