// resolvePoseMap: the common ways labs name their pose columns (x, pos_x, ________p_x________,
// position.x, robot0_eef_pos_0, qx, ori_x, quat_w, roll/pitch/yaw, gripper_position, finger_0,
// ...), and what the values say about units and the gripper's open and closed ends.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "core/data/pose_map.h"
#include "core/util/text_file.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

// Lower case, separators ('.', ' ', '-', '/', ':') as '_', runs of '_' as one, none at the ends.
std::string normalized(const std::string& name) {
    std::string out;
    for (unsigned char c : name) {
        const bool separator = c == '_' || c == '.' || c == ' ' || c == '-' || c == '/' || c == ':';
        if (separator) {
            if (!out.empty() && out.back() != '_') out += '_';
        } else {
            out += char(std::tolower(c));
        }
    }
    while (!out.empty() && out.back() == '_') out.pop_back();
    return out;
}

std::string lastToken(const std::string& stem) {
    const auto cut = stem.rfind('_');
    return cut == std::string::npos ? stem : stem.substr(cut + 1);
}

bool hasToken(const std::string& stem, std::initializer_list<const char*> words) {
    std::size_t start = 0;
    while (start <= stem.size()) {
        const std::size_t end = std::min(stem.find('_', start), stem.size());
        const std::string token = stem.substr(start, end - start);
        for (const char* w : words)
            if (token == w) return true;
        start = end + 1;
    }
    return false;
}

// Words that say a column is not the measured end-effector pose.
bool nuisance(const std::string& stem) {
    return hasToken(stem, {"vel", "velocity", "force", "torque", "effort", "target", "goal", "cmd",
                           "command", "desired", "des", "object", "obj", "error", "acc"});
}

// "pos_x" -> {"pos", "x"}; "qx" -> {"q", "x"}; "x" -> {"", "x"}.
std::pair<std::string, std::string> stemAndAxis(const std::string& n) {
    const auto cut = n.rfind('_');
    if (cut != std::string::npos) return {n.substr(0, cut), n.substr(cut + 1)};
    if (n.size() == 2 && std::string("pqr").find(n[0]) != std::string::npos) {
        return {n.substr(0, 1), n.substr(1)};
    }
    return {"", n};
}

using Demos = std::vector<const Eigen::MatrixXd*>;

// Columns grouped by stem: stem -> axis -> column name.
using Groups = std::map<std::string, std::map<std::string, std::string>>;

Groups groupColumns(const std::vector<std::string>& columns) {
    Groups groups;
    for (const std::string& c : columns) {
        const auto [stem, axis] = stemAndAxis(normalized(c));
        groups[stem].try_emplace(axis, c);
    }
    return groups;
}

// The columns of `axes` under one stem, or empty.
std::vector<std::string> pick(const std::map<std::string, std::string>& axes,
                              std::initializer_list<const char*> order) {
    std::vector<std::string> out;
    for (const char* a : order) {
        const auto it = axes.find(a);
        if (it == axes.end()) return {};
        out.push_back(it->second);
    }
    return out;
}

struct Candidate {
    std::string stem;
    std::vector<std::string> columns;
    OrientationForm form = OrientationForm::None;
};

std::string listCandidates(const std::vector<Candidate>& found) {
    std::string out;
    for (const Candidate& c : found) {
        std::string cols;
        for (const std::string& n : c.columns) cols += (cols.empty() ? "" : ",") + n;
        out += (out.empty() ? "" : "; ") + cols;
    }
    return out;
}

// Keeps the candidates without nuisance words when there are any; more than one left is
// ambiguous.
std::optional<Candidate> only(std::vector<Candidate> found, const std::string& what,
                              const std::string& flag, const fs::path& source) {
    std::vector<Candidate> clean;
    for (const Candidate& c : found)
        if (!nuisance(c.stem)) clean.push_back(c);
    if (!clean.empty()) found = clean;
    if (found.size() > 1) {
        failAt(source, 0, 0,
               "the " + what + " is ambiguous: the columns " + listCandidates(found) +
                   " all fit; choose with " + flag);
    }
    if (found.empty()) return std::nullopt;
    return found.front();
}

std::vector<Candidate> positionCandidates(const Groups& groups) {
    std::vector<Candidate> found;
    for (const auto& [stem, axes] : groups) {
        const std::string last = lastToken(stem);
        const bool named = stem.empty() || last == "p" || last == "pos" || last == "position" ||
                           last == "translation" || last == "trans" || last == "xyz";
        if (!named) continue;
        std::vector<std::string> cols = pick(axes, {"x", "y", "z"});
        if (cols.empty() && !stem.empty()) cols = pick(axes, {"0", "1", "2"});
        if (!cols.empty()) found.push_back({stem, cols, OrientationForm::None});
    }
    return found;
}

std::vector<Candidate> orientationCandidates(const Groups& groups) {
    std::vector<Candidate> found;
    for (const auto& [stem, axes] : groups) {
        const std::string last = lastToken(stem);
        const bool quatNamed = last == "q" || last == "o" || last == "quat" ||
                               last == "quaternion" || last == "ori" || last == "orientation" ||
                               last == "rot" || last == "rotation";
        if (quatNamed) {
            std::vector<std::string> cols = pick(axes, {"x", "y", "z", "w"});
            if (cols.empty()) cols = pick(axes, {"0", "1", "2", "3"});
            if (!cols.empty()) {
                found.push_back({stem, cols, OrientationForm::QuatXyzw});
                continue;
            }
        }
        // Three angles: roll/pitch/yaw under a stem ("" or "ee" ...) are read as one group.
        const auto rpy = pick(axes, {"roll", "pitch", "yaw"});
        if (!rpy.empty()) found.push_back({stem, rpy, OrientationForm::RpyRad});
    }
    // roll, pitch, yaw as whole names (stem "", axes "roll"...) are caught above; rx/ry/rz and
    // rot_x.. without a w could be angles or a rotation vector: the caller reports them.
    return found;
}

std::vector<std::string> threeAngleColumns(const Groups& groups) {
    for (const auto& [stem, axes] : groups) {
        const std::string last = lastToken(stem);
        if (last != "r" && last != "rot" && last != "rotation" && last != "ori" &&
            last != "orientation")
            continue;
        if (axes.count("w")) continue;
        const auto cols = pick(axes, {"x", "y", "z"});
        if (!cols.empty()) return cols;
    }
    return {};
}

// Gripper columns, best first: "gripper", then position/width-like names, then the rest.
std::vector<std::string> gripperCandidates(const std::vector<std::string>& columns) {
    std::vector<std::pair<int, std::string>> ranked;
    for (const std::string& c : columns) {
        const std::string n = normalized(c);
        const bool named = n.find("gripper") != std::string::npos ||
                           n.find("grip") != std::string::npos || n.rfind("finger", 0) == 0;
        if (!named || nuisance(n) || hasToken(n, {"joint", "state", "status"})) continue;
        int rank = 2;
        if (n == "gripper")
            rank = 0;
        else if (hasToken(n, {"position", "pos", "width", "qpos", "opening", "0"}))
            rank = 1;
        ranked.push_back({rank, c});
    }
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::string> out;
    for (const auto& r : ranked) out.push_back(r.second);
    return out;
}

void requireColumns(const std::vector<std::string>& wanted, const std::vector<std::string>& columns,
                    const std::string& field, const fs::path& source) {
    for (const std::string& w : wanted) {
        if (std::find(columns.begin(), columns.end(), w) == columns.end()) {
            std::string have;
            for (const std::string& c : columns) have += (have.empty() ? "" : ", ") + c;
            failAt(source, 0, 0,
                   "the pose map names column '" + w +
                       "', which the data does "
                       "not have; columns: " +
                       have,
                   field);
        }
    }
}

struct Range {
    double lo = INFINITY, hi = -INFINITY;
};

// Every column of the data and the demos' values in that order (the demos hold dropped columns
// too, so ranges are looked up here, not among the columns detection may use).
struct Table {
    const std::vector<std::string>& columns;
    const Demos& demos;
};

Range rangeOf(const Table& table, const std::string& column) {
    const auto& columns = table.columns;
    const Eigen::Index c = std::find(columns.begin(), columns.end(), column) - columns.begin();
    Range r;
    for (const Eigen::MatrixXd* d : table.demos) {
        for (Eigen::Index i = 0; i < d->rows(); ++i) {
            r.lo = std::min(r.lo, (*d)(i, c));
            r.hi = std::max(r.hi, (*d)(i, c));
        }
    }
    return r;
}

std::optional<LengthUnit> unitFromName(const std::string& column) {
    const std::string n = normalized(column);
    if (hasToken(n, {"mm"})) return LengthUnit::Millimetre;
    if (hasToken(n, {"cm"})) return LengthUnit::Centimetre;
    if (hasToken(n, {"m"})) return LengthUnit::Metre;
    return std::nullopt;
}

LengthUnit detectLengthUnit(const PoseMap& map, const Table& table, const fs::path& source) {
    if (auto u = unitFromName(map.position.front())) return *u;
    double reach = 0;
    for (const std::string& c : map.position) {
        const Range r = rangeOf(table, c);
        reach = std::max({reach, std::abs(r.lo), std::abs(r.hi)});
    }
    // A robot's workspace spans a few metres at most; 5..500 could be centimetres or
    // millimetres of a small workspace.
    if (reach <= 5.0) return LengthUnit::Metre;
    if (reach > 500.0) return LengthUnit::Millimetre;
    failAt(source, 0, 0,
           "position values reach " + formatNumber(reach) +
               ", too far for metres; are they centimetres or millimetres? give "
               "--position-unit cm or --position-unit mm");
}

TimeUnit detectTimeUnit(const std::string& time, double firstStamp) {
    if (time.find('+') != std::string::npos) return TimeUnit::Second;  // secs + nsecs, combined
    const std::string n = normalized(time);
    if (hasToken(n, {"ns", "nsec", "nsecs", "nanoseconds"})) return TimeUnit::Nanosecond;
    if (hasToken(n, {"us", "usec", "usecs", "microseconds"})) return TimeUnit::Microsecond;
    if (hasToken(n, {"ms", "msec", "msecs", "milliseconds"})) return TimeUnit::Millisecond;
    // Unix stamps: ~1.7e9 s, ~1.7e12 ms, ~1.7e15 us, ~1.7e18 ns.
    const double first = std::abs(firstStamp);
    if (first >= 1e17) return TimeUnit::Nanosecond;
    if (first >= 1e14) return TimeUnit::Microsecond;
    if (first >= 1e11) return TimeUnit::Millisecond;
    return TimeUnit::Second;
}

void resolvePosition(const PoseMapSpec& spec, const Groups& groups, PoseMap& map,
                     const std::vector<std::string>& columns, const Table& table,
                     const fs::path& source) {
    if (!spec.position.empty()) {
        requireColumns(spec.position, columns, "position", source);
        map.position = spec.position;
    } else if (const auto c =
                   only(positionCandidates(groups), "position", "--position A,B,C", source)) {
        map.position = c->columns;
        map.detected.push_back("position");
    }
    if (!map.hasPosition()) return;
    if (spec.positionUnit) {
        map.positionUnit = *spec.positionUnit;
    } else {
        map.positionUnit = detectLengthUnit(map, table, source);
        if (!spec.position.empty()) map.detected.push_back("position unit");
    }
}

void resolveOrientation(const PoseMapSpec& spec, const Groups& groups, PoseMap& map,
                        const std::vector<std::string>& columns, const Table& table,
                        const fs::path& source) {
    if (spec.fixedOrientation) map.fixedOrientation = *spec.fixedOrientation;
    if (spec.orientationForm == OrientationForm::None) return;
    if (!spec.orientation.empty()) {
        requireColumns(spec.orientation, columns, "orientation", source);
        map.orientation = spec.orientation;
        map.orientationForm = spec.orientationForm.value_or(OrientationForm::QuatXyzw);
        return;
    }
    const auto c =
        only(orientationCandidates(groups), "orientation", "--orientation FORM:A,B,C[,D]", source);
    if (!c) {
        const auto three = threeAngleColumns(groups);
        if (!three.empty()) {
            const std::string cols = three[0] + "," + three[1] + "," + three[2];
            failAt(source, 0, 0,
                   "the columns " + cols +
                       " could be roll-pitch-yaw or a rotation vector; give "
                       "--orientation rpy-rad:" +
                       cols + ", rpy-deg:" + cols + " or rotvec:" + cols +
                       " (or --orientation none)");
        }
        return;  // no orientation: a fixed one
    }
    map.orientation = c->columns;
    map.orientationForm = c->form;
    if (spec.orientationForm) {
        // A form without columns: the detected columns, read in the given form.
        map.orientationForm = *spec.orientationForm;
        if ((c->form == OrientationForm::QuatXyzw) !=
            (*spec.orientationForm == OrientationForm::QuatXyzw ||
             *spec.orientationForm == OrientationForm::QuatWxyz)) {
            failAt(source, 0, 0,
                   "--orientation " + nameOf(*spec.orientationForm) +
                       " does not fit the detected columns " + listCandidates({*c}) +
                       "; name the columns: --orientation FORM:A,B,C[,D]");
        }
    } else if (c->form == OrientationForm::RpyRad) {
        double reach = 0;
        for (const std::string& col : map.orientation) {
            const Range r = rangeOf(table, col);
            reach = std::max({reach, std::abs(r.lo), std::abs(r.hi)});
        }
        if (reach > 2 * M_PI + 0.1) map.orientationForm = OrientationForm::RpyDeg;
    }
    map.detected.push_back("orientation");
}

void resolveGripper(const PoseMapSpec& spec, PoseMap& map, const std::vector<std::string>& columns,
                    const Table& table, const fs::path& source) {
    if (spec.gripper) {
        if (spec.gripper->empty()) return;
        requireColumns({*spec.gripper}, columns, "gripper", source);
        map.gripper = *spec.gripper;
    } else {
        const std::vector<std::string> found = gripperCandidates(columns);
        if (found.empty()) return;
        map.gripper = found.front();
        map.detected.push_back("gripper");
    }
    const Range r = rangeOf(table, map.gripper);
    // Larger reads as more open (a width or a finger position); a gripper that never moved
    // within [0, 1] is taken as the demonstrator's 1 = open.
    double open = r.hi, closed = r.lo;
    if (open - closed < 1e-9) {
        const bool unit = r.lo >= 0 && r.hi <= 1;
        open = unit ? 1.0 : r.hi;
        closed = unit ? 0.0 : r.hi - 1.0;
    }
    if (spec.gripperOpen) open = *spec.gripperOpen;
    if (spec.gripperClosed) closed = *spec.gripperClosed;
    if (spec.gripper && (!spec.gripperOpen || !spec.gripperClosed))
        map.detected.push_back("gripper range");
    if (open == closed) {
        failAt(source, 0, 0,
               "the gripper's open and closed values are both " + formatNumber(open) +
                   "; give --gripper-open V --gripper-closed V",
               map.gripper);
    }
    map.gripperOpen = open;
    map.gripperClosed = closed;
}

// The pose channels are found by name after import, so a plain column may not carry one of
// their names where it would be taken for the pose (or where the pose already takes it).
void checkNames(const PoseMap& map, const fs::path& source) {
    const std::vector<std::string> channels = convertedChannels(map);
    const PoseLayout layout = poseLayout(channels);
    const int orientationAt = map.hasOrientation() ? (map.hasPosition() ? 3 : 0) : -1;
    const int gripperAt = map.hasGripper() ? int(channels.size() - map.plain.size()) - 1 : -1;
    const bool clash = layout.position != (map.hasPosition() ? 0 : -1) ||
                       layout.orientation != orientationAt || layout.gripper != gripperAt;
    for (const std::string& c : map.plain) {
        const auto& reserved = poseChannelNames();
        const bool taken = std::count(channels.begin(), channels.end(), c) > 1;
        if (taken || (clash && std::find(reserved.begin(), reserved.end(), c) != reserved.end())) {
            failAt(
                source, 0, 0,
                "column '" + c +
                    "' is not part of the pose map, but its name is one the pose "
                    "channels take; map it (--position, --orientation, --gripper) or leave it out "
                    "with --channels",
                c);
        }
    }
}

}  // namespace

PoseMap resolvePoseMap(const PoseMapSpec& spec, const std::vector<std::string>& columns,
                       const Demos& demos, const std::string& time, double firstStamp,
                       const fs::path& source) {
    requireColumns(spec.drop, columns, "drop", source);
    std::vector<std::string> usable;
    for (const std::string& c : columns)
        if (std::find(spec.drop.begin(), spec.drop.end(), c) == spec.drop.end())
            usable.push_back(c);
    const Groups groups = groupColumns(usable);
    PoseMap map;
    map.dropped = spec.drop;
    const Table table{columns, demos};
    resolvePosition(spec, groups, map, usable, table, source);
    resolveOrientation(spec, groups, map, usable, table, source);
    resolveGripper(spec, map, usable, table, source);
    map.time = time;
    if (spec.timeUnit) {
        map.timeUnit = *spec.timeUnit;
    } else {
        map.timeUnit = detectTimeUnit(time, firstStamp);
        if (map.timeUnit != TimeUnit::Second) map.detected.push_back("time unit");
    }
    map.frameTranslation = spec.frameTranslation.value_or(Eigen::Vector3d::Zero());
    map.frameRotation = spec.frameRotation.value_or(Eigen::Quaterniond::Identity());
    const std::vector<std::string> pose = sourceColumns(map);
    for (const std::string& c : usable)
        if (std::find(pose.begin(), pose.end(), c) == pose.end()) map.plain.push_back(c);
    for (const std::string& c : pose) {
        if (std::count(pose.begin(), pose.end(), c) > 1)
            failAt(source, 0, 0, "column '" + c + "' is mapped twice", c);
    }
    checkNames(map, source);
    return map;
}

}  // namespace sb
