#pragma once
// The selection panel's preview (seed 12.6: the chosen glyph can be rotated): one glyph with the current
// mapping, filling a small square, seen like the main view, turned by dragging, zoomed by the wheel and
// moved by a right or Shift drag. OpenGL draws it with
// the view; the CPU renderer's view worker draws it with the view, and a turn by the mouse is drawn off
// the GUI thread. Every picture asked for is numbered: an earlier one never covers a later.
#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <vector>

#include "view_renderer.h"
#include "vol/render_gl/gl_renderer.h"
#include "vol/render_gl/render_target.h"
#include "vol/scene/frame/glyph_resources.h"

namespace vol::viewer {

inline constexpr int kPreviewSize = 180;
inline constexpr float kMinPreviewZoom = 0.5f, kMaxPreviewZoom = 8.0f;

class PreviewGlyph {
public:
    /// Needs a current OpenGL context (its render target).
    PreviewGlyph(int resolution, int templateLevels);
    ~PreviewGlyph();  // waits for a picture being drawn

    unsigned texture() const { return target_->texture(); }
    RgbaImage image() const { return target_->read(true); }
    float azimuth() const { return azimuth_; }
    float elevation() const { return elevation_; }
    float zoom() const { return zoom_; }
    float panX() const { return panX_; }
    float panY() const { return panY_; }
    /// Turns the glyph by these degrees against the main camera (whose elevation is `cameraElevation`).
    void turn(float azimuth, float elevation, float cameraElevation);
    /// Zooms the preview in (factor > 1) or out, kMinPreviewZoom..kMaxPreviewZoom times the glyph filling it.
    void zoomBy(float factor);
    /// Moves the glyph by this many of the preview's pixels (right, down), at most the preview's size off centre.
    void pan(float dx, float dy);
    /// Faces the main view again, unzoomed and centred.
    void reset(float cameraElevation);
    /// A turned picture being drawn off the GUI thread.
    bool busy() const { return job_.valid(); }
    /// Turned, or its resources replaced: to be drawn again.
    bool dirty() const { return dirty_; }

    /// What the preview shows (the selected glyph, else the first), and from where.
    void sceneOf(const Scene& scene, std::optional<std::size_t> selected, const Camera& main, Scene& one, Camera& camera) const;
    /// Asks the CPU renderer's view worker to draw the preview with the view.
    void request(ViewRequest& r, const Scene& scene, std::optional<std::size_t> selected, const Camera& main);
    /// Shows the preview a CPU view brought, unless a turn or a later picture came since.
    void show(const ViewResult& shown);
    /// Draws the preview now, in the mode of the view it follows: with OpenGL, or (cpu) by the CPU
    /// renderer, off the GUI thread when async.
    void draw(RenderMode mode, const Scene& scene, std::optional<std::size_t> selected, const Camera& main, bool cpu, bool async,
              gl::Renderer& renderer, bool gpuSlicing);
    /// Takes the turned picture drawn off the GUI thread, once it is.
    void take();
    /// Before the resources change: new templates, the glyph type's dropped (all) or only the slices.
    /// A picture being drawn keeps the old ones and is not shown; the next is drawn with the new.
    enum class Change { Templates, Type, Slices };
    void change(Change c, int resolution, int templateLevels);

private:
    std::unique_ptr<gl::RenderTarget> target_;
    std::shared_ptr<GlyphResources> resources_;  // shared with the job while it draws
    std::vector<std::uint8_t> upload_;           // a CPU-drawn picture on its way to the texture
    float azimuth_ = 0, elevation_ = 0;          // the turn against the main camera
    float zoom_ = 1;                             // times the glyph filling the preview
    float panX_ = 0, panY_ = 0;                  // the glyph's offset, the preview's pixels at zoom 1 (right, down)
    bool dirty_ = false;
    std::uint64_t stamp_ = 0;  // turns by the mouse (a view asked for before one brings an old preview)
    std::uint64_t issued_ = 0, shownIssue_ = 0;  // pictures asked for; the one shown
    // The turned preview drawn off the GUI thread, and its number (last: it is waited for before the
    // resources it draws from go).
    std::future<RgbaImage> job_;
    std::uint64_t jobIssue_ = 0;
    std::uint64_t staleIssue_ = 0;  // jobs up to this issue draw what has changed since
};

}  // namespace vol::viewer
