// Headless images of scene descriptions (OSMesa, no display needed) that look like the 3D view:
// the same shapes, colours, lights and camera maths. Images are OpenCV BGR 8-bit.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>

#include "core/render/gl_renderer.h"
#include "core/render/scene_description.h"

namespace sb {

class OsMesaContext;

struct RenderOptions {
    int width = 640;
    int height = 480;
    // Drawn at supersample x the size and averaged down (INTER_AREA): anti-aliasing, since
    // OSMesa has no multisampling. 1 turns it off.
    int supersample = 2;
    Rgba background{236.0F / 255.0F, 239.0F / 255.0F, 243.0F / 255.0F, 1.0F};  // the 3D view's
};

// One OSMesa context with its GL objects. Use a renderer from one thread at a time; separate
// renderers may run on separate threads.
class OffscreenRenderer {
public:
    // Throws RenderError when OSMesa is missing (naming the library) or unusable.
    OffscreenRenderer();
    ~OffscreenRenderer();
    OffscreenRenderer(const OffscreenRenderer&) = delete;
    OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

    // The scene seen by `camera` (or by the scene's own camera). Throws RenderError for a size
    // or supersample factor out of range.
    cv::Mat render(const SceneDescription& scene, const Camera& camera,
                   const RenderOptions& options = {});
    cv::Mat render(const SceneDescription& scene, const RenderOptions& options = {}) {
        return render(scene, scene.camera, options);
    }

private:
    std::unique_ptr<OsMesaContext> context_;
    std::unique_ptr<GlRenderer> gl_;
};

// A camera on a sphere around the bounds' center: azimuth 0 looks along +x like the Front
// preset, positive azimuth turns the eye counter-clockwise seen from above; elevation lifts it.
// distance <= 0: far enough to frame the bounds, as the presets do.
Camera orbitCamera(const Eigen::AlignedBox3d& bounds, double azimuthDegrees,
                   double elevationDegrees, double distance = 0.0, double fovDegrees = 45.0);

// Where a world point lands in a width x height image of the camera (x right, y down, pixel
// centers at .5); nullopt behind the camera.
std::optional<Eigen::Vector2d> projectToPixel(const Camera& camera, int width, int height,
                                              const Eigen::Vector3d& world);

// PNG or JPEG by the file's extension. Throws RenderError naming the file when the extension is
// unknown or writing fails.
void writeImage(const cv::Mat& image, const std::filesystem::path& file);

}  // namespace sb
