// The GL side of offscreen rendering: entry points loaded by name into a table (no gl* symbol is
// resolved by the dynamic linker), one shader, vertex buffers per shape.
#include "core/render/gl_renderer.h"

#define GL_GLEXT_PROTOTYPES  // only for decltype below: no gl* function is linked
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <string>

namespace sb {
namespace {

// The near and far planes of the 3D view (widgets/robot_view.cpp).
constexpr double kNear = 0.02, kFar = 50.0;

// Lights as in the 3D view: direction of travel in the world frame, intensity.
const Eigen::Vector3f kLightDirections[2] = {Eigen::Vector3f(0.4F, 0.3F, -1.0F).normalized(),
                                             Eigen::Vector3f(0.8F, -0.6F, -0.2F).normalized()};
constexpr float kLightIntensities[2] = {0.8F, 0.45F};

constexpr const char* kVertexShader = R"(#version 120
attribute vec3 position;
attribute vec3 normal;
uniform mat4 viewProjection;
uniform mat4 model;
varying vec3 worldNormal;
void main() {
    worldNormal = mat3(model) * normal;
    gl_Position = viewProjection * model * vec4(position, 1.0);
}
)";

// Phong without specular, like the 3D view's materials: ambient is a fraction of the colour
// (1/3 opaque, 1/1.8 translucent), diffuse the colour itself; lines are unlit (ambient 1).
constexpr const char* kFragmentShader = R"(#version 120
uniform vec4 color;
uniform float ambient;
uniform float lit;
uniform vec3 lightDirection[2];
uniform float lightIntensity[2];
varying vec3 worldNormal;
void main() {
    vec3 n = normalize(worldNormal);
    float diffuse = 0.0;
    for (int i = 0; i < 2; ++i) {
        diffuse += lightIntensity[i] * max(dot(n, -lightDirection[i]), 0.0);
    }
    gl_FragColor = vec4(min(color.rgb * (ambient + lit * diffuse), 1.0), color.a);
}
)";

// clang-format off
#define SB_GL_FUNCTIONS(X)                                                                    \
    X(AttachShader) X(BindAttribLocation) X(BindBuffer) X(BlendFunc) X(BufferData) X(Clear)   \
    X(ClearColor) X(CompileShader) X(CullFace) X(CreateProgram) X(CreateShader) X(DepthMask)  \
    X(Disable) X(DisableVertexAttribArray) X(DrawArrays) X(DrawElements) X(Enable)            \
    X(EnableVertexAttribArray) X(Finish) X(GenBuffers) X(GetProgramInfoLog) X(GetProgramiv)  \
    X(GetShaderInfoLog) X(GetShaderiv) X(GetUniformLocation) X(LineWidth) X(LinkProgram)      \
    X(PixelStorei) X(ReadPixels) X(ShaderSource) X(Uniform1f) X(Uniform1fv) X(Uniform3fv)     \
    X(Uniform4fv) X(UniformMatrix4fv) X(UseProgram) X(VertexAttribPointer) X(Viewport)
// clang-format on

bool translucent(const Rgba& c) { return c[3] < 1.0F; }

}  // namespace

struct GlRenderer::Functions {
#define SB_DECLARE(name) decltype(&::gl##name) name = nullptr;
    SB_GL_FUNCTIONS(SB_DECLARE)
#undef SB_DECLARE
};

Eigen::Matrix4d cameraMatrix(const Camera& camera, double aspect) {
    const Eigen::Vector3d f = (camera.center - camera.eye).normalized();
    const Eigen::Vector3d s = f.cross(camera.up).normalized();
    const Eigen::Vector3d u = s.cross(f);
    Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
    view.block<1, 3>(0, 0) = s.transpose();
    view.block<1, 3>(1, 0) = u.transpose();
    view.block<1, 3>(2, 0) = -f.transpose();
    view(0, 3) = -s.dot(camera.eye);
    view(1, 3) = -u.dot(camera.eye);
    view(2, 3) = f.dot(camera.eye);
    const double t = 1.0 / std::tan(0.5 * camera.fovDegrees * M_PI / 180.0);
    Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
    projection(0, 0) = t / aspect;
    projection(1, 1) = t;
    projection(2, 2) = (kFar + kNear) / (kNear - kFar);
    projection(2, 3) = 2.0 * kFar * kNear / (kNear - kFar);
    projection(3, 2) = -1.0;
    return projection * view;
}

GlRenderer::GlRenderer(const GlProcLoader& load) : gl_(std::make_unique<Functions>()) {
#define SB_LOAD(name)                                                    \
    gl_->name = reinterpret_cast<decltype(gl_->name)>(load("gl" #name)); \
    if (!gl_->name) throw RenderError("the OpenGL context has no function gl" #name);
    SB_GL_FUNCTIONS(SB_LOAD)
#undef SB_LOAD
    const unsigned vertex = compile(GL_VERTEX_SHADER, kVertexShader);
    const unsigned fragment = compile(GL_FRAGMENT_SHADER, kFragmentShader);
    program_ = gl_->CreateProgram();
    gl_->AttachShader(program_, vertex);
    gl_->AttachShader(program_, fragment);
    gl_->BindAttribLocation(program_, static_cast<GLuint>(position_), "position");
    gl_->BindAttribLocation(program_, static_cast<GLuint>(normal_), "normal");
    gl_->LinkProgram(program_);
    GLint ok = 0;
    gl_->GetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        gl_->GetProgramInfoLog(program_, sizeof log, nullptr, log);
        throw RenderError(std::string("the renderer's shader does not link: ") + log);
    }
    uViewProjection_ = gl_->GetUniformLocation(program_, "viewProjection");
    uModel_ = gl_->GetUniformLocation(program_, "model");
    uColor_ = gl_->GetUniformLocation(program_, "color");
    uAmbient_ = gl_->GetUniformLocation(program_, "ambient");
    uLit_ = gl_->GetUniformLocation(program_, "lit");
    gl_->UseProgram(program_);
    float directions[6];
    for (int i = 0; i < 2; ++i) std::copy_n(kLightDirections[i].data(), 3, directions + 3 * i);
    gl_->Uniform3fv(gl_->GetUniformLocation(program_, "lightDirection"), 2, directions);
    gl_->Uniform1fv(gl_->GetUniformLocation(program_, "lightIntensity"), 2, kLightIntensities);
    GLuint stream[2];
    gl_->GenBuffers(2, stream);
    streamVertices_ = stream[0];
    streamIndices_ = stream[1];
}

// GL objects go with the context; deleting them here could hit another renderer's context.
GlRenderer::~GlRenderer() = default;

unsigned GlRenderer::compile(unsigned type, const char* source) const {
    const GLuint shader = gl_->CreateShader(type);
    gl_->ShaderSource(shader, 1, &source, nullptr);
    gl_->CompileShader(shader);
    GLint ok = 0;
    gl_->GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        gl_->GetShaderInfoLog(shader, sizeof log, nullptr, log);
        throw RenderError(std::string("the renderer's shader does not compile: ") + log);
    }
    return shader;
}

GlRenderer::GpuMesh GlRenderer::upload(const TriangleMesh& mesh, unsigned vertices,
                                       unsigned indices) const {
    std::vector<float> interleaved;
    interleaved.reserve(mesh.vertices.size() * 6);
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Eigen::Vector3f n =
            i < mesh.normals.size() ? mesh.normals[i] : Eigen::Vector3f::UnitZ();
        interleaved.insert(interleaved.end(), mesh.vertices[i].data(), mesh.vertices[i].data() + 3);
        interleaved.insert(interleaved.end(), n.data(), n.data() + 3);
    }
    gl_->BindBuffer(GL_ARRAY_BUFFER, vertices);
    gl_->BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
                    interleaved.data(), GL_STATIC_DRAW);
    gl_->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices);
    gl_->BufferData(GL_ELEMENT_ARRAY_BUFFER,
                    static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                    mesh.indices.data(), GL_STATIC_DRAW);
    return {vertices, indices, static_cast<int>(mesh.indices.size()), nullptr};
}

const GlRenderer::GpuMesh& GlRenderer::shapeMesh(const DrawShape& shape) {
    const ShapeKey key{static_cast<int>(shape.kind), shape.size.x(), shape.size.y(), shape.size.z(),
                       shape.mesh.get()};
    auto it = shapes_.find(key);
    if (it != shapes_.end()) return it->second;
    GLuint buffers[2];
    gl_->GenBuffers(2, buffers);
    GpuMesh mesh = upload(triangulate(shape), buffers[0], buffers[1]);
    mesh.keepAlive = shape.mesh;
    return shapes_.emplace(key, std::move(mesh)).first->second;
}

void GlRenderer::bindVertices(unsigned buffer) {
    // Interleaved: position then normal, three floats each.
    const auto stride = static_cast<GLsizei>(6 * sizeof(float));
    gl_->BindBuffer(GL_ARRAY_BUFFER, buffer);
    gl_->VertexAttribPointer(static_cast<GLuint>(position_), 3, GL_FLOAT, GL_FALSE, stride,
                             nullptr);
    gl_->VertexAttribPointer(static_cast<GLuint>(normal_), 3, GL_FLOAT, GL_FALSE, stride,
                             reinterpret_cast<const void*>(3 * sizeof(float)));
}

void GlRenderer::drawMesh(const GpuMesh& mesh, const Eigen::Matrix4f& model, const Rgba& color) {
    if (mesh.count == 0) return;
    gl_->UniformMatrix4fv(uModel_, 1, GL_FALSE, model.data());
    gl_->Uniform4fv(uColor_, 1, color.data());
    gl_->Uniform1f(uAmbient_, translucent(color) ? 1.0F / 1.8F : 1.0F / 3.0F);
    gl_->Uniform1f(uLit_, 1.0F);
    bindVertices(mesh.vertices);
    gl_->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.indices);
    gl_->DrawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr);
}

void GlRenderer::drawTube(const Tube& tube) {
    drawMesh(upload(triangulate(tube), streamVertices_, streamIndices_),
             Eigen::Matrix4f::Identity(), tube.color);
}

void GlRenderer::drawLines(const Polyline& line, float lineScale) {
    if (line.points.size() < 2) return;
    std::vector<float> points;
    points.reserve(line.points.size() * 6);
    for (const Eigen::Vector3d& p : line.points) {
        points.insert(points.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()),
                                     static_cast<float>(p.z()), 0.0F, 0.0F, 1.0F});
    }
    gl_->BindBuffer(GL_ARRAY_BUFFER, streamVertices_);
    gl_->BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(points.size() * sizeof(float)),
                    points.data(), GL_STREAM_DRAW);
    const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
    gl_->UniformMatrix4fv(uModel_, 1, GL_FALSE, identity.data());
    gl_->Uniform4fv(uColor_, 1, line.color.data());
    gl_->Uniform1f(uAmbient_, 1.0F);
    gl_->Uniform1f(uLit_, 0.0F);
    bindVertices(streamVertices_);
    gl_->LineWidth(std::max(1.0F, line.width * lineScale));
    gl_->DrawArrays(GL_LINE_STRIP, 0, static_cast<GLsizei>(line.points.size()));
}

void GlRenderer::begin(const Camera& camera, int width, int height, const Rgba& background) {
    gl_->Viewport(0, 0, width, height);
    gl_->ClearColor(background[0], background[1], background[2], 1.0F);
    gl_->Enable(GL_DEPTH_TEST);
    gl_->DepthMask(GL_TRUE);
    gl_->Disable(GL_BLEND);
    gl_->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl_->UseProgram(program_);
    const Eigen::Matrix4f viewProjection =
        cameraMatrix(camera, static_cast<double>(width) / height).cast<float>();
    gl_->UniformMatrix4fv(uViewProjection_, 1, GL_FALSE, viewProjection.data());
    gl_->EnableVertexAttribArray(static_cast<GLuint>(position_));
    gl_->EnableVertexAttribArray(static_cast<GLuint>(normal_));
}

cv::Mat GlRenderer::readBack(int width, int height) {
    gl_->DisableVertexAttribArray(static_cast<GLuint>(position_));
    gl_->DisableVertexAttribArray(static_cast<GLuint>(normal_));
    cv::Mat image(height, width, CV_8UC3);
    gl_->PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_->Finish();
    gl_->ReadPixels(0, 0, width, height, GL_BGR, GL_UNSIGNED_BYTE, image.data);
    cv::Mat flipped;
    cv::flip(image, flipped, 0);  // GL's first row is the bottom one
    return flipped;
}

cv::Mat GlRenderer::draw(const SceneDescription& scene, const Camera& camera, int width, int height,
                         float lineScale, const Rgba& background) {
    begin(camera, width, height, background);
    // Opaque things first; translucent ones after, back to front, without writing depth, so
    // what lies behind a region patch or a sigma band still shows through it.
    std::vector<const Drawable*> late;
    for (const Drawable& d : scene.drawables) {
        if (translucent(d.color)) {
            late.push_back(&d);
        } else {
            drawMesh(shapeMesh(d.shape), d.pose.matrix().cast<float>(), d.color);
        }
    }
    for (const Tube& t : scene.tubes) {
        if (!translucent(t.color)) drawTube(t);
    }
    for (const Polyline& p : scene.polylines) drawLines(p, lineScale);
    std::sort(late.begin(), late.end(), [&](const Drawable* a, const Drawable* b) {
        return (a->pose.translation() - camera.eye).squaredNorm() >
               (b->pose.translation() - camera.eye).squaredNorm();
    });
    gl_->Enable(GL_BLEND);
    gl_->BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    gl_->DepthMask(GL_FALSE);
    // Only the near faces: a region patch's bottom lies in its support's top face, and drawing
    // both would stripe it (depth fighting) and blend closed shapes twice.
    gl_->Enable(GL_CULL_FACE);
    gl_->CullFace(GL_BACK);
    for (const Drawable* d : late) {
        drawMesh(shapeMesh(d->shape), d->pose.matrix().cast<float>(), d->color);
    }
    for (const Tube& t : scene.tubes) {
        if (translucent(t.color)) drawTube(t);
    }
    gl_->Disable(GL_CULL_FACE);
    gl_->DepthMask(GL_TRUE);
    return readBack(width, height);
}

}  // namespace sb
