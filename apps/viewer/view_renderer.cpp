#include "view_renderer.h"

#include "vol/render_cpu/software_renderer.h"
#include "vol/scene/overlay/plot_overlay.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <utility>

namespace vol::viewer {

namespace {
using Clock = std::chrono::steady_clock;
double ms(Clock::time_point since) { return std::chrono::duration<double, std::milli>(Clock::now() - since).count(); }
}  // namespace


ViewRenderer::ViewRenderer(bool cpu, bool async, int resolution, int templateLevels)
    : cpu_(cpu),
      async_(async),
      resources_(std::make_unique<GlyphResources>(resolution, templateLevels)),
      previewResources_(std::make_unique<GlyphResources>(resolution, templateLevels)) {
    if (async_) worker_ = std::thread([this] { run(); });
}

ViewRenderer::~ViewRenderer() {
    {
        std::lock_guard lock(mutex_);
        quit_ = true;
    }
    wake_.notify_all();
    if (worker_.joinable()) worker_.join();
}

void ViewRenderer::submit(ViewRequest request) {
    if (!async_) {
        std::unique_lock lock(mutex_);
        waitIdle(lock);
        state_ = State::Building;  // (change() applies a resource change at once here: nothing builds meanwhile)
        lock.unlock();
        build(request);
        lock.lock();
        state_ = State::Ready;
        return;
    }
    {
        std::lock_guard lock(mutex_);
        if (pending_) request.newView = request.newView || pending_->newView;  // a replaced request's reslice still applies
        pending_ = std::move(request);
    }
    wake_.notify_all();
}

void ViewRenderer::run() {
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return quit_ || (state_ == State::Idle && pending_); });
        if (quit_) return;
        ViewRequest request = std::move(*pending_);
        pending_.reset();
        state_ = State::Building;
        const ResourceChange c = std::exchange(change_, {});
        const std::uint64_t generation = generation_;
        lock.unlock();
        applyChange(c);
        build(request);
        lock.lock();
        // Until the GUI thread presents it; dropped when the resources changed meanwhile (it shows what
        // was there before the change).
        state_ = generation == generation_ ? State::Ready : State::Idle;
        wake_.notify_all();
    }
}

void ViewRenderer::build(ViewRequest& request) {
    // A frame that cannot be made (its stacks would pass the memory budget) is said, not thrown: on the
    // worker an exception would end the program.
    try {
        buildFrame(request);
    } catch (const std::exception& e) {
        result_ = {};
        result_.mode = request.options.mode;
        result_.camera = request.camera;
        result_.error = e.what();
        done_ = 0, total_ = 0;
        request.scene.reset();
        request.previewScene.reset();
        building_ = std::move(request);
    }
}

void stereoViewEyes(StereoMode mode, const Scene& scene, int width, int height, int& eyeWidth, int& eyeHeight) {
    if (mode != StereoMode::SideBySide && mode != StereoMode::TopBottom) return stereoEyeSize(mode, width, height, eyeWidth, eyeHeight);
    const int plot = glyphAreaRight(scene, width, height);  // the legend's column beyond, drawn once
    stereoEyeSize(mode, plot, height, eyeWidth, eyeHeight);
}

// Each eye built and drawn in turn (a frame list lives until the next build), then the two in one
// picture of the view's size; the eyes see in perspective. Side by side and top and bottom, each eye
// draws the plot's overlay from its own camera (grid, axes, ticks) and the legend is drawn once over
// the pair, in its column right of both eyes.
void ViewRenderer::buildStereo(ViewRequest& request) {
    Camera centre = request.camera;
    centre.projection = Projection::Perspective;
    const StereoMode mode = request.stereo.mode;
    const bool split = mode == StereoMode::SideBySide || mode == StereoMode::TopBottom;
    int eyeW = 0, eyeH = 0;
    stereoViewEyes(mode, *request.scene, request.width, request.height, eyeW, eyeH);
    FrameOptions eyeOptions = request.options;
    if (split) eyeOptions.grid = false, eyeOptions.glyphRight = eyeW;  // no legend column in an eye
    RgbaImage eyes[2];
    for (int e = 0; e < 2; ++e) {
        const Camera eye = stereoEye(centre, e == 0 ? -1 : 1, request.stereo);
        buildFrameList(frame_, *request.scene, eye, *resources_, eyeW, eyeH, eyeOptions);
        if (split && request.options.grid) {
            labels_.camera = eye, labels_.width = eyeW, labels_.height = eyeH;
            buildOverlay(labels_, *request.scene, *resources_, OverlayPart::Plot);
            frame_.lines = labels_.lines;
            frame_.sprites = labels_.sprites;
        }
        target_.resize(eyeW, eyeH);
        draw(frame_, target_, eyes[e], true);
    }
    const RgbaImage pair = composeStereo(eyes[0], eyes[1], mode);
    image_ = RgbaImage(request.width, request.height);  // an odd size leaves a black last column or row
    for (int y = 0; y < std::min(pair.height, image_.height); ++y)
        std::copy_n(pair.at(0, y), static_cast<std::size_t>(std::min(pair.width, image_.width)) * 4, image_.at(0, y));
    for (std::size_t i = 3; i < image_.pixels.size(); i += 4) image_.pixels[i] = 255;
    if (split && request.options.grid) {  // the legend and notes, once, at the view's size
        labels_.camera = centre, labels_.width = request.width, labels_.height = request.height;
        buildOverlay(labels_, *request.scene, *resources_, OverlayPart::Legend);
        drawSprites(labels_.sprites, image_);
    }
}

void ViewRenderer::buildFrame(ViewRequest& request) {
    const auto t0 = Clock::now();
    if (request.newView) resources_->clearSlices();
    done_ = 0, total_ = 0;
    request.options.progress = [this](std::size_t d, std::size_t t) { done_ = d, total_ = t; };
    const bool stereo = request.stereo.mode != StereoMode::Off;
    // Navigating with the CPU renderer: the view built and drawn smaller, then enlarged (each drawn pixel
    // shown as scale x scale pixels); the camera frames the same view at any size.
    const int scale = cpu_ && !stereo && request.options.mode == RenderMode::Navigation ? std::clamp(request.navigationScale, 1, 4) : 1;
    const int w = std::max(1, request.width / scale), h = std::max(1, request.height / scale);
    if (stereo) {
        buildStereo(request);
    } else if (scale == 1 || !request.options.grid) {
        buildFrameList(frame_, *request.scene, request.camera, *resources_, w, h, request.options);
    } else {
        // Smaller: the overlay made at the view's own size (its labels and legend are drawn over the
        // enlarged picture, below), its world-space lines drawn with the glyphs, under them.
        labels_.camera = request.camera, labels_.width = request.width, labels_.height = request.height;
        buildOverlay(labels_, *request.scene, *resources_);
        FrameOptions glyphsOnly = request.options;
        glyphsOnly.grid = false;
        glyphsOnly.glyphRight = glyphAreaRight(*request.scene, request.width, request.height) * w / request.width;  // the legend's edge, scaled down
        buildFrameList(frame_, *request.scene, request.camera, *resources_, w, h, glyphsOnly);
        frame_.lines = labels_.lines;
    }
    // The selection box, over everything: lines of the frame list (of one drawn smaller, enlarged, it
    // would be blocky: then it goes over the enlarged picture, below).
    if (!stereo && scale == 1) frame_.lines.insert(frame_.lines.end(), request.selection.begin(), request.selection.end());
    result_ = {};
    result_.mode = request.options.mode;
    result_.camera = request.camera;
    result_.newView = request.newView;
    result_.counts = frame_.counts;  // stereo: the right eye's
    result_.buildMs = ms(t0);        // stereo: building and drawing both eyes
    result_.sliceMs = frame_.sliceSeconds * 1000.0;
    result_.templateBytes = resources_->templateBytes();
    result_.unsharedTemplateBytes = resources_->unsharedTemplateBytes();
    if (cpu_ && !stereo) {
        const auto t1 = Clock::now();
        target_.resize(w, h);
        if (scale == 1) {
            draw(frame_, target_, image_, true);
        } else {
            // The labels and legend at the view's own size, over the enlarged picture (drawn small, they
            // would be enlarged too: blocky, and laid out for the small picture's text size).
            draw(frame_, target_, small_, true);
            resizeNearest(small_, request.width, request.height, image_);
            if (request.options.grid) drawSprites(labels_.sprites, image_);
            drawLines(request.selection, request.camera, image_);
        }
        result_.drawMs = ms(t1);
    }
    if (cpu_ && request.previewScene && request.previewSize > 0) {
        result_.preview = renderCpu(*request.previewScene, request.previewCamera, *previewResources_, request.previewSize,
                                    request.previewSize, {.frame = {.mode = request.options.mode, .grid = false}});
        result_.previewStamp = request.previewStamp;
        result_.previewIssue = request.previewIssue;
    }
    done_ = 0, total_ = 0;
    // The frame holds nothing of the scenes (only the resources'): let go of them, so that the GUI thread
    // can copy its next snapshot into the same memory.
    request.scene.reset();
    request.previewScene.reset();
    building_ = std::move(request);
}

void uploadImage(const RgbaImage& image, unsigned texture, std::vector<std::uint8_t>& scratch) {
    // Rows bottom to top, as a render target's texture holds them (the GUI shows it flipped back).
    const std::size_t row = static_cast<std::size_t>(image.width) * 4;
    scratch.resize(image.pixels.size());
    for (int y = 0; y < image.height; ++y)
        std::copy_n(&image.pixels[static_cast<std::size_t>(image.height - 1 - y) * row], row, &scratch[static_cast<std::size_t>(y) * row]);
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, scratch.data());
    glBindTexture(GL_TEXTURE_2D, 0);
}

bool ViewRenderer::present(gl::Renderer& renderer, gl::RenderTarget& view) {
    std::unique_lock lock(mutex_);
    if (state_ != State::Ready) return false;
    error_ = result_.error;
    bool shownNow = error_.empty() && building_.width == view.width() && building_.height == view.height();
    if (shownNow) {
        const auto t0 = Clock::now();
        if (cpu_ || building_.stereo.mode != StereoMode::Off) uploadImage(image_, view.texture(), upload_);
        else renderer.draw(frame_, view.viewport(), {.clear = true, .opaque = true});
        glFinish();
        result_.drawMs += ms(t0);
        shown_ = result_;
    }
    state_ = State::Idle;
    lock.unlock();
    wake_.notify_all();
    return shownNow;
}

bool ViewRenderer::busy() const {
    std::lock_guard lock(mutex_);
    return state_ != State::Idle || pending_.has_value();
}

void ViewRenderer::waitWhileBuilding(double seconds) {
    std::unique_lock lock(mutex_);
    wake_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return state_ != State::Building; });
}

void ViewRenderer::waitIdle(std::unique_lock<std::mutex>& lock) {
    // A finished frame that nobody presented is dropped; a frame being built is waited for.
    wake_.wait(lock, [&] { return state_ != State::Building; });
    state_ = State::Idle;
}

void ViewRenderer::change(ResourceChange c) {
    std::lock_guard lock(mutex_);
    pending_.reset();                               // asked for with what changes
    if (state_ == State::Ready) state_ = State::Idle;  // built from it, not presented
    ++generation_;
    if (c.kind >= change_.kind) change_ = c;        // new templates include dropping them, dropping them the slices
    if (!async_) {                                  // nothing builds meanwhile: at once
        applyChange(change_);
        change_ = {};
    }
}

void ViewRenderer::applyChange(const ResourceChange& c) {
    using Kind = ResourceChange::Kind;
    switch (c.kind) {
        case Kind::None: break;
        case Kind::New:
            resources_ = std::make_unique<GlyphResources>(c.resolution, c.templateLevels);
            previewResources_ = std::make_unique<GlyphResources>(c.resolution, c.templateLevels);
            break;
        case Kind::All:
            resources_->clear();
            previewResources_->clear();
            break;
        case Kind::Slices:
            resources_->clearSlices();
            previewResources_->clearSlices();
            break;
    }
}

void ViewRenderer::resetResources(int resolution, int templateLevels) {
    change({.kind = ResourceChange::Kind::New, .resolution = resolution, .templateLevels = templateLevels});
}

void ViewRenderer::clearResources(bool slicesOnly) { change({.kind = slicesOnly ? ResourceChange::Kind::Slices : ResourceChange::Kind::All}); }

}  // namespace vol::viewer
