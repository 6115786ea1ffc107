#include "vol/scene/plot_scene.h"

#include <fmt/format.h>

#include <algorithm>

namespace vol {

PlotData makePlotScene(Scene& scene, const Mapping& mapping, const Table& table, const PlotOptions& o) {
    PlotData d;
    d.transforms.reserve(table.columnCount());
    for (std::size_t c = 0; c < table.columnCount(); ++c)
        d.transforms.emplace_back(table.column(c), c < o.scales.size() ? o.scales[c] : ColumnScale{});
    d.normalized = std::make_unique<NormalizedTable>(table, d.transforms);
    scene.type = &mapping.type();
    ColourSettings& colours = scene.prefs.colours;
    colours.categories = {};
    for (const FeatureSpec& f : scene.type->features()) {
        const Binding& b = mapping.binding(f.feature);
        if (isColourFeature(f.feature) && b.kind == Binding::Kind::Dimension && table.column(b.column).kind == ColumnKind::Nominal)
            colours.categories[index(f.feature)] =
                static_cast<std::uint16_t>(std::clamp<std::size_t>(table.column(b.column).categories.size(), 1, 65535));
    }
    Instances inst;
    inst.glyphs = std::move(scene.glyphs);  // its memory, made again
    makeInstances(inst, mapping, table, *d.normalized, {.missing = o.missing, .limit = o.limit, .keep = o.keep});
    scene.glyphs = std::move(inst.glyphs);
    scene.marks.clear();
    d.records.reserve(scene.glyphs.size());
    for (const GlyphInstance& g : scene.glyphs) d.records.push_back(g.record);
    auto mark = [&](std::size_t g, std::uint8_t bits) {
        if (scene.marks.empty()) scene.marks.assign(scene.glyphs.size(), 0);
        scene.marks[g] |= bits;
    };
    for (std::uint32_t g : inst.report.marked) mark(g, kMarkDefaulted);
    std::size_t highlighted = 0;
    if (!o.highlight.empty())
        for (std::size_t g = 0; g < scene.glyphs.size(); ++g) {
            const std::uint32_t r = scene.glyphs[g].record;
            const bool on = r < o.highlight.size() && o.highlight[r];
            highlighted += on;
            mark(g, on ? kMarkHighlighted : kMarkDimmed);
        }
    auto guides = std::make_shared<PlotGuides>(makeGuides(mapping, table, d.transforms));
    guides->records = accountRecords(inst.report, table, mapping, o.missing);
    if (!o.filterText.empty())
        for (auto& [reason, n] : guides->records.notDrawn)
            if (reason == "filtered out by --where") reason = "not matching " + o.filterText;
    if (!o.highlight.empty()) {
        guides->records.highlight = o.highlightText.empty() ? std::string("highlighted") : o.highlightText;
        guides->records.highlighted = highlighted;
    }
    if (o.labelColumn && *o.labelColumn < table.columnCount()) {
        const Column& c = table.column(*o.labelColumn);
        guides->labelDimension = c.name;
        guides->labels.assign(scene.glyphs.size(), std::string());
        for (std::size_t g = 0; g < scene.glyphs.size(); ++g) {
            const std::uint32_t r = scene.glyphs[g].record;
            if (r >= c.size() || (!o.highlight.empty() && !(r < o.highlight.size() && o.highlight[r]))) continue;
            guides->labels[g] = c.isMissing(r) ? std::string("(missing)") : c.rawText(r);
        }
    }
    if (o.missing == MissingMode::Shelf)
        for (auto& a : guides->axes)
            if (a && inst.report.missing[a->column] > 0) a->shelf = true;
    scene.clusters.reset();
    if (o.cluster) {
        addClusterGlyphs(scene, *o.cluster, mapping, table, *d.normalized);
        const ClusterSet& c = *scene.clusters;
        guides->records.clusters = fmt::format("{} cluster glyphs ({}) show their records' means; zoom into one to see them",
                                               c.groups.size(), c.method);
        if (c.unclustered) guides->records.clusters += fmt::format("; {} not in a cluster (a clustered value missing)", c.unclustered);
    }
    scene.guides = std::move(guides);
    d.report = std::move(inst.report);
    return d;
}

}  // namespace vol
