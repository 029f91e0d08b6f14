// The pose map: detection from real-looking headers, every orientation form against quaternions
// worked out by hand, units, frames, time units, the JSON form, and the errors bad maps get.
#include <gtest/gtest.h>

#include <cmath>

#include "core/data/importer.h"
#include "core/data/pose_map.h"
#include "data_test_util.h"

namespace sb {
namespace {

using test::TempDir;

// Resolves a map for one demo whose columns are `columns`, all values `value`.
PoseMap detect(const std::vector<std::string>& columns, double value = 0.1,
               const PoseMapSpec& spec = {}) {
    const Eigen::MatrixXd values =
        Eigen::MatrixXd::Constant(2, Eigen::Index(columns.size()), value);
    return resolvePoseMap(spec, columns, {&values}, "t", 0.0, "data");
}

struct HeaderCase {
    std::vector<std::string> columns;
    std::vector<std::string> position, orientation;
    std::string gripper;
};

TEST(PoseMapDetection, FindsThePoseInCommonHeaders) {
    const std::vector<HeaderCase> cases = {
        {{"x", "y", "z", "qx", "qy", "qz", "qw", "gripper"},
         {"x", "y", "z"},
         {"qx", "qy", "qz", "qw"},
         "gripper"},
        {{"pos_x", "pos_y", "pos_z", "ori_x", "ori_y", "ori_z", "ori_w", "gripper_position",
          "gripper_force"},
         {"pos_x", "pos_y", "pos_z"},
         {"ori_x", "ori_y", "ori_z", "ori_w"},
         "gripper_position"},
        {{"________p_x________", "________p_y________", "________p_z________", "right_s0",
          "gripper_position"},
         {"________p_x________", "________p_y________", "________p_z________"},
         {},
         "gripper_position"},
        {{"position.x", "position.y", "position.z", "orientation.w", "orientation.x",
          "orientation.y", "orientation.z"},
         {"position.x", "position.y", "position.z"},
         {"orientation.x", "orientation.y", "orientation.z", "orientation.w"},
         ""},
        {{"ee_pos_0", "ee_pos_1", "ee_pos_2", "gripper_width"},
         {"ee_pos_0", "ee_pos_1", "ee_pos_2"},
         {},
         "gripper_width"},
        {{"robot0_eef_pos_0", "robot0_eef_pos_1", "robot0_eef_pos_2", "robot0_eef_quat_0",
          "robot0_eef_quat_1", "robot0_eef_quat_2", "robot0_eef_quat_3", "robot0_gripper_qpos_0",
          "robot0_gripper_qpos_1"},
         {"robot0_eef_pos_0", "robot0_eef_pos_1", "robot0_eef_pos_2"},
         {"robot0_eef_quat_0", "robot0_eef_quat_1", "robot0_eef_quat_2", "robot0_eef_quat_3"},
         "robot0_gripper_qpos_0"},
        {{"cartesian_position_0", "cartesian_position_1", "cartesian_position_2", "q_x", "q_y",
          "q_z", "q_w", "finger_0"},
         {"cartesian_position_0", "cartesian_position_1", "cartesian_position_2"},
         {"q_x", "q_y", "q_z", "q_w"},
         "finger_0"},
        {{"position_x", "position_y", "position_z", "quat_w", "quat_x", "quat_y", "quat_z"},
         {"position_x", "position_y", "position_z"},
         {"quat_x", "quat_y", "quat_z", "quat_w"},
         ""},
        {{"X", "Y", "Z", "roll", "pitch", "yaw", "Gripper"},
         {"X", "Y", "Z"},
         {"roll", "pitch", "yaw"},
         "Gripper"},
    };
    for (const HeaderCase& c : cases) {
        SCOPED_TRACE(c.columns.front());
        const PoseMap map = detect(c.columns);
        EXPECT_EQ(map.position, c.position);
        EXPECT_EQ(map.orientation, c.orientation);
        EXPECT_EQ(map.gripper, c.gripper);
        EXPECT_FALSE(map.detected.empty());
    }
    const PoseMap rpy = detect({"x", "y", "z", "roll", "pitch", "yaw"});
    EXPECT_EQ(rpy.orientationForm, OrientationForm::RpyRad);
    const PoseMap deg = detect({"roll", "pitch", "yaw"}, 90.0);
    EXPECT_EQ(deg.orientationForm, OrientationForm::RpyDeg);
    EXPECT_FALSE(deg.hasPosition());
}

TEST(PoseMapDetection, AmbiguityNamesTheChoicesAndTheFlag) {
    try {
        detect({"x", "y", "z", "rx", "ry", "rz"});
        FAIL() << "rx, ry, rz accepted without a form";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("rpy-rad:rx,ry,rz"), std::string::npos) << what;
        EXPECT_NE(what.find("rotvec:rx,ry,rz"), std::string::npos) << what;
    }
    try {
        detect({"x", "y", "z", "pos_x", "pos_y", "pos_z"});
        FAIL() << "two position candidates accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--position"), std::string::npos) << e.what();
    }
    // A velocity triple next to the position is not a second candidate.
    EXPECT_EQ(detect({"pos_x", "pos_y", "pos_z", "vel_x", "vel_y", "vel_z"}).position,
              (std::vector<std::string>{"pos_x", "pos_y", "pos_z"}));
    try {
        detect({"px", "py", "pz"}, 120.0);
        FAIL() << "120 read as metres";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--position-unit"), std::string::npos) << e.what();
    }
    EXPECT_EQ(detect({"px", "py", "pz"}, 800.0).positionUnit, LengthUnit::Millimetre);
}

TEST(PoseMapDetection, AMissingColumnListsThoseThatExist) {
    PoseMapSpec spec;
    spec.position = {"a", "b", "c"};
    try {
        detect({"a", "b", "d"}, 0.1, spec);
        FAIL();
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("'c'"), std::string::npos) << what;
        EXPECT_NE(what.find("columns: a, b, d"), std::string::npos) << what;
    }
}

// One sample through the map: the converted row.
Eigen::VectorXd convert(const PoseMap& map, const std::vector<std::string>& columns,
                        const std::vector<double>& row) {
    Eigen::MatrixXd values(1, Eigen::Index(row.size()));
    for (std::size_t i = 0; i < row.size(); ++i) values(0, Eigen::Index(i)) = row[i];
    std::vector<Diagnostic> problems;
    return toPoseChannels(map, columns, values, "f.csv", {}, problems).row(0).transpose();
}

PoseMap orientationMap(OrientationForm form, std::vector<std::string> columns) {
    PoseMap map;
    map.position = {"px", "py", "pz"};
    map.orientationForm = form;
    map.orientation = std::move(columns);
    return map;
}

void expectQuaternion(const Eigen::VectorXd& row, double x, double y, double z, double w) {
    // Either sign is the same rotation; import keeps w >= 0 at the first sample.
    const double s = row[6] * w < 0 ? -1.0 : 1.0;
    EXPECT_NEAR(s * row[3], x, 1e-9);
    EXPECT_NEAR(s * row[4], y, 1e-9);
    EXPECT_NEAR(s * row[5], z, 1e-9);
    EXPECT_NEAR(s * row[6], w, 1e-9);
}

TEST(PoseMapConversion, EveryOrientationFormGivesTheHandComputedQuaternion) {
    const double h = std::sqrt(0.5);
    const std::vector<std::string> cols4 = {"px", "py", "pz", "a", "b", "c", "d"};
    const std::vector<std::string> cols3 = {"px", "py", "pz", "a", "b", "c"};
    // 90 degrees about z: (0, 0, sin 45, cos 45).
    expectQuaternion(convert(orientationMap(OrientationForm::QuatXyzw, {"a", "b", "c", "d"}), cols4,
                             {0, 0, 0, 0, 0, h, h}),
                     0, 0, h, h);
    expectQuaternion(convert(orientationMap(OrientationForm::QuatWxyz, {"a", "b", "c", "d"}), cols4,
                             {0, 0, 0, h, 0, 0, h}),
                     0, 0, h, h);
    expectQuaternion(convert(orientationMap(OrientationForm::RpyRad, {"a", "b", "c"}), cols3,
                             {0, 0, 0, 0, 0, M_PI / 2}),
                     0, 0, h, h);
    expectQuaternion(convert(orientationMap(OrientationForm::RpyDeg, {"a", "b", "c"}), cols3,
                             {0, 0, 0, 90, 0, 0}),
                     h, 0, 0, h);
    expectQuaternion(convert(orientationMap(OrientationForm::RotationVector, {"a", "b", "c"}),
                             cols3, {0, 0, 0, 0, M_PI / 2, 0}),
                     0, h, 0, h);
    // Fixed axes: roll 90 about x, then yaw 90 about z: q = qz(90) * qx(90) = (1/2, 1/2, 1/2, 1/2).
    expectQuaternion(convert(orientationMap(OrientationForm::RpyDeg, {"a", "b", "c"}), cols3,
                             {0, 0, 0, 90, 0, 90}),
                     0.5, 0.5, 0.5, 0.5);
    // A quaternion given with w first and a negative w comes back with w >= 0.
    expectQuaternion(convert(orientationMap(OrientationForm::QuatWxyz, {"a", "b", "c", "d"}), cols4,
                             {0, 0, 0, -1, 0, 0, 0}),
                     0, 0, 0, 1);
}

TEST(PoseMapConversion, UnitsFrameAndGripperAndBackAgain) {
    PoseMap map = orientationMap(OrientationForm::RpyDeg, {"a", "b", "c"});
    map.positionUnit = LengthUnit::Millimetre;
    map.gripper = "g";
    map.gripperOpen = 96;
    map.gripperClosed = 55;
    map.plain = {"force"};
    // The data frame: 1 m along x from the base, turned 90 degrees about z.
    map.frameTranslation = Eigen::Vector3d(1, 0, 0);
    map.frameRotation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
    const std::vector<std::string> columns = {"force", "px", "py", "pz", "a", "b", "c", "g"};
    const Eigen::VectorXd row = convert(map, columns, {7, 100, 0, 250, 0, 0, 0, 55});
    ASSERT_EQ(row.size(), 9);
    EXPECT_NEAR(row[0], 1.0, 1e-12);  // 0.1 m along the frame's x is the base's y
    EXPECT_NEAR(row[1], 0.1, 1e-12);
    EXPECT_NEAR(row[2], 0.25, 1e-12);
    const double h = std::sqrt(0.5);
    expectQuaternion(row, 0, 0, h, h);
    EXPECT_DOUBLE_EQ(row[7], 0.0);  // closed
    EXPECT_DOUBLE_EQ(row[8], 7.0);  // plain, as it was
    EXPECT_EQ(convertedChannels(map), (std::vector<std::string>{"x", "y", "z", "qx", "qy", "qz",
                                                                "qw", "gripper", "force"}));
    const Eigen::MatrixXd back = toSourceUnits(map, row.transpose());
    EXPECT_EQ(sourceColumns(map),
              (std::vector<std::string>{"px", "py", "pz", "a", "b", "c", "g", "force"}));
    const std::vector<double> want = {100, 0, 250, 0, 0, 0, 55, 7};
    for (std::size_t i = 0; i < want.size(); ++i)
        EXPECT_NEAR(back(0, Eigen::Index(i)), want[i], 1e-9) << sourceColumns(map)[i];
}

TEST(PoseMapConversion, ZeroQuaternionNamesFileLineAndColumn) {
    const PoseMap map = orientationMap(OrientationForm::QuatXyzw, {"a", "b", "c", "d"});
    Eigen::MatrixXd values = Eigen::MatrixXd::Zero(2, 7);
    values(0, 6) = 1;
    std::vector<Diagnostic> problems;
    try {
        toPoseChannels(map, {"px", "py", "pz", "a", "b", "c", "d"}, values, "f.csv", {2, 5},
                       problems);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().line, 5);
        EXPECT_EQ(e.diagnostic().field, "d");
        EXPECT_NE(std::string(e.what()).find("zero-norm quaternion"), std::string::npos);
    }
    const PoseMap rpy = orientationMap(OrientationForm::RpyRad, {"a", "b", "c"});
    values = Eigen::MatrixXd::Zero(1, 6);
    values(0, 4) = NAN;
    try {
        toPoseChannels(rpy, {"px", "py", "pz", "a", "b", "c"}, values, "f.csv", {}, problems);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().field, "b");
        EXPECT_NE(std::string(e.what()).find("non-finite angle at sample 1"), std::string::npos)
            << e.what();
    }
}

TEST(PoseMapConversion, GripperOutsideItsRangeWarnsWithTheRangeSeen) {
    PoseMap map;
    map.gripper = "g";
    map.gripperOpen = 96;
    map.gripperClosed = 55;
    Eigen::MatrixXd values(2, 1);
    values << 52, 99;  // 3 below closed and 3 above open: within 10 % of the 41 of travel
    std::vector<Diagnostic> problems;
    toPoseChannels(map, {"g"}, values, "f.csv", {}, problems);
    EXPECT_TRUE(problems.empty());
    values << 40, 100;
    toPoseChannels(map, {"g"}, values, "f.csv", {}, problems);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].severity, Severity::Warning);
    EXPECT_NE(problems[0].message.find("40..100"), std::string::npos) << problems[0].message;
}

TEST(PoseMapJson, RoundTripsAndRejectsABadFrame) {
    PoseMap map = orientationMap(OrientationForm::QuatWxyz, {"a", "b", "c", "d"});
    map.positionUnit = LengthUnit::Centimetre;
    map.gripper = "g";
    map.gripperOpen = 0.08;
    map.gripperClosed = 0.0;
    map.time = "secs+nsecs";
    map.timeUnit = TimeUnit::Second;
    map.frameTranslation = Eigen::Vector3d(0.1, 0.2, 0.3);
    map.plain = {"force"};
    map.dropped = {"force_z"};
    map.otherClocks = {"Time"};
    map.detected = {"gripper"};
    const PoseMap back = parsePoseMap(poseMapJson(map), "model");
    EXPECT_EQ(poseMapJson(back), poseMapJson(map));
    EXPECT_EQ(describePoseMap(back), describePoseMap(map));

    nlohmann::json bad = {{"frame", {{"rotation", {0, 0, 0, 2}}}}};
    try {
        parsePoseMapSpec(bad, "map.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().field, "frame.rotation");
        EXPECT_NE(std::string(e.what()).find("not a unit quaternion"), std::string::npos);
    }
    bad = {{"orientation", {{"form", "euler"}}}};
    EXPECT_THROW(parsePoseMapSpec(bad, "map.json"), InputError);
}

TEST(PoseMapImport, MillisecondTimeAndSecondsPlusNanoseconds) {
    TempDir dir;
    dir.write("ms.csv", "time_ms,px,py,pz\n0,0,0,0\n1500,0.1,0,0\n");
    const ImportResult ms = importDataset(dir / "ms.csv");
    EXPECT_EQ(ms.dataset.poseMap.timeUnit, TimeUnit::Millisecond);
    EXPECT_DOUBLE_EQ(ms.dataset.demos[0].duration, 1.5);

    ImportOptions given;
    given.pose.timeUnit = TimeUnit::Millisecond;
    dir.write("counter.csv", "Time,px,py,pz\n1,0,0,0\n11,0.1,0,0\n");
    EXPECT_DOUBLE_EQ(importDataset(dir / "counter.csv", given).dataset.demos[0].duration, 0.01);

    dir.write("ros.csv",
              "Time,ROS secs,ROS nsecs,px,py,pz\n1,1700000000,900000000,0,0,0\n"
              "11,1700000001,100000000,0.1,0,0\n");
    const ImportResult ros = importDataset(dir / "ros.csv");
    EXPECT_NEAR(ros.dataset.demos[0].duration, 0.2, 1e-6);
    EXPECT_EQ(ros.dataset.poseMap.time, "ROS secs+ROS nsecs");
    EXPECT_EQ(ros.dataset.poseMap.otherClocks, (std::vector<std::string>{"Time"}));
    EXPECT_EQ(ros.dataset.channels, (std::vector<std::string>{"x", "y", "z"}));
}

TEST(PoseMapImport, ThePlainColumnsStayAndAClashingNameIsAnError) {
    TempDir dir;
    dir.write("a.csv", "t,pos_x,pos_y,pos_z,force\n0,0,0,0,1\n1,0.1,0,0,2\n");
    const ImportResult r = importDataset(dir / "a.csv");
    EXPECT_EQ(r.dataset.channels, (std::vector<std::string>{"x", "y", "z", "force"}));
    EXPECT_EQ(r.dataset.poseMap.plain, (std::vector<std::string>{"force"}));
    dir.write("b.csv", "t,pos_x,pos_y,pos_z,x\n0,0,0,0,1\n1,0.1,0,0,2\n");
    try {
        importDataset(dir / "b.csv");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("column 'x'"), std::string::npos) << e.what();
    }
}

TEST(PoseMapImport, DroppedColumnsLeaveTheRestInPlace) {
    TempDir dir;
    // The force reads thousands: had ranges been looked up among the remaining columns, the
    // position would have read as millimetres and the gripper's range would be the force's.
    dir.write("a.csv", "t,force,px,py,pz,gripper\n0,1500,0.1,0.2,0.3,0\n1,2500,0.2,0.2,0.3,0.08\n");
    ImportOptions options;
    options.pose.drop = {"force"};
    const ImportResult r = importDataset(dir / "a.csv", options);
    EXPECT_EQ(r.dataset.poseMap.positionUnit, LengthUnit::Metre);
    EXPECT_DOUBLE_EQ(r.dataset.poseMap.gripperOpen, 0.08);
    EXPECT_EQ(r.dataset.channels, (std::vector<std::string>{"x", "y", "z", "gripper"}));
    EXPECT_DOUBLE_EQ(r.dataset.demos[0].values(1, 3), 1.0);
    options.pose.drop = {"torque"};
    EXPECT_THROW(importDataset(dir / "a.csv", options), InputError);
}

}  // namespace
}  // namespace sb
