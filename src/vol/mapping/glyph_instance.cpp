#include "vol/mapping/glyph_instance.h"

#include <cmath>

namespace vol {

GlyphInstance makeInstance(const Mapping& mapping, const NormalizedTable& table, std::size_t record) {
    GlyphInstance g;
    g.record = static_cast<std::uint32_t>(record);
    for (std::size_t f = 0; f < kFeatureCount; ++f) {
        const Feature feature = static_cast<Feature>(f);
        const Binding& b = mapping.binding(feature);
        float v = mapping.defaultValue(feature);
        if (b.kind == Binding::Kind::Constant) v = b.constant;
        else if (b.kind == Binding::Kind::Dimension) {
            const float x = table.value(b.column, record);
            if (!std::isnan(x)) v = x;
        }
        g.values[f] = v;
    }
    return g;
}

std::vector<GlyphInstance> makeInstances(const Mapping& mapping, const NormalizedTable& table, std::size_t limit) {
    const std::size_t n = limit == 0 ? table.rows() : std::min(limit, table.rows());
    std::vector<GlyphInstance> out;
    out.reserve(n);
    for (std::size_t r = 0; r < n; ++r) out.push_back(makeInstance(mapping, table, r));
    return out;
}

}  // namespace vol
