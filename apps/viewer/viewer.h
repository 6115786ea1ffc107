#pragma once
// The interactive viewer (DESIGN 7): a GLFW window with Dear ImGui panels around the 3D view.
// runViewer() opens the window; HeadlessViewer runs the same App on an EGL context with no window,
// its input synthesized (tests, screenshots for the docs).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vol/base/image.h"
#include "vol/data/animation.h"
#include "vol/data/scale.h"
#include "vol/data/source.h"
#include "vol/mapping/instances.h"
#include "vol/mapping/mapping.h"
#include "vol/scene/camera/camera.h"
#include "vol/scene/cluster/clusters.h"
#include "vol/scene/scene.h"
#include "vol/scene/camera/stereo.h"

namespace vol::viewer {

class App;

struct ViewerOptions {
    SourceSpec source{.records = 1000};  // what to load (the 2sphere generator by default)
    std::optional<Table> table;          // already loaded from `source` (else the viewer loads it)
    std::size_t limit = 0;               // first N records (0 = all)
    std::optional<Mapping> mapping;      // default: the glyph's default mapping (seed table H.1)
    std::string glyph = "hourglass";     // when no mapping is given
    ScenePreferences prefs;
    MissingMode missing = MissingMode::Skip;  // records missing a mapped value (mapping/instances.h)
    std::vector<ColumnScale> scales;          // per column of `table` (data/scale.h); empty: linear
    std::vector<std::uint8_t> keep;           // --where: per record of `table`, 0 = not drawn (counted); empty: all
    std::vector<std::uint8_t> highlight;      // --highlight: per record of `table`, 1 = highlighted, the rest dimmed; empty: none
    std::string whereText, highlightText;     // the expressions, for the account of records and the legend
    std::optional<ClusterSpec> cluster;       // --cluster: records grouped into cluster glyphs (scene/cluster/clusters.h)
    std::string label;                        // --label: the column whose values label the highlighted (selected) glyphs; "" = none
    AnimationSpec animation;                  // --animate, --track, --animate-bins (data/animation.h); column "" = none
    Camera camera;
    StereoSettings stereo;               // the 3D view as a stereo pair (scene/camera/stereo.h; the eyes in perspective)
    bool frameCamera = true;             // the home camera is `camera` framed to the 3D view (its zoom multiplies; scene/overlay/plot_overlay.h)
    int width = 1280, height = 800;      // window size
    std::string script;                  // a script file of synthesized input and checks (script.h)
    std::string screenshotDir = ".";     // where the screenshot key writes
    bool headless = false;               // EGL, no window; with a script, runs it and exits
    int frames = 0;                      // headless without a script: frames to run (0 = 1)
    std::string backend = "auto";        // the 3D view's renderer: auto (the CPU renderer on a software OpenGL), cpu or gl
    std::optional<bool> asyncView;       // build frames off the GUI thread (default: with a window, not headless)
    // Remote control (remote_protocol.h): listen for a driving viewer's commands, and/or drive another.
    int listenPort = -1;                      // --listen PORT (0: any free port); -1: not listening
    std::string listenAddress = "127.0.0.1";  // --listen-address
    std::string remote;                       // --remote HOST:PORT: this viewer drives that one
    std::string token;                        // the shared secret (--token-file or VOLUMETRICS_TOKEN); "" = none
    std::string layoutFile;                   // --layout: where the panels' layout is read at start and kept; "" = none
    // Called at the end of every frame (a display wall's master broadcasting the state, apps/cli/view_walls.h);
    // false ends the viewer as closing its window does.
    std::function<bool(const App&)> onFrame;
};

/// Opens the window and runs until it is closed (or the script ends). Returns the process exit code:
/// 0, or 1 when a script check failed. @throws InputError for bad data or mapping; std::runtime_error
/// when no window or OpenGL context can be made.
int runViewer(const ViewerOptions& options);

/// The viewer without a window: an EGL context, an offscreen framebuffer as the window, and ImGui
/// input set by the caller or a script. One per thread.
class HeadlessViewer {
public:
    /// @throws std::runtime_error when no EGL context can be made.
    explicit HeadlessViewer(const ViewerOptions& options);
    ~HeadlessViewer();

    /// Runs one frame (1/30 s of simulated time) with the input queued so far.
    void frame();
    /// Runs a script (script.h), one command per frame or more; returns the number of failed checks.
    int runScript(const std::string& text, const std::string& name = "script");
    /// The whole window as last drawn.
    RgbaImage screenshot() const;
    App& app();

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace vol::viewer
