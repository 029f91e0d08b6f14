// robomimic HDF5 files written here with libhdf5: demos named by their group, the end-effector
// observations detected as the pose map, mask filters, and the errors bad files get.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>

#include "core/data/importer.h"
#include "data_test_util.h"

namespace sb {
namespace {

using test::TempDir;

// Writes a float64 dataset of `dims` (rank 1..4) at `path`, creating the groups on the way.
void writeDoubles(hid_t file, const std::string& path, const std::vector<hsize_t>& dims,
                  const std::vector<double>& values) {
    const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl, 1);
    const hid_t space = H5Screate_simple(int(dims.size()), dims.data(), nullptr);
    const hid_t set =
        H5Dcreate2(file, path.c_str(), H5T_IEEE_F64LE, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(set);
    H5Sclose(space);
    H5Pclose(lcpl);
}

// One robomimic demo of `rows` samples: a line in x, the gripper closing halfway.
void writeDemo(hid_t file, const std::string& name, hsize_t rows, hsize_t quatRows = 0) {
    std::vector<double> pos, quat, grip, image(rows * 2 * 2 * 3, 0.5);
    for (hsize_t i = 0; i < rows; ++i) {
        pos.insert(pos.end(), {0.1 + 0.01 * double(i), -0.2, 0.9});
        grip.insert(grip.end(), {i < rows / 2 ? 0.04 : 0.0, i < rows / 2 ? -0.04 : 0.0});
    }
    quatRows = quatRows ? quatRows : rows;
    for (hsize_t i = 0; i < quatRows; ++i) quat.insert(quat.end(), {1.0, 0.0, 0.0, 0.0});
    const std::string obs = "data/" + name + "/obs/";
    writeDoubles(file, obs + "robot0_eef_pos", {rows, 3}, pos);
    writeDoubles(file, obs + "robot0_eef_quat", {quatRows, 4}, quat);
    writeDoubles(file, obs + "robot0_gripper_qpos", {rows, 2}, grip);
    writeDoubles(file, obs + "agentview_image", {rows, 2, 2, 3}, image);
    writeDoubles(file, "data/" + name + "/actions", {rows, 7}, std::vector<double>(rows * 7, 0));
}

void writeMask(hid_t file, const std::string& filter, const std::vector<std::string>& demos) {
    const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl, 1);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 8);
    std::string bytes;
    for (const std::string& d : demos) bytes += d + std::string(8 - d.size(), '\0');
    const hsize_t n = demos.size();
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t set =
        H5Dcreate2(file, ("mask/" + filter).c_str(), type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
    H5Dclose(set);
    H5Sclose(space);
    H5Tclose(type);
    H5Pclose(lcpl);
}

std::filesystem::path robomimicFile(const TempDir& dir, bool badLengths = false) {
    const std::filesystem::path path = dir / "low_dim.hdf5";
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    writeDemo(file, "demo_10", 12);
    writeDemo(file, "demo_1", 10);
    writeDemo(file, "demo_0", 11, badLengths ? 9 : 0);
    writeMask(file, "train", {"demo_0", "demo_10"});
    H5Fclose(file);
    return path;
}

TEST(Hdf5Import, RobomimicDemosAreNamedByGroupAndTheirPoseIsDetected) {
    TempDir dir;
    const ImportResult r = importDataset(robomimicFile(dir));
    ASSERT_EQ(r.dataset.demos.size(), 3u);
    EXPECT_EQ(r.dataset.demos[0].id, "demo_0");
    EXPECT_EQ(r.dataset.demos[1].id, "demo_1");
    EXPECT_EQ(r.dataset.demos[2].id, "demo_10");
    EXPECT_DOUBLE_EQ(r.dataset.demos[2].duration, 11.0 / 20.0);  // 20 Hz
    const PoseMap& map = r.dataset.poseMap;
    EXPECT_EQ(map.position, (std::vector<std::string>{"robot0_eef_pos_0", "robot0_eef_pos_1",
                                                      "robot0_eef_pos_2"}));
    EXPECT_EQ(map.orientationForm, OrientationForm::QuatXyzw);
    EXPECT_EQ(map.gripper, "robot0_gripper_qpos_0");
    EXPECT_DOUBLE_EQ(map.gripperOpen, 0.04);
    EXPECT_DOUBLE_EQ(map.gripperClosed, 0.0);
    EXPECT_EQ(r.dataset.channels, (std::vector<std::string>{"x", "y", "z", "qx", "qy", "qz", "qw",
                                                            "gripper", "robot0_gripper_qpos_1"}));
    // The image (rank 4) is no channel; the quaternion (1, 0, 0, 0) in x-y-z-w is 180 degrees
    // about x, kept as read.
    const Demonstration& d = r.dataset.demos[0];
    EXPECT_DOUBLE_EQ(d.values(0, 0), 0.1);
    EXPECT_DOUBLE_EQ(std::abs(d.values(0, 3)), 1.0);
    EXPECT_DOUBLE_EQ(d.values(0, 7), 1.0);   // open
    EXPECT_DOUBLE_EQ(d.values(10, 7), 0.0);  // closed
}

TEST(Hdf5Import, AMaskFilterChoosesTheDemos) {
    TempDir dir;
    ImportOptions options;
    options.hdf5Filter = "train";
    const ImportResult r = importDataset(robomimicFile(dir), options);
    ASSERT_EQ(r.dataset.demos.size(), 2u);
    EXPECT_EQ(r.dataset.demos[0].id, "demo_0");
    EXPECT_EQ(r.dataset.demos[1].id, "demo_10");
    options.hdf5Filter = "valid";
    try {
        importDataset(robomimicFile(dir), options);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().field, "mask/valid");
        EXPECT_NE(std::string(e.what()).find("filters: train"), std::string::npos) << e.what();
    }
}

TEST(Hdf5Import, BadFilesNameTheDatasetPath) {
    TempDir dir;
    try {
        importDataset(robomimicFile(dir, true));
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().field, "data/demo_0/obs/robot0_eef_quat") << e.what();
        EXPECT_NE(std::string(e.what()).find("9 rows"), std::string::npos) << e.what();
    }
    const auto text = dir.write("fake.hdf5", "t,x\n0,1\n");
    try {
        importDataset(text);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("not an HDF5 file"), std::string::npos) << e.what();
    }
    const std::filesystem::path empty = dir / "empty.h5";
    H5Fclose(H5Fcreate(empty.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    try {
        importDataset(empty);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().field, "data");
    }
}

// libhdf5 1.10 reads from a NULL pointer on this file (found by tests/fuzz): the reader runs in
// a child process, so the import ends with an error naming the file, and this process lives on.
TEST(Hdf5Import, AFileThatCrashesLibhdf5CostsAnErrorNotTheProgram) {
    TempDir dir;
    const std::filesystem::path file = dir / "damaged.hdf5";
    std::filesystem::copy_file(std::filesystem::path(SKILLBENCH_TEST_DATA) /
                                   "fuzz/hdf5/crash-8395188c8f137144bb2aed0a2d37d07afebff65a",
                               file);
    for (int again = 0; again < 2; ++again) {
        try {
            importDataset(file);
            FAIL();
        } catch (const InputError& e) {
            EXPECT_EQ(e.diagnostic().file, file) << e.what();
            EXPECT_NE(std::string(e.what()).find("the HDF5 reader stopped before it finished"),
                      std::string::npos)
                << e.what();
        }
    }
    EXPECT_EQ(importDataset(robomimicFile(dir)).dataset.demos.size(), 3u);  // and reads on
}

}  // namespace
}  // namespace sb
