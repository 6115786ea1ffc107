#include "vol/mapping/instances.h"

#include <algorithm>
#include <cmath>

namespace vol {

std::string_view missingModeName(MissingMode mode) {
    switch (mode) {
        case MissingMode::Skip: return "skip";
        case MissingMode::Default: return "default";
        case MissingMode::Shelf: return "shelf";
    }
    return "?";
}

std::optional<MissingMode> parseMissingMode(std::string_view name) {
    for (MissingMode m : {MissingMode::Skip, MissingMode::Default, MissingMode::Shelf})
        if (missingModeName(m) == name) return m;
    return std::nullopt;
}

Instances makeInstances(const Mapping& mapping, const Table& table, const NormalizedTable& normalized, const InstanceOptions& o) {
    Instances out;
    makeInstances(out, mapping, table, normalized, o);
    return out;
}

void makeInstances(Instances& out, const Mapping& mapping, const Table& table, const NormalizedTable& normalized, const InstanceOptions& o) {
    out.glyphs.clear();
    out.report = {};
    const std::size_t rows = o.limit == 0 ? normalized.rows() : std::min(o.limit, normalized.rows());
    if (out.glyphs.capacity() > 2 * rows + 4096) std::vector<GlyphInstance>().swap(out.glyphs);  // not kept for a far smaller table
    InstanceReport& rep = out.report;
    const std::size_t n = o.limit == 0 ? normalized.rows() : std::min(o.limit, normalized.rows());
    rep.total = n;
    rep.missing.assign(table.columnCount(), 0);
    rep.outside.assign(table.columnCount(), 0);
    const GlyphType& type = mapping.type();
    // The mapped dimensions, each once.
    std::vector<std::size_t> mapped;
    for (const FeatureSpec& s : type.features()) {
        const Binding& b = mapping.binding(s.feature);
        if (b.kind == Binding::Kind::Dimension && std::find(mapped.begin(), mapped.end(), b.column) == mapped.end()) mapped.push_back(b.column);
    }
    const InstancePlan plan(mapping);
    out.glyphs.reserve(n);
    for (std::size_t r = 0; r < n; ++r) {
        if (!o.keep.empty() && (r >= o.keep.size() || !o.keep[r])) {
            ++rep.filtered;
            continue;
        }
        bool anyMissing = false, anyOutside = false;
        for (const std::size_t c : mapped) {
            if (!std::isnan(normalized.value(c, r))) continue;
            if (table.column(c).isMissing(r)) ++rep.missing[c], anyMissing = true;
            else ++rep.outside[c], anyOutside = true;
        }
        if (anyOutside || (anyMissing && o.missing == MissingMode::Skip)) {
            ++rep.skipped;
            continue;
        }
        GlyphInstance g = plan.instance(normalized, r);  // a missing value takes the feature's default
        if (anyMissing) {
            bool marked = false, shelved = false;
            for (std::size_t f = 0; f < kFeatureCount; ++f) {
                const Binding& b = mapping.binding(static_cast<Feature>(f));
                if (b.kind != Binding::Kind::Dimension || !table.column(b.column).isMissing(r)) continue;
                const bool position = f <= index(Feature::Z);
                if (position && o.missing == MissingMode::Shelf) g.values[f] = kShelfPosition, shelved = true;
                else marked = true;
            }
            if (marked) rep.marked.push_back(static_cast<std::uint32_t>(out.glyphs.size()));
            if (shelved) ++rep.shelved;
        }
        out.glyphs.push_back(g);
    }
}

}  // namespace vol
