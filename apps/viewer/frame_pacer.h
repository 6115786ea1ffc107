#pragma once
// How long the windowed viewer's loop may wait for a 3D view on its way before it starts a GUI frame:
// what the frame's own work leaves of its period. A view that arrives in that time is shown in this frame
// rather than the next; a GUI frame never waits on a build beyond it.

#include <array>
#include <chrono>
#include <cstddef>

namespace vol::viewer {

class FramePacer {
public:
    using Clock = std::chrono::steady_clock;

    explicit FramePacer(double periodSeconds = 1.0 / 30.0) : period_(periodSeconds) {}
    /// Seconds the loop may wait at `now` before this frame's work starts: the period less the time since
    /// the last frame was shown and less the longest of the last frames' own work (a frame that shows a
    /// new view costs more than one that does not); 0 when nothing is left.
    double room(Clock::time_point now) const;
    /// The frame's own work starts (after the wait).
    void started(Clock::time_point now) { start_ = now; }
    /// The frame was shown (swapped): its work is remembered.
    void shown(Clock::time_point now);

private:
    double period_;
    std::array<double, 8> work_{};  // seconds, the last frames'
    std::size_t frames_ = 0;
    Clock::time_point start_{}, shown_{};
};

}  // namespace vol::viewer
