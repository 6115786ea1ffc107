#include "app.h"

#include "vol/backend/backend.h"

#include <epoxy/gl.h>
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <glm/geometric.hpp>

#include "vol/audio/spatial.h"
#include "vol/base/atomic_file.h"
#include "vol/base/error.h"
#include "vol/base/text.h"
#include "vol/io/png.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/render_cpu/software_renderer.h"
#include "vol/scene/overlay/plot_overlay.h"
#include "vol/scene/plot_scene.h"

namespace vol::viewer {

namespace {

constexpr float kSidebarWidth = 470.0f;
constexpr float kStatusHeight = 26.0f;
constexpr int kPreviewSize = 180;

ImTextureID textureId(unsigned texture) { return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture)); }

ImU32 colourOf(const Rgb& c, float alpha = 1.0f) { return ImGui::GetColorU32(ImVec4(c.r, c.g, c.b, alpha)); }

// A stable colour per dimension, for the mapping lines.
ImU32 dimensionColour(std::size_t column) {
    static const ImVec4 kColours[] = {{0.95f, 0.45f, 0.35f, 1}, {0.40f, 0.80f, 0.40f, 1}, {0.40f, 0.60f, 1.00f, 1},
                                      {0.95f, 0.80f, 0.30f, 1}, {0.75f, 0.45f, 0.95f, 1}, {0.30f, 0.85f, 0.85f, 1},
                                      {0.95f, 0.55f, 0.80f, 1}, {0.70f, 0.70f, 0.70f, 1}};
    return ImGui::GetColorU32(kColours[column % std::size(kColours)]);
}

std::string formatValue(double v) {
    if (std::abs(v) >= 1e5 || (v != 0 && std::abs(v) < 1e-3)) return fmt::format("{:.3g}", v);
    return fmt::format("{:.3f}", v);
}

// The 12 edges of a glyph's cube in the world.
std::vector<gl::OverlayLine> boxLines(const Placement& p, const glm::vec4& colour) {
    std::vector<gl::OverlayLine> out;
    for (int a = 0; a < 3; ++a)
        for (int i = 0; i < 4; ++i) {
            glm::vec3 u(0), v(0);
            const int b = (a + 1) % 3, c = (a + 2) % 3;
            u[a] = -1.1f, v[a] = 1.1f;
            u[b] = v[b] = (i & 1) ? 1.1f : -1.1f;
            u[c] = v[c] = (i & 2) ? 1.1f : -1.1f;
            out.push_back({p.toWorld(u), p.toWorld(v), colour});
        }
    return out;
}

}  // namespace

std::vector<std::string> helpLines() {
    return {"left drag: orbit the view",
            "right or middle drag: pan",
            "wheel: dolly (zoom)",
            "click a glyph: pick it (its record, its tone)",
            "pointer over a glyph: its tone (sound feature mapped)",
            "drag the preview: turn its glyph (right-click: face the view again)",
            "W A S D Q E: fly (sonar: the tones of the nearest glyphs)",
            "arrows: orbit",
            "R: reslice HD",
            "N: hold navigation mode",
            "V: orthographic / perspective",
            "H or Home: reset the camera",
            "P or F12: screenshot",
            "Ctrl+Z: undo a mapping or preference change",
            "Ctrl+Y or Ctrl+Shift+Z: redo",
            "F1: this help",
            "Esc: quit",
            "a dimension, then a feature: map it; right-click a feature: unmap it"};
}

App::App(const ViewerOptions& options)
    : options_(options), mapping_(*glyphTypes().front()), edit_{.mapping = mapping_}, committed_(edit_) {
    camera_ = options.camera;
    stereo_ = options.stereo;
    scene_.prefs = options.prefs;
    recordsPref_ = options.source.data.empty() || options.source.data == "2sphere" ? options.source.records : options.limit;
    whereKeep_ = options.keep, whereText_ = options.whereText;
    loadTable();
    if (options.mapping) {
        mapping_ = *options.mapping;
    } else {
        const GlyphType* type = findGlyphType(options.glyph);
        if (!type) throw InputError(fmt::format("unknown glyph type {}; glyph types: {}", options.glyph, glyphTypeNames()));
        mapping_ = defaultMapping(*type, table_);
    }
    if (mapping_.binding(Feature::Shape).kind == Binding::Kind::Dimension) chosen_ = mapping_.binding(Feature::Shape).column;
    renderer_ = std::make_unique<gl::Renderer>();
    preview_ = std::make_unique<gl::RenderTarget>(kPreviewSize, kPreviewSize, gl::TargetFormat::Float32);
    projectionPref_ = camera_.projection == Projection::Orthographic ? 0 : 1;
    glRenderer_ = gl::currentRenderer();
    const bool cpu = options.backend == "cpu" || (options.backend != "gl" && softwareRasterizer(glRenderer_));
    asyncData_ = options.asyncView.value_or(!options.headless);
    view3d_ = std::make_unique<ViewRenderer>(cpu, asyncData_, scene_.prefs.resolution, scene_.prefs.templateLevels);
    pickResources_ = std::make_unique<GlyphResources>(scene_.prefs.resolution, scene_.prefs.templateLevels);
    previewResources_ = std::make_shared<GlyphResources>(scene_.prefs.resolution, scene_.prefs.templateLevels);
    edit_ = committed_ = appliedSettings();
    rebuildInstances();
    // Sound: the default output device; none headless (tests, CI), and none on a machine without audio:
    // then the viewer says so once and stays silent (tones are still chosen, and counted).
    if (options.headless) {
        audioStatus_ = "sound: headless, silent";
    } else {
        std::string why;
        audio_ = audio::AudioDevice::openDefault(&why);
        audioStatus_ = audio_ ? "sound: " + audio_->name() : "sound: no audio device (" + why + "); the viewer stays silent";
        if (!audio_) std::fprintf(stderr, "volumetrics view: %s\n", audioStatus_.c_str());
    }
}

App::~App() = default;

void App::loadTable() {
    SourceSpec spec = options_.source;
    const bool generated = spec.data.empty() || spec.data == "2sphere";
    if (generated) spec.records = std::max<std::size_t>(recordsPref_, 1);
    if (options_.table) {
        table_ = std::move(*options_.table);
        options_.table.reset();
    } else {
        table_ = openSource(spec);
    }
    normalized_ = std::make_unique<NormalizedTable>(table_);
    histograms_.assign(table_.columnCount(), {});
    for (std::size_t c = 0; c < table_.columnCount(); ++c) {
        auto& h = histograms_[c];
        for (float v : normalized_->column(c))
            if (v == v) h[std::min<std::size_t>(h.size() - 1, static_cast<std::size_t>(v * h.size()))] += 1.0f;
        const float peak = *std::max_element(h.begin(), h.end());
        if (peak > 0)
            for (float& x : h) x /= peak;
    }
    if (chosen_ >= table_.columnCount()) chosen_ = 0;
    selected_.reset();  // rows are new
    initBrushes();
}

void App::rebuildInstances() {
    const bool generated = options_.source.data.empty() || options_.source.data == "2sphere";
    const std::span<const ColumnScale> scales =
        options_.scales.size() == table_.columnCount() ? std::span<const ColumnScale>(options_.scales) : std::span<const ColumnScale>();
    // --where and --highlight hold per record of the table they were evaluated on; not for another table
    auto perRecord = [this](const std::vector<std::uint8_t>& v) {
        return v.size() == table_.rows() ? std::span<const std::uint8_t>(v) : std::span<const std::uint8_t>();
    };
    const std::span<const std::uint8_t> keep = perRecord(options_.keep), highlight = perRecord(options_.highlight);
    PlotOptions plot{.missing = options_.missing, .limit = generated ? 0 : recordsPref_, .scales = scales, .keep = keep,
                     .highlight = highlight, .highlightText = options_.highlightText, .filterText = options_.whereText,
                     .cluster = options_.cluster ? &*options_.cluster : nullptr};
    try {
        makePlotScene(scene_, mapping_, table_, plot);
    } catch (const InputError& e) {
        if (!plot.cluster) throw;
        // A grouping the new mapping or table cannot make (a nominal dimension on x, a column gone):
        // the records are drawn without it, and the panel says why.
        message_ = fmt::format("no cluster glyphs: {}", e.what());
        messageIsError_ = true;
        plot.cluster = nullptr;
        makePlotScene(scene_, mapping_, table_, plot);
    }
    if (selected_ && *selected_ >= scene_.glyphs.size()) selected_.reset();
    markSceneChanged();
    updateDetail();
}

void App::markSceneChanged() {
    // The HD slices stay valid: they are per (template, pose, view), and new templates are sliced as needed.
    sceneChanged_ = true;
    snapshotStale_ = true;
    viewDirty_ = true;
    if (shownMode_ == RenderMode::HighDetail) hdRequested_ = true;
}

void App::mapFeature(Feature f) {
    if (!edit_.mapping.type().accepts(f) || chosen_ >= table_.columnCount()) return;
    edit_.mapping.bind(f, {.kind = Binding::Kind::Dimension, .column = chosen_});
    editChanged();
}

void App::unmapFeature(Feature f) {
    if (!edit_.mapping.type().accepts(f)) return;
    edit_.mapping.unbind(f);
    editChanged();
}

void App::setGlyphType(const GlyphType& type) {
    const Mapping& current = edit_.mapping;
    if (&type == &current.type()) return;
    typeMappings_.insert_or_assign(&current.type(), current);
    const auto remembered = typeMappings_.find(&type);
    Mapping m = remembered != typeMappings_.end() ? remembered->second : defaultMapping(type, table_);
    for (const FeatureSpec& s : type.features()) {
        if (!current.type().accepts(s.feature)) continue;  // this type's own feature: as remembered
        const Binding& b = current.binding(s.feature);
        if (b.kind == Binding::Kind::Default) m.unbind(s.feature);
        else m.bind(s.feature, b);
    }
    setMapping(std::move(m));
}

void App::setMapping(Mapping m) {
    edit_.mapping = std::move(m);
    editChanged();
}

void App::setSettings(const Settings& s) {
    edit_ = s;
    editChanged();
}

void App::editChanged() {
    if (liveRemap_ && pending()) apply(edit_);
}

void App::commitHistory() {
    if (edit_ == committed_) return;
    undo_.push_back(committed_);
    if (undo_.size() > 200) undo_.erase(undo_.begin());
    redo_.clear();
    committed_ = edit_;
}

void App::undo() {
    commitHistory();  // an edit still in progress counts as done
    if (undo_.empty()) return;
    redo_.push_back(edit_);
    edit_ = committed_ = undo_.back();
    undo_.pop_back();
    editChanged();
}

void App::redo() {
    commitHistory();
    if (redo_.empty()) return;
    undo_.push_back(edit_);
    edit_ = committed_ = redo_.back();
    redo_.pop_back();
    editChanged();
}

void App::run() {
    commitHistory();
    apply(edit_);
}

void App::setLiveRemap(bool on) {
    liveRemap_ = on;
    editChanged();
}

Settings App::appliedSettings() const {
    return {.mapping = mapping_, .prefs = scene_.prefs, .records = recordsPref_, .gpuSlicing = gpuSlicing_,
            .navWhileMoving = navWhileMoving_, .hdWhenStopped = hdWhenStopped_, .halfNavigation = halfNavigation_,
            .stillSeconds = stillSeconds_,
            .sound = soundOn_, .sonar = sonarOn_, .tone = tone_, .stereo = stereo_};
}

void App::apply(const Settings& next) {
    const Settings before = appliedSettings();
    const ScenePreferences &p = next.prefs, &q = before.prefs;
    const bool newType = &next.mapping.type() != &before.mapping.type();
    mapping_ = next.mapping;
    scene_.prefs = next.prefs;
    gpuSlicing_ = next.gpuSlicing;
    navWhileMoving_ = next.navWhileMoving;
    hdWhenStopped_ = next.hdWhenStopped;
    if (next.halfNavigation != halfNavigation_) halfNavigation_ = next.halfNavigation, viewDirty_ = true;
    stillSeconds_ = next.stillSeconds;
    soundOn_ = next.sound;
    sonarOn_ = next.sonar;
    tone_ = next.tone;
    if (!(next.stereo == stereo_)) {
        const bool reframe = next.stereo.mode != stereo_.mode;
        stereo_ = next.stereo;
        if (reframe) {
            camera_ = homeCamera();  // a pair frames each eye's picture, in perspective
            projectionPref_ = camera_.projection == Projection::Orthographic ? 0 : 1;
        }
        viewDirty_ = true;
    }
    if (next.records != before.records) {
        recordsPref_ = next.records;
        if (options_.source.data.empty() || options_.source.data == "2sphere") loadTable();  // a new 2sphere table
    }
    const bool newTemplates = p.resolution != q.resolution || p.templateLevels != q.templateLevels;
    const bool newSlices = !(p.slicing == q.slicing) || !(p.navigation == q.navigation);
    // Nothing here waits on a build: the view's worker makes its change before its next build, and the
    // turned preview's job (drawing from previewResources_) keeps the old resources while a fresh set
    // takes their place.
    const bool previewDrawing = previewJob_.valid();
    if (newTemplates || newType || newSlices) retirePreview();
    if (newTemplates) {
        view3d_->resetResources(p.resolution, p.templateLevels);
        pickResources_ = std::make_unique<GlyphResources>(p.resolution, p.templateLevels);
        previewResources_ = std::make_shared<GlyphResources>(p.resolution, p.templateLevels);
    } else if (newType) {  // other shapes: drop the templates and slices of the old type
        view3d_->clearResources(false);
        pickResources_->clear();
        if (previewDrawing) previewResources_ = std::make_shared<GlyphResources>(p.resolution, p.templateLevels);
        else previewResources_->clear();
    } else if (newSlices) {
        view3d_->clearResources(true);
        if (previewDrawing) previewResources_ = std::make_shared<GlyphResources>(p.resolution, p.templateLevels);
        else previewResources_->clearSlices();
    }
    rebuildInstances();
}

void App::loadMapping(const std::string& path) { setMapping(readMappingFile(path, table_)); }

void App::saveMapping(const std::string& path) const {
    const std::string json = mappingToJson(edit_.mapping, table_) + "\n";
    writeBytesAtomically(path, json);  // the output policy: never over an input, a device or a FIFO
}

// What a point of the view shows: the whole view's camera, or in a stereo pair the camera of the eye
// whose picture holds the point (side by side, top and bottom: at that picture's size; anaglyph: the
// middle eye, in perspective), with the point in that picture.
App::ViewPoint App::viewPoint(float x, float y) const {
    ViewPoint v{camera_, x, y, view_ ? view_->width() : 1, view_ ? view_->height() : 1};
    if (stereo_.mode == StereoMode::Off) return v;
    Camera centre = camera_;
    centre.projection = Projection::Perspective;
    int w = 0, h = 0;
    stereoEyeSize(stereo_.mode, v.width, v.height, w, h);
    int eye = 0;
    if (stereo_.mode == StereoMode::SideBySide && x >= static_cast<float>(w)) eye = 1, v.x -= static_cast<float>(w);
    else if (stereo_.mode == StereoMode::SideBySide) eye = -1;
    if (stereo_.mode == StereoMode::TopBottom && y >= static_cast<float>(h)) eye = 1, v.y -= static_cast<float>(h);
    else if (stereo_.mode == StereoMode::TopBottom) eye = -1;
    v.camera = eye == 0 ? centre : stereoEye(centre, eye, stereo_);
    v.width = w, v.height = h;
    return v;
}

void App::selectAt(float x, float y) {
    const ViewPoint v = viewPoint(x, y);
    const int w = v.width, h = v.height;
    const auto hit = pick(scene_, v.camera, *pickResources_, v.x, v.y, w, h);
    if (hit) selected_ = hit->glyph;
    else selected_.reset();
    updateDetail();
    viewDirty_ = true;
    if (selected_ && soundMapped()) playVoices({audio::glyphVoice(scene_, *selected_, v.camera, w, h, tone_)});
}

void App::hoverAt(float x, float y) {
    const ViewPoint v = viewPoint(x, y);
    const int w = v.width, h = v.height;
    const auto hit = pick(scene_, v.camera, *pickResources_, v.x, v.y, w, h);
    const std::optional<std::size_t> glyph = hit ? std::optional(hit->glyph) : std::nullopt;
    if (glyph == hovered_) return;
    hovered_ = glyph;
    if (hovered_ && soundMapped()) playVoices({audio::glyphVoice(scene_, *hovered_, v.camera, w, h, tone_)});
}

bool App::soundMapped() const { return soundOn_ && mapping_.binding(Feature::Sound).kind != Binding::Kind::Default; }

void App::playVoices(std::vector<audio::Voice> voices) {
    if (voices.empty()) return;
    voicesPlayed_ += voices.size();
    float end = 0;
    for (const audio::Voice& v : voices) end = std::max(end, v.delaySeconds + tone_.seconds);
    voicesUntil_ = std::max(voicesUntil_, time_ + end);
    if (audio_) audio_->play(voices, tone_);
    lastVoices_ = std::move(voices);
}

void App::sonar(const Camera& before) {
    // Flying (the eye moved, not just turned): every 0.6 s the three glyphs nearest the listening point,
    // one after another, each heard from where it is and quieter the farther it is.
    if (!sonarOn_ || !soundMapped() || !view_ || camera_.target == before.target) return;
    if (time_ - lastSonar_ < 0.6) return;
    lastSonar_ = time_;
    playVoices(audio::sonarVoices(scene_, camera_, view_->width(), view_->height(), tone_, 3, 0.3f, 0.15f));
}

void App::updateDetail() {
    detail_.clear();
    if (!selected_) return;
    const GlyphInstance& g = scene_.glyphs[*selected_];
    if (const ClusterGroup* group = scene_.clusters ? scene_.clusters->groupOfShell(*selected_) : nullptr) {
        detail_ = fmt::format("cluster glyph ({}; {})\n", scene_.type->name(), scene_.clusters->method);
        for (const std::string& line : describeGroup(summarizeGroup(*group, scene_, table_))) detail_ += line + "\n";
        return;
    }
    detail_ = fmt::format("record {} ({} glyph)\n", g.record, scene_.type->name());
    for (const Column& c : table_.columns())
        detail_ += fmt::format("  {} = {}\n", c.name, c.isMissing(g.record) ? std::string("(missing)") : c.rawText(g.record));
    detail_ += "mapping:\n";
    for (const std::string& line : describeMapping(mapping_, table_)) detail_ += "  " + line + "\n";
}

std::optional<Rect> App::widget(const std::string& id) const {
    const auto it = widgets_.find(id);
    if (it == widgets_.end()) return std::nullopt;
    return it->second;
}

void App::remember(const std::string& id) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    nextWidgets_[id] = {a.x, a.y, b.x, b.y};
}

bool App::busy() const {
    return orbiting_ || hdRequested_ || viewDirty_ || view3d_->busy() || readingData() || previewBusy() || screenshotRequest_ ||
           time_ - lastMotion_ < stillSeconds_ + 0.2 || time_ < voicesUntil_ ||  // delayed sonar tones start from frame()
           ImGui::IsAnyMouseDown() || (shownMode_ == RenderMode::Navigation && hdWhenStopped_ && !holdNavigation_);
}

std::optional<std::filesystem::path> App::takeScreenshotRequest() {
    auto r = screenshotRequest_;
    screenshotRequest_.reset();
    return r;
}

void App::nextScreenshot() {
    screenshotRequest_ = std::filesystem::path(options_.screenshotDir) / fmt::format("volumetrics-{:03d}.png", screenshotCount_++);
}

std::string App::saveScreenshot(const std::filesystem::path& path, const RgbaImage& image) {
    try {
        writePng(path, image);
        message_ = "wrote " + shownText(path.string(), 200);
        messageIsError_ = false;
        return {};
    } catch (const std::exception& e) {
        message_ = "screenshot not written: " + shownText(e.what(), 400);
        messageIsError_ = true;
        return message_;
    }
}

void App::drawViewBeneath(int framebufferWidth, int framebufferHeight) const {
    if (!view_ || !viewRect_) return;
    const ImGuiIO& io = ImGui::GetIO();
    const float sx = io.DisplaySize.x > 0 ? static_cast<float>(framebufferWidth) / io.DisplaySize.x : 1.0f;
    const float sy = io.DisplaySize.y > 0 ? static_cast<float>(framebufferHeight) / io.DisplaySize.y : 1.0f;
    const Rect& r = *viewRect_;
    GLint drawn = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawn);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, view_->viewport().framebuffer);
    // Window coordinates: row 0 at the bottom, as the view's framebuffer holds its picture.
    glBlitFramebuffer(0, 0, view_->width(), view_->height(), static_cast<GLint>(std::lround(r.x0 * sx)),
                      framebufferHeight - static_cast<GLint>(std::lround(r.y1 * sy)), static_cast<GLint>(std::lround(r.x1 * sx)),
                      framebufferHeight - static_cast<GLint>(std::lround(r.y0 * sy)), GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(drawn));
}

RgbaImage App::viewImage() const { return view_ ? view_->read(true) : RgbaImage{}; }
RgbaImage App::previewImage() const { return preview_ ? preview_->read(true) : RgbaImage{}; }

// ---- the frame ----

void App::frame() {
    ImGuiIO& io = ImGui::GetIO();
    const auto now = std::chrono::steady_clock::now();
    frameMs_ = 0.9 * frameMs_ + 0.1 * std::chrono::duration<double, std::milli>(now - lastFrame_).count();
    lastFrame_ = now;
    viewRect_.reset();
    const float dt = std::clamp(io.DeltaTime, 0.0f, 0.25f);
    time_ += dt;
    nextWidgets_.clear();
    finishOpen();  // a source read since the last frame

    const Rect view{kSidebarWidth, 0, std::max(kSidebarWidth + 16, io.DisplaySize.x), std::max(16.0f, io.DisplaySize.y - kStatusHeight)};
    const Camera before = camera_;
    if (!io.WantCaptureKeyboard) handleKeys(dt);
    if (orbiting_) camera_.azimuth += 30.0f * dt;

    drawSidebar();
    // Edits in the panels apply at once while live remap is on; a finished one (no slider held) goes
    // into the undo history.
    editChanged();
    if (!ImGui::IsAnyItemActive()) commitHistory();

    // The 3D view: an image of the view framebuffer, with an invisible button taking the mouse.
    ImGui::SetNextWindowPos(ImVec2(view.x0, view.y0));
    ImGui::SetNextWindowSize(ImVec2(view.x1 - view.x0, view.y1 - view.y0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    // No background: the view's picture covers the window (a software rasterizer would blend both).
    ImGui::Begin("3D view", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoBringToFrontOnFocus |
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoBackground);
    handleViewMouse(view);
    const bool moved = camera_.azimuth != before.azimuth || camera_.elevation != before.elevation || camera_.zoom != before.zoom ||
                       camera_.distance != before.distance || camera_.target != before.target ||
                       camera_.projection != before.projection || camera_.fovY != before.fovY;
    if (moved) {
        lastMotion_ = time_;
        viewDirty_ = true;
    }
    updateView(view);
    takePreview();
    if (previewDirty_) drawPreview();  // turned by the mouse
    if (view_) {
        // The picture itself is copied into the window's framebuffer under the GUI (drawViewBeneath):
        // drawn as an ImGui image it would be a blended, textured quad, dear on a software rasterizer.
        viewRect_ = {view.x0, view.y0, view.x0 + static_cast<float>(view_->width()), view.y0 + static_cast<float>(view_->height())};
        // Legend of the mode, top right of the view.
        const std::string tag = shownMode_ == RenderMode::HighDetail ? "HD" : "NAVIGATION";
        ImGui::GetWindowDrawList()->AddText(ImVec2(view.x1 - 12 - ImGui::CalcTextSize(tag.c_str()).x, view.y0 + 8),
                                            shownMode_ == RenderMode::HighDetail ? IM_COL32(120, 255, 120, 255)
                                                                                  : IM_COL32(255, 200, 80, 255),
                                            tag.c_str());
        // A view that could not be made (the memory budget): why, over the last picture.
        if (const std::string& error = view3d_->error(); !error.empty()) {
            const std::string text = "The 3D view could not be drawn: " + error;
            ImGui::GetWindowDrawList()->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(view.x0 + 12, view.y0 + 30),
                                                IM_COL32(255, 110, 90, 255), text.c_str(), nullptr, view.x1 - view.x0 - 24);
        }
    }
    ImGui::End();
    ImGui::PopStyleVar(2);

    sonar(before);
    if (audio_) audio_->update();
    drawStatusBar();
    if (help_) drawHelp();
    widgets_ = nextWidgets_;
}

void App::handleKeys(float dt) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.KeyCtrl) {  // shortcuts: Ctrl+Z undo, Ctrl+Y (or Ctrl+Shift+Z) redo
        if (ImGui::IsKeyPressed(key::Z, false)) io.KeyShift ? redo() : undo();
        if (ImGui::IsKeyPressed(key::Y, false)) redo();
        return;
    }
    const float speed = 0.6f * dt / camera_.zoom;
    auto down = [&](int k) { return ImGui::IsKeyDown(k); };
    if (down(key::W)) camera_.target += camera_.forward() * speed;
    if (down(key::S)) camera_.target -= camera_.forward() * speed;
    if (down(key::D)) camera_.target += camera_.right() * speed;
    if (down(key::A)) camera_.target -= camera_.right() * speed;
    if (down(key::E)) camera_.target += camera_.up() * speed;
    if (down(key::Q)) camera_.target -= camera_.up() * speed;
    if (down(key::Left)) camera_.azimuth -= 60.0f * dt;
    if (down(key::Right)) camera_.azimuth += 60.0f * dt;
    if (down(key::Up)) camera_.elevation = std::min(89.0f, camera_.elevation + 60.0f * dt);
    if (down(key::Down)) camera_.elevation = std::max(-89.0f, camera_.elevation - 60.0f * dt);
    if (ImGui::IsKeyPressed(key::R, false)) hdRequested_ = true, hdCameraValid_ = false, holdNavigation_ = false;
    if (ImGui::IsKeyPressed(key::N, false)) holdNavigation_ = !holdNavigation_, viewDirty_ = true;
    if (ImGui::IsKeyPressed(key::V, false)) {
        camera_.projection = camera_.projection == Projection::Orthographic ? Projection::Perspective : Projection::Orthographic;
        projectionPref_ = camera_.projection == Projection::Orthographic ? 0 : 1;
    }
    if (ImGui::IsKeyPressed(key::Home, false) || ImGui::IsKeyPressed(key::H, false)) camera_ = homeCamera();
    if (ImGui::IsKeyPressed(key::P, false) || ImGui::IsKeyPressed(key::F12, false)) nextScreenshot();
    if (ImGui::IsKeyPressed(key::F1, false)) help_ = !help_;
    if (ImGui::IsKeyPressed(key::Escape, false)) quit_ = true;
}

void App::handleViewMouse(const Rect& view) {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetCursorScreenPos(ImVec2(view.x0, view.y0));
    ImGui::InvisibleButton("view", ImVec2(view.x1 - view.x0, view.y1 - view.y0),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
    remember("view");
    const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
    viewHeld_ = active;
    if (active && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {  // orbit
        camera_.azimuth -= 0.4f * io.MouseDelta.x;
        camera_.elevation = std::clamp(camera_.elevation + 0.4f * io.MouseDelta.y, -89.0f, 89.0f);
    }
    if (active && (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle))) {  // pan
        const float worldPerPixel = 2.0f * camera_.halfHeight() / std::max(1.0f, view.y1 - view.y0);
        camera_.target -= camera_.right() * (io.MouseDelta.x * worldPerPixel);
        camera_.target += camera_.up() * (io.MouseDelta.y * worldPerPixel);
    }
    if (hovered && io.MouseWheel != 0.0f) {  // dolly
        camera_.zoom = std::clamp(camera_.zoom * std::pow(1.15f, io.MouseWheel), 0.05f, 200.0f);
    }
    // A click without a drag picks the glyph under the mouse (seed 13.3.1).
    if (hovered && ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 16.0f)
        selectAt(io.MousePos.x - view.x0 + 0.5f, io.MousePos.y - view.y0 + 0.5f);
    // The pointer resting on a glyph (not dragging): its tone, once per glyph entered (no picking while
    // there is no tone to play).
    if (hovered && !active && soundMapped() && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f))
        hoverAt(io.MousePos.x - view.x0 + 0.5f, io.MousePos.y - view.y0 + 0.5f);
    else if (!hovered)
        hovered_.reset();
}

Camera App::homeCamera() const {
    Camera c = options_.camera;
    if (stereo_.mode != StereoMode::Off) c.projection = Projection::Perspective;  // a pair is seen in perspective
    if (!options_.frameCamera || !view_) return c;
    int w = 0, h = 0;  // framed for one eye's picture
    stereoEyeSize(stereo_.mode, view_->width(), view_->height(), w, h);
    return frameCamera(c, scene_, w, h);
}

void App::updateView(const Rect& view) {
    const int w = std::max(16, static_cast<int>(view.x1 - view.x0)), h = std::max(16, static_cast<int>(view.y1 - view.y0));
    if (!view_ || view_->width() != w || view_->height() != h) {
        const bool first = !view_;
        view_ = std::make_unique<gl::RenderTarget>(w, h, gl::TargetFormat::Unorm8);  // what a window holds; faster to blend on llvmpipe
        viewDirty_ = true;
        if (first) camera_ = homeCamera();
    }
    const bool moving = time_ - lastMotion_ < (viewHeld_ ? stillSeconds_ : std::min(stillSeconds_, kRestAfterRelease));
    RenderMode want = shownMode_;
    if (holdNavigation_) want = RenderMode::Navigation;
    else if (moving && navWhileMoving_) want = RenderMode::Navigation;
    else if (hdRequested_) want = RenderMode::HighDetail;
    else if (shownMode_ == RenderMode::Navigation && hdWhenStopped_) want = RenderMode::HighDetail;  // motion stopped
    if (viewDirty_ || want != requestedMode_ || (want == RenderMode::HighDetail && hdRequested_)) renderView(want);
    else presentView();  // a frame the worker finished since
}

void App::renderView(RenderMode mode) {
    ViewRequest r;
    if (mode == RenderMode::HighDetail) {
        // A new view direction: drop the old HD slices so that memory stays bounded.
        const bool sameView = hdCameraValid_ && hdCamera_.azimuth == camera_.azimuth && hdCamera_.elevation == camera_.elevation &&
                              hdCamera_.projection == camera_.projection && hdCamera_.target == camera_.target;
        r.newView = !sameView;
        hdCamera_ = camera_;
        hdCameraValid_ = true;
        hdRequested_ = false;
    }
    // Cluster glyphs open as the camera nears them (their members show, their shells fade).
    if (openClusters(scene_, camera_, view_->width(), view_->height())) snapshotStale_ = true;
    if (snapshotStale_ || !snapshot_) {
        // Copied into the last snapshot where the worker has let go of it (it does once a frame is built):
        // its memory reused (a fresh copy of 10^6 glyphs went mostly to page faults, 0.7 s here).
        // (The acquire fence orders the worker's reads of it, before it let go, before these writes; a far
        // smaller scene gets a snapshot of its own size.)
        const bool alone = snapshot_ && snapshot_.use_count() == 1 && snapshot_->glyphs.capacity() <= 2 * scene_.glyphs.size() + 4096;
        if (alone) {
            std::atomic_thread_fence(std::memory_order_acquire);
            *snapshot_ = scene_;
        } else {
            snapshot_ = std::make_shared<Scene>(scene_);
        }
        snapshotStale_ = false;
    }
    r.scene = snapshot_;
    r.camera = camera_;
    r.width = view_->width(), r.height = view_->height();
    r.options = {.mode = mode, .volumeSlicing = gpuSlicing_, .grid = true};
    r.navigationScale = halfNavigation_ ? 2 : 1;
    r.stereo = stereo_;
    if (selected_) r.overlay = boxLines(placeGlyph(scene_.glyphs[*selected_], scene_.prefs), glm::vec4(1.0f, 1.0f, 0.2f, 1.0f));
    if (view3d_->cpu() && !scene_.glyphs.empty()) {
        auto one = std::make_shared<Scene>();
        previewScene(*one, r.previewCamera);
        r.previewScene = std::move(one);
        r.previewSize = kPreviewSize;
        r.previewStamp = previewStamp_;
        r.previewIssue = ++previewIssued_;
    }
    view3d_->submit(std::move(r));
    viewDirty_ = false;
    sceneChanged_ = false;
    requestedMode_ = mode;
    presentView();
}

void App::presentView() {
    if (!view3d_->present(*renderer_, *view_)) return;
    const ViewResult& shown = view3d_->shown();
    viewMs_ = shown.buildMs + shown.drawMs;
    sliceMs_ = shown.sliceMs;
    renderedCamera_ = shown.camera;
    shownMode_ = shown.mode;
    ++viewDraws_;
    // The preview, navigating while the view is, in detail when it is: drawn with the view by the CPU
    // renderer's worker, here by OpenGL.
    if (!view3d_->cpu()) drawPreview(shownMode_);
    else if (!shown.preview.pixels.empty() && shown.previewStamp == previewStamp_ &&  // not from before a turn
             shown.previewIssue > previewShownIssue_) {                              // nor older than the one shown
        uploadImage(shown.preview, preview_->texture(), previewUpload_);
        previewShownIssue_ = shown.previewIssue;
    }
}

void App::previewScene(Scene& one, Camera& cam) const {
    // One glyph with the current mapping, filling the preview, seen like the main view.
    one.type = scene_.type;
    one.prefs = scene_.prefs;
    GlyphInstance g = scene_.glyphs[selected_.value_or(0)];
    g.values[index(Feature::X)] = g.values[index(Feature::Y)] = g.values[index(Feature::Z)] = 0.5f;
    one.prefs.glyphSize = 0.42f / (0.5f + g[Feature::Size]);
    one.glyphs.push_back(g);
    cam = camera_;
    cam.target = glm::vec3(0.5f);
    cam.zoom = 1.35f;
    cam.projection = Projection::Orthographic;
    cam.azimuth += previewAzimuth_;  // turned by dragging the preview
    cam.elevation = std::clamp(cam.elevation + previewElevation_, -89.0f, 89.0f);
}

void App::drawPreview(RenderMode mode) {
    if (view3d_->cpu() && previewJob_.valid()) return;  // one at a time: the newest turn once it is drawn (previewDirty_ stays)
    previewDirty_ = false;
    if (scene_.glyphs.empty()) return;
    auto one = std::make_shared<Scene>();
    Camera cam;
    previewScene(*one, cam);
    if (view3d_->cpu()) {
        // Turned by the mouse: drawn by the renderer the 3D view uses (the faster here; on llvmpipe the GL
        // renderer's HD preview cost more than the GUI's whole frame), in a window off the GUI thread (the
        // first turn makes the glyph's templates, a second at resolution 256).
        const CpuRenderOptions options{.frame = {.mode = mode, .grid = false}};
        std::shared_ptr<GlyphResources> resources = previewResources_;
        auto draw = [one, cam, options, resources] { return renderCpu(*one, cam, *resources, kPreviewSize, kPreviewSize, options); };
        previewJobIssue_ = ++previewIssued_;
        if (asyncData_) {
            previewJob_ = std::async(std::launch::async, draw);
            return;
        }
        uploadImage(draw(), preview_->texture(), previewUpload_);
        previewShownIssue_ = previewJobIssue_;
        return;
    }
    // The last frame's GUI sampled this texture; on Mesa llvmpipe, drawing into it again before that work
    // has finished can leave the previous picture in place (seen while the preview turns), so finish first.
    glFinish();
    renderer_->draw(*one, cam, *previewResources_, *preview_, {.frame = {.mode = mode, .volumeSlicing = gpuSlicing_, .grid = false}, .opaque = true});
}

void App::turnPreview(float azimuth, float elevation) {
    previewAzimuth_ = std::fmod(previewAzimuth_ + azimuth, 360.0f);
    previewElevation_ = std::clamp(previewElevation_ + elevation, -89.0f - camera_.elevation, 89.0f - camera_.elevation);
    previewDirty_ = true;
    ++previewStamp_;
}

void App::takePreview() {
    if (!previewJob_.valid() || previewJob_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    RgbaImage image;
    try {
        image = previewJob_.get();
    } catch (const std::exception&) {  // (the memory budget) the preview stays as it was
        return;
    }
    if (previewJobIssue_ < previewShownIssue_) return;   // the view's worker brought a later picture meanwhile
    if (previewJobIssue_ <= previewStaleIssue_) return;  // drawn from what has changed since (previewDirty_ is set)
    uploadImage(image, preview_->texture(), previewUpload_);
    previewShownIssue_ = previewJobIssue_;
}

void App::retirePreview() {
    if (previewJob_.valid()) previewStaleIssue_ = previewJobIssue_;  // not shown when it is done
    previewDirty_ = true;                                           // drawn again with the new
}

// ---- panels ----

void App::drawSidebar() {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(kSidebarWidth, io.DisplaySize.y - kStatusHeight));
    ImGui::Begin("Volumetrics", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                             ImGuiWindowFlags_NoSavedSettings);
    auto header = [&](const char* name, const char* id, bool open) {
        const bool shown = ImGui::CollapsingHeader(name, open ? ImGuiTreeNodeFlags_DefaultOpen : 0);
        remember(std::string("header:") + id);
        return shown;
    };
    // The run bar (seed 12.6.1: the Run button, strong and larger than the others), always in sight.
    const bool pendingNow = pending();
    ImGui::PushStyleColor(ImGuiCol_Button, pendingNow ? ImVec4(0.85f, 0.25f, 0.10f, 1.0f) : ImVec4(0.55f, 0.20f, 0.10f, 1.0f));
    ImGui::PushStyleColor(ImGuiCol_ButtonHovered, ImVec4(0.95f, 0.35f, 0.15f, 1.0f));
    if (ImGui::Button("Run", ImVec2(90, 2 * ImGui::GetFrameHeight()))) run();
    ImGui::PopStyleColor(2);
    remember("button:run");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("map the features and preferences set in the panels onto the glyphs");
    ImGui::SameLine();
    ImGui::BeginGroup();
    bool live = liveRemap_;
    if (ImGui::Checkbox("live remap", &live)) setLiveRemap(live);
    remember("button:live-remap");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("on: every change shows at once; off: changes wait for Run (slow machines, large data)");
    ImGui::SameLine();
    ImGui::BeginDisabled(undo_.empty() && edit_ == committed_);
    if (ImGui::Button("Undo")) undo();
    ImGui::EndDisabled();
    remember("button:undo");
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Ctrl+Z: undo the last mapping or preference change");
    ImGui::SameLine();
    ImGui::BeginDisabled(redo_.empty());
    if (ImGui::Button("Redo")) redo();
    ImGui::EndDisabled();
    remember("button:redo");
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Ctrl+Y: redo");
    ImGui::SameLine();
    if (ImGui::Button("Help (F1)")) help_ = !help_;
    remember("button:help");
    if (pendingNow) ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.3f, 1.0f), "changes wait for Run");
    else ImGui::TextDisabled(liveRemap_ ? "changes show at once" : "nothing to run");
    ImGui::EndGroup();
    if (header("Data source", "source", false)) drawDataPanel();
    if (header("Data and features", "data", true)) drawMappingPanel();
    if (header("Glyph types", "glyphs", true)) drawGlyphPanel();
    if (header("Selection and preview", "selection", true)) drawSelectionPanel();
    if (header("Find and filter", "find", false)) drawFindPanel();
    if (header("Legend", "legend", false)) drawLegendPanel();
    if (header("Preferences", "preferences", false)) drawPreferencesPanel();
    if (header("Run", "run", true)) drawRunPanel();
    ImGui::End();
}

void App::drawMappingPanel() {
    ImGui::TextDisabled("click a dimension, then a feature; right-click a feature unmaps it");
    const GlyphType& type = edit_.mapping.type();
    const auto features = type.features();
    const std::size_t rows = std::max(table_.columnCount(), features.size());
    std::map<std::size_t, Rect> dimRects;
    std::map<Feature, Rect> featureRects;
    // Feature buttons wide enough for the longest name ("texture_orientation").
    float featureWidth = 115.0f;
    for (const FeatureSpec& s : features)
        featureWidth = std::max(featureWidth, ImGui::CalcTextSize(std::string(featureName(s.feature)).c_str()).x + 2.0f * ImGui::GetStyle().FramePadding.x);
    ImGui::PushStyleVar(ImGuiStyleVar_CellPadding, ImVec2(4, 1));  // tight rows: the preview stays in sight at 800 px high
    if (ImGui::BeginTable("mapping", 3, ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableSetupColumn("dimensions", ImGuiTableColumnFlags_WidthFixed, 262.0f);
        ImGui::TableSetupColumn("gap", ImGuiTableColumnFlags_WidthFixed, 30.0f);
        ImGui::TableSetupColumn("features", ImGuiTableColumnFlags_WidthFixed, featureWidth + 5.0f);
        for (std::size_t r = 0; r < rows; ++r) {
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            if (r < table_.columnCount()) {
                const Column& col = table_.column(r);
                ImGui::PushID(static_cast<int>(r));
                const bool chosen = r == chosen_;
                if (chosen) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.85f, 0.55f, 0.10f, 1.0f));
                if (ImGui::Button(col.name.c_str(), ImVec2(64, 0))) chosen_ = r;
                if (chosen) ImGui::PopStyleColor();
                remember("dim:" + col.name);
                const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
                const auto range = col.range();
                const std::string lo = range ? formatValue(range->first) : "-", hi = range ? formatValue(range->second) : "-";
                if (ImGui::IsItemHovered())
                    ImGui::SetTooltip("%s: %s, %zu missing, range %s .. %s\nclick, then click a feature to map it", col.name.c_str(),
                                      std::string(kindName(col.kind)).c_str(), col.missingCount(), lo.c_str(), hi.c_str());
                ImGui::SameLine();
                ImGui::PlotHistogram("##h", histograms_[r].data(), static_cast<int>(histograms_[r].size()), 0, nullptr, 0.0f, 1.0f,
                                     ImVec2(72, ImGui::GetFrameHeight()));
                ImGui::SameLine();
                ImGui::TextDisabled("%c %s..%s", std::string(kindName(col.kind))[0], lo.c_str(), hi.c_str());
                dimRects[r] = {a.x, a.y, b.x, b.y};
                ImGui::PopID();
            }
            ImGui::TableSetColumnIndex(2);
            if (r < features.size()) {
                const Feature f = features[r].feature;
                const Binding& bnd = edit_.mapping.binding(f);
                const std::string name(featureName(f));
                ImGui::PushID(static_cast<int>(100 + r));
                const bool mapped = bnd.kind == Binding::Kind::Dimension;
                if (mapped) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.20f, 0.45f, 0.30f, 1.0f));
                if (ImGui::Button(name.c_str(), ImVec2(featureWidth, 0))) mapFeature(f);
                if (mapped) ImGui::PopStyleColor();
                if (ImGui::IsItemClicked(ImGuiMouseButton_Right)) unmapFeature(f);
                remember("feature:" + name);
                if (ImGui::IsItemHovered())
                    ImGui::SetTooltip("%s: %s", name.c_str(),
                                      bnd.kind == Binding::Kind::Dimension ? table_.column(bnd.column).name.c_str()
                                      : bnd.kind == Binding::Kind::Constant ? fmt::format("constant {}", bnd.constant).c_str()
                                                                            : fmt::format("default {}", features[r].defaultValue).c_str());
                const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
                featureRects[f] = {a.x, a.y, b.x, b.y};
                ImGui::PopID();
            }
        }
        ImGui::EndTable();
    }
    ImGui::PopStyleVar();
    // A line from each dimension to the features it drives (DESIGN 7).
    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (const auto& [f, fr] : featureRects) {
        const Binding& b = edit_.mapping.binding(f);
        if (b.kind != Binding::Kind::Dimension || !dimRects.count(b.column)) continue;
        const Rect& dr = dimRects[b.column];
        const ImVec2 p0(dr.x0 + 262, dr.cy()), p1(fr.x0, fr.cy());
        dl->AddBezierCubic(p0, ImVec2(p0.x + 25, p0.y), ImVec2(p1.x - 25, p1.y), p1, dimensionColour(b.column), 1.5f);
    }
}

void App::drawGlyphPanel() {
    for (const GlyphType* t : glyphTypes()) {
        const std::string name(t->name());
        if (ImGui::RadioButton(name.c_str(), &edit_.mapping.type() == t)) setGlyphType(*t);
        remember("glyph:" + name);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(t->description()).c_str());
        ImGui::SameLine();
    }
    ImGui::NewLine();
    if (ImGui::Button("Default mapping")) setMapping(defaultMapping(edit_.mapping.type(), table_));
    remember("button:default-mapping");
}

void App::drawSelectionPanel() {
    ImGui::Image(textureId(preview_->texture()), ImVec2(kPreviewSize, kPreviewSize), ImVec2(0, 1), ImVec2(1, 0));
    remember("preview");
    // Dragging on the preview turns its glyph (seed 12.6: the chosen glyph can be rotated); a right-click
    // faces it like the main view again.
    const ImVec2 pmin = ImGui::GetItemRectMin(), pmax = ImGui::GetItemRectMax();
    ImGui::SetCursorScreenPos(pmin);
    ImGui::InvisibleButton("preview-drag", ImVec2(pmax.x - pmin.x, pmax.y - pmin.y),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("drag: turn the glyph; right-click: face the main view");
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left) && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0))
        turnPreview(-0.6f * io.MouseDelta.x, 0.6f * io.MouseDelta.y);
    if (ImGui::IsItemClicked(ImGuiMouseButton_Right)) turnPreview(-previewAzimuth_, -previewElevation_);
    ImGui::SameLine();
    ImGui::BeginGroup();
    if (detail_.empty()) ImGui::TextWrapped("Click a glyph in the 3D view to see its record. The preview shows %s.",
                                            selected_ ? "it" : "the first record");
    else ImGui::TextUnformatted(detail_.c_str());
    ImGui::EndGroup();
}

void App::drawLegendPanel() {
    const GlyphType& type = mapping_.type();
    for (const FeatureSpec& s : type.features()) {
        const Binding& b = mapping_.binding(s.feature);
        if (b.kind == Binding::Kind::Default) continue;
        if (isColourFeature(s.feature)) {
            const Rgb hue = scene_.prefs.colours.mode == ColourMode::Viridis ? viridis(1.0f) : scene_.prefs.colours.hues[index(s.feature)];
            ImDrawList* dl = ImGui::GetWindowDrawList();
            const ImVec2 p = ImGui::GetCursorScreenPos();
            const float h = ImGui::GetTextLineHeight();
            dl->AddRectFilledMultiColor(p, ImVec2(p.x + 60, p.y + h), colourOf({kBaseGrey, kBaseGrey, kBaseGrey}), colourOf(hue),
                                        colourOf(hue), colourOf({kBaseGrey, kBaseGrey, kBaseGrey}));
            ImGui::Dummy(ImVec2(60, h));
            ImGui::SameLine();
        }
        if (b.kind == Binding::Kind::Dimension) {
            const Column& c = table_.column(b.column);
            const auto r = c.range();
            ImGui::Text("%s <- %s  [%s .. %s]", std::string(featureName(s.feature)).c_str(), c.name.c_str(),
                        r ? formatValue(r->first).c_str() : "-", r ? formatValue(r->second).c_str() : "-");
        } else {
            ImGui::Text("%s = %.3g", std::string(featureName(s.feature)).c_str(), b.constant);
        }
    }
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("transparency: opacity 1 - 0.85 v; size 0.5x..1.5x; pose (tilt) 0..90 deg, heading 0..360 deg, "
                       "spin 0..90 deg; sound: pitch %.0f..%.0f Hz", tone_.lowHz, audio::toneFrequency(1.0f, tone_));
    ImGui::PopStyleColor();
}

void App::drawPreferencesPanel() {
    // Every control edits edit_ (the panels' settings); they reach the 3D view at once while live remap
    // is on, else on Run (apply() decides what has to be rebuilt).
    ScenePreferences& p = edit_.prefs;
    const bool generated = options_.source.data.empty() || options_.source.data == "2sphere";
    int records = static_cast<int>(edit_.records);
    // Applied on Enter or the +/- buttons, not on every keystroke (a 2sphere table is generated anew).
    if (ImGui::InputInt(generated ? "records (2sphere)" : "records (first N, 0 = all)", &records, 50, 1000,
                        ImGuiInputTextFlags_EnterReturnsTrue))
        edit_.records = static_cast<std::size_t>(std::clamp(records, generated ? 1 : 0, 1'000'000));
    remember("pref:records");
    ImGui::SliderFloat("glyph size", &p.glyphSize, 0.005f, 0.2f, "%.3f");
    ImGui::SliderInt("volume resolution", &p.resolution, 16, 128);
    ImGui::SliderInt("HD planes", &p.slicing.planes, 4, 128);
    ImGui::SliderInt("HD texture", &p.slicing.textureSize, 16, 256);
    ImGui::SliderInt("slab samples", &p.slicing.slabSamples, 1, 8);
    ImGui::SliderInt("nav planes", &p.navigation.planes, 4, 64);
    ImGui::SliderInt("nav texture", &p.navigation.textureSize, 16, 128);
    ImGui::SliderInt("template levels", &p.templateLevels, 2, 128);
    ImGui::SliderInt("pose levels", &p.poseLevels, 2, 64);
    remember("pref:pose-levels");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("steps of each pose angle (tilt, heading, spin): glyphs on one step share slices");
    int shading = p.slicing.shading == Shading::Lambert ? 0 : p.slicing.shading == Shading::DepthGrading ? 1 : 2;
    if (ImGui::Combo("shading", &shading, "Lambert\0depth grading\0none\0"))
        p.slicing.shading = shading == 0 ? Shading::Lambert : shading == 1 ? Shading::DepthGrading : Shading::None;
    int pattern = static_cast<int>(p.texturePattern);
    if (ImGui::Combo("texture pattern", &pattern, "noise\0stripes\0dots\0")) p.texturePattern = static_cast<TexturePattern>(pattern);
    remember("pref:texture-pattern");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("what the texture feature draws: its value sets the pattern's granularity, texture_orientation its turn");
    int stereo = static_cast<int>(edit_.stereo.mode);
    if (ImGui::Combo("stereo", &stereo, "off\0anaglyph (red-cyan)\0side by side\0top and bottom\0")) edit_.stereo.mode = static_cast<StereoMode>(stereo);
    remember("pref:stereo");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the 3D view as a stereo pair, in perspective, with off-axis frusta (picking uses the middle eye)");
    if (edit_.stereo.mode != StereoMode::Off) {
        ImGui::SliderFloat("eye separation", &edit_.stereo.separation, 0.0f, 0.5f, edit_.stereo.separation > 0.0f ? "%.3f" : "default");
        ImGui::SliderFloat("focal distance", &edit_.stereo.focalDistance, 0.0f, 10.0f, edit_.stereo.focalDistance > 0.0f ? "%.2f" : "default");
    }
    ImGui::SliderFloat("ambient", &p.ambient, 0.0f, 1.0f);
    ImGui::SliderFloat("specular exponent", &p.specularExponent, 1.0f, 128.0f);
    int colourMode = p.colours.mode == ColourMode::Viridis ? 1 : 0;
    if (ImGui::Combo("colours", &colourMode, "two hues per part\0viridis\0"))
        p.colours.mode = colourMode == 1 ? ColourMode::Viridis : ColourMode::Hues;
    ImGui::SliderInt("quantize colours", &p.colours.quantizeSteps, 0, 6);
    ImGui::SliderFloat("glass opacity", &p.colours.glassOpacity, 0.0f, 1.0f);
    remember("pref:glass-opacity");
    ImGui::Checkbox("grid and axes", &p.grid);
    remember("pref:grid");
    if (ImGui::Combo("projection", &projectionPref_, "orthographic\0perspective\0"))
        camera_.projection = projectionPref_ == 0 ? Projection::Orthographic : Projection::Perspective;
    ImGui::Checkbox("HD by GPU slicing (template volumes in the shader)", &edit_.gpuSlicing);
    remember("pref:gpu-slicing");
    ImGui::Checkbox("navigation mode while moving", &edit_.navWhileMoving);
    ImGui::Checkbox("HD when motion stops", &edit_.hdWhenStopped);
    ImGui::Checkbox("navigate at half resolution", &edit_.halfNavigation);
    remember("pref:half-navigation");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the CPU renderer draws the moving view at half its size, shown enlarged (HD at rest is full size)");
    ImGui::SliderFloat("rest before HD (s)", &edit_.stillSeconds, 0.05f, 2.0f);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("While a mouse button is held on the view; once it is released, HD follows %.1f s after the camera stops", App::kRestAfterRelease);
    // Levels of detail (DESIGN 10): impostors far, more planes near.
    ImGui::SliderFloat("impostors below (px)", &p.lod.impostorPixels, 0.0f, 64.0f, "%.0f");
    remember("pref:impostor-pixels");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("a glyph whose cube is narrower than this on screen is drawn as an impostor (0: never)");
    ImGui::SliderFloat("add planes beyond (px apart)", &p.lod.nearSpacing, 0.0f, 16.0f, "%.1f");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("HD: a glyph whose planes would lie farther apart on screen is sliced with more (0: never)");
    ImGui::SliderFloat("near plane spacing (px)", &p.lod.planePixels, 0.5f, 8.0f, "%.1f");
    ImGui::SliderInt("near max planes", &p.lod.maxPlanes, 16, 1024);
    // Navigation level of detail (DESIGN 5): fewer planes for glyphs small on screen.
    ImGui::Checkbox("navigation LOD", &p.navigationLod.enabled);
    ImGui::SliderFloat("LOD pixels per plane", &p.navigationLod.pixelsPerPlane, 1.0f, 8.0f, "%.1f");
    ImGui::SliderInt("LOD min planes", &p.navigationLod.minPlanes, 1, 64);
    drawSoundPreferences();
}

void App::drawSoundPreferences() {
    ImGui::Separator();
    ImGui::TextUnformatted("Sound");
    ImGui::Checkbox("tones on hover and pick", &edit_.sound);
    remember("pref:sound");
    ImGui::SameLine();
    ImGui::Checkbox("sonar while flying", &edit_.sonar);
    remember("pref:sonar");
    int timbre = static_cast<int>(edit_.tone.timbre);
    std::string items;
    for (audio::Timbre t : audio::kTimbres) items += std::string(audio::timbreName(t)) + '\0';
    if (ImGui::Combo("timbre", &timbre, items.c_str())) edit_.tone.timbre = static_cast<audio::Timbre>(timbre);
    remember("pref:timbre");
    float low = edit_.tone.lowHz;
    if (ImGui::SliderFloat("lowest note (Hz)", &low, 55.0f, 880.0f, "%.0f", ImGuiSliderFlags_Logarithmic)) edit_.tone.lowHz = low;
    ImGui::SliderFloat("octaves", &edit_.tone.octaves, 0.5f, 4.0f, "%.1f");
    ImGui::Checkbox("semitones", &edit_.tone.semitones);
    ImGui::TextDisabled("the sound feature sets the pitch; tones come from where the glyph is");
    ImGui::TextWrapped("%s", audioStatus_.c_str());
    if (mapping_.binding(Feature::Sound).kind == Binding::Kind::Default) ImGui::TextDisabled("map the sound feature to hear tones");
}

void App::drawRunPanel() {
    if (ImGui::Button("Reslice HD (R)")) hdRequested_ = true, hdCameraValid_ = false, holdNavigation_ = false;
    remember("button:hd");
    ImGui::SameLine();
    if (ImGui::Checkbox("hold navigation (N)", &holdNavigation_)) viewDirty_ = true;
    remember("button:hold-nav");
    ImGui::SameLine();
    ImGui::Checkbox("orbit", &orbiting_);
    remember("button:orbit");
    if (ImGui::Button("Reset camera (H)")) camera_ = homeCamera();
    ImGui::SameLine();
    if (ImGui::Button("Screenshot (P)")) nextScreenshot();
    remember("button:screenshot");
    ImGui::SetNextItemWidth(220);
    ImGui::InputText("##mappingpath", &mappingPath_);
    remember("input:mapping-path");
    ImGui::SameLine();
    // Runs a mapping file action, leaving its outcome (or its error) in the message line.
    auto mappingFile = [&](const char* done, const auto& action) {
        try {
            action();
            message_ = done + mappingPath_;
            messageIsError_ = false;
        } catch (const std::exception& e) {
            message_ = e.what();
            messageIsError_ = true;
        }
    };
    if (ImGui::Button("Save")) mappingFile("saved ", [&] { saveMapping(mappingPath_); });
    remember("button:save-mapping");
    ImGui::SameLine();
    if (ImGui::Button("Load")) mappingFile("loaded ", [&] { loadMapping(mappingPath_); });
    remember("button:load-mapping");
    if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
    ImGui::TextDisabled("mouse: left orbit, right/middle pan, wheel dolly, click picks;\nkeys: WASD QE fly, arrows orbit, "
                        "R reslice, N navigation, V projection, P screenshot,\nCtrl+Z undo, Ctrl+Y redo, F1 help, Esc quits");
}

void App::drawHelp() {
    // Over the 3D view, until F1, its button or the window's close box.
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(kSidebarWidth + 0.5f * (io.DisplaySize.x - kSidebarWidth), 0.45f * io.DisplaySize.y),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.92f);
    bool open = true;
    if (ImGui::Begin("Help: keys and mouse", &open, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                                                        ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove)) {
        remember("help");
        for (const std::string& line : helpLines()) {
            const auto colon = line.find(": ");
            ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.4f, 1.0f), "%s", line.substr(0, colon).c_str());
            ImGui::SameLine(215);
            ImGui::TextUnformatted(line.substr(colon + 2).c_str());
        }
        ImGui::Separator();
        ImGui::TextDisabled("navigation mode while the view moves, HD when it rests;\nchanges show at once unless live remap is off (then: Run)");
    }
    ImGui::End();
    if (!open) help_ = false;
}

void App::drawStatusBar() {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - kStatusHeight));
    ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, kStatusHeight));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 4));
    ImGui::Begin("status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
    const double viewFps = viewMs_ > 0 ? 1000.0 / viewMs_ : 0.0;
    const std::string tone = time_ < voicesUntil_ && !lastVoices_.empty()
                                 ? fmt::format(" | tone {:.0f} Hz{}", lastVoices_.back().hz, audio_ ? "" : " (silent)")
                                 : std::string();
    const auto [done, total] = view3d_->progress();
    std::string working = view3d_->busy() ? total > 0 ? fmt::format(" | slicing {}/{}", done, total) : std::string(" | building")
                                          : std::string();
    if (readingData()) working += " | reading data";
    const FrameCounts& c = view3d_->shown().counts;
    const double mib = 1.0 / (1024.0 * 1024.0);
    if (messageIsError_ && !message_.empty()) {
        ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.4f, 1.0f), "%s", message_.c_str());
        ImGui::SameLine();
    }
    ImGui::Text("%s | %zu %s glyphs (%zu impostors, %zu stacks, %zu near) | 3D frame %.1f ms (%.1f fps, slicing %.0f ms)%s | UI %.0f fps | "
                "templates %.1f MiB (unreduced %.1f) | %s | %s%s",
                shownMode_ == RenderMode::HighDetail ? "HD" : "navigation", scene_.glyphs.size(), std::string(scene_.type->name()).c_str(),
                c.impostors, c.stacks, c.volumes, viewMs_, viewFps, sliceMs_, working.c_str(), frameMs_ > 0 ? 1000.0 / frameMs_ : 0.0,
                static_cast<double>(view3d_->shown().templateBytes) * mib, static_cast<double>(view3d_->shown().unsharedTemplateBytes) * mib,
                view3d_->cpu() ? "CPU renderer" : "OpenGL", glRenderer_.c_str(), tone.c_str());
    ImGui::End();
    ImGui::PopStyleVar();
}

}  // namespace vol::viewer
