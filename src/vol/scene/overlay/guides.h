#pragma once
// What a picture must say about itself (DESIGN 11), before any camera: the axes (the dimension that
// drives x, y and z, its scale and its ticks), one legend entry per feature a dimension drives, and
// the account of the records (how many, how many drawn, why the others were not). The overlay
// (scene/overlay/plot_overlay.h) lays these out for a camera and image.
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "vol/data/scale.h"
#include "vol/mapping/instances.h"
#include "vol/mapping/mapping.h"
#include "vol/scene/overlay/ticks.h"

namespace vol {

struct AxisGuide {
    Feature feature = Feature::X;    // X, Y or Z
    std::size_t column = 0;
    std::string dimension;           // the column's name: the axis title
    ColumnKind kind = ColumnKind::Quantitative;
    ScaleKind scale = ScaleKind::Linear;
    bool inverted = false;
    std::vector<Tick> ticks;
    bool shelf = false;              // missing values of this axis sit on a shelf at kShelfPosition
};

enum class LegendKind : std::uint8_t {
    Ramp,      // a colour ramp from the low to the high end of the dimension, nice values along it
    Swatches,  // one colour per category (a nominal dimension)
    Samples,   // sample glyphs at low, middle and high values (shape, size, sand, pose, transparency, ...)
    Tones,     // the sound feature: the pitch at the low and high ends; vibration: its rate at both ends
};
std::string_view legendKindName(LegendKind kind);

struct LegendEntry {
    Feature feature = Feature::Colour1;
    std::size_t column = 0;
    std::string dimension;
    ColumnKind kind = ColumnKind::Quantitative;
    ScaleKind scale = ScaleKind::Linear;
    LegendKind legend = LegendKind::Ramp;
    /// Ramp: nice values along it (position = where on the ramp); Swatches: the categories;
    /// Samples: low, middle, high (position = the feature value of the sample); Tones: low and high.
    std::vector<Tick> ticks;
};

/// The records and what became of them.
struct RecordAccount {
    std::size_t total = 0;    // records considered
    std::size_t drawn = 0;
    /// Why records were not drawn, each with a count: "Horsepower missing", "Price outside --range",
    /// "filtered out by --where". A record missing two dimensions counts under both.
    std::vector<std::pair<std::string, std::size_t>> notDrawn;
    /// Per dimension, records drawn although it is missing (--missing default or shelf).
    std::vector<std::pair<std::string, std::size_t>> drawnMissing;
    MissingMode missing = MissingMode::Skip;
    std::size_t marked = 0;    // drawn at a default, marked
    std::size_t shelved = 0;   // on a shelf
    std::size_t highlighted = 0;
    std::string highlight;     // the highlight expression, empty when none
    std::string clusters;      // what the cluster glyphs are (scene/cluster/clusters.h), empty when none
};

struct PlotGuides {
    std::array<std::optional<AxisGuide>, 3> axes;  // x, y, z; empty where no dimension drives the position
    std::vector<LegendEntry> legend;               // in feature order
    RecordAccount records;
    /// Text labels (--label COLUMN): per glyph, its record's value of the column, "" for none; empty
    /// when no column labels the glyphs.
    std::vector<std::string> labels;
    std::string labelDimension;

    /// Sample-glyph images of the legend, made once per (feature, value, size, preferences) by the
    /// overlay (scene/overlay/plot_overlay.cpp) and kept here.
    struct SampleCache {
        std::mutex mutex;
        std::map<std::string, std::vector<std::uint32_t>> images;  // premultiplied RGBA8, square
    };
    std::shared_ptr<SampleCache> samples = std::make_shared<SampleCache>();
};

/// The guides of a mapping over a table whose columns are seen through `transforms` (one per column).
PlotGuides makeGuides(const Mapping& mapping, const Table& table, std::span<const ColumnTransform> transforms);
/// The account of an instance report (records not drawn by reason, marked and shelved ones).
RecordAccount accountRecords(const InstanceReport& report, const Table& table, const Mapping& mapping, MissingMode mode);

/// "sand colour 1", "x", "transparency": a feature as a legend writes it.
std::string featureLabel(Feature feature);
/// A legend entry's title: "colour 1: Price", "colour 1: Population (log scale)".
std::string legendTitle(const LegendEntry& entry);
/// Whether a feature's legend shows sample glyphs (shape, size, pose, ...), not a ramp or tones.
bool showsSamples(Feature feature);
bool isColourFeature(Feature feature);

}  // namespace vol
