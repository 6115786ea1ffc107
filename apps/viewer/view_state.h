#pragma once
// The 3D view's modes and what it shows (DESIGN 7): navigation while moving, HD when motion stops and
// on R; the snapshot of the scene its requests draw, the framebuffer it is shown in, and its timings.
// The frames themselves are built (and, with the CPU renderer, drawn) by a ViewRenderer off the GUI
// thread.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "settings.h"
#include "view_renderer.h"
#include "widgets.h"
#include "vol/render_gl/gl_renderer.h"
#include "vol/render_gl/render_target.h"

namespace vol::viewer {

class ViewState {
public:
    /// Released (or moved by the wheel, keys or a script): HD follows after this rest, or the settings'
    /// stillSeconds if shorter. A user holding the button may go on dragging; one who let go has stopped.
    static constexpr float kRestAfterRelease = 0.1f;

    /// Needs a current OpenGL context. cpu: the CPU renderer draws the frames, else OpenGL.
    ViewState(bool cpu, bool async, int resolution, int templateLevels);
    ~ViewState();

    bool cpu() const { return worker_->cpu(); }
    gl::Renderer& renderer() { return *renderer_; }
    const ViewResult& shown() const { return worker_->shown(); }
    const std::string& error() const { return worker_->error(); }
    /// The worker is building or drawing a frame.
    bool building() const { return worker_->busy(); }
    void waitWhileBuilding(double seconds) { worker_->waitWhileBuilding(seconds); }
    std::pair<std::size_t, std::size_t> progress() const { return worker_->progress(); }
    /// The mode of the picture shown.
    RenderMode mode() const { return shown_; }
    /// No change waits to be drawn, no frame is being built, and the view shows the mode it asked for.
    bool settled() const { return !dirty_ && !hdRequested_ && !worker_->busy() && shown_ == requested_; }
    /// Whether frames should keep coming at `time` (motion, a pending HD reslice, orbiting).
    bool busy(double time, const Settings& applied) const;

    // ---- what changes the view ----
    /// The scene changed: a new snapshot, drawn again (HD again when HD was shown). The HD slices stay
    /// valid: they are per (template, pose, view), and new templates are sliced as needed.
    void sceneChanged();
    void redraw() { dirty_ = true; }
    void requestHighDetail() { hdRequested_ = true; }
    /// Reslice HD now (R, the Run panel): a new view's slices, and navigation no longer held.
    void reslice() { hdRequested_ = true, hdCameraValid_ = false, hold_ = false; }
    bool holdingNavigation() const { return hold_; }
    void holdNavigation(bool on) { hold_ = on, dirty_ = true; }
    bool& orbiting() { return orbiting_; }
    /// The camera moved at `time` (seconds of the viewer's clock).
    void moved(double time) { lastMotion_ = time; }
    /// A mouse button is held on the view.
    void setHeld(bool held) { held_ = held; }
    bool held() const { return held_; }
    void resetResources(int resolution, int templateLevels) { worker_->resetResources(resolution, templateLevels); }
    void clearResources(bool slicesOnly) { worker_->clearResources(slicesOnly); }

    // ---- the frame ----
    /// The framebuffer at this size (a new one when it changes); true when it is the first.
    bool resize(int width, int height);
    bool hasTarget() const { return target_ != nullptr; }
    int width() const { return target_ ? target_->width() : 1; }
    int height() const { return target_ ? target_->height() : 1; }
    /// The mode the view should show at `time`, and whether a new frame must be asked for to show it.
    RenderMode wanted(double time, const Settings& applied) const;
    bool needsFrame(RenderMode want) const { return dirty_ || want != requested_ || (want == RenderMode::HighDetail && hdRequested_); }
    /// A request for a frame of `scene` in `mode` (cluster glyphs near the camera opened first); the
    /// caller adds the selection box and the preview, then submits it.
    ViewRequest request(RenderMode mode, Scene& scene, const Camera& camera, const Settings& applied);
    void submit(ViewRequest request);
    /// Brings a frame the worker finished into the view; true when the view changed.
    bool present();

    // ---- the picture ----
    /// Where the GUI shows the picture this frame (none until the view is laid out).
    void place(std::optional<Rect> rect) { rect_ = rect; }
    /// Copies the picture into the bound framebuffer where the GUI placed it (drawViewBeneath).
    void drawBeneath(int framebufferWidth, int framebufferHeight) const;
    RgbaImage image() const { return target_ ? target_->read(true) : RgbaImage{}; }
    std::uint64_t draws() const { return draws_; }
    double milliseconds() const { return ms_; }
    /// Build and draw time of the last HD frame of a new view direction shown (-1 before one).
    double resliceMilliseconds() const { return resliceMs_; }
    double sliceMilliseconds() const { return sliceMs_; }

private:
    std::unique_ptr<ViewRenderer> worker_;
    std::unique_ptr<gl::Renderer> renderer_;
    std::unique_ptr<gl::RenderTarget> target_;
    std::optional<Rect> rect_;
    std::shared_ptr<Scene> snapshot_;  // what the requests draw (const to the worker; this thread copies into it only when alone)
    bool snapshotStale_ = true;
    Camera hdCamera_;  // the camera of the last HD request: a new view direction drops its slices
    bool hdCameraValid_ = false;
    bool hdRequested_ = true, dirty_ = true, hold_ = false, held_ = false, orbiting_ = false;
    RenderMode shown_ = RenderMode::Navigation, requested_ = RenderMode::Navigation;
    double lastMotion_ = -1;
    std::uint64_t draws_ = 0;
    double ms_ = 0, sliceMs_ = 0, resliceMs_ = -1;
};

}  // namespace vol::viewer
