#pragma once
// Record + mapping -> glyph instance: the feature values that place, shape and colour one glyph.
#include <cstdint>
#include <vector>

#include "vol/data/normalize.h"
#include "vol/mapping/mapping.h"

namespace vol {

struct GlyphInstance {
    std::uint32_t record = 0;  // row in the table
    FeatureValues values{};    // every feature's value in [0,1] (mapped, constant, or the type's default)

    float operator[](Feature f) const { return values[index(f)]; }
};

/// Instances for the first `limit` records (all when limit is 0). A missing value takes the
/// feature's default constant.
std::vector<GlyphInstance> makeInstances(const Mapping& mapping, const NormalizedTable& table, std::size_t limit = 0);

/// The instance of one record.
GlyphInstance makeInstance(const Mapping& mapping, const NormalizedTable& table, std::size_t record);

}  // namespace vol
