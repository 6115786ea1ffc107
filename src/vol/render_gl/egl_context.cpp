#include "vol/render_gl/egl_context.h"

#include <dlfcn.h>
#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <fmt/format.h>

#include <mutex>
#include <vector>

namespace vol::gl {

namespace {

// libepoxy aborts the process when it cannot load libEGL, so check for it first.
bool libEglPresent() {
    void* h = dlopen("libEGL.so.1", RTLD_LAZY | RTLD_LOCAL);
    if (!h) h = dlopen("libEGL.so", RTLD_LAZY | RTLD_LOCAL);
    return h != nullptr;  // kept open: epoxy will use it
}

bool hasClientExtension(const char* name) {
    return epoxy_has_egl_extension(EGL_NO_DISPLAY, name);
}

EGLDisplay initialize(EGLDisplay d) {
    if (d == EGL_NO_DISPLAY) return d;
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) return EGL_NO_DISPLAY;
    return d;
}

struct Display {
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string platform;
};

std::vector<Display> candidateDisplays() {
    std::vector<Display> out;
    if (hasClientExtension("EGL_MESA_platform_surfaceless") && hasClientExtension("EGL_EXT_platform_base")) {
        EGLDisplay d = initialize(eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr));
        if (d != EGL_NO_DISPLAY) out.push_back({d, "surfaceless"});
    }
    if (hasClientExtension("EGL_EXT_device_enumeration") && hasClientExtension("EGL_EXT_platform_device")) {
        EGLDeviceEXT devices[8];
        EGLint count = 0;
        if (eglQueryDevicesEXT(8, devices, &count))
            for (EGLint i = 0; i < count; ++i) {
                EGLDisplay d = initialize(eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr));
                if (d != EGL_NO_DISPLAY) out.push_back({d, "device"});
            }
    }
    if (out.empty()) {
        EGLDisplay d = initialize(eglGetDisplay(EGL_DEFAULT_DISPLAY));
        if (d != EGL_NO_DISPLAY) out.push_back({d, "default"});
    }
    return out;
}

EGLContext createContext(EGLDisplay d) {
    if (!eglBindAPI(EGL_OPENGL_API)) return EGL_NO_CONTEXT;
    const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                                    EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!eglChooseConfig(d, configAttribs, &config, 1, &configs) || configs < 1) config = nullptr;
    if (!config && !epoxy_has_egl_extension(d, "EGL_KHR_no_config_context")) return EGL_NO_CONTEXT;
    for (int minor : {6, 5, 4, 3}) {
        const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, minor,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        EGLContext c = eglCreateContext(d, config ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
        if (c != EGL_NO_CONTEXT) return c;
    }
    return EGL_NO_CONTEXT;
}

std::string glString(GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return s ? s : "";
}

}  // namespace

std::unique_ptr<EglContext> EglContext::create(std::string* why) {
    auto fail = [&](std::string reason) -> std::unique_ptr<EglContext> {
        if (why) *why = std::move(reason);
        return nullptr;
    };
    if (!libEglPresent()) return fail("no EGL library (libEGL.so.1; Debian: libegl1)");
    const std::vector<Display> displays = candidateDisplays();
    if (displays.empty()) return fail("no EGL display (surfaceless, device or default)");
    std::string tried;
    for (const Display& d : displays) {
        EGLContext c = createContext(d.display);
        if (c == EGL_NO_CONTEXT) {
            tried += fmt::format(" {}: no OpenGL 4.3 core context (EGL error 0x{:x});", d.platform, eglGetError());
            continue;
        }
        if (!eglMakeCurrent(d.display, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) {
            tried += fmt::format(" {}: eglMakeCurrent without a surface failed;", d.platform);
            eglDestroyContext(d.display, c);
            continue;
        }
        std::unique_ptr<EglContext> ctx(new EglContext());
        ctx->display_ = d.display;
        ctx->context_ = c;
        ctx->info_.platform = d.platform;
        ctx->info_.vendor = glString(GL_VENDOR);
        ctx->info_.renderer = glString(GL_RENDERER);
        ctx->info_.version = glString(GL_VERSION);
        glGetIntegerv(GL_MAJOR_VERSION, &ctx->info_.major);
        glGetIntegerv(GL_MINOR_VERSION, &ctx->info_.minor);
        return ctx;
    }
    return fail("EGL:" + tried);
}

EglContext::~EglContext() {
    auto d = static_cast<EGLDisplay>(display_);
    eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(d, static_cast<EGLContext>(context_));
    // The display is left initialized: other contexts of this process may share it.
}

void EglContext::makeCurrent() {
    eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE, static_cast<EGLContext>(context_));
}

bool eglAvailable(std::string* why) {
    static std::once_flag once;
    static bool ok = false;
    static std::string reason;
    std::call_once(once, [] {
        std::string r;
        auto ctx = EglContext::create(&r);
        ok = ctx != nullptr;
        reason = r;
    });
    if (why) *why = reason;
    return ok;
}

}  // namespace vol::gl
