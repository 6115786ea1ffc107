#include "vol/scene/plot_scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

namespace vol {

namespace {

// The highlight's marks on the glyphs (kMarkHighlighted, the others kMarkDimmed; other marks kept);
// returns how many are highlighted.
std::size_t markHighlight(Scene& scene, std::span<const std::uint8_t> highlight) {
    for (std::uint8_t& m : scene.marks) m &= static_cast<std::uint8_t>(~(kMarkHighlighted | kMarkDimmed));
    if (highlight.empty()) return 0;
    if (scene.marks.empty()) scene.marks.assign(scene.glyphs.size(), 0);
    std::size_t highlighted = 0;
    for (std::size_t g = 0; g < scene.glyphs.size(); ++g) {
        const std::uint32_t r = scene.glyphs[g].record;
        const bool on = r < highlight.size() && highlight[r];
        highlighted += on;
        scene.marks[g] |= on ? kMarkHighlighted : kMarkDimmed;
    }
    return highlighted;
}

// What the guides say of the highlight (the legend's entry) and the labels it chooses.
void accountHighlight(PlotGuides& guides, const Scene& scene, const Table& table, const PlotOptions& o, std::size_t highlighted) {
    guides.records.highlight = o.highlight.empty() ? std::string() : o.highlightText.empty() ? std::string("highlighted") : o.highlightText;
    guides.records.highlighted = o.highlight.empty() ? 0 : highlighted;
    guides.labels.clear();
    guides.labelDimension.clear();
    if (o.labelColumn && *o.labelColumn < table.columnCount()) {
        const Column& c = table.column(*o.labelColumn);
        guides.labelDimension = c.name;
        guides.labels.assign(scene.glyphs.size(), std::string());
        for (std::size_t g = 0; g < scene.glyphs.size(); ++g) {
            const std::uint32_t r = scene.glyphs[g].record;
            if (r >= c.size() || (!o.highlight.empty() && !(r < o.highlight.size() && o.highlight[r]))) continue;
            guides.labels[g] = c.isMissing(r) ? std::string("(missing)") : c.rawText(r);
        }
    }
}

}  // namespace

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
    const std::size_t highlighted = markHighlight(scene, o.highlight);
    auto guides = std::make_shared<PlotGuides>(makeGuides(mapping, table, d.transforms));
    guides->records = accountRecords(inst.report, table, mapping, o.missing);
    if (!o.filterText.empty())
        for (auto& [reason, n] : guides->records.notDrawn)
            if (reason == "filtered out by --where") reason = "not matching " + o.filterText;
    accountHighlight(*guides, scene, table, o, highlighted);
    if (o.missing == MissingMode::Shelf)
        for (auto& a : guides->axes)
            if (a && inst.report.missing[a->column] > 0) a->shelf = true;
    scene.clusters.reset();
    // Groups asked for, else the automatic clustering of far regions where the preference is on.
    const std::optional<ClusterSpec> automatic =
        !o.cluster && scene.prefs.autoCluster > 0.0f ? std::optional(autoClusterSpec(scene.prefs.autoCluster)) : std::nullopt;
    if (const ClusterSpec* spec = o.cluster ? o.cluster : automatic ? &*automatic : nullptr) {
        addClusterGlyphs(scene, *spec, mapping, table, *d.normalized);
        const ClusterSet& c = *scene.clusters;
        if (c.glyphsPerPixel > 0.0f)  // each view says how many it closes (openClusters)
            guides->records.clusters = fmt::format("clustered over {:g} glyphs/pixel: {} regions, a {} x {} x {} grid",
                                                   c.glyphsPerPixel, c.groups.size(), c.gridCells, c.gridCells, c.gridCells);
        else
            guides->records.clusters = fmt::format("{} cluster glyphs ({}) show their records' means; zoom into one to see them",
                                                   c.groups.size(), c.method);
        if (c.unclustered) guides->records.clusters += fmt::format("; {} not in a cluster (a clustered value missing)", c.unclustered);
    }
    scene.guides = std::move(guides);
    d.report = std::move(inst.report);
    return d;
}

bool rehighlightPlotScene(Scene& scene, const Table& table, const PlotOptions& o) {
    if (!scene.guides || scene.clusters) return false;
    if (!o.highlight.empty() && o.highlight.size() != table.rows()) return false;
    const std::size_t highlighted = markHighlight(scene, o.highlight);
    // a copy: a view being built elsewhere may hold the guides it was given
    auto guides = std::make_shared<PlotGuides>(*scene.guides);
    accountHighlight(*guides, scene, table, o, highlighted);
    scene.guides = std::move(guides);
    return true;
}

}  // namespace vol
