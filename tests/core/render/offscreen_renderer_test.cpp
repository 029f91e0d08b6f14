// Tests of the OSMesa renderer: colours where the camera maths puts known objects,
// identical bytes for identical input, no display needed, image files.
#include "core/render/offscreen_renderer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <thread>
#include <vector>

#include "core/render/osmesa_context.h"
#include "tests/support/temp_dir.h"

namespace sb {
namespace {

class OffscreenRendererTest : public ::testing::Test {
protected:
    // Headless means headless: nothing may reach for an X server.
    void SetUp() override { unsetenv("DISPLAY"); }
};

Drawable box(const std::string& id, const Eigen::Vector3d& at, double size, const Rgba& color) {
    Drawable d;
    d.id = id;
    d.shape.size = Eigen::Vector3d::Constant(size);
    d.pose.translation() = at;
    d.color = color;
    return d;
}

Camera lookingAlongX() {
    Camera c;
    c.eye = Eigen::Vector3d(-2.0, 0.0, 0.0);
    c.center = Eigen::Vector3d::Zero();
    return c;
}

cv::Vec3b at(const cv::Mat& image, const Eigen::Vector2d& pixel) {
    return image.at<cv::Vec3b>(static_cast<int>(pixel.y()), static_cast<int>(pixel.x()));
}

// BGR
bool reddish(const cv::Vec3b& p) { return p[2] > 150 && p[1] < 80 && p[0] < 80; }
bool bluish(const cv::Vec3b& p) { return p[0] > 150 && p[1] < 100 && p[2] < 80; }

TEST_F(OffscreenRendererTest, RedBoxInFrontOfTheCameraFillsTheCentreOverTheBackground) {
    ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
    SceneDescription scene;
    scene.drawables.push_back(box("red", Eigen::Vector3d::Zero(), 0.4, {0.9F, 0.1F, 0.1F, 1.0F}));
    OffscreenRenderer renderer;
    RenderOptions options;
    options.width = 160;
    options.height = 120;
    const cv::Mat image = renderer.render(scene, lookingAlongX(), options);
    ASSERT_EQ(image.type(), CV_8UC3);
    ASSERT_EQ(image.cols, 160);
    ASSERT_EQ(image.rows, 120);
    const cv::Vec3b centre = image.at<cv::Vec3b>(60, 80);
    EXPECT_TRUE(reddish(centre)) << centre;
    // Lit by both lights like the 3D view: brighter than ambient alone (0.9 / 3 of 255).
    EXPECT_GT(centre[2], 200);
    EXPECT_EQ(image.at<cv::Vec3b>(0, 0), cv::Vec3b(243, 239, 236)) << "the 3D view's background";
    EXPECT_EQ(image.at<cv::Vec3b>(119, 159), cv::Vec3b(243, 239, 236));
}

TEST_F(OffscreenRendererTest, ObjectsAppearWhereTheCameraProjectsThem) {
    SceneDescription scene;
    const Eigen::Vector3d red(0.3, 0.6, 0.0), blue(-0.2, -0.5, 0.35);
    scene.drawables.push_back(box("red", red, 0.15, {0.9F, 0.1F, 0.1F, 1.0F}));
    scene.drawables.push_back(box("blue", blue, 0.15, {0.1F, 0.2F, 0.9F, 1.0F}));
    Camera camera;
    camera.eye = Eigen::Vector3d(-2.0, -1.2, 1.5);
    camera.center = Eigen::Vector3d(0.0, 0.0, 0.1);
    OffscreenRenderer renderer;
    RenderOptions options;
    options.width = 200;
    options.height = 150;
    const cv::Mat image = renderer.render(scene, camera, options);
    const auto r = projectToPixel(camera, 200, 150, red);
    const auto b = projectToPixel(camera, 200, 150, blue);
    ASSERT_TRUE(r && b);
    EXPECT_TRUE(reddish(at(image, *r))) << at(image, *r) << " at " << r->transpose();
    EXPECT_TRUE(bluish(at(image, *b))) << at(image, *b) << " at " << b->transpose();
    // Seen from the front left, +y lies to the left.
    EXPECT_LT(r->x(), b->x());
    EXPECT_FALSE(projectToPixel(camera, 200, 150, camera.eye - (camera.center - camera.eye)));
}

TEST_F(OffscreenRendererTest, LinesAreDrawnUnlitInTheirColour) {
    SceneDescription scene;
    scene.polylines.push_back({"path",
                               {Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 1, 0)},
                               {0.0F, 0.6F, 0.0F, 1.0F},
                               3.0F});
    OffscreenRenderer renderer;
    RenderOptions options;
    options.width = 120;
    options.height = 90;
    const cv::Mat image = renderer.render(scene, lookingAlongX(), options);
    const cv::Vec3b mid = image.at<cv::Vec3b>(45, 30);  // the line crosses the middle row
    EXPECT_LT(mid[0], 40);
    EXPECT_GT(mid[1], 120);
    EXPECT_LT(mid[2], 40);
}

// A box, a see-through box and a tube, seen from above one corner.
SceneDescription boxesAndATube() {
    SceneDescription scene;
    scene.drawables.push_back(box("a", Eigen::Vector3d::Zero(), 0.4, {0.2F, 0.7F, 0.3F, 1.0F}));
    scene.drawables.push_back(
        box("glass", Eigen::Vector3d(-0.3, 0.1, 0.1), 0.3, {0.3F, 0.5F, 0.9F, 0.3F}));
    scene.tubes.push_back({"mean",
                           {Eigen::Vector3d(0, -0.5, 0.3), Eigen::Vector3d(0, 0.5, 0.3)},
                           {0.02, 0.02},
                           {0.9F, 0.35F, 0.1F, 1.0F}});
    scene.camera = lookingAlongX();
    scene.camera.eye = Eigen::Vector3d(-1.5, -1.0, 1.0);
    return scene;
}

TEST_F(OffscreenRendererTest, SameSceneGivesIdenticalBytes) {
    const SceneDescription scene = boxesAndATube();
    const Camera camera = scene.camera;
    RenderOptions options;
    options.width = 128;
    options.height = 96;
    OffscreenRenderer first;
    const cv::Mat a = first.render(scene, camera, options);
    const cv::Mat b = first.render(scene, camera, options);
    OffscreenRenderer second;
    const cv::Mat c = second.render(scene, camera, options);
    ASSERT_EQ(a.size(), c.size());
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(a, c, cv::NORM_INF), 0.0);
    EXPECT_GT(cv::norm(a, first.render(SceneDescription{}, camera, options), cv::NORM_INF), 0.0);
}

// The labeling task renders grids on its worker thread while other renders may run: separate
// renderers on separate threads, at the same time, draw what one renderer draws alone (the
// ThreadSanitizer build of scripts/test checks this test for races too).
TEST_F(OffscreenRendererTest, RenderersOnSeparateThreadsAtOnceGiveTheSameBytes) {
    const SceneDescription scene = boxesAndATube();
    const Camera camera = scene.camera;
    RenderOptions options;
    options.width = 96;
    options.height = 72;
    const cv::Mat alone = OffscreenRenderer().render(scene, camera, options);
    constexpr int kThreads = 3, kRendersEach = 4;
    std::vector<std::vector<cv::Mat>> images(kThreads);
    {
        std::vector<std::jthread> threads;
        for (int t = 0; t < kThreads; ++t)
            threads.emplace_back([&, t] {
                OffscreenRenderer renderer;
                for (int i = 0; i < kRendersEach; ++i)
                    images[size_t(t)].push_back(renderer.render(scene, camera, options));
            });
    }
    for (const std::vector<cv::Mat>& perThread : images) {
        ASSERT_EQ(perThread.size(), size_t(kRendersEach));
        for (const cv::Mat& image : perThread)
            EXPECT_EQ(cv::norm(alone, image, cv::NORM_INF), 0.0);
    }
}

TEST_F(OffscreenRendererTest, SupersamplingSmoothsEdgesAndRejectsBadSizes) {
    SceneDescription scene;
    scene.drawables.push_back(box("red", Eigen::Vector3d::Zero(), 0.4, {0.9F, 0.1F, 0.1F, 1.0F}));
    Camera camera = lookingAlongX();
    camera.up = Eigen::Vector3d(0.0, 0.3, 1.0);  // tilted edges show the staircase
    OffscreenRenderer renderer;
    RenderOptions options;
    options.width = 100;
    options.height = 100;
    auto distinctColours = [](const cv::Mat& m) {
        std::set<int> colours;
        for (int y = 0; y < m.rows; ++y) {
            for (int x = 0; x < m.cols; ++x) {
                const cv::Vec3b p = m.at<cv::Vec3b>(y, x);
                colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
            }
        }
        return colours.size();
    };
    options.supersample = 1;
    const std::size_t hard = distinctColours(renderer.render(scene, camera, options));
    options.supersample = 2;
    const std::size_t smooth = distinctColours(renderer.render(scene, camera, options));
    EXPECT_GT(smooth, hard) << "averaged edges blend box and background";
    options.supersample = 9;
    EXPECT_THROW(renderer.render(scene, camera, options), RenderError);
    options.supersample = 2;
    options.width = 0;
    EXPECT_THROW(renderer.render(scene, camera, options), RenderError);
}

TEST_F(OffscreenRendererTest, OrbitCameraMatchesTheFrontPresetAtZeroAngles) {
    const Eigen::AlignedBox3d bounds(Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 1));
    const Camera front = presetCamera(CameraPreset::Front, bounds);
    const Camera orbit = orbitCamera(bounds, 0.0, 0.0);
    EXPECT_LT((orbit.eye - front.eye).norm(), 1e-9);
    EXPECT_LT((orbit.center - front.center).norm(), 1e-9);
    const Camera side = orbitCamera(bounds, 90.0, 30.0, 4.0);
    EXPECT_NEAR((side.eye - side.center).norm(), 4.0, 1e-9);
    EXPECT_LT(side.eye.y(), side.center.y()) << "azimuth 90 looks along +y";
    EXPECT_NEAR(side.eye.z() - side.center.z(), 2.0, 1e-9);
}

TEST_F(OffscreenRendererTest, WritesPngAndJpegAndNamesAFileItCannotWrite) {
    const test::TempDir dir;
    cv::Mat image(30, 40, CV_8UC3, cv::Scalar(10, 120, 230));
    writeImage(image, dir / "a.png");
    writeImage(image, dir / "b.JPG");
    const cv::Mat png = cv::imread((dir / "a.png").string());
    ASSERT_FALSE(png.empty());
    EXPECT_EQ(cv::norm(png, image, cv::NORM_INF), 0.0) << "PNG is lossless";
    EXPECT_EQ(cv::imread((dir / "b.JPG").string()).size(), image.size());
    const auto missing = dir / "no such folder" / "c.png";
    try {
        writeImage(image, missing);
        FAIL() << "wrote into a missing folder";
    } catch (const RenderError& e) {
        EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
    }
    EXPECT_THROW(writeImage(image, dir / "d.bmp2"), RenderError);
}

TEST_F(OffscreenRendererTest, AMissingOsMesaLibraryIsAnErrorNamingIt) {
    try {
        OsMesaContext context({"libOSMesa-not-installed.so.8"});
        FAIL() << "opened a library that does not exist";
    } catch (const RenderError& e) {
        EXPECT_NE(std::string(e.what()).find("libOSMesa-not-installed.so.8"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace sb
