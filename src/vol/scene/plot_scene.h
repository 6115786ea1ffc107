#pragma once
// A scene that reads truthfully (DESIGN 11), from a table and a mapping: the glyphs of the records
// that can be drawn (missing values by the chosen mode, values outside a range never), the marks of
// records drawn at a default or highlighted, categorical colours for nominal dimensions, and the
// guides (axes, legend, the account of records) the overlay draws. The CLI and the viewer build
// their scenes with it.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "vol/data/normalize.h"
#include "vol/data/scale.h"
#include "vol/mapping/instances.h"
#include "vol/scene/cluster/clusters.h"
#include "vol/scene/overlay/guides.h"
#include "vol/scene/scene.h"

namespace vol {

struct PlotOptions {
    MissingMode missing = MissingMode::Skip;
    std::size_t limit = 0;                    // first N records (0 = all)
    std::span<const ColumnScale> scales;      // per column; empty = linear everywhere
    std::span<const std::uint8_t> keep;       // per record, 0 = filtered out; empty = keep all
    std::span<const std::uint8_t> highlight;  // per record, 1 = highlighted (the others dimmed); empty = none
    std::string highlightText;                // what the legend says the highlight is
    std::string filterText;                   // what the notes say the filter is
    const ClusterSpec* cluster = nullptr;     // group the records into cluster glyphs (scene/cluster/clusters.h); null: none
    /// A column whose values label the highlighted glyphs (all of them without a highlight) in the
    /// picture (--label); none: no labels.
    std::optional<std::size_t> labelColumn;
};

/// What a plot scene was made from: the transforms and normalized values of the columns, and what
/// became of the records.
struct PlotData {
    std::vector<ColumnTransform> transforms;  // per column
    std::unique_ptr<NormalizedTable> normalized;
    InstanceReport report;
    std::vector<std::uint32_t> records;       // per record glyph, its record (increasing); cluster glyphs follow them
};

/// Fills scene.type, glyphs, marks, guides and the colour categories of `scene.prefs`; keeps the other
/// preferences. @throws InputError when a scale cannot apply (data/scale.h).
PlotData makePlotScene(Scene& scene, const Mapping& mapping, const Table& table, const PlotOptions& options = {});

/// The highlight of a scene makePlotScene made changed, and nothing else (`o` as it was but for
/// highlight, highlightText and labelColumn): the glyphs' marks, the legend's highlight entry and the
/// labels made again, the glyphs kept (a selection over 10^5 records in the viewer: a fraction of a
/// millisecond against making the scene). False, and the scene unchanged, where it cannot be done so
/// (cluster glyphs, a highlight of another table): make the scene again.
bool rehighlightPlotScene(Scene& scene, const Table& table, const PlotOptions& o);

}  // namespace vol
