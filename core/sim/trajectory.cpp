// CSV reading and writing of end-effector trajectories.
#include "core/sim/trajectory.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "core/util/diagnostic.h"
#include "core/util/text_file.h"
#include "core/sim/scene.h"

namespace sb {

const std::vector<std::string>& trajectoryColumns() {
    static const std::vector<std::string> kColumns = {"t",  "x",  "y",  "z",      "qx",
                                                      "qy", "qz", "qw", "gripper"};
    return kColumns;
}

std::string trajectoryCsv(const EeTrajectory& trajectory) {
    std::string out = "t,x,y,z,qx,qy,qz,qw,gripper\n";
    char buf[32];
    for (const EeSample& s : trajectory.samples) {
        const std::array<double, 9> v = {s.t,
                                         s.position.x(),
                                         s.position.y(),
                                         s.position.z(),
                                         s.orientation.x(),
                                         s.orientation.y(),
                                         s.orientation.z(),
                                         s.orientation.w(),
                                         s.gripper};
        for (std::size_t i = 0; i < v.size(); ++i) {
            const double x = std::abs(v[i]) < 1e-12 ? 0.0 : v[i];
            const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 9);
            out.append(buf, r.ptr);
            out += i + 1 < v.size() ? ',' : '\n';
        }
    }
    return out;
}

namespace {

std::vector<std::string_view> splitLine(std::string_view line) {
    std::vector<std::string_view> cells;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        std::string_view cell =
            line.substr(start, comma == std::string_view::npos ? comma : comma - start);
        while (!cell.empty() && (cell.front() == ' ' || cell.front() == '\t'))
            cell.remove_prefix(1);
        while (!cell.empty() &&
               (cell.back() == ' ' || cell.back() == '\t' || cell.back() == '\r')) {
            cell.remove_suffix(1);
        }
        cells.push_back(cell);
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return cells;
}

EeSample sampleFrom(const std::array<double, 9>& v) {
    EeSample s;
    s.t = v[0];
    s.position = Eigen::Vector3d(v[1], v[2], v[3]);
    s.orientation = Eigen::Quaterniond(v[7], v[4], v[5], v[6]);
    s.gripper = v[8];
    return s;
}

}  // namespace

EeTrajectory parseTrajectoryCsv(std::string_view text, const std::filesystem::path& file) {
    const auto& names = trajectoryColumns();
    std::array<int, 9> columnOf{};
    EeTrajectory traj;
    int lineNo = 0;
    std::size_t pos = 0;
    bool header = true;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        ++lineNo;
        if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
        const std::vector<std::string_view> cells = splitLine(line);
        if (header) {
            for (std::size_t c = 0; c < names.size(); ++c) {
                const auto it = std::find(cells.begin(), cells.end(), names[c]);
                if (it == cells.end()) failAt(file, lineNo, 0, "missing column", names[c]);
                columnOf[c] = static_cast<int>(it - cells.begin());
            }
            header = false;
            continue;
        }
        std::array<double, 9> v{};
        for (std::size_t c = 0; c < names.size(); ++c) {
            const int col = columnOf[c];
            if (col >= static_cast<int>(cells.size())) {
                failAt(file, lineNo, 0, "row has too few cells", names[c]);
            }
            const std::string_view cell = cells[col];
            const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v[c]);
            if (r.ec != std::errc() || r.ptr != cell.data() + cell.size() || !std::isfinite(v[c])) {
                failAt(file, lineNo, col + 1, "not a number: '" + std::string(cell) + "'",
                       names[c]);
            }
        }
        EeSample s = sampleFrom(v);
        if (s.orientation.norm() < 1e-9) failAt(file, lineNo, 0, "zero quaternion", "qw");
        s.orientation.normalize();
        if (!traj.samples.empty() && s.t < traj.samples.back().t) {
            failAt(file, lineNo, columnOf[0] + 1, "time goes backwards", "t");
        }
        traj.samples.push_back(s);
    }
    if (header) failAt(file, 0, 0, "empty file: expected a header row t,x,y,z,qx,qy,qz,qw,gripper");
    if (traj.samples.empty()) failAt(file, lineNo, 0, "no samples after the header row");
    return traj;
}

EeTrajectory loadTrajectoryCsv(const std::filesystem::path& file) {
    return parseTrajectoryCsv(readWholeFile(file), file);
}

const Eigen::Quaterniond& defaultApproach() {
    // A missing or broken bundled scene is an InputError naming it: an installation without
    // its resources cannot pose position-only data, and says so instead of guessing.
    static const Eigen::Quaterniond kApproach = [] {
        const KitchenScene scene = loadDefaultScene();
        return Eigen::Quaterniond(scene.baseToWorld().linear().transpose() *
                                  scene.robot.home.orientation.toRotationMatrix());
    }();
    return kApproach;
}

EeTrajectory trajectoryFromMatrix(const Eigen::VectorXd& time, const Eigen::MatrixXd& values,
                                  const std::vector<std::string>& channels, const PoseMap* map) {
    const PoseLayout pose = poseLayout(channels, map);
    if (pose.position < 0) {
        std::string have;
        for (const std::string& c : channels) have += (have.empty() ? "" : ",") + c;
        throw Error("no position among the channels " + have +
                                    " (import maps the position with --position)");
    }
    if (time.size() != values.rows())
        throw Error("time and values differ in length");
    EeTrajectory traj;
    traj.hasGripper = pose.gripper >= 0;
    for (Eigen::Index i = 0; i < values.rows(); ++i) {
        EeSample s;
        s.t = time[i];
        s.position = values.row(i).segment<3>(pose.position).transpose();
        s.orientation = pose.fixedOrientation.value_or(defaultApproach());
        if (pose.orientation >= 0) {
            const auto q = values.row(i).segment<4>(pose.orientation);
            s.orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
            if (s.orientation.norm() < 1e-9) s.orientation = Eigen::Quaterniond::Identity();
        }
        s.orientation.normalize();
        if (pose.gripper >= 0) s.gripper = values(i, pose.gripper);
        traj.samples.push_back(s);
    }
    return traj;
}

}  // namespace sb
