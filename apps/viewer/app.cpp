#include "app.h"
#include "remote_link.h"

#include "vol/mapping/suggest.h"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "vol/audio/spatial.h"
#include "vol/backend/backend.h"
#include "vol/base/atomic_file.h"
#include "vol/base/error.h"
#include "vol/base/text.h"
#include "vol/io/png.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/scene/overlay/plot_overlay.h"
#include "vol/scene/motion.h"
#include "vol/scene/plot_scene.h"

namespace vol::viewer {

namespace {

// The 3D view's renderer: the CPU renderer (the registry's, its picture shown as a texture) or the
// window's own OpenGL context (not the registry's gl backend, which makes a headless context of its
// own) as asked, else (auto) the CPU renderer where OpenGL is a software rasterizer.
bool drawsOnCpu(const ViewerOptions& options) {
    return options.backend == kReferenceBackend || (options.backend == kAutoBackend && softwareRasterizer(gl::currentRenderer()));
}

}  // namespace

std::vector<std::string> helpLines() {
    return {"left drag: orbit the view",
            "right or middle drag: pan",
            "B: box select; then a left drag selects the records in the box (Shift adds, Ctrl removes)",
            "L: lasso select; then a left drag selects the records in the path drawn",
            "wheel: dolly (zoom)",
            "click a glyph: pick it (its record, its tone)",
            "pointer over a glyph: its tone (sound feature mapped); resting there, its record's values",
            "drag the preview: turn its glyph (wheel: zoom; right or Shift drag: move; right-click: face the view again)",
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
    : options_(options),
      applied_{.mapping = Mapping(*glyphTypes().front()), .prefs = options.prefs, .stereo = options.stereo},
      history_(applied_),
      camera_(options.camera),
      previousCamera_(options.camera),
      async_(options.asyncView.value_or(!options.headless)),
      view_(drawsOnCpu(options), async_, options.prefs.resolution, options.prefs.templateLevels),
      pickResources_(std::make_unique<GlyphResources>(options.prefs.resolution, options.prefs.templateLevels)),
      preview_(options.prefs.resolution, options.prefs.templateLevels),
      glRenderer_(gl::currentRenderer()) {
    scene_.prefs = options.prefs;
    applied_.records = isGenerator(options.source.data) ? options.source.records : options.limit;
    filter_.setWhere(options.keep, options.whereText);
    loadTable();
    if (options.mapping) {
        applied_.mapping = *options.mapping;
    } else {
        const GlyphType* type = findGlyphType(options.glyph);
        if (!type) throw InputError(fmt::format("unknown glyph type {}; glyph types: {}", options.glyph, glyphTypeNames()));
        applied_.mapping = defaultMapping(*type, table_);
    }
    if (const Binding& shape = applied_.mapping.binding(Feature::Shape); shape.kind == Binding::Kind::Dimension) mappingPanel_.choose(shape.column);
    preferencesPanel_.followCamera(camera_);
    history_.restart(applied_);
    loadLayoutFile();
    rebuildInstances();
    sound_.open(options.headless);
    if (options.listenPort >= 0 || !options.remote.empty()) remote_ = std::make_unique<RemoteLink>(options);
}

App::~App() {
    if (layoutDirty_) saveLayoutFile();
    // Quitting while recording keeps what was recorded.
    if (recorder_.recording()) {
        try {
            std::fprintf(stderr, "%s\n", recorder_.stop().c_str());
        } catch (const std::exception& e) {
            std::fprintf(stderr, "volumetrics: the recording was not written: %s\n", e.what());
        }
    }
}

void App::loadTable() {
    SourceSpec spec = options_.source;
    if (isGenerator(spec.data)) spec.records = std::max<std::size_t>(applied_.records, 1);
    if (options_.table) {
        table_ = std::move(*options_.table);
        options_.table.reset();
    } else {
        table_ = openSource(spec);
    }
    mappingPanel_.setTable(table_);
    linked_.setTable(table_);
    selection_.select(std::nullopt);  // rows are new
    filter_.reset(table_, options_);
    player_.reset(table_, options_.animation);
}

void App::rebuildInstances() {
    const bool generated = isGenerator(options_.source.data);
    const std::span<const ColumnScale> scales =
        options_.scales.size() == table_.columnCount() ? std::span<const ColumnScale>(options_.scales) : std::span<const ColumnScale>();
    // --where and --highlight hold per record of the table they were evaluated on; not for another table
    auto perRecord = [this](const std::vector<std::uint8_t>& v) {
        return v.size() == table_.rows() ? std::span<const std::uint8_t>(v) : std::span<const std::uint8_t>();
    };
    std::span<const std::uint8_t> keep = perRecord(options_.keep);
    const std::span<const std::uint8_t> highlight = perRecord(options_.highlight);
    std::string filterText = options_.whereText;
    std::vector<std::uint8_t> stepKeep;  // --animate: the step's records among those kept
    if (player_.active()) {
        const Animation& a = player_.animation();
        stepKeep = a.keep(table_, player_.step(), keep);
        keep = stepKeep;
        filterText = filterText.empty() ? a.stepText(player_.step()) : fmt::format("{} and {}", filterText, a.stepText(player_.step()));
        if (a.tracked()) filterText += fmt::format(", the latest of each {}", table_.column(a.trackColumn()).name);
        stepRecords_ = static_cast<std::size_t>(std::count(stepKeep.begin(), stepKeep.end(), std::uint8_t{1}));
    } else {
        stepRecords_ = keep.empty() ? table_.rows() : static_cast<std::size_t>(std::count(keep.begin(), keep.end(), std::uint8_t{1}));
    }
    PlotOptions plot{.missing = options_.missing, .limit = generated ? 0 : applied_.records, .scales = scales, .keep = keep,
                     .highlight = highlight, .highlightText = options_.highlightText, .filterText = shownText(filterText, 48),
                     .cluster = options_.cluster ? &*options_.cluster : nullptr,
                     .labelColumn = options_.label.empty() ? std::nullopt : table_.find(options_.label)};
    try {
        makePlotScene(scene_, applied_.mapping, table_, plot);
    } catch (const InputError& e) {
        if (!plot.cluster) throw;
        // A grouping the new mapping or table cannot make (a nominal dimension on x, a column gone):
        // the records are drawn without it, and the panel says why.
        report(fmt::format("no cluster glyphs: {}", e.what()), true);
        plot.cluster = nullptr;
        makePlotScene(scene_, applied_.mapping, table_, plot);
    }
    still_ = scene_.glyphs;
    moveGlyphs();
    selection_.keepWithin(scene_.glyphs.size());
    markSceneChanged();
    describeSelection();
}

void App::rehighlight() {
    PlotOptions plot{.highlight = options_.highlight.size() == table_.rows() ? std::span<const std::uint8_t>(options_.highlight) : std::span<const std::uint8_t>(),
                     .highlightText = options_.highlightText,
                     .labelColumn = options_.label.empty() ? std::nullopt : table_.find(options_.label)};
    if (!rehighlightPlotScene(scene_, table_, plot)) return rebuildInstances();
    markSceneChanged();
    describeSelection();
}

void App::showStep(std::size_t k) {
    if (player_.show(k, time_)) rebuildInstances();
}

bool App::moving() const { return movesOnItsOwn(applied_.mapping); }

void App::moveGlyphs() {
    if (!moving() || still_.size() != scene_.glyphs.size()) return;
    vol::moveGlyphs(still_, scene_.glyphs, scene_.prefs, time_);
}

void App::markSceneChanged() { view_.sceneChanged(); }

// ---- the settings ----

void App::mapFeature(Feature f) {
    Mapping& m = history_.edit().mapping;
    if (!m.type().accepts(f) || mappingPanel_.chosen() >= table_.columnCount()) return;
    m.bind(f, {.kind = Binding::Kind::Dimension, .column = mappingPanel_.chosen()});
    editChanged();
}

void App::unmapFeature(Feature f) {
    Mapping& m = history_.edit().mapping;
    if (!m.type().accepts(f)) return;
    m.unbind(f);
    editChanged();
}

void App::setGlyphType(const GlyphType& type) {
    const Mapping& current = history_.edited().mapping;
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
    history_.edit().mapping = std::move(m);
    editChanged();
}

void App::suggestMapping() {
    const MappingSuggestion s = vol::suggestMapping(mapping().type(), table_);
    suggestedReasons_.clear();
    for (const FeatureProposal& p : s.proposals) {
        std::string features;
        for (Feature f : p.features) features += (features.empty() ? "" : ", ") + std::string(featureName(f));
        suggestedReasons_.push_back(features + " <- " + table_.column(p.column).name + ": " + p.reason);
    }
    for (const std::string& line : s.passedOver) suggestedReasons_.push_back("passed over: " + line);
    suggested_ = s.mapping;
    setMapping(s.mapping);
}

std::vector<std::string> App::suggestionReasons() const {
    return suggested_ && *suggested_ == mapping() ? suggestedReasons_ : std::vector<std::string>{};
}

void App::setSettings(const Settings& s) {
    history_.set(s);
    editChanged();
}

void App::editChanged() {
    if (history_.live() && pending()) apply(history_.edited());
}

void App::undo() {
    if (history_.undo()) editChanged();
}

void App::redo() {
    if (history_.redo()) editChanged();
}

void App::run() {
    history_.commit();
    apply(history_.edited());
}

void App::setLiveRemap(bool on) {
    history_.setLive(on);
    editChanged();
}

void App::apply(const Settings& next) {
    const Settings before = applied_;
    applied_ = next;
    scene_.prefs = next.prefs;
    if (next.halfNavigation != before.halfNavigation) view_.redraw();
    if (!(next.stereo == before.stereo)) {
        if (next.stereo.mode != before.stereo.mode) {
            camera_ = homeCamera();  // a pair frames each eye's picture, in perspective
            preferencesPanel_.followCamera(camera_);
        }
        view_.redraw();
    }
    if (next.records != before.records && isGenerator(options_.source.data)) loadTable();  // a new 2sphere table
    changeResources(before, &next.mapping.type() != &before.mapping.type());
    rebuildInstances();
}

void App::changeResources(const Settings& before, bool newType) {
    // Nothing here waits on a build: the view's worker makes its change before its next build, and the
    // turned preview's job keeps the old resources while a fresh set takes their place.
    const ScenePreferences &p = applied_.prefs, &q = before.prefs;
    const bool newTemplates = p.resolution != q.resolution || p.templateLevels != q.templateLevels;
    const bool newSlices = !(p.slicing == q.slicing) || !(p.navigation == q.navigation);
    if (newTemplates) {
        view_.resetResources(p.resolution, p.templateLevels);
        pickResources_ = std::make_unique<GlyphResources>(p.resolution, p.templateLevels);
        preview_.change(PreviewGlyph::Change::Templates, p.resolution, p.templateLevels);
    } else if (newType) {  // other shapes: drop the templates and slices of the old type
        view_.clearResources(false);
        pickResources_->clear();
        preview_.change(PreviewGlyph::Change::Type, p.resolution, p.templateLevels);
    } else if (newSlices) {
        view_.clearResources(true);
        preview_.change(PreviewGlyph::Change::Slices, p.resolution, p.templateLevels);
    }
}

void App::loadMapping(const std::string& path) { setMapping(readMappingFile(path, table_)); }

void App::saveMapping(const std::string& path) const {
    const std::string json = mappingToJson(history_.edited().mapping, table_) + "\n";
    writeBytesAtomically(path, json);  // the output policy: never over an input, a device or a FIFO
}

// ---- picking and tones ----

// What a point of the view shows: the whole view's camera, or in a stereo pair the camera of the eye
// whose picture holds the point (side by side, top and bottom: at that picture's size; anaglyph: the
// middle eye, in perspective), with the point in that picture.
App::ViewPoint App::viewPoint(float x, float y) const {
    ViewPoint v{camera_, x, y, view_.width(), view_.height()};
    const StereoSettings& stereo = applied_.stereo;
    if (stereo.mode == StereoMode::Off) return v;
    Camera centre = camera_;
    centre.projection = Projection::Perspective;
    int w = 0, h = 0;
    stereoViewEyes(stereo.mode, scene_, v.width, v.height, w, h);  // the legend's column beyond the eyes
    int eye = 0;
    if (stereo.mode == StereoMode::SideBySide && x >= static_cast<float>(w)) eye = 1, v.x -= static_cast<float>(w);  // (the legend: off the picture)
    else if (stereo.mode == StereoMode::SideBySide) eye = -1;
    if (stereo.mode == StereoMode::TopBottom && y >= static_cast<float>(h)) eye = 1, v.y -= static_cast<float>(h);
    else if (stereo.mode == StereoMode::TopBottom) eye = -1;
    v.camera = eye == 0 ? centre : stereoEye(centre, eye, stereo);
    v.width = w, v.height = h;
    return v;
}

void App::selectAt(float x, float y) {
    const ViewPoint v = viewPoint(x, y);
    const int w = v.width, h = v.height;
    const auto hit = pick(scene_, v.camera, *pickResources_, v.x, v.y, w, h);
    selection_.select(hit ? std::optional(hit->glyph) : std::nullopt);
    describeSelection();
    view_.redraw();
    if (const auto glyph = selection_.glyph(); glyph && soundMapped())
        sound_.play({voiceOf(*glyph, v)}, applied_.tone, time_);
}

audio::Voice App::voiceOf(std::size_t glyph, const ViewPoint& v) const {
    if (const ClusterGroup* group = scene_.clusters ? scene_.clusters->groupOfShell(glyph) : nullptr)
        return audio::clusterVoice(scene_, *group, v.camera, v.width, v.height, applied_.tone);
    return audio::glyphVoice(scene_, glyph, v.camera, v.width, v.height, applied_.tone);
}

void App::hoverAt(float x, float y) {
    const ViewPoint v = viewPoint(x, y);
    const int w = v.width, h = v.height;
    const auto hit = pick(scene_, v.camera, *pickResources_, v.x, v.y, w, h);
    if (!sound_.hover(hit ? std::optional(hit->glyph) : std::nullopt)) return;
    if (const auto glyph = sound_.hovered(); glyph && soundMapped()) sound_.play({voiceOf(*glyph, v)}, applied_.tone, time_);
}

bool App::soundMapped() const { return applied_.sound && applied_.mapping.binding(Feature::Sound).kind != Binding::Kind::Default; }

void App::sonar(const Camera& before) {
    // The density sonar: whenever the camera moves (turns included), the records ahead as a pitch or a click rate.
    const bool moved = camera_.azimuth != before.azimuth || camera_.elevation != before.elevation || camera_.zoom != before.zoom ||
                       camera_.target != before.target || camera_.distance != before.distance;
    if (applied_.sound && applied_.densitySonar) {
        if (moved)
            if (const auto ahead = sound_.density(scene_, camera_, applied_.tone, applied_.densitySonarMode, time_)) densityAhead_ = ahead;
        if (applied_.densitySonarMode == audio::SonarMode::Rate) sound_.clicks(applied_.tone, time_);
    }
    // Flying (the eye moved, not just turned).
    if (!applied_.sonar || !soundMapped() || !view_.hasTarget() || camera_.target == before.target) return;
    sound_.sonar(scene_, camera_, view_.width(), view_.height(), applied_.tone, time_);
}

// ---- screenshots ----

bool App::busy() const {
    return view_.busy(time_, applied_) || readingData() || previewBusy() || screenshotRequest_ || recorder_.recording() ||
           sound_.sounding(time_) ||  // delayed sonar tones start from frame()
           player_.playing() || moving() ||  // the animation's steps, glyphs that move on their own
           ImGui::IsAnyMouseDown();
}

bool App::panelHoldsMouse() const { return ImGui::IsAnyMouseDown() && ImGui::IsAnyItemActive() && !view_.held(); }

std::optional<std::filesystem::path> App::takeScreenshotRequest() {
    auto r = screenshotRequest_;
    screenshotRequest_.reset();
    return r;
}

void App::nextScreenshot() {
    screenshotRequest_ = std::filesystem::path(options_.screenshotDir) / fmt::format("volumetrics-{:03d}.png", screenshotCount_++);
}

// ---- recording ----

std::string App::startRecording(const std::filesystem::path& path, const std::string& where) {
    try {
        recorder_.start(path, where);
        report("recording " + shownText(path.string(), 200), false);
        return {};
    } catch (const std::exception& e) {
        report("not recording: " + shownText(e.what(), 400), true);
        return message_;
    }
}

std::string App::stopRecording() {
    try {
        report(recorder_.stop(), false);
        return {};
    } catch (const std::exception& e) {
        report("the recording was not written: " + shownText(e.what(), 400), true);
        return message_;
    }
}

void App::toggleRecording() {
    if (recorder_.recording()) {
        stopRecording();
        return;
    }
    startRecording(std::filesystem::path(options_.screenshotDir) / fmt::format("volumetrics-{:03d}.mp4", recordingCount_++), "Record");
}

void App::recordFrame() {
    if (!recorder_.recording()) return;
    try {
        recorder_.add(view_.image(), time_);
    } catch (const std::exception& e) {
        report("the recording stopped and was not written: " + shownText(e.what(), 400), true);
    }
}

std::string App::saveScreenshot(const std::filesystem::path& path, const RgbaImage& image) {
    try {
        writePng(path, image);
        report("wrote " + shownText(path.string(), 200), false);
        return {};
    } catch (const std::exception& e) {
        report("screenshot not written: " + shownText(e.what(), 400), true);
        return message_;
    }
}

}  // namespace vol::viewer
