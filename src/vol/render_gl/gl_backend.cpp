// The OpenGL renderer as a backend (backend/backend.h), on a headless EGL context of its own; the registry
// (backend/registry.cpp) lists it where volumetrics is built with OpenGL.
#include <epoxy/gl.h>

#include "vol/backend/backend.h"
#include "vol/render_gl/egl_context.h"
#include "vol/render_gl/gl_renderer.h"

namespace vol {

namespace {

class GlBackend final : public FrameBackend {
public:
    GlBackend(std::unique_ptr<gl::EglContext> context, int w, int h)
        : context_(std::move(context)), renderer_(std::make_unique<gl::Renderer>()),
          target_(std::make_unique<gl::RenderTarget>(w, h, gl::TargetFormat::Unorm8)) {}
    std::string_view name() const override { return "gl"; }
    std::string title() const override { return "OpenGL: " + context_->info().renderer; }
    std::string tag() const override { return "gl: " + context_->info().renderer; }
    bool slicesVolumes() const override { return true; }
    bool emulated() const override { return softwareRasterizer(context_->info().renderer); }
    void draw(const FrameList& frame) override {
        renderer_->draw(frame, target_->viewport());
        glFinish();
    }
    RgbaImage render(const FrameList& frame) override { return gl::renderGl(*renderer_, frame); }
    void renderPremultiplied(const FrameList& frame, CpuTarget& out) override {
        if (!floatTarget_) floatTarget_ = std::make_unique<gl::RenderTarget>(target_->width(), target_->height(), gl::TargetFormat::Float32);
        renderer_->draw(frame, floatTarget_->viewport());
        out.width = floatTarget_->width(), out.height = floatTarget_->height();
        floatTarget_->readFloat(out.pixels);
    }
    RgbaImage renderLayer(const FrameList& frame) override { return gl::renderGl(*renderer_, frame, false); }

private:
    std::unique_ptr<gl::EglContext> context_;
    std::unique_ptr<gl::Renderer> renderer_;
    std::unique_ptr<gl::RenderTarget> target_;
    std::unique_ptr<gl::RenderTarget> floatTarget_;  // made when sort-last rendering first asks for a part
};

}  // namespace

namespace detail {
BackendEntry glBackendEntry() {
    return {"gl", "OpenGL 4.3 through headless EGL", [](int w, int h, std::string& why) -> std::unique_ptr<FrameBackend> {
                auto context = gl::EglContext::create(&why);
                if (!context) {
                    why = "no OpenGL 4.3 context: " + why;
                    return nullptr;
                }
                return std::make_unique<GlBackend>(std::move(context), w, h);
            },
            40.0};  // the targets, 8-bit and float, and the pictures read back
}
}  // namespace detail

}  // namespace vol
