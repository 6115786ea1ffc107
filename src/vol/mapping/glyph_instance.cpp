#include "vol/mapping/glyph_instance.h"

#include <cmath>

namespace vol {

InstancePlan::InstancePlan(const Mapping& mapping) {
    for (std::size_t f = 0; f < kFeatureCount; ++f) {
        const Feature feature = static_cast<Feature>(f);
        const Binding& b = mapping.binding(feature);
        base_.values[f] = b.kind == Binding::Kind::Constant ? b.constant : mapping.defaultValue(feature);
        if (b.kind == Binding::Kind::Dimension) driven_.emplace_back(f, b.column);
    }
}

GlyphInstance makeInstance(const Mapping& mapping, const NormalizedTable& table, std::size_t record) {
    return InstancePlan(mapping).instance(table, record);
}

std::vector<GlyphInstance> makeInstances(const Mapping& mapping, const NormalizedTable& table, std::size_t limit) {
    const std::size_t n = limit == 0 ? table.rows() : std::min(limit, table.rows());
    const InstancePlan plan(mapping);
    std::vector<GlyphInstance> out;
    out.reserve(n);
    for (std::size_t r = 0; r < n; ++r) out.push_back(plan.instance(table, r));
    return out;
}

}  // namespace vol
