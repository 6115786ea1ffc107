#pragma once
// Record + mapping -> glyph instance: the feature values that place, shape and colour one glyph.
#include <cstdint>
#include <utility>
#include <vector>

#include "vol/data/normalize.h"
#include "vol/mapping/mapping.h"

namespace vol {

/// The record of a glyph that stands for no single record (a cluster glyph, scene/cluster/clusters.h).
inline constexpr std::uint32_t kNoRecord = UINT32_MAX;

struct GlyphInstance {
    std::uint32_t record = 0;  // row in the table; kNoRecord for a cluster glyph
    FeatureValues values{};    // every feature's value in [0,1] (mapped, constant, or the type's default)
    float extent = 1.0f;       // multiplies the size the size feature gives (a cluster glyph encloses its members)
    float opacity = 1.0f;      // multiplies the palette's opacity; 0: not drawn, not picked (a closed cluster's members)

    float operator[](Feature f) const { return values[index(f)]; }
};

/// A mapping made ready for many records: the instance every record starts from (each feature's
/// constant or the type's default) and the features a dimension drives.
class InstancePlan {
public:
    explicit InstancePlan(const Mapping& mapping);
    /// The instance of one record: a mapped value where the record has one, else the feature's default.
    GlyphInstance instance(const NormalizedTable& table, std::size_t record) const {
        GlyphInstance g = base_;
        g.record = static_cast<std::uint32_t>(record);
        for (const auto& [feature, column] : driven_) {
            const float x = table.value(column, record);
            if (x == x) g.values[feature] = x;  // not NaN (missing or outside the range)
        }
        return g;
    }

private:
    GlyphInstance base_;
    std::vector<std::pair<std::size_t, std::size_t>> driven_;  // (feature index, column)
};

/// Instances for the first `limit` records (all when limit is 0). A missing value takes the
/// feature's default constant.
std::vector<GlyphInstance> makeInstances(const Mapping& mapping, const NormalizedTable& table, std::size_t limit = 0);

/// The instance of one record (InstancePlan(mapping).instance(table, record)).
GlyphInstance makeInstance(const Mapping& mapping, const NormalizedTable& table, std::size_t record);

}  // namespace vol
