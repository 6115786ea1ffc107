#pragma once
// The seed's test data set (DESIGN 9): records in two sphere-shaped clusters, reproducible from a seed.
#include <cstdint>
#include <string>

#include "vol/data/table.h"

namespace vol {

/// The most records the generator makes (about 60 bytes each; more is a mistake, not a data set).
inline constexpr std::size_t kMaxTwoSphereRecords = 10'000'000;

struct TwoSphereSettings {
    std::size_t records = 1000;
    std::uint64_t seed = 1;
};

/// Columns: X, Y, Z (position, uniform inside one of two spheres of radius 0.2 centred at
/// (0.3,0.3,0.3) and (0.7,0.7,0.7)), W (cluster id 0 or 1), Trend (rises with X+Y, with noise),
/// Radius (distance from the record's cluster centre) and Kind (nominal: "alpha", "beta", "gamma",
/// by angle around the cluster's axis).
/// @throws InputError when records is 0 or more than kMaxTwoSphereRecords.
Table generateTwoSphere(const TwoSphereSettings& settings);

}  // namespace vol
