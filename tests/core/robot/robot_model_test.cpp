// URDF loading: structure, mesh URIs and packages, per-link mesh errors.
#include "core/robot/robot_model.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "core/util/diagnostic.h"
#include "tests/core/robot/mesh_fixtures.h"
#include "tests/support/temp_dir.h"

namespace sb {
namespace {

std::string robotWith(const std::string& body) {
    return "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n" + body + "</robot>\n";
}

std::string meshLink(const std::string& name, const std::string& uri) {
    return "<link name=\"" + name + "\"><visual><geometry><mesh filename=\"" + uri +
           "\" scale=\"2 2 2\"/></geometry></visual></link>\n";
}

std::string fixedJoint(const std::string& name, const std::string& parent,
                       const std::string& child) {
    return "<joint name=\"" + name + "\" type=\"fixed\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/></joint>\n";
}

std::string errorOf(const std::filesystem::path& file) {
    try {
        loadUrdf(file);
    } catch (const InputError& e) {
        return e.diagnostic().text();
    }
    return "";
}

TEST(RobotModel, ReadsLinksJointsLimitsMimicAndMaterials) {
    test::TempDir dir;
    const auto file = dir.write("r.urdf", robotWith(R"(
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="base"><visual><origin xyz="0 0 0.1"/><geometry><box size="1 2 3"/></geometry>
    <material name="red"/></visual></link>
  <link name="arm"><visual><geometry><cylinder radius="0.1" length="0.5"/></geometry></visual>
    <visual><geometry><sphere radius="0.2"/></geometry></visual></link>
  <link name="f1"/><link name="f2"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 1" rpy="0 0 1.5707963"/><axis xyz="0 0 2"/>
    <limit lower="-1" upper="2" effort="10" velocity="3"/></joint>
  <joint name="j2" type="prismatic"><parent link="arm"/><child link="f1"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="1" velocity="1"/></joint>
  <joint name="j3" type="prismatic"><parent link="arm"/><child link="f2"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="1" velocity="1"/>
    <mimic joint="j2" multiplier="-1" offset="0.01"/></joint>
  <transmission name="t"><type>x</type></transmission>
  <gazebo reference="arm"><material>Gazebo/Red</material></gazebo>
  <ros2_control name="rc" type="system"><hardware><plugin>x</plugin></hardware></ros2_control>
)"));
    const RobotModel r = loadUrdf(file);
    EXPECT_EQ(r.name, "r");
    EXPECT_EQ(r.root, "base");
    ASSERT_EQ(r.links.size(), 4U);
    EXPECT_EQ(r.links[0].name, "base");
    const Visual& box = r.links[0].visuals.at(0);
    EXPECT_EQ(box.kind, GeometryKind::Box);
    EXPECT_EQ(box.size, Eigen::Vector3d(1, 2, 3));
    EXPECT_NEAR(box.origin.translation().z(), 0.1, 1e-12);
    EXPECT_FLOAT_EQ(box.color[0], 1.0F);
    EXPECT_FLOAT_EQ(box.color[1], 0.0F);
    const Link& arm = r.links[static_cast<std::size_t>(r.findLink("arm"))];
    ASSERT_EQ(arm.visuals.size(), 2U);
    EXPECT_EQ(arm.visuals[0].kind, GeometryKind::Cylinder);
    EXPECT_DOUBLE_EQ(arm.visuals[0].length, 0.5);
    EXPECT_EQ(arm.visuals[1].kind, GeometryKind::Sphere);
    const Joint& j1 = r.joints[static_cast<std::size_t>(r.findJoint("j1"))];
    EXPECT_EQ(j1.type, JointType::Revolute);
    EXPECT_EQ(j1.parent, "base");
    EXPECT_EQ(j1.axis, Eigen::Vector3d::UnitZ());  // normalised
    EXPECT_DOUBLE_EQ(j1.limits.lower, -1.0);
    EXPECT_DOUBLE_EQ(j1.limits.upper, 2.0);
    EXPECT_DOUBLE_EQ(j1.limits.velocity, 3.0);
    EXPECT_NEAR((j1.origin.linear() * Eigen::Vector3d::UnitX()).y(), 1.0, 1e-6);
    const Joint& j3 = r.joints[static_cast<std::size_t>(r.findJoint("j3"))];
    ASSERT_TRUE(j3.mimic.has_value());
    EXPECT_EQ(j3.mimic->joint, "j2");
    EXPECT_DOUBLE_EQ(j3.mimic->multiplier, -1.0);
    EXPECT_DOUBLE_EQ(j3.mimic->offset, 0.01);
    EXPECT_TRUE(r.loadErrors().empty());
}

TEST(RobotModel, MissingLinkIsAnErrorNamingFileAndLink) {
    test::TempDir dir;
    const auto file =
        dir.write("r.urdf", robotWith("<link name=\"a\"/>" + fixedJoint("j", "a", "ghost")));
    const std::string e = errorOf(file);
    EXPECT_NE(e.find(file.string()), std::string::npos) << e;
    EXPECT_NE(e.find("ghost"), std::string::npos) << e;
}

TEST(RobotModel, JointCycleIsAnError) {
    test::TempDir dir;
    const auto file =
        dir.write("r.urdf", robotWith("<link name=\"a\"/><link name=\"b\"/>" +
                                      fixedJoint("ab", "a", "b") + fixedJoint("ba", "b", "a")));
    const std::string e = errorOf(file);
    EXPECT_NE(e.find(file.string()), std::string::npos) << e;
    EXPECT_NE(e.find("root"), std::string::npos) << e;
}

TEST(RobotModel, NotXmlIsAnError) {
    test::TempDir dir;
    EXPECT_NE(errorOf(dir.write("r.urdf", "<robot name=\"x\"><link")), "");
    EXPECT_NE(errorOf(dir / "missing.urdf").find("cannot open"), std::string::npos);
}

TEST(RobotModel, BrokenMeshIsAnErrorOnItsLinkAndTheRestLoads) {
    test::TempDir dir;
    std::string cut = test::binaryStl(10);
    cut.resize(200);
    dir.write("meshes/cut.stl", cut);
    dir.write("meshes/good.stl", test::asciiStl());
    const auto file = dir.write(
        "r.urdf", robotWith(meshLink("a", "meshes/good.stl") + meshLink("b", "meshes/cut.stl") +
                            meshLink("c", "meshes/nothing.stl") + fixedJoint("ab", "a", "b") +
                            fixedJoint("bc", "b", "c")));
    const RobotModel r = loadUrdf(file);
    ASSERT_EQ(r.links.size(), 3U);
    const Visual& good = r.links[0].visuals.at(0);
    EXPECT_FALSE(good.meshFailed);
    ASSERT_TRUE(good.mesh);
    EXPECT_EQ(good.mesh->triangleCount(), 1U);
    EXPECT_EQ(good.scale, Eigen::Vector3d(2, 2, 2));
    EXPECT_TRUE(r.links[0].errors.empty());
    for (std::size_t i : {1U, 2U}) {
        EXPECT_EQ(r.links[i].errors.size(), 1U) << r.links[i].name;
        EXPECT_TRUE(r.links[i].visuals.at(0).meshFailed);
        EXPECT_TRUE(r.links[i].visuals.at(0).mesh);  // something to draw in its place
    }
    EXPECT_NE(r.links[2].errors[0].find("nothing.stl"), std::string::npos);
    EXPECT_EQ(r.loadErrors().size(), 2U);
}

TEST(RobotModel, MeshNameDifferingInCaseIsFoundWithAWarning) {
    test::TempDir dir;
    dir.write("meshes/Part.STL", test::asciiStl());
    const RobotModel r = loadUrdf(dir.write("r.urdf", robotWith(meshLink("a", "meshes/part.stl"))));
    EXPECT_TRUE(r.links[0].errors.empty());
    EXPECT_FALSE(r.links[0].visuals[0].meshFailed);
    ASSERT_EQ(r.links[0].warnings.size(), 1U);
    EXPECT_NE(r.links[0].warnings[0].find("Part.STL"), std::string::npos);
}

TEST(RobotModel, PackageUrisResolveThroughGivenRootsAndRosPackagePath) {
    test::TempDir dir;
    dir.write("pkgroot/arm_description/meshes/a.stl", test::asciiStl());
    dir.write("ros/other_pkg/m/b.obj", test::objTriangle());
    dir.write("abs.stl", test::asciiStl());
    const std::string body = meshLink("a", "package://arm_description/meshes/a.stl") +
                             meshLink("b", "package://other_pkg/m/b.obj") +
                             meshLink("c", "file://" + (dir / "abs.stl").string()) +
                             fixedJoint("ab", "a", "b") + fixedJoint("bc", "a", "c");
    const auto file = dir.write("urdf/r.urdf", robotWith(body));
    ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + (dir / "ros").string()).c_str(), 1);
    const RobotModel r = loadUrdf(file, {{"arm_description", dir / "pkgroot/arm_description"}});
    ::unsetenv("ROS_PACKAGE_PATH");
    EXPECT_TRUE(r.loadErrors().empty()) << r.loadErrors().front();
    EXPECT_EQ(r.links[0].visuals[0].meshFile, dir / "pkgroot/arm_description/meshes/a.stl");
    EXPECT_EQ(r.links[1].visuals[0].meshFile, dir / "ros/other_pkg/m/b.obj");
}

// an unknown package fails its link only, like a missing mesh file.
TEST(RobotModel, UnknownPackageIsAnErrorOnItsLinkNamingPackageAndLink) {
    test::TempDir dir;
    dir.write("good.stl", test::asciiStl());
    const auto file = dir.write(
        "r.urdf",
        robotWith(meshLink("base", "good.stl") + meshLink("arm", "package://nowhere/x.stl") +
                  meshLink("cam", "model://cam/c.dae") + fixedJoint("j", "base", "arm") +
                  fixedJoint("k", "base", "cam")));
    const RobotModel r = loadUrdf(file);
    ASSERT_EQ(r.links.size(), 3U);
    EXPECT_FALSE(r.links[0].visuals.at(0).meshFailed);
    const Link& arm = r.links[static_cast<std::size_t>(r.findLink("arm"))];
    ASSERT_EQ(arm.errors.size(), 1U);
    EXPECT_TRUE(arm.visuals.at(0).meshFailed);
    EXPECT_TRUE(arm.visuals.at(0).mesh);  // the stand-in box
    const Link& cam = r.links[static_cast<std::size_t>(r.findLink("cam"))];
    ASSERT_EQ(cam.errors.size(), 1U);
    EXPECT_NE(cam.errors[0].find("scheme 'model'"), std::string::npos) << cam.errors[0];
    const std::vector<std::string> errors = r.loadErrors();
    ASSERT_EQ(errors.size(), 2U);
    EXPECT_NE(errors[0].find("link arm"), std::string::npos) << errors[0];
    EXPECT_NE(errors[0].find("unknown package 'nowhere'"), std::string::npos) << errors[0];
    EXPECT_NE(errors[0].find("package://nowhere/x.stl"), std::string::npos) << errors[0];
}

TEST(RobotModel, PackagesUnderAFolderAreItsSubfolders) {
    test::TempDir dir;
    dir.write("ws/arm_description/meshes/a.stl", test::asciiStl());
    dir.write("ws/not_a_package.txt", "x");
    dir.write("other/arm_description/meshes/a.stl", test::asciiStl());
    PackagePaths packages;
    addPackagesUnder(dir / "ws", packages);
    addPackagesUnder(dir / "other", packages);  // the first root keeps the name
    addPackagesUnder(dir / "missing", packages);
    ASSERT_EQ(packages.size(), 1U);
    EXPECT_EQ(packages.at("arm_description"), dir / "ws/arm_description");
    const auto file =
        dir.write("r.urdf", robotWith(meshLink("a", "package://arm_description/meshes/a.stl")));
    EXPECT_TRUE(loadUrdf(file, packages).loadErrors().empty());
}

TEST(RobotModel, BundledUr10Loads) {
    const RobotModel r = loadUrdf(defaultRobotPath());
    EXPECT_EQ(r.root, "base_link");
    EXPECT_GE(r.findLink("tcp"), 0);
    EXPECT_TRUE(r.loadErrors().empty());
}

}  // namespace
}  // namespace sb
