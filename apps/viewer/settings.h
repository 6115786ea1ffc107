#pragma once
// What undo/redo and the Run button cover (DESIGN 7, seed 12.6: Run): the mapping and every preference
// of the panels (not the camera), and the history of their edits.
#include <cstddef>
#include <vector>

#include "vol/audio/spatial.h"
#include "vol/mapping/mapping.h"
#include "vol/scene/camera/stereo.h"
#include "vol/scene/scene.h"

namespace vol::viewer {

/// The panels edit one Settings; the 3D view draws another, the same one while "live remap" is on,
/// else the one the last Run applied.
struct Settings {
    Mapping mapping;
    ScenePreferences prefs;
    std::size_t records = 0;  // 2sphere: records generated; a file: the first N (0 = all)
    bool gpuSlicing = false;  // HD by hardware slicing (template volumes sampled in the shader)
    bool navWhileMoving = true, hdWhenStopped = true;
    // While moving, HD instead of navigation when the last HD frame of a new view direction (resliced and
    // drawn) took at most hdMovingBudgetMs: HD stays on while the camera moves where it keeps up.
    bool hdWhileMovingFits = false;
    float hdMovingBudgetMs = 33.0f;
    bool halfNavigation = true;  // the CPU renderer draws navigation views at half the view's size (shown enlarged)
    float stillSeconds = 0.35f;  // how long the camera must rest before the HD reslice
    bool sound = true;           // tones on hover and pick, when the sound feature is mapped
    bool sonar = true;           // while flying, the nearest glyphs' tones
    bool densitySonar = false;   // as the camera moves, a tone whose pitch says how many records lie ahead (audio/spatial.h)
    audio::SonarMode densitySonarMode = audio::SonarMode::Pitch;  // or as a click rate
    audio::SoundSettings tone;
    StereoSettings stereo;       // the 3D view as a stereo pair (off: one view)
    bool operator==(const Settings&) const = default;
};

/// The edited settings and the history of finished edits (at most 200 undone), and live remap: whether
/// an edit applies at once or waits for Run.
class SettingsHistory {
public:
    explicit SettingsHistory(const Settings& start) : edit_(start), committed_(start) {}

    const Settings& edited() const { return edit_; }
    /// The settings the panels edit in place (an edit is finished by commit()).
    Settings& edit() { return edit_; }
    void set(const Settings& s) { edit_ = s; }
    /// Records a finished edit for undo.
    void commit();
    /// Back to the settings before the last edit (one still in progress counts as done); false when none.
    bool undo();
    bool redo();
    /// Starts the history again from these settings (the old ones name another table's columns).
    void restart(const Settings& s);
    bool canUndo() const { return !undo_.empty() || !(edit_ == committed_); }
    std::size_t undoDepth() const { return undo_.size(); }
    std::size_t redoDepth() const { return redo_.size(); }
    bool live() const { return live_; }
    void setLive(bool on) { live_ = on; }

private:
    Settings edit_, committed_;
    std::vector<Settings> undo_, redo_;
    bool live_ = true;
};

}  // namespace vol::viewer
