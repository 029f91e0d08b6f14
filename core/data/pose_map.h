// The pose map: which columns of a lab's log hold the end-effector position, orientation,
// gripper and time, in which units and conventions, and where the data frame sits in the robot
// base frame. Import converts the mapped columns into the pose channels every later step reads
// (base frame, metres, quaternion x-y-z-w, gripper 0 = closed .. 1 = open); the map travels with
// the dataset and the models, so results can be shown in the log's own units again.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/util/diagnostic.h"

namespace sb {

enum class LengthUnit { Metre, Centimetre, Millimetre };
enum class OrientationForm { None, QuatXyzw, QuatWxyz, RpyRad, RpyDeg, RotationVector };
enum class TimeUnit { Second, Millisecond, Microsecond, Nanosecond };

// What the user said (CLI flags, a --pose-map file, the GUI form). Every unset part is detected
// from the column names and values.
struct PoseMapSpec {
    std::vector<std::string> position;  // 3 columns; empty = detect
    std::optional<LengthUnit> positionUnit;
    std::optional<OrientationForm> orientationForm;  // None: a fixed orientation
    std::vector<std::string> orientation;            // 3 or 4 columns, in the form's order
    std::optional<Eigen::Quaterniond> fixedOrientation;
    std::optional<std::string> gripper;  // "" = no gripper; unset = detect
    std::optional<double> gripperOpen, gripperClosed;
    std::optional<TimeUnit> timeUnit;
    std::optional<Eigen::Vector3d> frameTranslation;
    std::optional<Eigen::Quaterniond> frameRotation;
    std::vector<std::string> drop;  // columns left out

    bool empty() const;  // nothing given: everything detected
};

// A map with every part decided.
struct PoseMap {
    std::vector<std::string> position;  // empty = the data has no position
    LengthUnit positionUnit = LengthUnit::Metre;
    OrientationForm orientationForm = OrientationForm::None;
    std::vector<std::string> orientation;
    // With OrientationForm::None, in the robot base frame; unset = the default kitchen's
    // approach from above (its robot's home orientation).
    std::optional<Eigen::Quaterniond> fixedOrientation;
    std::string gripper;  // empty = no gripper
    double gripperOpen = 1.0, gripperClosed = 0.0;
    std::string time;  // the time column(s) as read, e.g. "t" or "ROS secs+ROS nsecs"
    TimeUnit timeUnit = TimeUnit::Second;
    std::vector<std::string> otherClocks;  // time-like columns besides the time, not read
    Eigen::Vector3d frameTranslation = Eigen::Vector3d::Zero();
    Eigen::Quaterniond frameRotation = Eigen::Quaterniond::Identity();
    std::vector<std::string> plain;     // other columns, kept as they are
    std::vector<std::string> dropped;   // columns left out
    std::vector<std::string> detected;  // the parts that were detected: "position", "gripper"...

    bool known() const { return !time.empty(); }  // made by an import (older models have none)
    bool hasPosition() const { return !position.empty(); }
    bool hasOrientation() const { return orientationForm != OrientationForm::None; }
    bool hasGripper() const { return !gripper.empty(); }
};

// Where the pose sits among a model's or dataset's channels after import. -1 = absent.
struct PoseLayout {
    int position = -1;     // x, y, z at position .. position + 2 (metres, base frame)
    int orientation = -1;  // qx, qy, qz, qw at orientation .. orientation + 3
    int gripper = -1;      // 0 = closed .. 1 = open
    std::optional<Eigen::Quaterniond> fixedOrientation;  // when no orientation; as in PoseMap
};

// The names import gives the pose channels, in this order: x,y,z, qx,qy,qz,qw, gripper.
const std::vector<std::string>& poseChannelNames();

// The pose channels among `channels` (found by the names above, which import reserves for
// them); `map`, when given, supplies the fixed orientation.
PoseLayout poseLayout(const std::vector<std::string>& channels, const PoseMap* map = nullptr);

// Decides every unset part of `spec` from the columns and their values (`demos`: per demo,
// samples x columns). Throws InputError at `source` for a named column that is missing (listing
// those that exist), for what stays ambiguous (naming the choices and the flag), and for a frame
// rotation that is not a unit quaternion. `time` is the time column(s) the reader used;
// `firstStamp` a demo's first raw time, for unit detection by magnitude (Unix stamps).
PoseMap resolvePoseMap(const PoseMapSpec& spec, const std::vector<std::string>& columns,
                       const std::vector<const Eigen::MatrixXd*>& demos, const std::string& time,
                       double firstStamp, const std::filesystem::path& source);

// The channels import produces: the pose channels the map has, then the plain ones.
std::vector<std::string> convertedChannels(const PoseMap& map);
// The source columns convertedChannels is made from, in the order toSourceUnits writes them.
std::vector<std::string> sourceColumns(const PoseMap& map);

// One demo's values (samples x columns, in `columns` order) as convertedChannels. Quaternions
// are normalized and kept in one hemisphere along the demo. Throws InputError naming the file,
// the line (lines[i] when given, else the sample) and the column for a zero-norm quaternion or a
// non-finite angle. Appends one warning to `problems` when the gripper leaves [closed, open] by
// more than 10 % of its travel.
Eigen::MatrixXd toPoseChannels(const PoseMap& map, const std::vector<std::string>& columns,
                               const Eigen::MatrixXd& values, const std::filesystem::path& file,
                               const std::vector<int>& lines, std::vector<Diagnostic>& problems);

// The inverse: convertedChannels values back to sourceColumns in the log's own units and form.
Eigen::MatrixXd toSourceUnits(const PoseMap& map, const Eigen::MatrixXd& converted);

double secondsPer(TimeUnit unit);
double metresPer(LengthUnit unit);

// "pose map: position pos_x,pos_y,pos_z (m) · orientation quat-xyzw ori_x,... · gripper g
// open=95 closed=8 · time stamp (s) · frame identity (detected: position, gripper)"
std::string describePoseMap(const PoseMap& map);

// The map as a spec that gives every part, so a re-import reads the columns the same way.
PoseMapSpec poseMapSpecOf(const PoseMap& map);

// JSON (docs/formats.md). A spec's unset parts are left out; a map writes every part.
nlohmann::json poseMapSpecJson(const PoseMapSpec& spec);
nlohmann::json poseMapJson(const PoseMap& map);
// Throws InputError naming `file` and the field path (under `path`, e.g. "dataset.poseMap").
PoseMapSpec parsePoseMapSpec(const nlohmann::json& j, const std::filesystem::path& file,
                             const std::string& path = {});
PoseMap parsePoseMap(const nlohmann::json& j, const std::filesystem::path& file,
                     const std::string& path = {});
// A --pose-map file.
PoseMapSpec loadPoseMapSpec(const std::filesystem::path& file);

// Parsers for the CLI's words; std::nullopt for an unknown word.
std::optional<LengthUnit> lengthUnitNamed(const std::string& name);            // m, cm, mm
std::optional<TimeUnit> timeUnitNamed(const std::string& name);                // s, ms, us, ns
std::optional<OrientationForm> orientationFormNamed(const std::string& name);  // quat-xyzw...
std::string nameOf(LengthUnit unit);
std::string nameOf(TimeUnit unit);
std::string nameOf(OrientationForm form);

}  // namespace sb
