// The viewer on a headless EGL context: an offscreen framebuffer stands in for the window and the
// caller (or a script) supplies the ImGui input. Used by the GUI tests and for docs/ screenshots.
#include <epoxy/gl.h>
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "app.h"
#include "script.h"
#include "viewer.h"
#include "vol/base/error.h"
#include "vol/io/png.h"
#include "vol/render_gl/egl_context.h"

namespace vol::viewer {

struct HeadlessViewer::Impl {
    std::unique_ptr<gl::EglContext> context;
    ImGuiContext* imgui = nullptr;
    std::unique_ptr<gl::RenderTarget> window;
    std::unique_ptr<App> app;
    int width = 0, height = 0;

    ~Impl() {
        app.reset();
        window.reset();
        if (imgui) {
            ImGui_ImplOpenGL3_Shutdown();
            ImGui::DestroyContext(imgui);
        }
    }

    void frame(ScriptPlayer* player) {
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
        io.DisplayFramebufferScale = ImVec2(1, 1);
        io.DeltaTime = 1.0f / 30.0f;  // simulated time: scripts are deterministic
        if (player) player->beforeFrame(*app, io);
        ImGui_ImplOpenGL3_NewFrame();
        ImGui::NewFrame();
        app->frame();
        ImGui::Render();
        glBindFramebuffer(GL_FRAMEBUFFER, window->viewport().framebuffer);
        glViewport(0, 0, width, height);
        glDisable(GL_SCISSOR_TEST);
        glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        app->drawViewBeneath(width, height);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        RgbaImage shot;
        const auto request = app->takeScreenshotRequest();
        if (request || (player && player->wantsWindow())) shot = window->read(true);
        if (request) app->saveScreenshot(*request, shot);
        if (player) player->afterFrame(*app, shot);
    }
};

HeadlessViewer::HeadlessViewer(const ViewerOptions& options) : impl_(std::make_unique<Impl>()) {
    std::string why;
    impl_->context = gl::EglContext::create(&why);
    if (!impl_->context) throw std::runtime_error("volumetrics view --headless: no OpenGL context: " + why);
    impl_->width = options.width;
    impl_->height = options.height;
    IMGUI_CHECKVERSION();
    impl_->imgui = ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGui_ImplOpenGL3_Init("#version 430");
    impl_->window = std::make_unique<gl::RenderTarget>(options.width, options.height, gl::TargetFormat::Unorm8);
    ViewerOptions o = options;
    if (!o.asyncView) o.asyncView = false;  // frames drawn as they are asked for: scripts are deterministic
    impl_->app = std::make_unique<App>(o);
}

HeadlessViewer::~HeadlessViewer() = default;

void HeadlessViewer::frame() { impl_->frame(nullptr); }

int HeadlessViewer::runScript(const std::string& text, const std::string& name) {
    ScriptPlayer player(text, name);
    while (!player.done() && !impl_->app->quitRequested()) impl_->frame(&player);
    return player.failures();
}

RgbaImage HeadlessViewer::screenshot() const { return impl_->window->read(true); }

App& HeadlessViewer::app() { return *impl_->app; }

}  // namespace vol::viewer
