#pragma once
// Where the viewer's panels lie (seed 15: a freely movable toolbar), without ImGui: each panel docked in
// the left or the right column, floating as a window of its own, or hidden; the Run bar's column (the
// sidebar) on one side; the columns and the 3D view arranged from them; the layout written to and read
// from a small text file (remembered between runs). The default is the one sidebar on the left with
// every panel in its place.
#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "widgets.h"

namespace vol::viewer {

/// The sidebar's panels, in their order there.
enum class PanelId { Time, Source, Data, Glyphs, Selection, Find, Legend, Preferences, Run, Linked };
inline constexpr std::size_t kPanelCount = 10;
enum class PanelPlace { Left, Right, Floating, Hidden };

/// The panel's short name (scripts, the layout file, widget ids "header:NAME"), and its title.
std::string_view panelKey(PanelId id);
std::string_view panelTitle(PanelId id);
std::optional<PanelId> parsePanel(std::string_view key);
std::string_view placeName(PanelPlace p);

struct PanelState {
    PanelPlace place = PanelPlace::Left;
    PanelPlace restore = PanelPlace::Left;  // where a hidden panel comes back (shown again)
    float x = 480, y = 40, w = 420, h = 420;  // the floating window (window pixels)
    bool operator==(const PanelState&) const = default;
};

/// The columns and the 3D view of one frame. A column with no panel docked has no width; the sidebar's
/// column with none becomes a strip along the top holding only the Run bar.
struct PanelFrame {
    std::optional<Rect> left, right;  // the docked columns
    Rect sidebar;                     // where the Run bar's window lies (a column or the top strip)
    bool strip = false;               // the sidebar is the top strip
    Rect view;                        // what the columns leave to the 3D view
};

struct PanelLayout {
    std::array<PanelState, kPanelCount> panels{};
    bool sidebarRight = false;  // the Run bar's column on the right

    static constexpr float kColumnWidth = 470.0f, kStripHeight = 64.0f, kSnap = 40.0f;

    PanelState& operator[](PanelId id) { return panels[static_cast<std::size_t>(id)]; }
    const PanelState& operator[](PanelId id) const { return panels[static_cast<std::size_t>(id)]; }
    PanelPlace sidebarPlace() const { return sidebarRight ? PanelPlace::Right : PanelPlace::Left; }

    void dock(PanelId id, PanelPlace side);  // Left or Right
    void floatAt(PanelId id, float x, float y);
    void hide(PanelId id);
    void show(PanelId id);
    /// A floating window let go at (x, w) in a window `width` wide: docked to the column of the edge it
    /// was released near (within kSnap pixels, or over a docked column), else left floating.
    void release(PanelId id, float width);
    /// `present`: the panels there are this frame (the Time panel only with an animation).
    PanelFrame arrange(float width, float height, float statusHeight, const std::array<bool, kPanelCount>& present) const;
    bool operator==(const PanelLayout&) const = default;
};

/// The layout as text ("volumetrics-panels 1", then "sidebar left|right" and one line per panel:
/// "panel NAME left|right", "panel NAME float X Y W H" or "panel NAME hidden left|right|float [X Y W H]"),
/// and back; comments (#) and blank lines are skipped. @throws InputError naming `where` and the line for anything else.
std::string writeLayout(const PanelLayout& layout);
PanelLayout parseLayout(std::string_view text, const std::string& where);
/// Reads a layout file (a regular file of at most 64 KiB). @throws InputError naming the file.
PanelLayout loadLayout(const std::filesystem::path& path);
/// Writes it atomically (a folder made if missing; never over what is not a regular file). @throws on failure.
void saveLayout(const std::filesystem::path& path, const PanelLayout& layout);
/// Where a windowed viewer keeps its layout: $XDG_CONFIG_HOME/volumetrics/panels.layout, else
/// ~/.config/volumetrics/panels.layout ("" when neither is set).
std::filesystem::path defaultLayoutPath();

}  // namespace vol::viewer
