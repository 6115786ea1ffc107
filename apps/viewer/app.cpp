#include "app.h"

#include <epoxy/gl.h>
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <glm/geometric.hpp>

#include "vol/base/atomic_file.h"
#include "vol/base/error.h"
#include "vol/mapping/glyph_instance.h"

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

bool isColourFeature(Feature f) {
    return f >= Feature::Colour1 && f <= Feature::FootColour2;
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

App::App(const ViewerOptions& options)
    : options_(options), mapping_(*glyphTypes().front()) {
    camera_ = options.camera;
    scene_.prefs = options.prefs;
    recordsPref_ = options.source.data.empty() || options.source.data == "2sphere" ? options.source.records : options.limit;
    loadTable();
    if (options.mapping) {
        mapping_ = *options.mapping;
    } else {
        const GlyphType* type = findGlyphType(options.glyph);
        if (!type) throw InputError(fmt::format("unknown glyph type {}; glyph types: {}", options.glyph, glyphTypeNames()));
        mapping_ = defaultMapping(*type, table_);
    }
    if (mapping_.binding(Feature::Shape).kind == Binding::Kind::Dimension) chosen_ = mapping_.binding(Feature::Shape).column;
    resources_ = std::make_unique<GlyphResources>(scene_.prefs.resolution, scene_.prefs.templateLevels);
    renderer_ = std::make_unique<gl::Renderer>();
    preview_ = std::make_unique<gl::RenderTarget>(kPreviewSize, kPreviewSize, gl::TargetFormat::Float32);
    shadingPref_ = scene_.prefs.slicing.shading == Shading::Lambert ? 0 : scene_.prefs.slicing.shading == Shading::DepthGrading ? 1 : 2;
    projectionPref_ = camera_.projection == Projection::Orthographic ? 0 : 1;
    glRenderer_ = gl::currentRenderer();
    rebuildInstances();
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
}

void App::rebuildInstances() {
    scene_.type = &mapping_.type();
    const bool generated = options_.source.data.empty() || options_.source.data == "2sphere";
    scene_.glyphs = makeInstances(mapping_, *normalized_, generated ? 0 : recordsPref_);
    if (selected_ && *selected_ >= scene_.glyphs.size()) selected_.reset();
    markSceneChanged();
    updateDetail();
}

void App::markSceneChanged() {
    // The HD slices stay valid: they are per (template, pose, view), and new templates are sliced as needed.
    sceneChanged_ = true;
    viewDirty_ = true;
    if (shownMode_ == RenderMode::HighDetail) hdRequested_ = true;
}

void App::mapFeature(Feature f) {
    if (!mapping_.type().accepts(f) || chosen_ >= table_.columnCount()) return;
    mapping_.bind(f, {.kind = Binding::Kind::Dimension, .column = chosen_});
    rebuildInstances();
}

void App::unmapFeature(Feature f) {
    if (!mapping_.type().accepts(f)) return;
    mapping_.unbind(f);
    rebuildInstances();
}

void App::setGlyphType(const GlyphType& type) {
    if (&type == &mapping_.type()) return;
    Mapping m = defaultMapping(type, table_);
    for (const FeatureSpec& s : type.features())
        if (mapping_.type().accepts(s.feature) && mapping_.binding(s.feature).kind != Binding::Kind::Default)
            m.bind(s.feature, mapping_.binding(s.feature));
    setMapping(std::move(m));
}

void App::setMapping(Mapping m) {
    mapping_ = std::move(m);
    resources_->clear();  // other shapes: drop the templates and slices of the old mapping
    rebuildInstances();
}

void App::loadMapping(const std::string& path) { setMapping(readMappingFile(path, table_)); }

void App::saveMapping(const std::string& path) const {
    const std::string json = mappingToJson(mapping_, table_) + "\n";
    writeBytesAtomically(path, json);  // the output policy: never over an input, a device or a FIFO
}

void App::selectAt(float x, float y) {
    const int w = view_ ? view_->width() : 1, h = view_ ? view_->height() : 1;
    const auto hit = pick(scene_, camera_, *resources_, x, y, w, h);
    if (hit) selected_ = hit->glyph;
    else selected_.reset();
    updateDetail();
    viewDirty_ = true;
}

void App::updateDetail() {
    detail_.clear();
    if (!selected_) return;
    const GlyphInstance& g = scene_.glyphs[*selected_];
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
    return orbiting_ || hdRequested_ || viewDirty_ || screenshotRequest_ || time_ - lastMotion_ < stillSeconds_ + 0.2 ||
           ImGui::IsAnyMouseDown() || (shownMode_ == RenderMode::Navigation && hdWhenStopped_ && !holdNavigation_);
}

std::optional<std::filesystem::path> App::takeScreenshotRequest() {
    auto r = screenshotRequest_;
    screenshotRequest_.reset();
    return r;
}

RgbaImage App::viewImage() const { return view_ ? view_->read(true) : RgbaImage{}; }

// ---- the frame ----

void App::frame() {
    ImGuiIO& io = ImGui::GetIO();
    const auto now = std::chrono::steady_clock::now();
    frameMs_ = 0.9 * frameMs_ + 0.1 * std::chrono::duration<double, std::milli>(now - lastFrame_).count();
    lastFrame_ = now;
    const float dt = std::clamp(io.DeltaTime, 0.0f, 0.25f);
    time_ += dt;
    nextWidgets_.clear();

    const Rect view{kSidebarWidth, 0, std::max(kSidebarWidth + 16, io.DisplaySize.x), std::max(16.0f, io.DisplaySize.y - kStatusHeight)};
    const Camera before = camera_;
    if (!io.WantCaptureKeyboard) handleKeys(dt);
    if (orbiting_) camera_.azimuth += 30.0f * dt;

    drawSidebar();

    // The 3D view: an image of the view framebuffer, with an invisible button taking the mouse.
    ImGui::SetNextWindowPos(ImVec2(view.x0, view.y0));
    ImGui::SetNextWindowSize(ImVec2(view.x1 - view.x0, view.y1 - view.y0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    ImGui::Begin("3D view", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoBringToFrontOnFocus |
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollWithMouse);
    handleViewMouse(view);
    const bool moved = camera_.azimuth != before.azimuth || camera_.elevation != before.elevation || camera_.zoom != before.zoom ||
                       camera_.distance != before.distance || camera_.target != before.target ||
                       camera_.projection != before.projection || camera_.fovY != before.fovY;
    if (moved) {
        lastMotion_ = time_;
        viewDirty_ = true;
    }
    updateView(view);
    if (view_) {
        ImGui::GetWindowDrawList()->AddImage(textureId(view_->texture()), ImVec2(view.x0, view.y0),
                                             ImVec2(view.x0 + view_->width(), view.y0 + view_->height()), ImVec2(0, 1),
                                             ImVec2(1, 0));
        // Legend of the mode, top right of the view.
        const std::string tag = shownMode_ == RenderMode::HighDetail ? "HD" : "NAVIGATION";
        ImGui::GetWindowDrawList()->AddText(ImVec2(view.x1 - 12 - ImGui::CalcTextSize(tag.c_str()).x, view.y0 + 8),
                                            shownMode_ == RenderMode::HighDetail ? IM_COL32(120, 255, 120, 255)
                                                                                  : IM_COL32(255, 200, 80, 255),
                                            tag.c_str());
    }
    ImGui::End();
    ImGui::PopStyleVar(2);

    drawStatusBar();
    widgets_ = nextWidgets_;
}

void App::handleKeys(float dt) {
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
    if (ImGui::IsKeyPressed(key::Home, false) || ImGui::IsKeyPressed(key::H, false)) camera_ = options_.camera;
    if (ImGui::IsKeyPressed(key::P, false) || ImGui::IsKeyPressed(key::F12, false))
        screenshotRequest_ = std::filesystem::path(options_.screenshotDir) / fmt::format("volumetrics-{:03d}.png", screenshotCount_++);
    if (ImGui::IsKeyPressed(key::Escape, false)) quit_ = true;
}

void App::handleViewMouse(const Rect& view) {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetCursorScreenPos(ImVec2(view.x0, view.y0));
    ImGui::InvisibleButton("view", ImVec2(view.x1 - view.x0, view.y1 - view.y0),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
    remember("view");
    const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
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
}

void App::updateView(const Rect& view) {
    const int w = std::max(16, static_cast<int>(view.x1 - view.x0)), h = std::max(16, static_cast<int>(view.y1 - view.y0));
    if (!view_ || view_->width() != w || view_->height() != h) {
        view_ = std::make_unique<gl::RenderTarget>(w, h, gl::TargetFormat::Unorm8);  // what a window holds; faster to blend on llvmpipe
        viewDirty_ = true;
    }
    const bool moving = time_ - lastMotion_ < stillSeconds_;
    RenderMode want = shownMode_;
    if (holdNavigation_) want = RenderMode::Navigation;
    else if (moving && navWhileMoving_) want = RenderMode::Navigation;
    else if (hdRequested_) want = RenderMode::HighDetail;
    else if (shownMode_ == RenderMode::Navigation && hdWhenStopped_) want = RenderMode::HighDetail;  // motion stopped
    if (viewDirty_ || want != shownMode_ || (want == RenderMode::HighDetail && hdRequested_)) renderView(want);
}

void App::renderView(RenderMode mode) {
    if (mode == RenderMode::HighDetail) {
        // A new view direction: drop the old HD slices so that memory stays bounded.
        const bool sameView = hdCameraValid_ && hdCamera_.azimuth == camera_.azimuth && hdCamera_.elevation == camera_.elevation &&
                              hdCamera_.projection == camera_.projection && hdCamera_.target == camera_.target;
        if (!sameView) resources_->clearSlices();
        hdCamera_ = camera_;
        hdCameraValid_ = true;
        hdRequested_ = false;
    }
    std::vector<gl::OverlayLine> overlay;
    if (selected_) overlay = boxLines(placeGlyph(scene_.glyphs[*selected_], scene_.prefs), glm::vec4(1.0f, 1.0f, 0.2f, 1.0f));
    const auto t0 = std::chrono::steady_clock::now();
    gl::GlRenderOptions ro{.mode = mode, .hardwareSlicing = gpuSlicing_, .grid = scene_.prefs.grid, .opaque = true, .overlay = overlay};
    renderer_->draw(scene_, camera_, *resources_, *view_, ro);
    glFinish();
    viewMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    sliceMs_ = renderer_->lastFrame().prepareSeconds * 1000.0;
    renderedCamera_ = camera_;
    shownMode_ = mode;
    viewDirty_ = false;
    sceneChanged_ = false;
    ++viewDraws_;
    drawPreview();
}

void App::drawPreview() {
    if (scene_.glyphs.empty()) return;
    // One glyph with the current mapping, filling the preview, seen like the main view.
    Scene one;
    one.type = scene_.type;
    one.prefs = scene_.prefs;
    GlyphInstance g = scene_.glyphs[selected_.value_or(0)];
    g.values[index(Feature::X)] = g.values[index(Feature::Y)] = g.values[index(Feature::Z)] = 0.5f;
    one.prefs.glyphSize = 0.42f / (0.5f + g[Feature::Size]);
    one.glyphs.push_back(g);
    Camera cam = camera_;
    cam.target = glm::vec3(0.5f);
    cam.zoom = 1.35f;
    cam.projection = Projection::Orthographic;
    renderer_->draw(one, cam, *resources_, *preview_,
                    {.mode = RenderMode::HighDetail, .hardwareSlicing = gpuSlicing_, .grid = false, .opaque = true});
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
    if (header("Data and features", "data", true)) drawMappingPanel();
    if (header("Glyph types", "glyphs", true)) drawGlyphPanel();
    if (header("Selection and preview", "selection", true)) drawSelectionPanel();
    if (header("Legend", "legend", false)) drawLegendPanel();
    if (header("Preferences", "preferences", false)) drawPreferencesPanel();
    if (header("Run", "run", true)) drawRunPanel();
    ImGui::End();
}

void App::drawMappingPanel() {
    ImGui::TextDisabled("click a dimension, then a feature; right-click a feature unmaps it");
    const GlyphType& type = mapping_.type();
    const auto features = type.features();
    const std::size_t rows = std::max(table_.columnCount(), features.size());
    std::map<std::size_t, Rect> dimRects;
    std::map<Feature, Rect> featureRects;
    if (ImGui::BeginTable("mapping", 3, ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableSetupColumn("dimensions", ImGuiTableColumnFlags_WidthFixed, 262.0f);
        ImGui::TableSetupColumn("gap", ImGuiTableColumnFlags_WidthFixed, 40.0f);
        ImGui::TableSetupColumn("features", ImGuiTableColumnFlags_WidthFixed, 120.0f);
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
                const Binding& bnd = mapping_.binding(f);
                const std::string name(featureName(f));
                ImGui::PushID(static_cast<int>(100 + r));
                const bool mapped = bnd.kind == Binding::Kind::Dimension;
                if (mapped) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.20f, 0.45f, 0.30f, 1.0f));
                if (ImGui::Button(name.c_str(), ImVec2(115, 0))) mapFeature(f);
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
    // A line from each dimension to the features it drives (DESIGN 7).
    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (const auto& [f, fr] : featureRects) {
        const Binding& b = mapping_.binding(f);
        if (b.kind != Binding::Kind::Dimension || !dimRects.count(b.column)) continue;
        const Rect& dr = dimRects[b.column];
        const ImVec2 p0(dr.x0 + 262, dr.cy()), p1(fr.x0, fr.cy());
        dl->AddBezierCubic(p0, ImVec2(p0.x + 25, p0.y), ImVec2(p1.x - 25, p1.y), p1, dimensionColour(b.column), 1.5f);
    }
}

void App::drawGlyphPanel() {
    for (const GlyphType* t : glyphTypes()) {
        const std::string name(t->name());
        if (ImGui::RadioButton(name.c_str(), &mapping_.type() == t)) setGlyphType(*t);
        remember("glyph:" + name);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(t->description()).c_str());
        ImGui::SameLine();
    }
    ImGui::NewLine();
    if (ImGui::Button("Default mapping")) setMapping(defaultMapping(mapping_.type(), table_));
    remember("button:default-mapping");
}

void App::drawSelectionPanel() {
    ImGui::Image(textureId(preview_->texture()), ImVec2(kPreviewSize, kPreviewSize), ImVec2(0, 1), ImVec2(1, 0));
    remember("preview");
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
    ImGui::TextDisabled("transparency: opacity 1 - 0.85 v; size 0.5x..1.5x; pose 0..90 deg");
}

void App::drawPreferencesPanel() {
    ScenePreferences& p = scene_.prefs;
    const bool generated = options_.source.data.empty() || options_.source.data == "2sphere";
    int records = static_cast<int>(recordsPref_);
    // Applied on Enter or the +/- buttons, not on every keystroke (a 2sphere table is generated anew).
    if (ImGui::InputInt(generated ? "records (2sphere)" : "records (first N, 0 = all)", &records, 50, 1000,
                        ImGuiInputTextFlags_EnterReturnsTrue)) {
        recordsPref_ = static_cast<std::size_t>(std::clamp(records, generated ? 1 : 0, 1'000'000));
        if (generated) loadTable();
        rebuildInstances();
    }
    remember("pref:records");
    bool placement = false, slices = false, templates = false;
    placement |= ImGui::SliderFloat("glyph size", &p.glyphSize, 0.005f, 0.2f, "%.3f");
    templates |= ImGui::SliderInt("volume resolution", &p.resolution, 16, 128);
    slices |= ImGui::SliderInt("HD planes", &p.slicing.planes, 4, 128);
    slices |= ImGui::SliderInt("HD texture", &p.slicing.textureSize, 16, 256);
    slices |= ImGui::SliderInt("slab samples", &p.slicing.slabSamples, 1, 8);
    slices |= ImGui::SliderInt("nav planes", &p.navigation.planes, 4, 64);
    slices |= ImGui::SliderInt("nav texture", &p.navigation.textureSize, 16, 128);
    templates |= ImGui::SliderInt("template levels", &p.templateLevels, 2, 128);
    placement |= ImGui::SliderInt("pose levels", &p.poseLevels, 2, 64);
    if (ImGui::Combo("shading", &shadingPref_, "Lambert\0depth grading\0none\0")) {
        p.slicing.shading = shadingPref_ == 0 ? Shading::Lambert : shadingPref_ == 1 ? Shading::DepthGrading : Shading::None;
        slices = true;
    }
    placement |= ImGui::SliderFloat("ambient", &p.ambient, 0.0f, 1.0f);
    placement |= ImGui::SliderFloat("specular exponent", &p.specularExponent, 1.0f, 128.0f);
    int colourMode = p.colours.mode == ColourMode::Viridis ? 1 : 0;
    if (ImGui::Combo("colours", &colourMode, "two hues per part\0viridis\0")) {
        p.colours.mode = colourMode == 1 ? ColourMode::Viridis : ColourMode::Hues;
        placement = true;
    }
    placement |= ImGui::SliderInt("quantize colours", &p.colours.quantizeSteps, 0, 6);
    placement |= ImGui::SliderFloat("glass opacity", &p.colours.glassOpacity, 0.0f, 1.0f);
    placement |= ImGui::Checkbox("grid and axes", &p.grid);
    if (ImGui::Combo("projection", &projectionPref_, "orthographic\0perspective\0"))
        camera_.projection = projectionPref_ == 0 ? Projection::Orthographic : Projection::Perspective;
    if (ImGui::Checkbox("HD by GPU slicing (template volumes in the shader)", &gpuSlicing_)) markSceneChanged();
    remember("pref:gpu-slicing");
    ImGui::Checkbox("navigation mode while moving", &navWhileMoving_);
    ImGui::Checkbox("HD when motion stops", &hdWhenStopped_);
    ImGui::SliderFloat("rest before HD (s)", &stillSeconds_, 0.05f, 2.0f);
    // Navigation level of detail (DESIGN 5): fewer planes for glyphs small on screen.
    placement |= ImGui::Checkbox("navigation LOD", &p.navigationLod.enabled);
    placement |= ImGui::SliderFloat("LOD pixels per plane", &p.navigationLod.pixelsPerPlane, 1.0f, 8.0f, "%.1f");
    placement |= ImGui::SliderInt("LOD min planes", &p.navigationLod.minPlanes, 1, 64);
    if (templates) {
        resources_ = std::make_unique<GlyphResources>(p.resolution, p.templateLevels);
        markSceneChanged();
    } else if (slices) {
        resources_->clearSlices();
        markSceneChanged();
    } else if (placement) {
        markSceneChanged();
    }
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
    if (ImGui::Button("Reset camera (H)")) camera_ = options_.camera;
    ImGui::SameLine();
    if (ImGui::Button("Screenshot (P)"))
        screenshotRequest_ = std::filesystem::path(options_.screenshotDir) / fmt::format("volumetrics-{:03d}.png", screenshotCount_++);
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
        } catch (const std::exception& e) {
            message_ = e.what();
        }
    };
    if (ImGui::Button("Save")) mappingFile("saved ", [&] { saveMapping(mappingPath_); });
    remember("button:save-mapping");
    ImGui::SameLine();
    if (ImGui::Button("Load")) mappingFile("loaded ", [&] { loadMapping(mappingPath_); });
    remember("button:load-mapping");
    if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
    ImGui::TextDisabled("mouse: left orbit, right/middle pan, wheel dolly, click picks;\nkeys: WASD QE fly, arrows orbit, "
                        "R reslice, N navigation, V projection, P screenshot, Esc quits");
}

void App::drawStatusBar() {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - kStatusHeight));
    ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, kStatusHeight));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 4));
    ImGui::Begin("status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
    const double viewFps = viewMs_ > 0 ? 1000.0 / viewMs_ : 0.0;
    ImGui::Text("%s | %zu %s glyphs | 3D frame %.1f ms (%.1f fps, slicing %.0f ms) | UI %.0f fps | %zu stacks, %.1f MB | %s",
                shownMode_ == RenderMode::HighDetail ? "HD" : "navigation", scene_.glyphs.size(),
                std::string(scene_.type->name()).c_str(), viewMs_, viewFps, sliceMs_, frameMs_ > 0 ? 1000.0 / frameMs_ : 0.0,
                renderer_->lastFrame().residentStacks, static_cast<double>(renderer_->lastFrame().textureBytes) / 1e6,
                glRenderer_.c_str());
    ImGui::End();
    ImGui::PopStyleVar();
}

}  // namespace vol::viewer
