// The viewer's panels as movable windows (panel_layout.h; seed 15: a freely movable toolbar): each
// docked in the left or right column (the sidebar is the Run bar's), floating as its own window, or
// hidden; a header's float button or a drag of it detaches a panel, a floating one let go near an edge
// docks there, the Panels menu of the Run bar hides, shows and docks them. Dear ImGui 1.86 has no
// docking: the columns are plain windows placed by the layout.
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_internal.h>  // BringWindowToDisplayBack: the columns under the floating panels

#include <algorithm>
#include <iostream>

#include "app.h"

namespace vol::viewer {

namespace {

constexpr PanelId kOrder[kPanelCount] = {PanelId::Time,      PanelId::Source, PanelId::Data,        PanelId::Glyphs, PanelId::Selection,
                                         PanelId::Find,      PanelId::Legend, PanelId::Preferences, PanelId::Run,    PanelId::Linked};

bool openByDefault(PanelId id) {
    return id == PanelId::Time || id == PanelId::Data || id == PanelId::Glyphs || id == PanelId::Selection || id == PanelId::Run;
}

std::string keyOf(PanelId id) { return std::string(panelKey(id)); }

}  // namespace

bool App::panelPresent(PanelId id) const { return id != PanelId::Time || player_.active() || !player_.error().empty(); }

void App::drawPanels() {
    drawColumn(layout_.sidebarPlace());
    const PanelPlace other = layout_.sidebarRight ? PanelPlace::Left : PanelPlace::Right;
    if (layout_.sidebarRight ? frameLayout_.left : frameLayout_.right) drawColumn(other);
    for (const PanelId id : kOrder)
        if (layout_[id].place == PanelPlace::Floating && panelPresent(id)) drawFloatingPanel(id);
}

void App::drawColumn(PanelPlace side) {
    const bool sidebar = side == layout_.sidebarPlace();
    const Rect r = sidebar ? frameLayout_.sidebar : side == PanelPlace::Left ? *frameLayout_.left : *frameLayout_.right;
    ImGui::SetNextWindowPos(ImVec2(r.x0, r.y0));
    ImGui::SetNextWindowSize(ImVec2(r.x1 - r.x0, r.y1 - r.y0));
    const char* name = sidebar ? "Volumetrics" : side == PanelPlace::Left ? "Volumetrics (left)" : "Volumetrics (right)";
    ImGui::Begin(name, nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                    (frameLayout_.strip && sidebar ? ImGuiWindowFlags_NoTitleBar : 0));
    ImGui::BringWindowToDisplayBack(ImGui::GetCurrentWindow());  // the floating panels stay over the columns
    if (sidebar) drawRunBar();
    for (const PanelId id : kOrder)
        if (layout_[id].place == side && panelPresent(id) && drawDockedHeader(id)) drawPanelBody(id);
    ImGui::End();
}

// A docked panel's header: folds it; its float button (or a drag of the header) detaches it.
bool App::drawDockedHeader(PanelId id) {
    const std::string title(panelTitle(id));
    const bool shown = ImGui::CollapsingHeader(title.c_str(), ImGuiTreeNodeFlags_AllowItemOverlap | (openByDefault(id) ? ImGuiTreeNodeFlags_DefaultOpen : 0));
    widgets_.remember("header:" + keyOf(id));
    const ImVec2 headerMin = ImGui::GetItemRectMin();
    const bool dragged = ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 12.0f);
    ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - 56.0f);
    ImGui::PushID(title.c_str());
    const bool floated = ImGui::SmallButton("float");
    ImGui::PopID();
    widgets_.remember("panel-float:" + keyOf(id));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("detach this panel into a window of its own (or drag its header)");
    if (floated || dragged) {
        const ImVec2 m = ImGui::GetIO().MousePos;
        setPanelPlace(id, PanelPlace::Floating, dragged ? std::pair{m.x - 40.0f, m.y - 10.0f} : std::pair{headerMin.x + 480.0f, headerMin.y});
    }
    return shown && !floated && !dragged;
}

void App::drawFloatingPanel(PanelId id) {
    PanelState& s = layout_[id];
    const std::size_t i = static_cast<std::size_t>(id);
    const ImGuiIO& io = ImGui::GetIO();
    if (placePanel_[i]) {  // where the layout says: at start, or set by a script or the menu
        // kept on the screen: at least its title bar's start in sight
        s.x = std::clamp(s.x, 0.0f, std::max(0.0f, io.DisplaySize.x - 80.0f)), s.y = std::clamp(s.y, 0.0f, std::max(0.0f, io.DisplaySize.y - 40.0f));
        ImGui::SetNextWindowPos(ImVec2(s.x, s.y), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(s.w, s.h), ImGuiCond_Always);
        placePanel_[i] = false;
    }
    ImGui::SetNextWindowBgAlpha(1.0f);  // opaque: the view's picture not read through it
    bool open = true;
    const std::string title = fmt::format("{}###panel-{}", panelTitle(id), panelKey(id));
    ImGui::Begin(title.c_str(), &open, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    widgets_.rememberRect("panel-title:" + keyOf(id), Rect{pos.x, pos.y, pos.x + size.x, pos.y + ImGui::GetFrameHeight()});
    const bool dock = ImGui::SmallButton("dock");
    widgets_.remember("panel-dock:" + keyOf(id));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("back into the sidebar (or let the window go near the left or right edge)");
    ImGui::SameLine();
    const bool hide = ImGui::SmallButton("hide");
    widgets_.remember("panel-hide:" + keyOf(id));
    drawPanelBody(id);
    ImGui::End();
    if (pos.x != s.x || pos.y != s.y || size.x != s.w || size.y != s.h) {  // dragged or resized by the user
        s.x = pos.x, s.y = pos.y, s.w = size.x, s.h = size.y;
        panelMoving_[i] = true;
    }
    if (panelMoving_[i] && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {  // let go: near an edge it docks there
        panelMoving_[i] = false;
        layout_.release(id, io.DisplaySize.x);
        layoutChanged();
    }
    if (dock) setPanelPlace(id, layout_.sidebarPlace());
    else if (hide || !open) setPanelPlace(id, PanelPlace::Hidden);
}

void App::drawPanelBody(PanelId id) {
    switch (id) {
        case PanelId::Time:
            if (player_.draw(time_, widgets_)) rebuildInstances();
            break;
        case PanelId::Source:
            if (const auto spec = data_.draw(table_, options_.source, applied_.records, widgets_)) beginOpen(*spec);
            break;
        case PanelId::Data: mappingPanel_.draw(*this, widgets_); break;
        case PanelId::Glyphs: mappingPanel_.drawGlyphTypes(*this, widgets_); break;
        case PanelId::Selection: drawSelectionPanel(preview_, selection_, camera_, widgets_); break;
        case PanelId::Find: filter_.draw(*this, options_, widgets_); break;
        case PanelId::Legend: drawLegendPanel(applied_.mapping, scene_.prefs, table_, applied_.tone); break;
        case PanelId::Preferences:
            preferencesPanel_.draw(history_.edit(), camera_, isGenerator(options_.source.data), sound_,
                                   applied_.mapping.binding(Feature::Sound).kind == Binding::Kind::Default, widgets_);
            break;
        case PanelId::Run: {
            const RunActions asked = runPanel_.draw(*this, view_, widgets_);
            if (asked.resetCamera) camera_ = homeCamera();
            if (asked.screenshot) nextScreenshot();
            if (asked.record) toggleRecording();
            break;
        }
        case PanelId::Linked: linked_.draw(*this, widgets_); break;
    }
}

// The Run bar's Panels menu: each panel shown or hidden, docked left or right, or floating; the sidebar's side.
void App::drawPanelsMenu() {
    if (ImGui::Button("Panels")) ImGui::OpenPopup("panels-menu");
    widgets_.remember("button:panels");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("show, hide, float or dock the panels; the sidebar's side");
    if (!ImGui::BeginPopup("panels-menu")) return;
    for (const PanelId id : kOrder) {
        if (!panelPresent(id)) continue;
        ImGui::PushID(static_cast<int>(id));
        const PanelPlace place = layout_[id].place;
        bool shown = place != PanelPlace::Hidden;
        if (ImGui::Checkbox(std::string(panelTitle(id)).c_str(), &shown)) setPanelPlace(id, shown ? layout_[id].restore : PanelPlace::Hidden);
        widgets_.remember("panel-shown:" + keyOf(id));
        for (const PanelPlace p : {PanelPlace::Left, PanelPlace::Right, PanelPlace::Floating}) {
            ImGui::SameLine(p == PanelPlace::Left ? 200.0f : 0.0f);
            if (ImGui::RadioButton(std::string(placeName(p)).c_str(), place == p)) setPanelPlace(id, p);
            widgets_.remember(fmt::format("panel-{}:{}", placeName(p), panelKey(id)));
        }
        ImGui::PopID();
    }
    ImGui::Separator();
    bool right = layout_.sidebarRight;
    if (ImGui::Checkbox("sidebar on the right", &right)) setSidebarRight(right);
    widgets_.remember("button:sidebar-right");
    if (ImGui::Button("Reset layout")) resetPanels();
    widgets_.remember("button:reset-panels");
    ImGui::EndPopup();
}

void App::setPanelPlace(PanelId id, PanelPlace place, std::optional<std::pair<float, float>> at) {
    const std::size_t i = static_cast<std::size_t>(id);
    switch (place) {
        case PanelPlace::Left:
        case PanelPlace::Right: layout_.dock(id, place); break;
        case PanelPlace::Hidden: layout_.hide(id); break;
        case PanelPlace::Floating: {
            const PanelState& s = layout_[id];
            const auto [x, y] = at.value_or(std::pair{s.x, s.y});
            layout_.floatAt(id, x, y);
            placePanel_[i] = true;
            break;
        }
    }
    panelMoving_[i] = false;
    layoutChanged();
}

void App::setSidebarRight(bool right) {
    if (layout_.sidebarRight == right) return;
    layout_.sidebarRight = right;
    for (PanelState& s : layout_.panels) {  // the sidebar's panels go with it, the other column's to the other side
        if (s.place == PanelPlace::Left || s.place == PanelPlace::Right) s.place = s.place == PanelPlace::Left ? PanelPlace::Right : PanelPlace::Left;
        if (s.restore == PanelPlace::Left || s.restore == PanelPlace::Right) s.restore = s.restore == PanelPlace::Left ? PanelPlace::Right : PanelPlace::Left;
    }
    layoutChanged();
}

void App::resetPanels() {
    layout_ = PanelLayout{};
    layoutChanged();
}

void App::layoutChanged() {
    for (std::size_t i = 0; i < kPanelCount; ++i)
        if (layout_.panels[i].place == PanelPlace::Floating && !panelMoving_[i]) placePanel_[i] = true;
    layoutDirty_ = true;
}

void App::saveLayoutFile() {
    layoutDirty_ = false;
    if (options_.layoutFile.empty()) return;
    try {
        saveLayout(options_.layoutFile, layout_);
    } catch (const std::exception& e) {
        report(fmt::format("the panel layout was not kept: {}", e.what()), true);
    }
}

void App::loadLayoutFile() {
    if (options_.layoutFile.empty() || !std::filesystem::exists(options_.layoutFile)) return;  // none yet: the default
    try {
        layout_ = loadLayout(options_.layoutFile);
    } catch (const std::exception& e) {  // a corrupt or hostile file: refused, the default layout used (and kept the file as it is)
        const std::string text = fmt::format("{} (the default panel layout is used)", e.what());
        std::cerr << "volumetrics view: " << text << "\n";
        report(text, true);
        layout_ = PanelLayout{};
        options_.layoutFile.clear();  // not written over: the user may want to look at it
        return;
    }
    for (std::size_t i = 0; i < kPanelCount; ++i) placePanel_[i] = layout_.panels[i].place == PanelPlace::Floating;
}

}  // namespace vol::viewer
