#pragma once
// The viewer's state and GUI, independent of the window system: it builds the ImGui panels of one
// frame (between ImGui::NewFrame and ImGui::Render) and draws the 3D view into its own framebuffer,
// shown as an ImGui image. The GLFW loop (run_glfw.cpp) and the headless loop (headless.cpp) drive it.
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "data_panel.h"
#include "find_panel.h"
#include "linked_views.h"
#include "panel_layout.h"
#include "panels.h"
#include "preview.h"
#include "recorder.h"
#include "selection.h"
#include "settings.h"
#include "sound.h"
#include "time_panel.h"
#include "view_state.h"
#include "viewer.h"
#include "widgets.h"
#include "vol/data/table.h"
#include "vol/mapping/mapping.h"
#include "vol/scene/frame/glyph_resources.h"
#include "vol/scene/picking.h"

namespace vol::viewer {

class RemoteLink;

// Key codes: GLFW's (printable keys are their upper-case ASCII code), as the GLFW ImGui backend
// fills io.KeysDown; the headless loop and scripts use the same numbers.
namespace key {
inline constexpr int Space = 32, A = 'A', B = 'B', D = 'D', E = 'E', H = 'H', L = 'L', N = 'N', P = 'P', Q = 'Q', R = 'R', S = 'S',
                     V = 'V', W = 'W', Y = 'Y', Z = 'Z', Escape = 256, Right = 262, Left = 263, Down = 264, Up = 265,
                     Home = 268, F1 = 290, F12 = 301;
}

/// The keys and mouse actions the help overlay lists (F1), one "keys: action" line each.
std::vector<std::string> helpLines();

class App {
public:
    /// Loads the data and builds the scene; needs a current OpenGL 4.3 context and an ImGui context.
    /// @throws InputError for a bad source or mapping file.
    explicit App(const ViewerOptions& options);
    ~App();

    /// Builds this frame's panels and, when something changed, redraws the 3D view.
    void frame();
    bool quitRequested() const { return quit_; }
    /// Whether frames should keep coming (motion, a pending HD reslice, orbiting); else the loop may wait for events.
    bool busy() const;
    /// A mouse button is held on a panel's widget (a brush in the linked views, a slider), not on the 3D view.
    bool panelHoldsMouse() const;
    /// A screenshot asked for this frame (key P / F12, the Run panel, a script): where to write the window.
    std::optional<std::filesystem::path> takeScreenshotRequest();
    void requestScreenshot(const std::filesystem::path& path) { screenshotRequest_ = path; }
    /// Writes a screenshot the loop took. A failure (the folder gone, the disk full) is said in the status
    /// bar and the Run panel, and the viewer goes on; returns the error, "" when written.
    std::string saveScreenshot(const std::filesystem::path& path, const RgbaImage& image);
    /// Records the 3D view into an MP4 film (recorder.h) until stopRecording(); `where` names the request
    /// in messages. Returns the error ("" when started), also said in the status bar.
    std::string startRecording(const std::filesystem::path& path, const std::string& where = "record");
    /// Finishes the film; returns the error, "" when written (said in the Run panel).
    std::string stopRecording();
    bool recording() const { return recorder_.recording(); }
    int recordedFrames() const { return recorder_.frames(); }
    /// What the status bar says of the last action that failed ("" when none).
    std::string statusAlert() const { return messageIsError_ ? message_ : std::string(); }
    /// The last action's result, shown in the Run panel (an error also in the status bar).
    const std::string& message() const { return message_; }
    void report(std::string text, bool error) { message_ = std::move(text), messageIsError_ = error; }

    // ---- queries (status bar, scripts, tests) ----
    const Table& table() const { return table_; }
    /// The mapping the panels show and edit; appliedMapping(): the one the 3D view draws (the same while
    /// live remap is on).
    const Mapping& mapping() const { return history_.edited().mapping; }
    const Mapping& appliedMapping() const { return applied_.mapping; }
    const Settings& settings() const { return history_.edited(); }
    /// The settings the 3D view draws.
    const Settings& appliedSettings() const { return applied_; }
    /// Whether edits wait for Run (live remap off and something changed).
    bool pending() const { return !(history_.edited() == applied_); }
    bool liveRemap() const { return history_.live(); }
    std::size_t undoDepth() const { return history_.undoDepth(); }
    std::size_t redoDepth() const { return history_.redoDepth(); }
    bool helpShown() const { return help_; }
    /// The preview of one glyph as last drawn, and its turn (degrees) against the main camera.
    RgbaImage previewImage() const { return preview_.image(); }
    float previewAzimuth() const { return preview_.azimuth(); }
    float previewElevation() const { return preview_.elevation(); }
    float previewZoom() const { return preview_.zoom(); }
    float previewPanX() const { return preview_.panX(); }
    float previewPanY() const { return preview_.panY(); }
    /// Turns the preview's glyph by these degrees (dragging the preview; a right-click turns it back).
    void turnPreview(float azimuth, float elevation) { preview_.turn(azimuth, elevation, camera_.elevation); }
    /// The preview turned by the mouse being drawn off the GUI thread (the CPU renderer, in a window).
    bool previewBusy() const { return preview_.busy(); }
    /// Tones: how many were played (or, with no audio device, would have been), the last of them, and
    /// the audio device's state ("" while none was needed yet).
    std::size_t voicesPlayed() const { return sound_.voicesPlayed(); }
    const std::vector<audio::Voice>& lastVoices() const { return sound_.lastVoices(); }
    std::optional<std::size_t> hoveredGlyph() const { return sound_.hovered(); }
    /// The density sonar's last count of records ahead (audio::recordsAhead); nullopt before its first tone.
    std::optional<std::size_t> densityAhead() const { return densityAhead_; }
    /// The density sonar's rate mode: the click rate it keeps (0: silent) and the clicks played.
    float densityClickRate() const { return sound_.clickRate(); }
    std::size_t densityClicks() const { return sound_.clicksPlayed(); }
    /// What the tooltip beside the resting pointer says of the glyph under it: its record and values
    /// ("" over the background or a cluster glyph).
    std::string hoverText() const;
    const std::string& audioStatus() const { return sound_.status(); }
    const Scene& scene() const { return scene_; }
    Camera& camera() { return camera_; }
    const Camera& camera() const { return camera_; }
    /// The home view (the options' camera, framed to the 3D view when asked): a display wall's navigation
    /// is the camera's change from it (scene/camera/navigation.h).
    Camera home() const { return homeCamera(); }
    /// The selection as an expression of the filter language (a find's, or a box selection's rows); "" when none.
    std::string selectionText() const;
    /// The remote control (--listen, --remote), or nullptr.
    const RemoteLink* remote() const { return remote_.get(); }
    RenderMode viewMode() const { return view_.mode(); }
    std::optional<std::size_t> selectedGlyph() const { return selection_.glyph(); }
    /// The detail text of the selected glyph ("" when none): record, raw values, mapping.
    const std::string& detailText() const { return selection_.detail(); }
    /// Where a named widget was drawn in the last frame: "dim:NAME", "feature:NAME", "glyph:NAME",
    /// "button:NAME", "header:NAME" (data, glyphs, selection, legend, preferences, run), "view" (the 3D view).
    std::optional<Rect> widget(const std::string& id) const { return widgets_.find(id); }
    /// The 3D view as last drawn, and how many times it has been drawn.
    RgbaImage viewImage() const { return view_.image(); }
    /// Copies the 3D view's picture into the bound framebuffer (framebufferWidth x framebufferHeight,
    /// the display's size in its pixels) where the GUI places it: after clearing, before the GUI's
    /// draw data, which draws over it.
    void drawViewBeneath(int framebufferWidth, int framebufferHeight) const { view_.drawBeneath(framebufferWidth, framebufferHeight); }
    std::uint64_t viewDraws() const { return view_.draws(); }
    double viewMilliseconds() const { return view_.milliseconds(); }
    /// The backend drawing the 3D view ("CPU" or "OpenGL").
    bool cpuView() const { return view_.cpu(); }
    /// Why the 3D view's last frame could not be made (its slices would pass the memory budget); "" when it was.
    const std::string& viewError() const { return view_.error(); }
    /// Whether the view's worker is building or drawing a frame.
    bool viewBusy() const { return view_.building(); }
    /// Before a GUI frame: waits up to `seconds` for a 3D view being built (the GUI stays responsive).
    void waitForView(double seconds) { view_.waitWhileBuilding(seconds); }
    /// Nothing left to show: no change waits to be drawn, no frame is being built, and the view shows
    /// the mode it asked for (scripts wait for this before comparing pictures).
    bool viewSettled() const { return view_.settled(); }
    std::string mappingJson() const { return mappingToJson(applied_.mapping, table_); }
    /// What the mapping panel says of the chosen dimension (categories with counts, dates as dates).
    /// Build and draw time of the last HD frame of a new view direction (-1 before one).
    double resliceMilliseconds() const { return view_.resliceMilliseconds(); }
    const std::string& chosenDimensionDetail() const { return mappingPanel_.chosenDetail(); }

    // ---- actions (the GUI calls these; so can scripts and tests) ----
    void chooseDimension(std::size_t column) { mappingPanel_.choose(column); }
    void mapFeature(Feature f);    // binds the chosen dimension
    void unmapFeature(Feature f);
    /// Switches the glyph type: features both types have keep their bindings; the others come back as the
    /// user last left them on this type (its default mapping the first time).
    void setGlyphType(const GlyphType& type);
    void setMapping(Mapping m);
    /// Applies the suggested mapping for the glyph type (mapping/suggest.h: the strongest features for the
    /// most telling dimensions), as the mapping panel's Suggest button does.
    void suggestMapping();
    /// Its lines of reasons, while the mapping is the one suggested; empty otherwise.
    std::vector<std::string> suggestionReasons() const;
    /// Edits the panel settings (applied at once while live remap is on).
    void setSettings(const Settings& s);
    void undo();
    void redo();
    /// Applies the edited settings to the 3D view (the Run button).
    void run();
    void setLiveRemap(bool on);
    void showHelp(bool on) { help_ = on; }
    void loadMapping(const std::string& path);  // @throws InputError
    void saveMapping(const std::string& path) const;
    void selectAt(float viewX, float viewY);    // pixels inside the 3D view, top left origin
    /// The pointer over the view at (viewX, viewY): the glyph there, whose tone plays when it changes.
    void hoverAt(float viewX, float viewY);
    void requestHighDetail() { view_.requestHighDetail(); }

    // ---- other data (DESIGN 11): the data panel ----
    /// Opens another source (a CSV or SQLite file, a table or query, a PostgreSQL URI, or 2sphere). The
    /// mapping keeps the dimensions the new table has by name (else the type's default mapping); --where and
    /// the highlight are evaluated again on the new table (dropped where they name columns it lacks); the
    /// ranges start again; undo history is dropped (it names the old table's columns). A source that cannot
    /// be read changes nothing; dataError() says why. Returns whether it opened and was drawn.
    bool openData(const SourceSpec& spec);
    /// Opens the current source again (a file that changed on disk).
    bool reloadData() { return openData(options_.source); }
    /// The panel's Open and Reload: as openData, but with the view built off the GUI thread (a window) the
    /// source is read on a thread of its own, so that a large file or a slow database leaves the GUI
    /// running; frame() takes the table once it is read. One read at a time (the buttons wait meanwhile).
    void beginOpen(const SourceSpec& spec);
    /// A source being read by beginOpen (the panel and the status bar say so; scripts wait for it).
    bool readingData() const { return data_.reading(); }
    const std::string& dataError() const { return data_.error(); }
    const std::string& dataMessage() const { return data_.message(); }
    const SourceSpec& source() const { return options_.source; }

    // ---- find and filter (DESIGN 11; seed H.3 task 5): a search that highlights and flies, ranges that brush ----
    /// Highlights the records where `expression` holds (the language of --highlight, data/filter.h), dims
    /// the rest and flies the camera to the matches. A bad expression changes nothing and sets findError().
    void find(const std::string& expression);
    void clearFind();
    /// Selecting by region: the records whose glyph centres fall in the box between two points of the
    /// view (pixels, top left origin), hidden ones included, become the selection (Replace), join it
    /// (Add, Shift) or leave it (Remove, Ctrl). The selection is drawn as the highlight (the rest dimmed);
    /// returns how many records it holds.
    enum class SelectMode { Replace, Add, Remove };
    std::size_t selectInBox(float x0, float y0, float x1, float y1, SelectMode mode);
    /// The same for records chosen in any view (the linked views' brushes): they become, join or leave
    /// the selection; returns how many it holds.
    std::size_t selectRecords(std::span<const std::size_t> records, SelectMode mode);
    /// Per record of the table, 1 where selected (highlighted); empty when nothing is.
    const std::vector<std::uint8_t>& selectionMask() const { return options_.highlight; }
    LinkedViews& linkedViews() { return linked_; }
    /// The records selected (highlighted), in source order.
    std::vector<std::size_t> selectedRecords() const;
    /// Writes them with every column of the source (data/csv_writer) to FILE.csv or .tsv; "" when
    /// written, else why not (an input, a directory, another extension, nothing selected).
    std::string exportSelection(const std::string& path);
    /// The same in a closed polygon of view pixels (a lasso).
    std::size_t selectInPolygon(std::span<const glm::vec2> polygon, SelectMode mode);
    bool boxSelecting() const { return boxSelect_; }
    bool lassoSelecting() const { return lassoSelect_; }
    void setBoxSelecting(bool on) { boxSelect_ = on; }
    /// Turns nothing, moves the target to the centre of the drawn matches and zooms so that they fill about
    /// half the view (never out beyond the framed home view, never in more than 20 times).
    void flyToHighlighted();
    /// Groups the records into cluster glyphs by a --cluster text (k-means:K[:DIMS] or a column); "" ungroups.
    /// A bad text or a grouping the data cannot make changes nothing and is said in the panel (clusterError()).
    void setClusters(const std::string& text);
    const std::string& clusterError() const { return filter_.clusterError(); }
    std::size_t foundCount() const { return filter_.found(); }
    const std::string& findError() const { return filter_.findError(); }
    using Brush = FindFilter::Brush;
    /// Sets a column's range (clamped to the column's; lo > hi swaps them). @pre column < table().columnCount()
    void setBrush(std::size_t column, double lo, double hi);
    void clearBrushes();
    const Brush& brush(std::size_t column) const { return filter_.brush(column); }
    /// The records inside every active range and passing --where: those drawn (before missing values).
    std::size_t keptCount() const { return filter_.kept(); }

    // ---- time in motion (data/animation.h): the Time panel ----
    /// The player of --animate (inactive without it).
    const TimePlayer& timePlayer() const { return player_; }
    /// Shows animation step k (the scrubber); playing goes on from there.
    void showStep(std::size_t k);
    void playAnimation(bool on) { player_.play(on, time_); }
    /// The records step k draws (before missing values; data/animation.h); all kept records without an animation.
    std::size_t stepRecords() const { return stepRecords_; }
    /// Whether glyphs move on their own (the vibration feature mapped, scene/motion.h).
    bool moving() const;

    // ---- movable panels (panel_layout.h): docked left or right, floating, hidden; remembered in --layout ----
    const PanelLayout& panelLayout() const { return layout_; }
    /// Changes where a panel lies (the Panels menu, a header's float button or drag, a script) and
    /// writes the layout file when there is one. A floating panel goes to (x, y) when given.
    void setPanelPlace(PanelId id, PanelPlace place, std::optional<std::pair<float, float>> at = std::nullopt);
    void setSidebarRight(bool right);
    void resetPanels();
    /// Where the 3D view lies in the window this frame (what the docked columns leave).
    Rect viewRect() const { return frameLayout_.view; }

private:
    void loadTable();
    void moveGlyphs();  // the vibrating glyphs to where they are at this frame's time
    void rebuildInstances();
    void rehighlight();  // the highlight alone changed: marks and legend made again, the glyphs kept (else rebuildInstances)
    void markSceneChanged();
    void handleKeys(float dt);
    void handleViewMouse(const Rect& view);
    void drawPanels();                 // the columns, the floating panels (panel_windows.cpp)
    void drawColumn(PanelPlace side);  // one docked column: the Run bar in the sidebar's, then its panels in their order
    void drawPanelBody(PanelId id);
    bool drawDockedHeader(PanelId id);
    void drawFloatingPanel(PanelId id);
    void drawPanelsMenu();
    bool panelPresent(PanelId id) const;
    void layoutChanged();  // written to the layout file once no mouse button is down
    void saveLayoutFile();
    void loadLayoutFile();
    void drawRunBar();
    void drawViewWindow(const Rect& view, const Camera& before);
    struct ViewPoint {
        Camera camera;
        float x, y;
        int width, height;
    };
    ViewPoint viewPoint(float x, float y) const;
    bool adoptTable(const SourceSpec& spec, Table next);  // the rest of openData, with the table read
    void finishOpen();  // takes the table beginOpen has read, once it is (a failed read: its error in the panel)
    void drawStatusBar();
    void updateView(const Rect& view);
    Camera homeCamera() const;  // the options' camera, framed to the view when asked
    void describeSelection() { selection_.describe(scene_, table_, applied_.mapping); }
    void apply(const Settings& next);
    void changeResources(const Settings& before, bool newType);  // after apply(): the templates and slices that changed
    void editChanged();  // after the edited settings changed: applied at once when live
    bool soundMapped() const;
    audio::Voice voiceOf(std::size_t glyph, const ViewPoint& v) const;  // a record's tone, or a cluster glyph's (its records' mean, as loud as it is large)
    void sonar(const Camera& before);
    void nextScreenshot();  // asks for the next numbered screenshot in --screenshot-dir
    void toggleRecording();  // the Record button: a numbered film in --screenshot-dir, or its end
    void recordFrame();      // the view's picture into the film being recorded

    ViewerOptions options_;
    Table table_;
    Scene scene_;
    Settings applied_;         // what the 3D view draws
    SettingsHistory history_;
    std::optional<Mapping> suggested_;           // the last suggestion applied
    std::vector<std::string> suggestedReasons_;  // and its reasons  // what the panels edit, and its undo history
    std::map<const GlyphType*, Mapping> typeMappings_;  // per glyph type, its mapping when the user left it
    Camera camera_;
    Camera previousCamera_;  // as the last frame left it: a change between frames (a script, a peer) moves the view too
    bool async_ = false;  // the view built, the data read and the turned preview drawn off the GUI thread
    ViewState view_;
    std::unique_ptr<GlyphResources> pickResources_;
    PreviewGlyph preview_;
    Selection selection_;
    Sound sound_;
    WidgetMap widgets_;
    MappingPanel mappingPanel_;
    PreferencesPanel preferencesPanel_;
    RunPanel runPanel_;
    DataPanel data_;
    FindFilter filter_;
    LinkedViews linked_;  // the scatter and histograms brushing the one selection
    TimePlayer player_;   // --animate: the step shown, playing or not
    std::vector<GlyphInstance> still_;  // the scene's glyphs where they rest (those that vibrate move about them)
    std::size_t stepRecords_ = 0;
    std::optional<std::size_t> densityAhead_;
    std::string glRenderer_;  // the OpenGL renderer's name (the status bar)
    double time_ = 0, frameMs_ = 0;
    std::chrono::steady_clock::time_point lastFrame_ = std::chrono::steady_clock::now();
    bool help_ = false, quit_ = false;
    static constexpr double kHoverRest = 0.3;  // seconds the pointer rests on a glyph before its values show
    double pointerRestSince_ = 0;  // when the pointer last moved over the view
    bool restPicked_ = false;      // the glyph under the resting pointer was picked
    bool boxSelect_ = false;    // B: a left drag in the view selects in a box instead of orbiting
    bool lassoSelect_ = false;  // L: ... in the drag's path
    std::vector<glm::vec2> lasso_;  // the path being drawn, view pixels
    std::string message_;
    bool messageIsError_ = false;
    std::optional<std::filesystem::path> screenshotRequest_;
    int screenshotCount_ = 0;
    Recorder recorder_;
    int recordingCount_ = 0;
    std::unique_ptr<RemoteLink> remote_;  // polled each frame (never waits on the network)
    PanelLayout layout_;
    PanelFrame frameLayout_;
    std::array<bool, kPanelCount> placePanel_{};  // a floating panel to be put where the layout says, next frame
    std::array<bool, kPanelCount> panelMoving_{}; // a floating panel being dragged (snapped when let go)
    bool layoutDirty_ = false;
};

}  // namespace vol::viewer
