#include "widgets.h"

#include <imgui.h>

namespace vol::viewer {

void WidgetMap::remember(const std::string& id) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    next_[id] = {a.x, a.y, b.x, b.y};
}

std::optional<Rect> WidgetMap::find(const std::string& id) const {
    const auto it = shown_.find(id);
    if (it == shown_.end()) return std::nullopt;
    return it->second;
}

}  // namespace vol::viewer
