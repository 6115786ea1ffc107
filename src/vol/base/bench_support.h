#pragma once
// Shared by the benchmarks (`volumetrics bench`, vol_bench_gl): the seed's measured performance
// (appendix H.2, DESIGN 8) and facts about this process and machine.
#include <sys/resource.h>

#include <cstddef>
#include <fstream>
#include <string>

namespace vol {

/// One row of the seed's table: hourglass glyphs, 2 x P4 Xeon 2.4 GHz, GeForce 4, 2004.
struct SeedPerformance {
    std::size_t n;    // glyphs
    double hdFps;     // high-detail frame rate
    double navFps;    // navigation-mode frame rate
    double resliceS;  // seconds to reslice all glyphs
};
inline constexpr SeedPerformance kSeedPerformance[] = {
    {50, 9.05, 145.99, 3.9}, {250, 1.80, 30.33, 19.55}, {500, 0.89, 15.13, 39.3}, {1000, 0.405, 7.5, 78.44}};

/// The seed's row for n glyphs, or nullptr.
inline const SeedPerformance* seedPerformance(std::size_t n) {
    for (const SeedPerformance& r : kSeedPerformance)
        if (r.n == n) return &r;
    return nullptr;
}

/// Peak resident memory of this process, MiB.
inline double peakRssMiB() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;
}

/// The CPU's model name from /proc/cpuinfo.
inline std::string cpuName() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

}  // namespace vol
