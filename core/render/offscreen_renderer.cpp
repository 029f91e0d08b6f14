// The offscreen renderer: an OSMesa context, the GL drawing, supersampling and image files.
#include "core/render/offscreen_renderer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "core/util/atomic_file.h"
#include "core/render/image_codec.h"
#include "core/render/osmesa_context.h"

namespace sb {
namespace {

constexpr int kMaxSupersample = 4;
constexpr int kMaxSide = 8192;  // pixels drawn per side, supersampling included

}  // namespace

OffscreenRenderer::OffscreenRenderer() : context_(std::make_unique<OsMesaContext>()) {
    context_->makeCurrent(1, 1);
    gl_ = std::make_unique<GlRenderer>(
        [this](const char* name) { return context_->procAddress(name); });
}

OffscreenRenderer::~OffscreenRenderer() = default;

cv::Mat OffscreenRenderer::render(const SceneDescription& scene, const Camera& camera,
                                  const RenderOptions& options) {
    const int s = options.supersample;
    if (s < 1 || s > kMaxSupersample) {
        throw RenderError("supersample must be 1 to " + std::to_string(kMaxSupersample) + ", not " +
                          std::to_string(s));
    }
    if (options.width < 1 || options.height < 1 || options.width * s > kMaxSide ||
        options.height * s > kMaxSide) {
        throw RenderError("image size " + std::to_string(options.width) + " x " +
                          std::to_string(options.height) + " (x" + std::to_string(s) +
                          ") is outside 1 to " + std::to_string(kMaxSide) + " pixels per side");
    }
    const int width = options.width * s, height = options.height * s;
    context_->makeCurrent(width, height);  // another renderer may have been current here
    cv::Mat image =
        gl_->draw(scene, camera, width, height, static_cast<float>(s), options.background);
    if (s == 1) return image;
    cv::Mat small;
    cv::resize(image, small, cv::Size(options.width, options.height), 0, 0, cv::INTER_AREA);
    return small;
}

Camera orbitCamera(const Eigen::AlignedBox3d& bounds, double azimuthDegrees,
                   double elevationDegrees, double distance, double fovDegrees) {
    Camera c = presetCamera(CameraPreset::Front, bounds, fovDegrees);
    const double fitted = (c.eye - c.center).norm();
    const double az = azimuthDegrees * M_PI / 180.0;
    // Straight up or down the up vector is undefined; stop just short of the poles.
    const double el = std::clamp(elevationDegrees, -89.0, 89.0) * M_PI / 180.0;
    const Eigen::Vector3d direction(-std::cos(el) * std::cos(az), -std::cos(el) * std::sin(az),
                                    std::sin(el));
    c.eye = c.center + (distance > 0.0 ? distance : std::max(fitted, 1e-3)) * direction;
    c.up = Eigen::Vector3d::UnitZ();
    return c;
}

std::optional<Eigen::Vector2d> projectToPixel(const Camera& camera, int width, int height,
                                              const Eigen::Vector3d& world) {
    const Eigen::Vector4d clip =
        cameraMatrix(camera, static_cast<double>(width) / height) * world.homogeneous();
    if (clip.w() <= 0.0) return std::nullopt;
    const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
    return Eigen::Vector2d(0.5 * (x + 1.0) * width, 0.5 * (1.0 - y) * height);
}

void writeImage(const cv::Mat& image, const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (ext != ".png" && ext != ".jpg" && ext != ".jpeg") {
        throw RenderError("cannot write image " + file.string() +
                          ": the extension must be .png, .jpg or .jpeg");
    }
    try {
        const std::vector<std::uint8_t> encoded =
            encodeImage(image, ext == ".png" ? ImageFormat::Png : ImageFormat::Jpeg);
        AtomicWriteOptions noBackup;  // an image is output, not a document the user edits
        noBackup.keepBackup = false;
        writeFileAtomically(
            file, std::string_view(reinterpret_cast<const char*>(encoded.data()), encoded.size()),
            noBackup);
    } catch (const std::exception& e) {
        throw RenderError("cannot write image " + file.string() + ": " + e.what());
    }
}

}  // namespace sb
