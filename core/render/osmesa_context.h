// An offscreen OpenGL context from Mesa's OSMesa, opened with dlopen at run time (never linked,
// so its gl* symbols cannot shadow the GUI's libGL; docs/architecture.md, platform pitfalls).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/render/gl_renderer.h"

namespace sb {

// One OSMesa context drawing into its own RGBA buffer. Not thread-safe: one thread at a time
// may use it (and the GL code drawing into it).
class OsMesaContext {
public:
    // Opens the first of `libraries` that loads. Throws RenderError naming the library when none
    // can be opened or it lacks an entry point, and when no OpenGL 2.1 (or later) compatibility
    // context can be made.
    explicit OsMesaContext(const std::vector<std::string>& libraries = {"libOSMesa.so.8",
                                                                        "libOSMesa.so"});
    ~OsMesaContext();
    OsMesaContext(const OsMesaContext&) = delete;
    OsMesaContext& operator=(const OsMesaContext&) = delete;

    // Makes the context current on this thread with a width x height color + depth buffer.
    void makeCurrent(int width, int height);
    // Looks up a GL entry point of this context; null when it has none.
    GlProc procAddress(const char* name) const;

private:
    struct Api;
    void* library_ = nullptr;
    std::unique_ptr<Api> api_;
    void* context_ = nullptr;
    std::vector<std::uint8_t> buffer_;
    int width_ = 0, height_ = 0;
};

}  // namespace sb
