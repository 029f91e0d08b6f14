// OpenGL 2.1 drawing of a scene description: Phong-lit shapes and tubes, unlit lines. It only
// needs a current context and a way to look up entry points, so OSMesa can be replaced by
// another offscreen context (surfaceless EGL) without touching it.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <tuple>

#include "core/render/scene_description.h"
#include "core/util/diagnostic.h"

namespace sb {

// Offscreen rendering failed: no OSMesa library, no context, a shader error, a bad size.
class RenderError : public Error {
public:
    using Error::Error;
};

using GlProc = void (*)();
using GlProcLoader = std::function<GlProc(const char*)>;

// Projection times view for a camera (the same near/far planes as the 3D view), mapping world
// points to clip space of a width/height = aspect image.
Eigen::Matrix4d cameraMatrix(const Camera& camera, double aspect);

// Draws scene descriptions into the framebuffer of the context current on this thread. GL
// objects are made once per shape and live as long as the context. One thread at a time.
class GlRenderer {
public:
    // Loads every entry point through `load` (with the context current) and builds the shader;
    // throws RenderError naming a missing entry point or the shader's log.
    explicit GlRenderer(const GlProcLoader& load);
    ~GlRenderer();
    GlRenderer(const GlRenderer&) = delete;
    GlRenderer& operator=(const GlRenderer&) = delete;

    // Draws into the current width x height framebuffer and reads it back: BGR 8-bit, top row
    // first. Line widths are multiplied by lineScale (to keep them as wide after downsampling).
    cv::Mat draw(const SceneDescription& scene, const Camera& camera, int width, int height,
                 float lineScale, const Rgba& background);

private:
    struct Functions;
    struct GpuMesh {
        unsigned vertices = 0, indices = 0;
        int count = 0;
        std::shared_ptr<const TriangleMesh> keepAlive;  // the key's mesh pointer stays valid
    };
    using ShapeKey = std::tuple<int, double, double, double, const TriangleMesh*>;

    const GpuMesh& shapeMesh(const DrawShape& shape);
    GpuMesh upload(const TriangleMesh& mesh, unsigned vertices, unsigned indices) const;
    void begin(const Camera& camera, int width, int height, const Rgba& background);
    cv::Mat readBack(int width, int height);
    void bindVertices(unsigned buffer);
    void drawMesh(const GpuMesh& mesh, const Eigen::Matrix4f& model, const Rgba& color);
    void drawLines(const Polyline& line, float lineScale);
    void drawTube(const Tube& tube);
    unsigned compile(unsigned type, const char* source) const;

    std::unique_ptr<Functions> gl_;
    unsigned program_ = 0;
    int position_ = 0, normal_ = 1;
    int uViewProjection_ = -1, uModel_ = -1, uColor_ = -1, uAmbient_ = -1, uLit_ = -1;
    std::map<ShapeKey, GpuMesh> shapes_;
    unsigned streamVertices_ = 0, streamIndices_ = 0;  // tubes and lines, rewritten per draw
};

}  // namespace sb
