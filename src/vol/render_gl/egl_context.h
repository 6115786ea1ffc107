#pragma once
// A headless OpenGL context through EGL (DESIGN 6): Mesa's surfaceless platform first
// (EGL_PLATFORM_SURFACELESS_MESA; llvmpipe on a CPU-only machine), then an EGL device
// (EGL_PLATFORM_DEVICE_EXT; the NVIDIA driver), then the default display. OpenGL 4.3+ core,
// no window and no default framebuffer: draw into a gl::RenderTarget.
#include <memory>
#include <string>

namespace vol::gl {

struct ContextInfo {
    std::string platform;  // "surfaceless", "device" or "default"
    std::string vendor;    // GL_VENDOR
    std::string renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version;   // GL_VERSION
    int major = 0, minor = 0;
};

class EglContext {
public:
    /// Makes a context and makes it current on this thread; nullptr (with the reason in `why`)
    /// when no EGL library, display or OpenGL 4.3 core context is available. Never aborts.
    static std::unique_ptr<EglContext> create(std::string* why = nullptr);
    ~EglContext();
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    void makeCurrent();
    const ContextInfo& info() const { return info_; }

private:
    EglContext() = default;
    void* display_ = nullptr;
    void* context_ = nullptr;
    ContextInfo info_;
};

/// Whether an EGL context can be made here (tries once per process and caches the answer).
bool eglAvailable(std::string* why = nullptr);

}  // namespace vol::gl
