// The windowed viewer: GLFW, an OpenGL 4.3 core context, Dear ImGui's GLFW and OpenGL 3 backends.
#define GLFW_INCLUDE_NONE
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cstdio>
#include <optional>
#include <stdexcept>

#include <tbb/global_control.h>

#include "app.h"
#include "frame_pacer.h"
#include "script.h"
#include "viewer.h"
#include "vol/base/error.h"
#include "vol/base/input_file.h"
#include "vol/base/limits.h"
#include "vol/base/text.h"
#include "vol/io/png.h"
#include "vol/render_gl/render_target.h"

namespace vol::viewer {

namespace {

// Read once under the input policy (a regular file or a pipe, at most 1 MiB; remembered as an
// input, so no screenshot or saved mapping replaces it).
std::string readScript(const std::string& path) { return readSmallInputFile(path, "a viewer script", kMaxScriptFileBytes); }

int runHeadless(const ViewerOptions& options) {
    // The script is read and checked before the OpenGL context exists: a bad script is bad input.
    const std::string script = options.script.empty() ? std::string() : readScript(options.script);
    if (!options.script.empty()) checkScriptOutputs(parseScript(script, options.script), options.script);
    HeadlessViewer viewer(options);
    if (!options.script.empty()) {
        const int failures = viewer.runScript(script, options.script);
        if (failures > 0) std::fprintf(stderr, "volumetrics view: %d script check(s) failed\n", failures);
        return failures > 0 ? 1 : 0;
    }
    for (int f = 0; f < std::max(1, options.frames); ++f) viewer.frame();
    return 0;
}

}  // namespace

int runViewer(const ViewerOptions& options) {
    if (options.headless) return runHeadless(options);
    std::unique_ptr<ScriptPlayer> player;
    if (!options.script.empty()) {
        const std::string script = readScript(options.script);
        checkScriptOutputs(parseScript(script, options.script), options.script);
        player = std::make_unique<ScriptPlayer>(script, options.script);
    }

    glfwSetErrorCallback([](int code, const char* what) { std::fprintf(stderr, "volumetrics view: GLFW error %d: %s\n", code, what); });
    if (!glfwInit())
        throw std::runtime_error("volumetrics view: no window system (is DISPLAY set? try xvfb-run, or --headless with --script)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(options.width, options.height, "Volumetrics", nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        throw std::runtime_error("volumetrics view: cannot open an OpenGL 4.3 core window");
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(player ? 0 : 1);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 430");
    int exitCode = 0;
    {
        App app(options);
        FramePacer pacer;
        std::optional<tbb::global_control> panelDrag;
        while (!glfwWindowShouldClose(window) && !app.quitRequested()) {
            if (player || app.busy()) glfwPollEvents();
            else glfwWaitEventsTimeout(0.1);  // idle: no need to redraw 30 times a second on a CPU renderer
            // A view on its way is shown in this frame rather than the next, in what the frame's own work
            // leaves of 1/30 s (frame_pacer.h), and not at all while a panel holds the mouse: a GUI frame never
            // waits on a build beyond that (it waited a whole 1/30 s on top of its work: 50-57 ms frames while
            // brushing 10^5 records).
            const bool panelHeld = app.panelHoldsMouse();
            if (const double room = pacer.room(FramePacer::Clock::now()); room > 0.001 && !panelHeld) app.waitForView(room);
            pacer.started(FramePacer::Clock::now());
            // While a panel holds the mouse (a brush in the linked views, a slider), the 3D view's builds
            // that it causes run on one core, the other left to the GUI and its software rasterizer.
            if (panelHeld) {
                if (!panelDrag) panelDrag.emplace(tbb::global_control::max_allowed_parallelism, 1);
            } else {
                panelDrag.reset();
            }
            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            if (player) player->beforeFrame(app, io);
            ImGui::NewFrame();
            app.frame();
            ImGui::Render();
            int w = 0, h = 0;
            glfwGetFramebufferSize(window, &w, &h);
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glViewport(0, 0, w, h);
            glDisable(GL_SCISSOR_TEST);
            glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            app.drawViewBeneath(w, h);
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            RgbaImage shot;
            const auto request = app.takeScreenshotRequest();
            if (request || (player && player->wantsWindow())) shot = gl::readFramebuffer(0, w, h, true);
            if (request) {
                const std::string failed = app.saveScreenshot(*request, shot);
                if (failed.empty()) std::fprintf(stderr, "volumetrics view: wrote %s\n", shownText(request->string(), 400).c_str());
                else std::fprintf(stderr, "volumetrics view: %s\n", failed.c_str());
            }
            if (player) {
                player->afterFrame(app, shot);
                if (player->done()) break;
            }
            glfwSwapBuffers(window);
            pacer.shown(FramePacer::Clock::now());
        }
        if (player && player->failures() > 0) {
            std::fprintf(stderr, "volumetrics view: %d script check(s) failed\n", player->failures());
            exitCode = 1;
        }
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return exitCode;
}

}  // namespace vol::viewer
