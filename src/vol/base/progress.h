#pragma once
// Progress of a long phase on stderr, when stderr is a terminal: after a phase has run for about a
// second, one line "NAME: DONE/TOTAL UNIT, 3.2 s" (or "NAME: 3.2 s" when the phase has no count),
// redrawn a few times a second by a thread of its own, and a last "NAME: done in 4.0 s" (or the line
// cleared, when the phase ends in an exception, so the error message stands alone). Short phases,
// and runs whose stderr is a file or a pipe, print nothing.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

namespace vol {

class PhaseProgress {
public:
    /// `unit` names what DONE/TOTAL count ("stacks", "rows"); the phase starts now.
    explicit PhaseProgress(std::string name, std::string unit = {});
    ~PhaseProgress();
    PhaseProgress(const PhaseProgress&) = delete;
    PhaseProgress& operator=(const PhaseProgress&) = delete;

    /// Thread safe; cheap (two atomic stores).
    void update(std::size_t done, std::size_t total) {
        done_.store(done, std::memory_order_relaxed);
        total_.store(total, std::memory_order_relaxed);
    }
    void operator()(std::size_t done, std::size_t total) { update(done, total); }

    /// Whether progress lines are shown at all (stderr is a terminal, or VOL_PROGRESS=1 forces it).
    static bool enabled();
    /// Seconds a phase runs before its line appears.
    static constexpr double kDelaySeconds = 1.0;

private:
    void run();
    std::string line(double seconds) const;

    std::string name_, unit_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::atomic<std::size_t> done_{0}, total_{0};
    std::mutex mutex_;
    std::condition_variable wake_;
    bool finished_ = false;
    bool shown_ = false;
    int uncaught_ = std::uncaught_exceptions();  // more at the end: the phase failed
    std::thread ticker_;
};

}  // namespace vol
