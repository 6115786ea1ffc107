#pragma once
// Where the GUI's named widgets were drawn (scripts and tests click them by name).
#include <map>
#include <optional>
#include <string>

namespace vol::viewer {

struct Rect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // window pixels, top left origin
    float cx() const { return 0.5f * (x0 + x1); }
    float cy() const { return 0.5f * (y0 + y1); }
    bool contains(float x, float y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

/// The widgets of the last frame, and those of the frame being built.
class WidgetMap {
public:
    /// Where the widget just drawn (ImGui's last item) lies, under `id`, in the frame being built.
    void remember(const std::string& id);
    /// A region that is no ImGui item (a window's title bar), under `id`.
    void rememberRect(const std::string& id, const Rect& r) { next_[id] = r; }
    /// Where a widget was drawn in the last frame.
    std::optional<Rect> find(const std::string& id) const;
    void beginFrame() { next_.clear(); }
    void endFrame() { shown_ = next_; }

private:
    std::map<std::string, Rect> shown_, next_;
};

}  // namespace vol::viewer
