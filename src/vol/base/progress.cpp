#include "vol/base/progress.h"
#include "vol/base/standard_streams.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace vol {

bool PhaseProgress::enabled() {
    static const bool on = [] {
        const char* force = std::getenv("VOL_PROGRESS");
        if (force && std::strcmp(force, "0") == 0) return false;
        if (force && std::strcmp(force, "1") == 0) return true;
        return ::isatty(STDERR_FILENO) == 1;
    }();
    return on;
}

PhaseProgress::PhaseProgress(std::string name, std::string unit) : name_(std::move(name)), unit_(std::move(unit)) {
    if (enabled()) ticker_ = std::thread([this] { run(); });
}

PhaseProgress::~PhaseProgress() {
    if (!ticker_.joinable()) return;
    {
        std::lock_guard lock(mutex_);
        finished_ = true;
    }
    wake_.notify_all();
    ticker_.join();
    if (shown_) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        if (std::uncaught_exceptions() > uncaught_) note("\r\033[K");
        else note("\r\033[K{}: done in {:.1f} s\n", name_, s);
        std::fflush(stderr);
    }
}

std::string PhaseProgress::line(double seconds) const {
    const std::size_t total = total_.load(std::memory_order_relaxed);
    if (total == 0) return fmt::format("{}: {:.1f} s", name_, seconds);
    return fmt::format("{}: {}/{}{}{}, {:.1f} s", name_, done_.load(std::memory_order_relaxed), total, unit_.empty() ? "" : " ",
                       unit_, seconds);
}

void PhaseProgress::run() {
    std::unique_lock lock(mutex_);
    const auto first = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(kDelaySeconds));
    if (wake_.wait_until(lock, first, [this] { return finished_; })) return;
    for (;;) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        // \r and "erase to the end of the line": the line is redrawn in place
        note("\r\033[K{}", line(s));
        std::fflush(stderr);
        shown_ = true;
        if (wake_.wait_for(lock, std::chrono::milliseconds(250), [this] { return finished_; })) return;
    }
}

}  // namespace vol
