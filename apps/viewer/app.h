#pragma once
// The viewer's state and GUI, independent of the window system: it builds the ImGui panels of one
// frame (between ImGui::NewFrame and ImGui::Render) and draws the 3D view into its own framebuffer,
// shown as an ImGui image. The GLFW loop (run_glfw.cpp) and the headless loop (headless.cpp) drive it.
#include <array>
#include <chrono>
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "view_renderer.h"
#include "viewer.h"
#include "vol/audio/openal_output.h"
#include "vol/data/normalize.h"
#include "vol/data/table.h"
#include "vol/mapping/mapping.h"
#include "vol/render_gl/gl_renderer.h"
#include "vol/render_gl/render_target.h"
#include "vol/scene/frame/glyph_resources.h"
#include "vol/scene/picking.h"

namespace vol::viewer {

struct Rect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // window pixels, top left origin
    float cx() const { return 0.5f * (x0 + x1); }
    float cy() const { return 0.5f * (y0 + y1); }
    bool contains(float x, float y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

// Key codes: GLFW's (printable keys are their upper-case ASCII code), as the GLFW ImGui backend
// fills io.KeysDown; the headless loop and scripts use the same numbers.
namespace key {
inline constexpr int Space = 32, A = 'A', D = 'D', E = 'E', H = 'H', N = 'N', P = 'P', Q = 'Q', R = 'R', S = 'S',
                     V = 'V', W = 'W', Y = 'Y', Z = 'Z', Escape = 256, Right = 262, Left = 263, Down = 264, Up = 265,
                     Home = 268, F1 = 290, F12 = 301;
}

/// What undo/redo and the Run button cover: the mapping and every preference of the panels (not the
/// camera). The panels edit one Settings; the 3D view draws another, the same one while "live remap"
/// is on, else the one the last Run applied.
struct Settings {
    Mapping mapping;
    ScenePreferences prefs;
    std::size_t records = 0;  // 2sphere: records generated; a file: the first N (0 = all)
    bool gpuSlicing = false;  // HD by hardware slicing (template volumes sampled in the shader)
    bool navWhileMoving = true, hdWhenStopped = true;
    bool halfNavigation = true;  // the CPU renderer draws navigation views at half the view's size (shown enlarged)
    float stillSeconds = 0.35f;  // how long the camera must rest before the HD reslice
    bool sound = true;           // tones on hover and pick, when the sound feature is mapped
    bool sonar = true;           // while flying, the nearest glyphs' tones
    audio::SoundSettings tone;
    StereoSettings stereo;       // the 3D view as a stereo pair (off: one view)
    bool operator==(const Settings&) const = default;
};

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
    /// A screenshot asked for this frame (key P / F12, the Run panel, a script): where to write the window.
    std::optional<std::filesystem::path> takeScreenshotRequest();
    void requestScreenshot(const std::filesystem::path& path) { screenshotRequest_ = path; }
    /// Writes a screenshot the loop took. A failure (the folder gone, the disk full) is said in the status
    /// bar and the Run panel, and the viewer goes on; returns the error, "" when written.
    std::string saveScreenshot(const std::filesystem::path& path, const RgbaImage& image);
    /// What the status bar says of the last action that failed ("" when none).
    std::string statusAlert() const { return messageIsError_ ? message_ : std::string(); }

    // ---- queries (status bar, scripts, tests) ----
    const Table& table() const { return table_; }
    /// The mapping the panels show and edit; appliedMapping(): the one the 3D view draws (the same while
    /// live remap is on).
    const Mapping& mapping() const { return edit_.mapping; }
    const Mapping& appliedMapping() const { return mapping_; }
    const Settings& settings() const { return edit_; }
    /// Whether edits wait for Run (live remap off and something changed).
    bool pending() const { return !(edit_ == appliedSettings()); }
    bool liveRemap() const { return liveRemap_; }
    std::size_t undoDepth() const { return undo_.size(); }
    std::size_t redoDepth() const { return redo_.size(); }
    bool helpShown() const { return help_; }
    /// The preview of one glyph as last drawn, and its turn (degrees) against the main camera.
    RgbaImage previewImage() const;
    float previewAzimuth() const { return previewAzimuth_; }
    float previewElevation() const { return previewElevation_; }
    /// Turns the preview's glyph by these degrees (dragging the preview; a right-click turns it back).
    void turnPreview(float azimuth, float elevation);
    /// The preview turned by the mouse being drawn off the GUI thread (the CPU renderer, in a window).
    bool previewBusy() const { return previewJob_.valid(); }
    /// Tones: how many were played (or, with no audio device, would have been), the last of them, and
    /// the audio device's state ("" while none was needed yet).
    std::size_t voicesPlayed() const { return voicesPlayed_; }
    const std::vector<audio::Voice>& lastVoices() const { return lastVoices_; }
    std::optional<std::size_t> hoveredGlyph() const { return hovered_; }
    const std::string& audioStatus() const { return audioStatus_; }
    const Scene& scene() const { return scene_; }
    Camera& camera() { return camera_; }
    RenderMode viewMode() const { return shownMode_; }
    std::optional<std::size_t> selectedGlyph() const { return selected_; }
    /// The detail text of the selected glyph ("" when none): record, raw values, mapping.
    const std::string& detailText() const { return detail_; }
    /// Where a named widget was drawn in the last frame: "dim:NAME", "feature:NAME", "glyph:NAME",
    /// "button:NAME", "header:NAME" (data, glyphs, selection, legend, preferences, run), "view" (the 3D view).
    std::optional<Rect> widget(const std::string& id) const;
    /// The 3D view as last drawn, and how many times it has been drawn.
    RgbaImage viewImage() const;
    /// Copies the 3D view's picture into the bound framebuffer (framebufferWidth x framebufferHeight,
    /// the display's size in its pixels) where the GUI places it: after clearing, before the GUI's
    /// draw data, which draws over it.
    void drawViewBeneath(int framebufferWidth, int framebufferHeight) const;
    std::uint64_t viewDraws() const { return viewDraws_; }
    double viewMilliseconds() const { return viewMs_; }
    /// The backend drawing the 3D view ("CPU" or "OpenGL").
    bool cpuView() const { return view3d_->cpu(); }
    /// Why the 3D view's last frame could not be made (its slices would pass the memory budget); "" when it was.
    const std::string& viewError() const { return view3d_->error(); }
    /// Whether the view's worker is building or drawing a frame.
    bool viewBusy() const { return view3d_->busy(); }
    /// Before a GUI frame: waits up to `seconds` for a 3D view being built (the GUI stays responsive).
    void waitForView(double seconds) { view3d_->waitWhileBuilding(seconds); }
    /// Nothing left to show: no change waits to be drawn, no frame is being built, and the view shows
    /// the mode it asked for (scripts wait for this before comparing pictures).
    bool viewSettled() const {
        return !viewDirty_ && !hdRequested_ && !view3d_->busy() && shownMode_ == requestedMode_;
    }
    std::string mappingJson() const { return mappingToJson(mapping_, table_); }

    // ---- actions (the GUI calls these; so can scripts and tests) ----
    void chooseDimension(std::size_t column) { chosen_ = column; }
    void mapFeature(Feature f);    // binds the chosen dimension
    void unmapFeature(Feature f);
    /// Switches the glyph type: features both types have keep their bindings; the others come back as the
    /// user last left them on this type (its default mapping the first time).
    void setGlyphType(const GlyphType& type);
    void setMapping(Mapping m);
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
    void requestHighDetail() { hdRequested_ = true; }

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
    bool readingData() const { return reading_.valid(); }
    const std::string& dataError() const { return dataError_; }
    const std::string& dataMessage() const { return dataMessage_; }
    const SourceSpec& source() const { return options_.source; }

    // ---- find and filter (DESIGN 11; seed H.3 task 5): a search that highlights and flies, ranges that brush ----
    /// Highlights the records where `expression` holds (the language of --highlight, data/filter.h), dims
    /// the rest and flies the camera to the matches. A bad expression changes nothing and sets findError().
    void find(const std::string& expression);
    void clearFind();
    /// Groups the records into cluster glyphs by a --cluster text (k-means:K[:DIMS] or a column); "" ungroups.
    /// A bad text or a grouping the data cannot make changes nothing and is said in the panel (clusterError()).
    void setClusters(const std::string& text);
    const std::string& clusterError() const { return clusterError_; }
    std::size_t foundCount() const { return foundCount_; }
    const std::string& findError() const { return findError_; }
    /// A range of one column in data units: records outside any active range are not drawn (and counted,
    /// as --where counts them). inRange: the records of the column inside it (missing ones are not).
    struct Brush {
        double lo = 0, hi = 0;       // the range; the column's whole range when inactive
        double min = 0, max = 0;     // the column's range
        bool usable = false;         // a quantitative, ordinal or time column with values
        std::size_t inRange = 0;
        bool active() const { return usable && (lo > min || hi < max); }
    };
    /// Sets a column's range (clamped to the column's; lo > hi swaps them). @pre column < table().columnCount()
    void setBrush(std::size_t column, double lo, double hi);
    void clearBrushes();
    const Brush& brush(std::size_t column) const { return brushes_[column]; }
    /// The records inside every active range and passing --where: those drawn (before missing values).
    std::size_t keptCount() const { return kept_; }

private:
    void loadTable();
    void rebuildInstances();
    void markSceneChanged();
    void handleKeys(float dt);
    void handleViewMouse(const Rect& view);
    void drawSidebar();
    void drawMappingPanel();
    void drawGlyphPanel();
    void drawPreferencesPanel();
    void drawRunPanel();
    void drawSelectionPanel();
    void drawLegendPanel();
    struct ViewPoint {
        Camera camera;
        float x, y;
        int width, height;
    };
    ViewPoint viewPoint(float x, float y) const;
    void drawFindPanel();
    void drawDataPanel();
    void listDirectory();
    /// Whether openData may read the source (not a directory, FIFO or device: they would block); else
    /// dataError_ says why.
    bool readable(const SourceSpec& spec);
    /// The rest of openData, with the table read.
    bool adoptTable(const SourceSpec& spec, Table next);
    /// Takes the table beginOpen has read, once it is (a failed read: its error in the panel).
    void finishOpen();
    void initBrushes();
    void applyFilters();
    void flyToHighlighted();
    void drawPreview(RenderMode mode = RenderMode::HighDetail);  // the mode of the view it follows
    void takePreview();  // the turned preview drawn off the GUI thread, once it is
    void retirePreview();  // before what the preview is drawn from changes: a picture being drawn is not shown
    void previewScene(Scene& one, Camera& camera) const;         // what the preview shows, and from where
    void drawStatusBar();
    void updateView(const Rect& view);
    Camera homeCamera() const;  // the options' camera, framed to the view when asked
    void renderView(RenderMode mode);
    void presentView();
    void updateDetail();
    void remember(const std::string& id);
    Settings appliedSettings() const;
    void apply(const Settings& next);
    void editChanged();     // after edit_ changed outside the panels: applied at once when live
    void commitHistory();   // records a finished edit for undo
    void drawHelp();
    void drawSoundPreferences();
    bool soundMapped() const;
    void playVoices(std::vector<audio::Voice> voices);
    void sonar(const Camera& before);

    ViewerOptions options_;
    Table table_;
    std::unique_ptr<NormalizedTable> normalized_;
    std::vector<std::array<float, 24>> histograms_;  // per column, normalized counts
    Mapping mapping_;
    Scene scene_;
    std::unique_ptr<ViewRenderer> view3d_;                        // the 3D view, built off this thread
    std::unique_ptr<GlyphResources> pickResources_;
    std::shared_ptr<GlyphResources> previewResources_;  // shared with the preview's job while it draws
    std::shared_ptr<Scene> snapshot_;  // what the view's requests draw (const to the worker; this thread copies into it only when alone)
    bool snapshotStale_ = true;
    std::unique_ptr<gl::Renderer> renderer_;
    std::unique_ptr<gl::RenderTarget> view_, preview_;
    std::optional<Rect> viewRect_;  // where the GUI shows view_ this frame (drawViewBeneath)
    std::vector<std::uint8_t> previewUpload_;  // the CPU-drawn preview on its way to its texture
    Camera camera_, renderedCamera_, hdCamera_;
    bool hdCameraValid_ = false;

    std::size_t chosen_ = 0;
    std::optional<std::size_t> selected_;
    std::string detail_;
    std::map<std::string, Rect> widgets_, nextWidgets_;

    // Modes (DESIGN 7): navigation while moving, HD when motion stops and on R.
    bool navWhileMoving_ = true, hdWhenStopped_ = true, holdNavigation_ = false;
    bool halfNavigation_ = true;
    bool gpuSlicing_ = false;  // HD by hardware slicing (template volumes sampled in the shader)
    float stillSeconds_ = 0.35f;  // how long the camera must rest before the HD reslice, a button held on the view
    // Released (or moved by the wheel, keys or a script): HD follows after this rest, or stillSeconds_
    // if shorter. A user holding the button may go on dragging; one who let go has stopped.
    static constexpr float kRestAfterRelease = 0.1f;
    bool viewHeld_ = false;       // a mouse button is held on the 3D view
    bool soundOn_ = true, sonarOn_ = true;
    audio::SoundSettings tone_;
    StereoSettings stereo_;
    double time_ = 0, lastMotion_ = -1;
    bool hdRequested_ = true;
    RenderMode shownMode_ = RenderMode::Navigation, requestedMode_ = RenderMode::Navigation;
    bool sceneChanged_ = true, viewDirty_ = true;
    bool orbiting_ = false;  // auto-orbit (Run panel)
    bool quit_ = false;

    // The edited settings, the history of finished edits, live remap (DESIGN 7, seed 12.6: Run).
    Settings edit_, committed_;
    std::vector<Settings> undo_, redo_;
    bool liveRemap_ = true;
    std::map<const GlyphType*, Mapping> typeMappings_;  // per glyph type, its mapping when the user left it
    bool help_ = false;

    // The preview's own turn against the main camera (dragged with the mouse).
    float previewAzimuth_ = 0, previewElevation_ = 0;
    bool previewDirty_ = false;
    std::uint64_t previewStamp_ = 0;  // turns of the preview by the mouse (a view asked for before one brings an old preview)
    // Every preview picture asked for (of the view's worker or the turned preview's job) is numbered: an
    // earlier one never covers a later (the glyph selected, the mapping may have changed in between).
    std::uint64_t previewIssued_ = 0, previewShownIssue_ = 0;

    // Sound: the device (none headless or without audio hardware), what was played, the hovered glyph.
    std::unique_ptr<audio::AudioDevice> audio_;
    std::string audioStatus_;
    std::size_t voicesPlayed_ = 0;
    std::vector<audio::Voice> lastVoices_;
    std::optional<std::size_t> hovered_;
    double lastSonar_ = -10, voicesUntil_ = -1;
    std::optional<std::filesystem::path> screenshotRequest_;
    int screenshotCount_ = 0;
    std::uint64_t viewDraws_ = 0;
    double viewMs_ = 0, sliceMs_ = 0, frameMs_ = 0;
    std::chrono::steady_clock::time_point lastFrame_ = std::chrono::steady_clock::now();
    std::string mappingPath_ = "mapping.json";
    std::string message_;  // last action's result, shown in the Run panel
    bool messageIsError_ = false;  // and in the status bar while it is an error
    void nextScreenshot();     // asks for the next numbered screenshot in --screenshot-dir
    std::size_t recordsPref_ = 0;
    // The data panel: the fields, the listing of the typed path's directory, the SQLite/PostgreSQL tables.
    std::string dataPath_, dataTable_, dataQuery_, dataError_, dataMessage_, listedFor_;
    std::vector<std::string> dataEntries_;  // the directory's folders (with a trailing /) and data files
    std::vector<std::string> dataTables_;   // the tables of the typed database
    std::string probedFor_;                 // the path sqlitePath_ and dataTables_ were worked out for
    bool listed_ = false;                   // dataEntries_ holds the listing for listedFor_
    bool sqlitePath_ = false;
    // A source beginOpen reads off the GUI thread: the read, what it reads, since when.
    bool asyncData_ = false;
    std::future<Table> reading_;
    SourceSpec readingSpec_;
    std::chrono::steady_clock::time_point readingSince_;
    // Find and filter: --where as given, the ranges, the search.
    std::vector<std::uint8_t> whereKeep_;
    std::string whereText_;
    std::vector<Brush> brushes_;
    std::size_t kept_ = 0;
    std::string findText_;  // the search field
    std::string findError_;
    std::string clusterText_, clusterError_;  // the cluster field and why its grouping could not be made
    std::size_t foundCount_ = 0;
    int projectionPref_ = 0;
    std::string glRenderer_;
    // The turned preview drawn off the GUI thread, and its turn (last: it is waited for before the
    // resources it draws from go).
    std::future<RgbaImage> previewJob_;
    std::uint64_t previewJobIssue_ = 0;
    std::uint64_t previewStaleIssue_ = 0;  // jobs up to this issue draw what has changed since
};

}  // namespace vol::viewer
