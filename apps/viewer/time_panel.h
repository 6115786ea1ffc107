#pragma once
// Time in motion in the viewer (data/animation.h): the "Time" panel's player, with Play/Pause, a step
// back and forth, a scrubber over the steps and the speed in steps a second. It holds which step is
// shown; the App draws that step's records (rebuildInstances) when it changes. The clock is the App's
// (headless: 1/30 s a frame), so that scripts see the same steps every run.
#include <cstddef>
#include <optional>
#include <string>

#include "vol/data/animation.h"
#include "widgets.h"

namespace vol::viewer {

class TimePlayer {
public:
    /// The animation of `spec` on `table` (none for an empty column). A table without the columns, or
    /// one that cannot animate them, leaves no animation, and error() says why.
    void reset(const Table& table, const AnimationSpec& spec);
    bool active() const { return animation_.has_value(); }
    const Animation& animation() const { return *animation_; }
    std::size_t step() const { return step_; }
    bool playing() const { return playing_; }
    double stepsPerSecond() const { return stepsPerSecond_; }
    const std::string& error() const { return error_; }

    /// Shows step k (clamped to the last); true when it changed. Playing goes on from there.
    bool show(std::size_t k, double now);
    void play(bool on, double now);
    /// The step playing has reached at `now`; true when it changed.
    bool advance(double now);
    /// The panel's widgets (button:play, button:step-back, button:step-next, slider:step); true when the
    /// step changed.
    bool draw(double now, WidgetMap& widgets);

private:
    std::optional<Animation> animation_;
    std::size_t step_ = 0, startStep_ = 0;
    double startTime_ = 0;
    bool playing_ = false;
    double stepsPerSecond_ = 2.0;
    std::string error_;
};

}  // namespace vol::viewer
