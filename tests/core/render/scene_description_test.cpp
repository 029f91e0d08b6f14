// Tests of the scene description: the kitchen's drawables, gripper marker, cameras, triangles.
#include "core/render/scene_description.h"

#include <gtest/gtest.h>

#include "tests/core/render/render_fixtures.h"

namespace sb {
namespace {

using test::find;
using test::kitchen;

TEST(SceneDescription, KitchenHasEveryFixtureAndObjectWithItsShape) {
    const KitchenScene& scene = kitchen();
    const SceneDescription d = describeKitchen(scene, initialState(scene));
    for (const Fixture& f : scene.fixtures) {
        const Drawable* x = find(d, "fixture/" + f.name);
        ASSERT_NE(x, nullptr) << f.name;
        EXPECT_TRUE(x->pose.translation().isApprox(f.pose.position));
        EXPECT_EQ(x->shape.size, f.shape.size);
    }
    const int tomato = scene.findObject("tomato");
    ASSERT_GE(tomato, 0);
    const Drawable* t = find(d, "object/tomato");
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->shape.kind, DrawShapeKind::Cylinder);
    // Object frames are at the bottom center; drawables at the shape center.
    const Eigen::Vector3d bottom = scene.initial[tomato].pose.position;
    EXPECT_NEAR(t->pose.translation().z() - bottom.z(), 0.5 * scene.objects[tomato].shape.height(),
                1e-12);
    EXPECT_FLOAT_EQ(t->color[0], scene.objects[tomato].color[0]);
    EXPECT_FLOAT_EQ(t->color[3], 1.0F);
}

TEST(SceneDescription, RegionsAreTranslucentPatchesAndThePotRegionIsLeftToItsFixture) {
    const KitchenScene& scene = kitchen();
    const SceneDescription d = describeKitchen(scene, initialState(scene));
    const Drawable* left = find(d, "region/left cupboard");
    ASSERT_NE(left, nullptr);
    EXPECT_LT(left->color[3], 1.0F);
    EXPECT_GT(left->pose.translation().z(),
              scene.regions[scene.findRegion("left cupboard")].support);
    EXPECT_EQ(find(d, "region/pot"), nullptr);
}

TEST(SceneDescription, AbsentObjectsAreNotDrawnAndMovedOnesAreDrawnWhereTheyAre) {
    const KitchenScene& scene = kitchen();
    WorldState state = initialState(scene);
    state.objects[scene.findObject("milk")].status = ObjectStatus::Absent;
    state.objects[scene.findObject("lemon")].pose.position = Eigen::Vector3d(0.3, 0.1, 1.4);
    const SceneDescription d = describeKitchen(scene, state);
    EXPECT_EQ(find(d, "object/milk"), nullptr);
    const Drawable* lemon = find(d, "object/lemon");
    ASSERT_NE(lemon, nullptr);
    EXPECT_NEAR(lemon->pose.translation().x(), 0.3, 1e-12);
    EXPECT_GT(lemon->pose.translation().z(), 1.4);
}

TEST(SceneDescription, GripperFingersOpenWithTheGripperValueAroundTheTcp) {
    const KitchenScene& scene = kitchen();
    Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
    tcp.translation() = Eigen::Vector3d(0.5, 0.0, 1.2);
    auto gap = [&](double opening) {
        SceneDescription d;
        addGripper(d, scene, tcp, opening);
        EXPECT_EQ(d.drawables.size(), 3U);
        const Drawable* l = find(d, "gripper/finger left");
        const Drawable* r = find(d, "gripper/finger right");
        EXPECT_TRUE(l && r);
        if (!l || !r) return 0.0;
        EXPECT_NEAR(0.5 * (l->pose.translation() + r->pose.translation()).z(), 1.2, 1e-12);
        return (l->pose.translation() - r->pose.translation()).norm() - scene.gripper.finger.x();
    };
    EXPECT_NEAR(gap(1.0), scene.gripper.opening, 1e-12);
    EXPECT_LT(gap(0.0), gap(1.0));
    EXPECT_GT(gap(0.0), 0.0);
}

TEST(SceneDescription, KitchenCameraFramesTheWorkspaceNotTheWholeCounter) {
    const KitchenScene& scene = kitchen();
    const SceneDescription d = describeKitchen(scene, initialState(scene));
    ASSERT_FALSE(d.focus.isEmpty());
    EXPECT_TRUE(d.focus.contains(scene.robot.base.position));
    EXPECT_TRUE(d.focus.contains(find(d, "object/tomato")->pose.translation()));
    EXPECT_FALSE(d.focus.contains(find(d, "fixture/counter")->pose.translation()));
    EXPECT_TRUE(framedBounds(d).isApprox(d.focus));
    EXPECT_TRUE(d.camera.center.isApprox(d.focus.center()));
    SceneDescription unfocused = d;
    unfocused.focus.setEmpty();
    EXPECT_TRUE(framedBounds(unfocused).isApprox(sceneBounds(d)));
}

TEST(SceneDescription, RobotLinksAreAppendedUnderTheirNames) {
    SceneDescription d;
    LinkVisual link;
    link.name = "forearm";
    link.shape.kind = DrawShapeKind::Sphere;
    addRobotLinks(d, {link});
    ASSERT_NE(find(d, "robot/forearm"), nullptr);
    EXPECT_EQ(find(d, "robot/forearm")->shape.kind, DrawShapeKind::Sphere);
}

TEST(SceneDescription, WorldPathAddsTheRobotBase) {
    const KitchenScene& scene = kitchen();
    EeTrajectory t;
    t.samples.resize(2);
    t.samples[1].position = Eigen::Vector3d(0.4, 0.1, 0.2);
    const std::vector<Eigen::Vector3d> p = worldPath(scene, t);
    ASSERT_EQ(p.size(), 2U);
    EXPECT_TRUE(p[0].isApprox(scene.robot.base.position));
    EXPECT_TRUE(p[1].isApprox(scene.baseToWorld() * Eigen::Vector3d(0.4, 0.1, 0.2)));
}

TEST(SceneDescription, PresetCamerasLookAtTheBoundsFromTheirSideAndSeeAllOfIt) {
    const KitchenScene& scene = kitchen();
    const Eigen::AlignedBox3d bounds = sceneBounds(describeKitchen(scene, initialState(scene)));
    ASSERT_FALSE(bounds.isEmpty());
    const double radius = 0.5 * bounds.diagonal().norm();
    const Camera front = presetCamera(CameraPreset::Front, bounds);
    EXPECT_TRUE(front.center.isApprox(bounds.center()));
    EXPECT_LT(front.eye.x(), bounds.min().x());
    EXPECT_GT(presetCamera(CameraPreset::Top, bounds).eye.z(), bounds.max().z());
    EXPECT_GT(presetCamera(CameraPreset::Left, bounds).eye.y(), bounds.max().y());
    EXPECT_LT(presetCamera(CameraPreset::Right, bounds).eye.y(), bounds.min().y());
    for (CameraPreset p : {CameraPreset::Front, CameraPreset::Top, CameraPreset::Reset}) {
        const Camera c = presetCamera(p, bounds);
        const double halfFov = 0.5 * c.fovDegrees * M_PI / 180.0;
        EXPECT_GE((c.eye - c.center).norm() * std::sin(halfFov), radius - 1e-9);
        EXPECT_NEAR(c.up.cross(c.eye - c.center).norm() > 1e-6, 1, 0);  // up not along view
    }
}

// Every triangle's winding agrees with its vertex normals: outward faces, lit from outside.
void expectConsistent(const TriangleMesh& m) {
    ASSERT_EQ(m.vertices.size(), m.normals.size());
    ASSERT_FALSE(m.indices.empty());
    ASSERT_EQ(m.indices.size() % 3, 0U);
    for (std::size_t i = 0; i < m.indices.size(); i += 3) {
        for (int k = 0; k < 3; ++k) ASSERT_LT(m.indices[i + k], m.vertices.size());
        const Eigen::Vector3f& a = m.vertices[m.indices[i]];
        const Eigen::Vector3f face =
            (m.vertices[m.indices[i + 1]] - a).cross(m.vertices[m.indices[i + 2]] - a);
        if (face.norm() < 1e-12F) continue;  // degenerate at a sphere's pole
        EXPECT_GT(face.dot(m.normals[m.indices[i]]), 0.0F) << "triangle " << i / 3;
    }
}

TEST(Triangulate, ShapesHaveOutwardTrianglesAndTheirSize) {
    for (DrawShapeKind kind :
         {DrawShapeKind::Box, DrawShapeKind::Cylinder, DrawShapeKind::Sphere}) {
        DrawShape s;
        s.kind = kind;
        s.size = kind == DrawShapeKind::Sphere ? Eigen::Vector3d::Constant(0.4)
                                               : Eigen::Vector3d(0.2, 0.2, 0.6);
        const TriangleMesh m = triangulate(s);
        expectConsistent(m);
        Eigen::AlignedBox3f box;
        for (const Eigen::Vector3f& v : m.vertices) box.extend(v);
        EXPECT_TRUE(box.sizes().isApprox(s.size.cast<float>(), 1e-5F)) << static_cast<int>(kind);
    }
}

TEST(Triangulate, MeshesAreScaledAndMissingMeshesGiveNothing) {
    auto mesh = std::make_shared<TriangleMesh>(triangulate(DrawShape{}));
    DrawShape s;
    s.kind = DrawShapeKind::Mesh;
    s.size = Eigen::Vector3d(2.0, 1.0, 1.0);
    s.mesh = mesh;
    const TriangleMesh m = triangulate(s);
    expectConsistent(m);
    EXPECT_FLOAT_EQ(m.vertices[0].x(), 2.0F * mesh->vertices[0].x());
    s.mesh = nullptr;
    EXPECT_TRUE(triangulate(s).indices.empty());
}

TEST(Triangulate, TubeFollowsItsPathAtItsRadius) {
    Tube t;
    t.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}};
    t.radii = {0.1, 0.2, 0.1, 0.05};
    const TriangleMesh m = triangulate(t, 8);
    expectConsistent(m);
    ASSERT_EQ(m.vertices.size(), 4U * 8U);
    for (std::size_t i = 0; i < t.points.size(); ++i) {
        for (int s = 0; s < 8; ++s) {
            const Eigen::Vector3f v = m.vertices[i * 8 + s];
            EXPECT_NEAR((v - t.points[i].cast<float>()).norm(), t.radii[i], 1e-5);
        }
    }
    t.points.resize(1);
    EXPECT_TRUE(triangulate(t).indices.empty());
}

}  // namespace
}  // namespace sb
