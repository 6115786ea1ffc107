#include "view_state.h"

#include <epoxy/gl.h>
#include <imgui.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "vol/scene/cluster/clusters.h"

namespace vol::viewer {

ViewState::ViewState(bool cpu, bool async, int resolution, int templateLevels)
    : worker_(std::make_unique<ViewRenderer>(cpu, async, resolution, templateLevels)), renderer_(std::make_unique<gl::Renderer>()) {}

ViewState::~ViewState() = default;

bool ViewState::busy(double time, const Settings& applied) const {
    return orbiting_ || hdRequested_ || dirty_ || worker_->busy() || time - lastMotion_ < applied.stillSeconds + 0.2 ||
           (shown_ == RenderMode::Navigation && applied.hdWhenStopped && !hold_);
}

void ViewState::sceneChanged() {
    snapshotStale_ = true;
    dirty_ = true;
    if (shown_ == RenderMode::HighDetail) hdRequested_ = true;
}

bool ViewState::resize(int width, int height) {
    if (target_ && target_->width() == width && target_->height() == height) return false;
    const bool first = !target_;
    target_ = std::make_unique<gl::RenderTarget>(width, height, gl::TargetFormat::Unorm8);  // what a window holds; faster to blend on llvmpipe
    dirty_ = true;
    return first;
}

RenderMode ViewState::wanted(double time, const Settings& applied) const {
    const bool moving = time - lastMotion_ < (held_ ? applied.stillSeconds : std::min(applied.stillSeconds, kRestAfterRelease));
    if (hold_) return RenderMode::Navigation;
    const bool hdKeepsUp = applied.hdWhileMovingFits && resliceMs_ >= 0 && resliceMs_ <= applied.hdMovingBudgetMs;
    if (moving && applied.navWhileMoving && !hdKeepsUp) return RenderMode::Navigation;
    if (hdRequested_) return RenderMode::HighDetail;
    if (shown_ == RenderMode::Navigation && applied.hdWhenStopped) return RenderMode::HighDetail;  // motion stopped
    return shown_;
}

ViewRequest ViewState::request(RenderMode mode, Scene& scene, const Camera& camera, const Settings& applied) {
    ViewRequest r;
    if (mode == RenderMode::HighDetail) {
        // A new view direction: drop the old HD slices so that memory stays bounded.
        const bool sameView = hdCameraValid_ && hdCamera_.azimuth == camera.azimuth && hdCamera_.elevation == camera.elevation &&
                              hdCamera_.projection == camera.projection && hdCamera_.target == camera.target;
        r.newView = !sameView;
        hdCamera_ = camera;
        hdCameraValid_ = true;
        hdRequested_ = false;
    }
    // Cluster glyphs open as the camera nears them (their members show, their shells fade).
    if (openClusters(scene, camera, target_->width(), target_->height())) snapshotStale_ = true;
    if (snapshotStale_ || !snapshot_) {
        // Copied into the last snapshot where the worker has let go of it (it does once a frame is built):
        // its memory reused (a fresh copy of 10^6 glyphs went mostly to page faults, 0.7 s here).
        // (The acquire fence orders the worker's reads of it, before it let go, before these writes; a far
        // smaller scene gets a snapshot of its own size.)
        const bool alone = snapshot_ && snapshot_.use_count() == 1 && snapshot_->glyphs.capacity() <= 2 * scene.glyphs.size() + 4096;
        if (alone) {
            std::atomic_thread_fence(std::memory_order_acquire);
            *snapshot_ = scene;
        } else {
            snapshot_ = std::make_shared<Scene>(scene);
        }
        snapshotStale_ = false;
    }
    r.scene = snapshot_;
    r.camera = camera;
    r.width = target_->width(), r.height = target_->height();
    r.options = {.mode = mode, .volumeSlicing = applied.gpuSlicing, .grid = true};
    r.navigationScale = applied.halfNavigation ? 2 : 1;
    r.stereo = applied.stereo;
    return r;
}

void ViewState::submit(ViewRequest request) {
    const RenderMode mode = request.options.mode;
    worker_->submit(std::move(request));
    dirty_ = false;
    requested_ = mode;
}

bool ViewState::present() {
    if (!worker_->present(*renderer_, *target_)) return false;
    const ViewResult& shown = worker_->shown();
    ms_ = shown.buildMs + shown.drawMs;
    sliceMs_ = shown.sliceMs;
    if (shown.mode == RenderMode::HighDetail && shown.newView) resliceMs_ = ms_;
    shown_ = shown.mode;
    ++draws_;
    return true;
}

void ViewState::drawBeneath(int framebufferWidth, int framebufferHeight) const {
    if (!target_ || !rect_) return;
    const ImGuiIO& io = ImGui::GetIO();
    const float sx = io.DisplaySize.x > 0 ? static_cast<float>(framebufferWidth) / io.DisplaySize.x : 1.0f;
    const float sy = io.DisplaySize.y > 0 ? static_cast<float>(framebufferHeight) / io.DisplaySize.y : 1.0f;
    const Rect& r = *rect_;
    GLint drawn = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawn);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target_->viewport().framebuffer);
    // Window coordinates: row 0 at the bottom, as the view's framebuffer holds its picture.
    glBlitFramebuffer(0, 0, target_->width(), target_->height(), static_cast<GLint>(std::lround(r.x0 * sx)),
                      framebufferHeight - static_cast<GLint>(std::lround(r.y1 * sy)), static_cast<GLint>(std::lround(r.x1 * sx)),
                      framebufferHeight - static_cast<GLint>(std::lround(r.y0 * sy)), GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(drawn));
}

}  // namespace vol::viewer
