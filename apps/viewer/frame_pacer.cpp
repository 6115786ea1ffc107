#include "frame_pacer.h"

#include <algorithm>

namespace vol::viewer {

double FramePacer::room(Clock::time_point now) const {
    if (frames_ == 0) return 0;  // no frame shown yet: no measure of the work
    const double since = std::chrono::duration<double>(now - shown_).count();
    const double work = *std::max_element(work_.begin(), work_.end());
    return std::max(0.0, period_ - since - work);
}

void FramePacer::shown(Clock::time_point now) {
    work_[frames_++ % work_.size()] = std::chrono::duration<double>(now - start_).count();
    shown_ = now;
}

}  // namespace vol::viewer
