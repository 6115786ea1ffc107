#pragma once
// The sidebar's panels that hold state of their own (the mapping panel's chosen dimension and
// histograms, the preferences' projection, the Run panel's mapping file), and those drawn from the
// viewer's state alone (legend, selection and preview, help).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "settings.h"
#include "widgets.h"
#include "vol/data/table.h"
#include "vol/scene/camera/camera.h"

namespace vol::viewer {

class App;
class PreviewGlyph;
class Selection;
class Sound;
class ViewState;

/// "Data and features" and "Glyph types": dimensions on the left (each with its histogram), the glyph
/// type's features on the right, a line from each dimension to the features it drives (DESIGN 7).
class MappingPanel {
public:
    /// The histograms of a new table's columns; the chosen dimension kept where the table has it.
    void setTable(const Table& table);
    std::size_t chosen() const { return chosen_; }
    void choose(std::size_t column) { chosen_ = column; }
    /// What the panel last said of the chosen dimension (columnDetail), "" before the first frame.
    const std::string& chosenDetail() const { return chosenDetail_; }
    void draw(App& app, WidgetMap& widgets);
    void drawGlyphTypes(App& app, WidgetMap& widgets);

private:
    std::vector<std::array<float, 24>> histograms_;  // per column, normalized counts
    std::size_t chosen_ = 0;
    std::string chosenDetail_;
};

/// "Preferences": every control edits the panels' settings (applied at once while live remap is on,
/// else on Run); the projection is the camera's, at once.
class PreferencesPanel {
public:
    void followCamera(const Camera& camera) { projection_ = camera.projection == Projection::Orthographic ? 0 : 1; }
    /// generated: the source is the 2sphere generator (records generated, not the first N).
    void draw(Settings& edit, Camera& camera, bool generated, const Sound& sound, bool soundUnmapped, WidgetMap& widgets);

private:
    void drawSound(Settings& edit, const Sound& sound, bool soundUnmapped, WidgetMap& widgets);
    void drawPicture(ScenePreferences& prefs, WidgetMap& widgets);  // background, rim, clustering far regions
    int projection_ = 0;
    float autoClusterGlyphsPerPixel_ = 0.5f;  // automatic clustering's threshold, kept while it is off
};

/// What the Run panel asks of the viewer beyond the view's modes and the mapping file.
struct RunActions {
    bool resetCamera = false, screenshot = false, record = false;
};

/// "Run": reslice, hold navigation, orbit, reset the camera, a screenshot, the mapping file.
class RunPanel {
public:
    RunActions draw(App& app, ViewState& view, WidgetMap& widgets);

private:
    std::string mappingPath_ = "mapping.json";
};

/// "Legend": each mapped feature, its dimension and range (or constant), colour ramps.
void drawLegendPanel(const Mapping& mapping, const ScenePreferences& prefs, const Table& table, const audio::SoundSettings& tone);
/// "Selection and preview": the preview (dragged to turn it) and the selected glyph's record.
void drawSelectionPanel(PreviewGlyph& preview, const Selection& selection, const Camera& camera, WidgetMap& widgets);
/// The help window over the 3D view (F1); `open` false once closed.
void drawHelp(float sidebarWidth, bool& open, WidgetMap& widgets);

}  // namespace vol::viewer
