#include "vol/data/two_sphere.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "vol/base/error.h"
#include "vol/base/limits.h"
#include "vol/data/column_builder.h"

namespace vol {

namespace {
// SplitMix64: tiny, seedable, identical on every platform (unlike std:: distributions).
struct SplitMix64 {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0,1)
};
}  // namespace

Table generateTwoSphere(const TwoSphereSettings& settings) {
    if (settings.records == 0 || settings.records > kMaxTwoSphereRecords)
        throw InputError(fmt::format("2sphere: the number of records (-n) must lie in 1..{}, got {}", kMaxTwoSphereRecords,
                                     settings.records));
    // seven columns of a double and a missing flag each
    requireWithinMemoryBudget(static_cast<double>(settings.records) * 7 * (sizeof(double) + 1),
                              fmt::format("2sphere with {} records", settings.records), "generate fewer records (-n)");
    SplitMix64 rng{settings.seed * 0x2545F4914F6CDD1Dull + 1};
    constexpr double kRadius = 0.2;
    const char* kinds[] = {"alpha", "beta", "gamma"};
    ColumnBuilder x("X"), y("Y"), z("Z"), w("W"), trend("Trend"), radius("Radius"), kind("Kind");
    for (std::size_t i = 0; i < settings.records; ++i) {
        const int cluster = rng.uniform() < 0.5 ? 0 : 1;
        const double c = cluster == 0 ? 0.3 : 0.7;
        double dx, dy, dz, r2;
        do {  // rejection sampling: uniform inside the ball
            dx = 2.0 * rng.uniform() - 1.0;
            dy = 2.0 * rng.uniform() - 1.0;
            dz = 2.0 * rng.uniform() - 1.0;
            r2 = dx * dx + dy * dy + dz * dz;
        } while (r2 > 1.0);
        const double px = c + kRadius * dx, py = c + kRadius * dy, pz = c + kRadius * dz;
        x.addNumber(px);
        y.addNumber(py);
        z.addNumber(pz);
        w.addNumber(cluster);
        trend.addNumber(0.5 * (px + py) + 0.05 * (rng.uniform() - 0.5));
        radius.addNumber(kRadius * std::sqrt(r2));
        const double angle = std::atan2(dy, dx) + std::numbers::pi;  // [0, 2pi]
        kind.addText(kinds[static_cast<int>(angle / (2.0 * std::numbers::pi) * 3.0) % 3]);
    }
    std::vector<Column> columns;
    for (ColumnBuilder* b : {&x, &y, &z, &w, &trend, &radius, &kind}) columns.push_back(std::move(*b).finish());
    return Table(fmt::format("2sphere(n={}, seed={})", settings.records, settings.seed), std::move(columns));
}

}  // namespace vol
