#include "preview.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>

#include "vol/render_cpu/software_renderer.h"

namespace vol::viewer {

PreviewGlyph::PreviewGlyph(int resolution, int templateLevels)
    : target_(std::make_unique<gl::RenderTarget>(kPreviewSize, kPreviewSize, gl::TargetFormat::Float32)),
      resources_(std::make_shared<GlyphResources>(resolution, templateLevels)) {}

PreviewGlyph::~PreviewGlyph() {
    if (job_.valid()) job_.wait();
}

void PreviewGlyph::turn(float azimuth, float elevation, float cameraElevation) {
    azimuth_ = std::fmod(azimuth_ + azimuth, 360.0f);
    elevation_ = std::clamp(elevation_ + elevation, -89.0f - cameraElevation, 89.0f - cameraElevation);
    dirty_ = true;
    ++stamp_;
}

void PreviewGlyph::zoomBy(float factor) {
    if (!(factor > 0.0f) || !std::isfinite(factor)) return;
    zoom_ = std::clamp(zoom_ * factor, kMinPreviewZoom, kMaxPreviewZoom);
    dirty_ = true;
    ++stamp_;
}

void PreviewGlyph::pan(float dx, float dy) {
    if (!std::isfinite(dx) || !std::isfinite(dy)) return;
    // Stored at zoom 1, so that a zoom keeps the glyph's point under the preview's centre.
    const float limit = static_cast<float>(kPreviewSize);
    panX_ = std::clamp(panX_ + dx / zoom_, -limit, limit);
    panY_ = std::clamp(panY_ + dy / zoom_, -limit, limit);
    dirty_ = true;
    ++stamp_;
}

void PreviewGlyph::reset(float cameraElevation) {
    turn(-azimuth_, -elevation_, cameraElevation);
    zoom_ = 1, panX_ = panY_ = 0;
}

void PreviewGlyph::sceneOf(const Scene& scene, std::optional<std::size_t> selected, const Camera& main, Scene& one, Camera& cam) const {
    // One glyph with the current mapping, filling the preview, seen like the main view.
    one.type = scene.type;
    one.prefs = scene.prefs;
    GlyphInstance g = scene.glyphs[selected.value_or(0)];
    g.values[index(Feature::X)] = g.values[index(Feature::Y)] = g.values[index(Feature::Z)] = 0.5f;
    one.prefs.glyphSize = 0.42f / (0.5f + g[Feature::Size]);
    one.glyphs.push_back(g);
    cam = main;
    cam.target = glm::vec3(0.5f);
    cam.zoom = 1.35f;
    cam.projection = Projection::Orthographic;
    cam.azimuth += azimuth_;  // turned by dragging the preview
    cam.elevation = std::clamp(cam.elevation + elevation_, -89.0f, 89.0f);
    // Moved by a right drag (the target the other way, in the preview's plane at zoom 1), zoomed by the wheel.
    const float worldPerPixel = 1.0f / cam.pixelsPerUnit(cam.distance, kPreviewSize);
    cam.target += worldPerPixel * (-panX_ * cam.right() + panY_ * cam.up());
    cam.zoom *= zoom_;
}

void PreviewGlyph::request(ViewRequest& r, const Scene& scene, std::optional<std::size_t> selected, const Camera& main) {
    auto one = std::make_shared<Scene>();
    sceneOf(scene, selected, main, *one, r.previewCamera);
    r.previewScene = std::move(one);
    r.previewSize = kPreviewSize;
    r.previewStamp = stamp_;
    r.previewIssue = ++issued_;
}

void PreviewGlyph::show(const ViewResult& shown) {
    if (shown.preview.pixels.empty() || shown.previewStamp != stamp_ ||  // not from before a turn
        shown.previewIssue <= shownIssue_)                                // nor older than the one shown
        return;
    uploadImage(shown.preview, target_->texture(), upload_);
    shownIssue_ = shown.previewIssue;
}

void PreviewGlyph::draw(RenderMode mode, const Scene& scene, std::optional<std::size_t> selected, const Camera& main, bool cpu,
                        bool async, gl::Renderer& renderer, bool gpuSlicing) {
    if (cpu && job_.valid()) return;  // one at a time: the newest turn once it is drawn (dirty_ stays)
    dirty_ = false;
    if (scene.glyphs.empty()) return;
    auto one = std::make_shared<Scene>();
    Camera cam;
    sceneOf(scene, selected, main, *one, cam);
    if (cpu) {
        // Turned by the mouse: drawn by the renderer the 3D view uses (the faster here; on llvmpipe the GL
        // renderer's HD preview cost more than the GUI's whole frame), in a window off the GUI thread (the
        // first turn makes the glyph's templates, a second at resolution 256).
        const CpuRenderOptions options{.frame = {.mode = mode, .grid = false}};
        std::shared_ptr<GlyphResources> resources = resources_;
        auto picture = [one, cam, options, resources] { return renderCpu(*one, cam, *resources, kPreviewSize, kPreviewSize, options); };
        jobIssue_ = ++issued_;
        if (async) {
            job_ = std::async(std::launch::async, picture);
            return;
        }
        uploadImage(picture(), target_->texture(), upload_);
        shownIssue_ = jobIssue_;
        return;
    }
    // The last frame's GUI sampled this texture; on Mesa llvmpipe, drawing into it again before that work
    // has finished can leave the previous picture in place (seen while the preview turns), so finish first.
    glFinish();
    renderer.draw(*one, cam, *resources_, *target_, {.frame = {.mode = mode, .volumeSlicing = gpuSlicing, .grid = false}, .opaque = true});
}

void PreviewGlyph::take() {
    if (!job_.valid() || job_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    RgbaImage image;
    try {
        image = job_.get();
    } catch (const std::exception&) {  // (the memory budget) the preview stays as it was
        return;
    }
    if (jobIssue_ < shownIssue_) return;   // the view's worker brought a later picture meanwhile
    if (jobIssue_ <= staleIssue_) return;  // drawn from what has changed since (dirty_ is set)
    uploadImage(image, target_->texture(), upload_);
    shownIssue_ = jobIssue_;
}

void PreviewGlyph::change(Change c, int resolution, int templateLevels) {
    // Nothing waits on the job: it keeps the old resources while a fresh set takes their place.
    const bool drawing = job_.valid();
    if (drawing) staleIssue_ = jobIssue_;  // not shown when it is done
    dirty_ = true;                         // drawn again with the new
    if (c == Change::Templates || drawing) resources_ = std::make_shared<GlyphResources>(resolution, templateLevels);
    else if (c == Change::Type) resources_->clear();
    else resources_->clearSlices();
}

}  // namespace vol::viewer
