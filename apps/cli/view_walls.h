#pragma once
// `mpirun -np K volumetrics view --walls CONFIG` (DESIGN 12, VR++'s master and slaves): rank 0 runs the
// viewer (a window, or headless with a script) and, at the end of each of its frames, broadcasts the
// walls' state (wall_state.h: the mapping, the camera as the world's navigation, the selection, the
// preferences that change the picture, the head, the frame number); ranks 1..K-1 draw their walls from it
// (wall i on rank 1 + i mod (K-1); rank 0 draws none, its time is the GUI's) and the frame is locked: every
// wall of a frame is drawn before any is written, and rank 0's next frame waits for them. With
// --wall-frames DIR each frame's pictures are written (DIR/NAME-FFFFF.png) with the state they show
// (DIR/state-FFFFF.json, what `wall --config CONFIG --state FILE` draws again).
//
// Ending: when the viewer ends (its window closed, its script done, an error) rank 0 says so and every
// rank ends with its status; a wall's error ends the viewer and every rank, with a message naming the rank.
#include <string>

#include "scene_options.h"
#include "viewer.h"
#include "vol/scene/camera/walls.h"

namespace vol::cli {

class ViewWalls {
public:
    ViewWalls(std::string configPath, std::string framesDir) : configPath_(std::move(configPath)), framesDir_(std::move(framesDir)) {}

    /// Every rank, inside together(): the configuration read and checked, the ranks counted, the frames'
    /// folder checked. @throws InputError naming the flag or the file.
    void prepare();
    /// Rank 0: runs the viewer as the walls' master. Returns the viewer's status (1: failed script checks).
    int lead(viewer::ViewerOptions v);
    /// Ranks 1..K-1: draw their walls from rank 0's state until it ends; its status.
    int follow(const SceneOptions& options, BuiltScene& b);

    const DisplayConfig& config() const { return config_; }

private:
    std::string configPath_, framesDir_;
    DisplayConfig config_;
};

}  // namespace vol::cli
