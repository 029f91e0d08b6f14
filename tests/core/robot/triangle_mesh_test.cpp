// Mesh loading through assimp: STL ascii/binary, OBJ, Collada unit and up axis, broken files.
#include "core/robot/triangle_mesh.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/util/diagnostic.h"
#include "tests/core/robot/mesh_fixtures.h"
#include "tests/support/temp_dir.h"

namespace sb {
namespace {

Eigen::Vector3f maxCorner(const TriangleMesh& m) {
    Eigen::Vector3f c = Eigen::Vector3f::Constant(-1e9F);
    for (const auto& v : m.vertices) c = c.cwiseMax(v);
    return c;
}

// Writes `text` as `name` into a fresh folder and loads it.
TriangleMesh loadWritten(const std::string& name, const std::string& text) {
    test::TempDir dir;
    return loadMesh(dir.write(name, text));
}

TEST(TriangleMesh, ReadsAsciiStl) {
    const TriangleMesh m = loadWritten("tri.stl", test::asciiStl());
    EXPECT_EQ(m.triangleCount(), 1U);
    EXPECT_EQ(m.normals.size(), m.vertices.size());
    EXPECT_NEAR(maxCorner(m).x(), 1.0F, 1e-6F);
}

TEST(TriangleMesh, ReadsBinaryStlEvenWhenItsHeaderSaysSolid) {
    test::TempDir dir;
    EXPECT_EQ(loadMesh(dir.write("a.stl", test::binaryStl(3))).triangleCount(), 3U);
    const TriangleMesh m = loadMesh(dir.write("b.STL", test::binaryStl(2, "solid exported")));
    EXPECT_EQ(m.triangleCount(), 2U);
    EXPECT_NEAR(maxCorner(m).x(), 2.0F, 1e-6F);
}

TEST(TriangleMesh, TruncatedBinaryStlIsAnErrorNamingTheFile) {
    test::TempDir dir;
    std::string data = test::binaryStl(10);
    data.resize(data.size() - 70);  // a download cut short
    const auto file = dir.write("cut.stl", data);
    try {
        loadMesh(file);
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().file, file);
    }
}

TEST(TriangleMesh, AsciiStlWithGarbageIsAnError) {
    EXPECT_THROW(loadWritten("bad.stl", "solid x\n facet normal nonsense\n"), InputError);
}

TEST(TriangleMesh, ReadsObj) {
    const TriangleMesh m = loadWritten("tri.obj", test::objTriangle());
    EXPECT_EQ(m.triangleCount(), 1U);
    EXPECT_NEAR(maxCorner(m).y(), 0.5F, 1e-6F);
}

TEST(TriangleMesh, ColladaUnitAndZUpAreHonoured) {
    const TriangleMesh m =
        loadWritten("z.dae", test::colladaTriangle("Z_UP", "100 0 0 0 50 0 0 0 100"));
    ASSERT_EQ(m.triangleCount(), 1U);
    const Eigen::Vector3f c = maxCorner(m);
    EXPECT_NEAR(c.x(), 1.0F, 1e-5F);
    EXPECT_NEAR(c.y(), 0.5F, 1e-5F);
    EXPECT_NEAR(c.z(), 1.0F, 1e-5F);  // still up: not turned into assimp's y-up
}

TEST(TriangleMesh, ColladaYUpIsTurnedZUp) {
    const TriangleMesh m =
        loadWritten("y.dae", test::colladaTriangle("Y_UP", "0 0 0 50 0 0 0 100 0"));
    const Eigen::Vector3f c = maxCorner(m);
    EXPECT_NEAR(c.x(), 0.5F, 1e-5F);
    EXPECT_NEAR(c.z(), 1.0F, 1e-5F);
}

TEST(TriangleMesh, ReadsGltf) {
    const TriangleMesh m = loadWritten("tri.gltf", test::gltfTriangle());
    EXPECT_EQ(m.triangleCount(), 1U);
    EXPECT_NEAR(maxCorner(m).x(), 1.0F, 1e-6F);
}

TEST(TriangleMesh, MissingFileIsAnError) {
    test::TempDir dir;
    EXPECT_THROW(loadMesh(dir / "none.stl"), InputError);
}

TEST(TriangleMesh, CacheReturnsTheSameMeshForTheSameFile) {
    test::TempDir dir;
    const auto file = dir.write("tri.stl", test::asciiStl());
    EXPECT_EQ(cachedMesh(file).get(), cachedMesh(dir.path() / "." / "tri.stl").get());
}

TEST(TriangleMesh, BoxHasTwelveOutwardTriangles) {
    const TriangleMesh m = boxMesh(Eigen::Vector3f(1, 2, 3));
    ASSERT_EQ(m.triangleCount(), 12U);
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const Eigen::Vector3f& a = m.vertices[m.indices[3 * t]];
        const Eigen::Vector3f& b = m.vertices[m.indices[3 * t + 1]];
        const Eigen::Vector3f& c = m.vertices[m.indices[3 * t + 2]];
        EXPECT_GT((b - a).cross(c - a).dot(a), 0.0F);
    }
}

}  // namespace
}  // namespace sb
