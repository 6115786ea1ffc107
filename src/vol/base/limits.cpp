#include "vol/base/limits.h"

#include <fmt/format.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <mutex>

#include "vol/base/error.h"
#include "vol/base/text.h"

namespace vol {

namespace {
std::mutex limitsMutex;
ResourceLimits current;

std::size_t cgroupLimit() {
    // cgroup v2, then v1; "max" (or a huge v1 value) means no limit
    for (const char* file : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
        std::ifstream in(file);
        std::string text;
        if (!(in >> text)) continue;
        unsigned long long v = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec == std::errc() && ptr == text.data() + text.size() && v > 0) return static_cast<std::size_t>(v);
    }
    return SIZE_MAX;
}
}  // namespace

std::size_t availableMemoryBytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    const std::size_t physical = pages > 0 && page > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(page)
                                                       : std::size_t{4} << 30;
    return std::min(physical, cgroupLimit());
}

std::size_t defaultMemoryBudget() {
    return static_cast<std::size_t>(static_cast<double>(availableMemoryBytes()) * kDefaultMemoryFraction);
}

ResourceLimits resourceLimits() {
    std::lock_guard lock(limitsMutex);
    ResourceLimits l = current;
    if (l.memoryBudget == 0) l.memoryBudget = current.memoryBudget = defaultMemoryBudget();
    return l;
}

void setResourceLimits(const ResourceLimits& limits) {
    std::lock_guard lock(limitsMutex);
    current = limits;
}

std::optional<std::size_t> parseByteSize(std::string_view text, std::string* why) {
    const auto bad = [&](std::string_view problem) -> std::optional<std::size_t> {
        if (why)
            *why = fmt::format("expected a size such as 8G, 512M, 2000000000 or 25% (of the memory), got {}{}", quotedText(text),
                               problem);
        return std::nullopt;
    };
    std::string_view t = text;
    if (t.empty() || !(t.front() >= '0' && t.front() <= '9')) return bad("");
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || !std::isfinite(v)) return bad(" (not a number)");
    std::string_view unit = t.substr(static_cast<std::size_t>(ptr - t.data()));
    double bytes = v;
    if (unit == "%") {
        if (v <= 0.0 || v > 100.0) return bad(" (a percentage must lie in (0, 100])");
        bytes = static_cast<double>(availableMemoryBytes()) * v / 100.0;
    } else {
        if (unit.ends_with("iB")) unit.remove_suffix(2);
        else if (unit.size() > 1 && (unit.back() == 'B' || unit.back() == 'b')) unit.remove_suffix(1);
        else if (unit == "B" || unit == "b") unit = {};
        double scale = 1.0;
        if (unit.size() > 1) return bad(" (unknown unit)");
        if (!unit.empty()) {
            switch (unit.front()) {
                case 'k': case 'K': scale = 1024.0; break;
                case 'm': case 'M': scale = 1024.0 * 1024.0; break;
                case 'g': case 'G': scale = 1024.0 * 1024.0 * 1024.0; break;
                case 't': case 'T': scale = 1024.0 * 1024.0 * 1024.0 * 1024.0; break;
                default: return bad(" (unknown unit)");
            }
        }
        bytes = v * scale;
    }
    if (bytes < 1.0) return bad(" (zero)");
    if (bytes >= 1.8e19) return bad(" (too large)");
    return static_cast<std::size_t>(bytes);
}

std::string formatBytes(double bytes) {
    if (bytes < 1024.0) return fmt::format("{:.0f} B", bytes);
    const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    int u = -1;
    while (bytes >= 1024.0 && u < 5) bytes /= 1024.0, ++u;
    return fmt::format("{:.1f} {}", bytes, units[u]);
}

std::size_t residentBytes() {
    std::ifstream in("/proc/self/statm");
    std::size_t pages = 0, resident = 0;
    if (!(in >> pages >> resident)) return 0;
    return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

bool withinMemoryBudget(double bytes) {
    // What the process holds already counts too: the budget bounds the whole process.
    return !(bytes + static_cast<double>(residentBytes()) > static_cast<double>(resourceLimits().memoryBudget));
}

void requireWithinMemoryBudget(double bytes, std::string_view what, std::string_view hint) {
    if (withinMemoryBudget(bytes)) return;
    const std::size_t budget = resourceLimits().memoryBudget;
    const double held = static_cast<double>(residentBytes());
    std::string need = formatBytes(bytes), have = formatBytes(static_cast<double>(budget));
    if (need == have)  // just over: the rounded figures alone would read as equal
        need += fmt::format(" ({:.0f} bytes)", bytes), have += fmt::format(" ({} bytes)", budget);
    const std::string inUse = held >= 0.05 * static_cast<double>(budget) || bytes <= static_cast<double>(budget)
                                  ? fmt::format(" with the {} in use", formatBytes(held))
                                  : std::string();
    const std::string tail = fmt::format("more than the memory budget of {} (--memory-budget){}{}", have, hint.empty() ? "" : "; ", hint);
    if (bytes <= 0) throw InputError(fmt::format("{}: {} in use, {}", what, formatBytes(held), tail));  // a check of what is held
    throw InputError(fmt::format("{} would need about {}{}, {}", what, need, inUse, tail));
}

}  // namespace vol
