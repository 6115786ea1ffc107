#pragma once
// Scripts drive the viewer through synthesized Dear ImGui input, one command per line, for tests and
// for the screenshots in docs/ (`volumetrics view --script FILE`). Clicks land on the widgets where
// they were drawn in the previous frame, so a script exercises the same code as a mouse.
//
//   # comment
//   wait N                       run N frames
//   wait-hd                      run frames until the view shows HD (at most 600)
//   click ID | rightclick ID     a widget: dim:NAME, feature:NAME, glyph:NAME, button:NAME, header:NAME, view
//   click-view X Y               a left click at pixel (X, Y) of the 3D view
//   click-glyph I                a left click on the projected centre of glyph I (scene order)
//   drag-view X0 Y0 X1 Y1 [left|right]  a drag in the view (left orbits, right pans), over 10 frames
//   drag ID DX DY [left|right|shift] [FX FY]  a drag from the centre of a widget (e.g. preview), or from
//                                (FX, FY) off its centre, by (DX, DY), over 10 frames (shift: left with Shift)
//   drag-path X0 Y0 X1 Y1 X2 Y2 ...  a left drag in the view through the points (3 frames a segment; a lasso)
//   hover-glyph I                the pointer onto the projected centre of glyph I (no click)
//   wheel N [ID]                 the mouse wheel over the view (or over widget ID, e.g. preview), N notches
//   key NAME [FRAMES]            a key (R, N, P, V, H, W, A, S, D, Q, E, Y, Z, F1, Left, Right, Up, Down, Home, F12)
//                                held; Ctrl+NAME with Ctrl held (Ctrl+Z undo, Ctrl+Y redo)
//   camera AZ EL ZOOM            set the camera
//   screenshot PATH              the whole window after this frame; screenshot-view PATH: the 3D view
//   record start PATH.mp4 | record stop   record the 3D view into an MP4 film (a frame each 1/30 s of GUI time)
//   mark                         remember the 3D view image
//   expect-view-changed | expect-view-same   against the marked image
//   expect-mapping FEATURE DIMENSION|none    the mapping the panels show; expect-applied: the one drawn
//   expect-pending yes|no        whether edits wait for Run
//   expect-selected RECORD|cluster|none    expect-detail TEXT...
//   expect-mode hd|nav           expect-glyphs N     expect-not-blank (the last window screenshot)
//   save-mapping PATH | load-mapping PATH    type TEXT into the focused text field
//   map FEATURE DIMENSION|none|VALUE    as a remote peer's map / unmap (remote_protocol.h)
//   select [EXPRESSION...]       as a remote peer's select: the find's expression; none clears
//   expect-camera AZ EL [ZOOM]   the camera (within 0.01)
//   wait-remote connected|closed frames until the remote link is in step (a driver has taken the
//                                listener's state; a listener has a peer), or the peer has gone; at most 60 s
//   stats                        print (stdout) the 3D views shown since the last stats, how many a
//                                second, their mean build and draw time, the mode and the renderer
//   quit
#include <imgui.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "app.h"
#include "script_parse.h"

namespace vol::viewer {

/// Share of pixels (in %) whose colour differs by more than 8 levels in a channel; 100 when the sizes
/// differ or the pictures are empty (expect-view-changed, expect-view-same, and the viewer's tests).
double changedPercent(const RgbaImage& a, const RgbaImage& b);

class ScriptPlayer {
public:
    /// Parses and checks the script (script_parse.h). @throws InputError naming the line of an unknown
    /// command or a bad argument (a number that is not finite or out of range included).
    ScriptPlayer(const std::string& text, const std::string& name);

    bool done() const { return current_ >= commands_.size(); }
    /// Sets this frame's input (before ImGui::NewFrame).
    void beforeFrame(App& app, ImGuiIO& io);
    /// Runs the checks of the current command (after the frame was drawn). `window` is the frame's
    /// screenshot when one was asked for (the loops fill it in), else empty.
    void afterFrame(App& app, const RgbaImage& window);
    /// Whether the current command wants the window captured after this frame, and where ("" = in memory).
    bool wantsWindow() const;
    std::string windowPath() const;
    int failures() const { return failures_; }

private:
    using Command = ScriptCommand;
    void fail(const std::string& what);
    bool remoteCommand(App& app, const Command& c, int step, std::chrono::steady_clock::time_point now);
    void next();
    float number(std::size_t i) const;
    void dragStep(int button);  // a drag's steps after the first: press, 10 moves from from_ to to_, release
    void timeCommand(App& app, const Command& c);  // scrub, expect-step (the Time panel)
    void panelCommand(App& app, const Command& c);  // panel, expect-panel (panel_layout.h)
    void printStats(App& app, std::chrono::steady_clock::time_point now);  // `stats`: one line on standard output

    std::string name_;
    std::vector<Command> commands_;
    std::size_t current_ = 0;
    int step_ = 0;
    int failures_ = 0;
    ImVec2 mouse_{-1, -1}, from_{0, 0}, to_{0, 0};
    bool down_[3] = {false, false, false};
    float wheel_ = 0;
    std::vector<int> keys_;
    bool ctrl_ = false;
    bool shift_ = false;  // Shift held (a drag with "shift")
    RgbaImage marked_;
    RgbaImage lastWindow_;
    bool statsStarted_ = false;
    std::chrono::steady_clock::time_point statsSince_, lastFrame_, waitSince_;
    std::uint64_t lastDraws_ = 0, statsViews_ = 0, statsTimed_ = 0, statsFrames_ = 0;
    double statsMs_ = 0, statsLongestMs_ = 0;
};

}  // namespace vol::viewer
