// OSMesa through dlopen: the library, its four entry points and one context.
#include "core/render/osmesa_context.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <string>

namespace sb {
namespace {

using CreateAttribsFn = OSMesaContext (*)(const int*, OSMesaContext);
using CreateExtFn = OSMesaContext (*)(GLenum, GLint, GLint, GLint, OSMesaContext);
using MakeCurrentFn = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using DestroyFn = void (*)(OSMesaContext);
using GetProcAddressFn = OSMESAproc (*)(const char*);

}  // namespace

struct OsMesaContext::Api {
    CreateAttribsFn createAttribs = nullptr;
    CreateExtFn createExt = nullptr;
    MakeCurrentFn makeCurrent = nullptr;
    DestroyFn destroy = nullptr;
    GetProcAddressFn getProcAddress = nullptr;
};

OsMesaContext::OsMesaContext(const std::vector<std::string>& libraries) {
    std::string tried, opened, names;
    for (const std::string& name : libraries) {
        names += (names.empty() ? "" : " or ") + name;
        library_ = dlopen(name.c_str(), RTLD_LOCAL | RTLD_NOW);
        if (library_) {
            opened = name;
            break;
        }
        const char* why = dlerror();
        tried += (tried.empty() ? "" : "; ") + (why ? std::string(why) : name);
    }
    if (!library_) {
        throw RenderError("cannot open the OSMesa library (" + names +
                          ") for offscreen rendering: " + tried +
                          ". Install Mesa's OSMesa (Debian: libosmesa6).");
    }
    api_ = std::make_unique<Api>();
    Api& api = *api_;
    auto symbol = [&](const char* name) { return dlsym(library_, name); };
    api.createAttribs = reinterpret_cast<CreateAttribsFn>(symbol("OSMesaCreateContextAttribs"));
    api.createExt = reinterpret_cast<CreateExtFn>(symbol("OSMesaCreateContextExt"));
    api.makeCurrent = reinterpret_cast<MakeCurrentFn>(symbol("OSMesaMakeCurrent"));
    api.destroy = reinterpret_cast<DestroyFn>(symbol("OSMesaDestroyContext"));
    api.getProcAddress = reinterpret_cast<GetProcAddressFn>(symbol("OSMesaGetProcAddress"));
    if ((!api.createAttribs && !api.createExt) || !api.makeCurrent || !api.destroy ||
        !api.getProcAddress) {
        throw RenderError("the OSMesa library " + opened +
                          " lacks OSMesaCreateContextAttribs/Ext, OSMesaMakeCurrent, "
                          "OSMesaDestroyContext or OSMesaGetProcAddress");
    }
    OSMesaContext context = nullptr;
    if (api.createAttribs) {
        // clang-format off
        const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                                  OSMESA_DEPTH_BITS, 24,
                                  OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION, 2,
                                  OSMESA_CONTEXT_MINOR_VERSION, 1,
                                  0};
        // clang-format on
        context = api.createAttribs(attributes, nullptr);
    }
    if (!context && api.createExt) context = api.createExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!context) {
        throw RenderError("OSMesa (" + opened + ") could not create an OpenGL 2.1 context");
    }
    context_ = context;
}

// The library is never closed: Mesa keeps process-wide state (its LLVM JIT, the screen) that
// unloading would pull away from under the next context, and a closed library would leave the
// sanitizers' reports of that state without a module name to suppress them by.
OsMesaContext::~OsMesaContext() { api_->destroy(static_cast<OSMesaContext>(context_)); }

void OsMesaContext::makeCurrent(int width, int height) {
    if (width != width_ || height != height_) {
        buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
        width_ = width;
        height_ = height;
    }
    if (!api_->makeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                           width, height)) {
        throw RenderError("OSMesa could not draw into a " + std::to_string(width) + " x " +
                          std::to_string(height) + " buffer (too large?)");
    }
}

GlProc OsMesaContext::procAddress(const char* name) const {
    return reinterpret_cast<GlProc>(api_->getProcAddress(name));
}

}  // namespace sb
