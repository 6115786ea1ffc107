#pragma once
// The resource limits of this process: the memory budget that every large allocation is estimated
// against before it is made, the longest wait for a data source, and the most rows a source may
// deliver. The executables set them once from their flags (--memory-budget, --timeout, --max-rows)
// before any work starts; library users and tests may set them too. Reading them is thread safe.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace vol {

/// Fraction of the machine's memory (or of the cgroup's limit, when lower) the default budget allows.
inline constexpr double kDefaultMemoryFraction = 0.5;
/// Rows a source may deliver unless --max-rows says otherwise.
inline constexpr std::size_t kDefaultMaxRows = 10'000'000;
/// Seconds a database statement may run, and a pipe or FIFO may stay silent, unless --timeout says otherwise.
inline constexpr double kDefaultTimeoutSeconds = 60.0;
/// The largest mapping file and viewer script the tool reads (they are small hand-written files).
inline constexpr std::size_t kMaxMappingFileBytes = 1u << 20;
inline constexpr std::size_t kMaxScriptFileBytes = 1u << 20;

struct ResourceLimits {
    std::size_t memoryBudget = 0;  // bytes; 0 = the default (kDefaultMemoryFraction of the memory)
    double timeoutSeconds = kDefaultTimeoutSeconds;  // 0 = no limit
    std::size_t maxRows = kDefaultMaxRows;
};

/// The limits now in force (memoryBudget resolved: never 0).
ResourceLimits resourceLimits();
void setResourceLimits(const ResourceLimits& limits);

/// Physical memory, or the cgroup's memory limit when that is lower, in bytes.
std::size_t availableMemoryBytes();
/// kDefaultMemoryFraction of availableMemoryBytes().
std::size_t defaultMemoryBudget();

/// A size as the user writes it: bytes, or with a K, M, G or T suffix (powers of 1024, an optional
/// trailing B or iB), or a percentage of the memory ("25%"); nullopt with `why` set when malformed.
std::optional<std::size_t> parseByteSize(std::string_view text, std::string* why = nullptr);

/// "512 B", "3.2 MiB", "41.7 GiB".
std::string formatBytes(double bytes);

/// Resident memory of this process, bytes (0 when unknown).
std::size_t residentBytes();

/// @throws InputError "WHAT would need about 41.7 GiB, more than the memory budget of 12.0 GiB
///         (--memory-budget); HINT" when bytes, with the memory the process holds already, exceed
///         the budget. Call it before allocating.
void requireWithinMemoryBudget(double bytes, std::string_view what, std::string_view hint);
/// Whether requireWithinMemoryBudget(bytes, ...) would pass.
bool withinMemoryBudget(double bytes);

}  // namespace vol
