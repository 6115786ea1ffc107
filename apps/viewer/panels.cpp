#include "panels.h"

#include <fmt/format.h>
#include <imgui.h>
#include <imgui_internal.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "app.h"
#include "column_text.h"
#include "preview.h"
#include "selection.h"
#include "view_state.h"
#include "vol/data/normalize.h"
#include "vol/data/time.h"

namespace vol::viewer {

namespace {

ImTextureID textureId(unsigned texture) { return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture)); }

// A tooltip that wraps at about 60 characters (a category list can be long).
void wrappedTooltip(const std::string& text) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

// The text cut to fit `width` pixels, with "..." where it was cut (at a UTF-8 character's start).
std::string fitText(const std::string& text, float width) {
    if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
    auto cut = [&](std::size_t n) {
        while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
        return text.substr(0, n) + "...";
    };
    std::size_t lo = 0, hi = text.size();  // cut(lo) fits (or lo is 0), cut(hi) does not
    while (hi - lo > 1) {
        const std::size_t mid = (lo + hi) / 2;
        (ImGui::CalcTextSize(cut(mid).c_str()).x <= width ? lo : hi) = mid;
    }
    return cut(lo);
}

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

}  // namespace

// ---- data and features, glyph types ----

void MappingPanel::setTable(const Table& table) {
    const NormalizedTable normalized(table);
    histograms_.assign(table.columnCount(), {});
    for (std::size_t c = 0; c < table.columnCount(); ++c) {
        auto& h = histograms_[c];
        for (float v : normalized.column(c))
            if (v == v) h[std::min<std::size_t>(h.size() - 1, static_cast<std::size_t>(v * h.size()))] += 1.0f;
        const float peak = *std::max_element(h.begin(), h.end());
        if (peak > 0)
            for (float& x : h) x /= peak;
    }
    if (chosen_ >= table.columnCount()) chosen_ = 0;
}

void MappingPanel::draw(App& app, WidgetMap& widgets) {
    const Table& table = app.table();
    const Mapping& mapping = app.mapping();
    // The chosen dimension in full (its whole name, categories by name with their counts, dates as dates) on
    // one line, cut with "..." where it is longer and then whole in its tooltip.
    constexpr const char* kHint = "click a dimension, then a feature; right-click a feature unmaps it";
    if (chosen_ < table.columnCount()) {
        chosenDetail_ = columnDetail(table.column(chosen_));
        const std::string line = fitText(chosenDetail_, ImGui::GetContentRegionAvail().x);
        ImGui::TextUnformatted(line.c_str());
        widgets.remember("dim-detail");
        if (ImGui::IsItemHovered()) wrappedTooltip(chosenDetail_ + "\n" + kHint);
    } else {
        ImGui::TextDisabled("%s", kHint);
    }
    const GlyphType& type = mapping.type();
    const auto features = type.features();
    const std::size_t rows = std::max(table.columnCount(), features.size());
    std::map<std::size_t, Rect> dimRects;
    std::map<Feature, Rect> featureRects;
    // Feature buttons wide enough for the longest name ("texture_orientation").
    float featureWidth = 115.0f;
    for (const FeatureSpec& s : features)
        featureWidth = std::max(featureWidth, ImGui::CalcTextSize(std::string(featureName(s.feature)).c_str()).x + 2.0f * ImGui::GetStyle().FramePadding.x);
    // Dimension buttons as wide as the longest name needs (up to what leaves the histogram and a short
    // range beside them), so that names are read whole; a longer one is cut and its tooltip has it all.
    constexpr float kDimensionsWidth = 262.0f, kHistogramWidth = 40.0f, kSummaryWidth = 66.0f;
    const float pad = 2.0f * ImGui::GetStyle().FramePadding.x, gap = ImGui::GetStyle().ItemSpacing.x;
    float dimWidth = 64.0f;
    for (const Column& col : table.columns()) dimWidth = std::max(dimWidth, ImGui::CalcTextSize(col.name.c_str()).x + pad);
    dimWidth = std::min(dimWidth, kDimensionsWidth - kHistogramWidth - kSummaryWidth - 2.0f * gap);
    ImGui::PushStyleVar(ImGuiStyleVar_CellPadding, ImVec2(4, 1));  // tight rows: the preview stays in sight at 800 px high
    if (ImGui::BeginTable("mapping", 3, ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableSetupColumn("dimensions", ImGuiTableColumnFlags_WidthFixed, kDimensionsWidth);
        ImGui::TableSetupColumn("gap", ImGuiTableColumnFlags_WidthFixed, 30.0f);
        ImGui::TableSetupColumn("features", ImGuiTableColumnFlags_WidthFixed, featureWidth + 5.0f);
        for (std::size_t r = 0; r < rows; ++r) {
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            if (r < table.columnCount()) {
                const Column& col = table.column(r);
                ImGui::PushID(static_cast<int>(r));
                const bool chosen = r == chosen_;
                if (chosen) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.85f, 0.55f, 0.10f, 1.0f));
                if (ImGui::Button(col.name.c_str(), ImVec2(dimWidth, 0))) chosen_ = r;
                if (chosen) ImGui::PopStyleColor();
                widgets.remember("dim:" + col.name);
                const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
                const std::string summary = columnSummary(col);
                if (ImGui::IsItemHovered()) wrappedTooltip(columnDetail(col) + "\nclick, then click a feature to map it");
                ImGui::SameLine();
                ImGui::PlotHistogram("##h", histograms_[r].data(), static_cast<int>(histograms_[r].size()), 0, nullptr, 0.0f, 1.0f,
                                     ImVec2(kHistogramWidth, ImGui::GetFrameHeight()));
                ImGui::SameLine();
                ImGui::TextDisabled("%s", summary.c_str());
                dimRects[r] = {a.x, a.y, b.x, b.y};
                ImGui::PopID();
            }
            ImGui::TableSetColumnIndex(2);
            if (r < features.size()) {
                const Feature f = features[r].feature;
                const Binding& bnd = mapping.binding(f);
                const std::string name(featureName(f));
                ImGui::PushID(static_cast<int>(100 + r));
                const bool mapped = bnd.kind == Binding::Kind::Dimension;
                if (mapped) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.20f, 0.45f, 0.30f, 1.0f));
                if (ImGui::Button(name.c_str(), ImVec2(featureWidth, 0))) app.mapFeature(f);
                if (mapped) ImGui::PopStyleColor();
                if (ImGui::IsItemClicked(ImGuiMouseButton_Right)) app.unmapFeature(f);
                widgets.remember("feature:" + name);
                if (ImGui::IsItemHovered())
                    ImGui::SetTooltip("%s: %s", name.c_str(),
                                      bnd.kind == Binding::Kind::Dimension ? table.column(bnd.column).name.c_str()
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
        const Binding& b = app.mapping().binding(f);
        if (b.kind != Binding::Kind::Dimension || !dimRects.count(b.column)) continue;
        const Rect& dr = dimRects[b.column];
        const ImVec2 p0(dr.x0 + 262, dr.cy()), p1(fr.x0, fr.cy());
        dl->AddBezierCubic(p0, ImVec2(p0.x + 25, p0.y), ImVec2(p1.x - 25, p1.y), p1, dimensionColour(b.column), 1.5f);
    }
}

void MappingPanel::drawGlyphTypes(App& app, WidgetMap& widgets) {
    for (const GlyphType* t : glyphTypes()) {
        const std::string name(t->name());
        if (ImGui::RadioButton(name.c_str(), &app.mapping().type() == t)) app.setGlyphType(*t);
        widgets.remember("glyph:" + name);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(t->description()).c_str());
        ImGui::SameLine();
    }
    ImGui::NewLine();
    if (ImGui::Button("Default mapping")) app.setMapping(defaultMapping(app.mapping().type(), app.table()));
    widgets.remember("button:default-mapping");
    ImGui::SameLine();
    if (ImGui::Button("Suggest")) app.suggestMapping();
    widgets.remember("button:suggest");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the strongest features (position > colour > size > shape > texture) for the most telling dimensions "
                          "(spread, distinct values, missing share; near-duplicates passed over)");
    for (const std::string& line : app.suggestionReasons()) ImGui::TextWrapped("%s", line.c_str());
}

// ---- selection and preview, legend ----

void drawSelectionPanel(PreviewGlyph& preview, const Selection& selection, const Camera& camera, WidgetMap& widgets) {
    ImGui::Image(textureId(preview.texture()), ImVec2(kPreviewSize, kPreviewSize), ImVec2(0, 1), ImVec2(1, 0));
    widgets.remember("preview");
    // Dragging on the preview turns its glyph (seed 12.6: the chosen glyph can be rotated), the wheel zooms
    // it, a right or Shift drag moves it; a right-click faces it like the main view again, unzoomed.
    const ImVec2 pmin = ImGui::GetItemRectMin(), pmax = ImGui::GetItemRectMax();
    ImGui::SetCursorScreenPos(pmin);
    ImGui::InvisibleButton("preview-drag", ImVec2(pmax.x - pmin.x, pmax.y - pmin.y),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemHovered()) {
        ImGui::SetItemUsingMouseWheel();  // the wheel zooms the preview, not the panel
        ImGui::SetTooltip("drag: turn the glyph; wheel: zoom; right or Shift drag: move it; right-click: face the main view");
        if (io.MouseWheel != 0.0f) preview.zoomBy(std::pow(1.25f, io.MouseWheel));
        if (ImGui::IsMouseReleased(ImGuiMouseButton_Right) && io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Right] < 9.0f)
            preview.reset(camera.elevation);
    }
    const bool moved = io.MouseDelta.x != 0 || io.MouseDelta.y != 0;
    if (ImGui::IsItemActive() && moved) {
        if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || (io.KeyShift && ImGui::IsMouseDragging(ImGuiMouseButton_Left)))
            preview.pan(io.MouseDelta.x, io.MouseDelta.y);
        else if (ImGui::IsMouseDragging(ImGuiMouseButton_Left))
            preview.turn(-0.6f * io.MouseDelta.x, 0.6f * io.MouseDelta.y, camera.elevation);
    }
    ImGui::SameLine();
    ImGui::BeginGroup();
    if (selection.detail().empty())
        ImGui::TextWrapped("Click a glyph in the 3D view to see its record. The preview shows %s.", selection.glyph() ? "it" : "the first record");
    else ImGui::TextUnformatted(selection.detail().c_str());
    ImGui::EndGroup();
}

void drawLegendPanel(const Mapping& mapping, const ScenePreferences& prefs, const Table& table, const audio::SoundSettings& tone) {
    const GlyphType& type = mapping.type();
    for (const FeatureSpec& s : type.features()) {
        const Binding& b = mapping.binding(s.feature);
        if (b.kind == Binding::Kind::Default) continue;
        if (isColourFeature(s.feature)) {
            const Rgb hue = prefs.colours.mode == ColourMode::Viridis ? viridis(1.0f) : prefs.colours.hues[index(s.feature)];
            ImDrawList* dl = ImGui::GetWindowDrawList();
            const ImVec2 p = ImGui::GetCursorScreenPos();
            const float h = ImGui::GetTextLineHeight();
            dl->AddRectFilledMultiColor(p, ImVec2(p.x + 60, p.y + h), colourOf({kBaseGrey, kBaseGrey, kBaseGrey}), colourOf(hue),
                                        colourOf(hue), colourOf({kBaseGrey, kBaseGrey, kBaseGrey}));
            ImGui::Dummy(ImVec2(60, h));
            ImGui::SameLine();
        }
        if (b.kind == Binding::Kind::Dimension) {
            const Column& c = table.column(b.column);
            const auto r = c.range();
            ImGui::Text("%s <- %s  [%s .. %s]", std::string(featureName(s.feature)).c_str(), c.name.c_str(),
                        r ? formatValue(r->first).c_str() : "-", r ? formatValue(r->second).c_str() : "-");
        } else {
            ImGui::Text("%s = %.3g", std::string(featureName(s.feature)).c_str(), b.constant);
        }
    }
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("transparency: opacity 1 - 0.85 v; size 0.5x..1.5x; pose (tilt) 0..90 deg, heading 0..360 deg, "
                       "spin 0..90 deg; sound: pitch %.0f..%.0f Hz", tone.lowHz, audio::toneFrequency(1.0f, tone));
    ImGui::PopStyleColor();
}

// ---- run, help ----

RunActions RunPanel::draw(App& app, ViewState& view, WidgetMap& widgets) {
    RunActions asked;
    if (ImGui::Button("Reslice HD (R)")) view.reslice();
    widgets.remember("button:hd");
    ImGui::SameLine();
    bool hold = view.holdingNavigation();
    if (ImGui::Checkbox("hold navigation (N)", &hold)) view.holdNavigation(hold);
    widgets.remember("button:hold-nav");
    ImGui::SameLine();
    ImGui::Checkbox("orbit", &view.orbiting());
    widgets.remember("button:orbit");
    if (ImGui::Button("Reset camera (H)")) asked.resetCamera = true;
    ImGui::SameLine();
    if (ImGui::Button("Screenshot (P)")) asked.screenshot = true;
    widgets.remember("button:screenshot");
    ImGui::SameLine();
    if (ImGui::Button(app.recording() ? fmt::format("Stop recording ({} frames)###record", app.recordedFrames()).c_str() : "Record###record"))
        asked.record = true;
    widgets.remember("button:record");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("record the 3D view into an MP4 film (30 frames a second) in the screenshot folder; again to stop");
    ImGui::SetNextItemWidth(220);
    ImGui::InputText("##mappingpath", &mappingPath_);
    widgets.remember("input:mapping-path");
    ImGui::SameLine();
    // Runs a mapping file action, leaving its outcome (or its error) in the message line.
    auto mappingFile = [&](const char* done, const auto& action) {
        try {
            action();
            app.report(done + mappingPath_, false);
        } catch (const std::exception& e) {
            app.report(e.what(), true);
        }
    };
    if (ImGui::Button("Save")) mappingFile("saved ", [&] { app.saveMapping(mappingPath_); });
    widgets.remember("button:save-mapping");
    ImGui::SameLine();
    if (ImGui::Button("Load")) mappingFile("loaded ", [&] { app.loadMapping(mappingPath_); });
    widgets.remember("button:load-mapping");
    if (!app.message().empty()) ImGui::TextWrapped("%s", app.message().c_str());
    ImGui::TextDisabled("mouse: left orbit, right/middle pan, wheel dolly, click picks;\nkeys: WASD QE fly, arrows orbit, "
                        "R reslice, N navigation, V projection, P screenshot,\nCtrl+Z undo, Ctrl+Y redo, F1 help, Esc quits");
    return asked;
}

void drawHelp(float sidebarWidth, bool& open, WidgetMap& widgets) {
    // Over the 3D view, until F1, its button or the window's close box.
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(sidebarWidth + 0.5f * (io.DisplaySize.x - sidebarWidth), 0.45f * io.DisplaySize.y),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.92f);
    if (ImGui::Begin("Help: keys and mouse", &open, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                                                        ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove)) {
        widgets.remember("help");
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
}

}  // namespace vol::viewer
