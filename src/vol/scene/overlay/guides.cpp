#include "vol/scene/overlay/guides.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace vol {

std::string_view legendKindName(LegendKind kind) {
    switch (kind) {
        case LegendKind::Ramp: return "ramp";
        case LegendKind::Swatches: return "swatches";
        case LegendKind::Samples: return "samples";
        case LegendKind::Tones: return "tones";
    }
    return "?";
}

std::string legendTitle(const LegendEntry& e) {
    std::string title = featureLabel(e.feature) + ": " + e.dimension;
    if (e.scale != ScaleKind::Linear) title += fmt::format(" ({} scale)", scaleName(e.scale));
    return title;
}

std::string featureLabel(Feature f) {
    std::string s(featureName(f));
    for (char& c : s)
        if (c == '_') c = ' ';
    if (!s.empty() && (s.back() == '1' || s.back() == '2')) s.insert(s.size() - 1, " ");
    return s;
}

bool isColourFeature(Feature f) { return f >= Feature::Colour1 && f <= Feature::FootColour2; }

bool showsSamples(Feature f) { return f != Feature::X && f != Feature::Y && f != Feature::Z && !isColourFeature(f) && f != Feature::Sound &&
                                    f != Feature::Vibration; }

namespace {

// Low, middle and high values of a column through its transform, for sample glyphs and tones.
std::vector<Tick> samples(const Column& column, const ColumnTransform& t, int count) {
    std::vector<Tick> out;
    if (column.kind == ColumnKind::Nominal) {
        const std::size_t n = column.categories.size();
        if (n == 0) return out;
        std::vector<std::size_t> picks = {0};
        if (count == 3 && n > 2) picks.push_back(n / 2);
        if (n > 1) picks.push_back(n - 1);
        for (std::size_t i : picks) out.push_back({static_cast<double>(i), column.categories[i], static_cast<float>(t.toUnit(static_cast<double>(i)))});
        return out;
    }
    if (column.kind == ColumnKind::Ordinal) {
        // few levels: each one
        std::vector<double> levels;
        for (std::size_t i = 0; i < column.size() && levels.size() <= static_cast<std::size_t>(count); ++i)
            if (!column.missing[i] && std::find(levels.begin(), levels.end(), column.values[i]) == levels.end()) levels.push_back(column.values[i]);
        if (levels.size() <= static_cast<std::size_t>(count)) {
            std::sort(levels.begin(), levels.end());
            for (double v : levels)
                if (const double u = t.toUnit(v); !std::isnan(u)) out.push_back({v, formatValue(column, v), static_cast<float>(u)});
            return out;
        }
    }
    // values written to two significant digits of the span (the ends as they are, at that precision);
    // the span in halves, as it may pass the largest double (-1e308..1e308)
    const double halfSpan = 0.5 * t.hi() - 0.5 * t.lo();
    const double step = halfSpan > 0 ? std::pow(10.0, std::floor(std::log10(halfSpan) + std::log10(2.0)) - 1) : 1.0;
    for (int i = 0; i < count; ++i) {
        const double u = count == 1 || t.constant() ? 0.5 : static_cast<double>(i) / (count - 1);
        double v = t.fromUnit(u);
        std::string label;
        if (column.kind == ColumnKind::Time) label = formatValue(column, v);
        else if (column.kind == ColumnKind::Ordinal) v = std::round(v), label = formatValue(column, v);
        else if (i != 0 && i != count - 1) {
            // a value between the ends at two significant digits: of the span on a linear scale, of
            // itself on the others (the middle of a log scale of 1..900,000 is about 950, not 0)
            const double own = v != 0.0 ? std::pow(10.0, std::floor(std::log10(std::abs(v))) - 1) : step;
            const double k = t.kind() == ScaleKind::Linear ? step : own;
            v = std::round(v / k) * k;
            label = formatTickNumber(v, k);
        } else {
            label = formatTickNumber(v, step);
        }
        out.push_back({v, label, static_cast<float>(t.toUnit(v))});
        if (t.constant()) break;
    }
    return out;
}

}  // namespace

PlotGuides makeGuides(const Mapping& mapping, const Table& table, std::span<const ColumnTransform> transforms) {
    PlotGuides g;
    const GlyphType& type = mapping.type();
    for (const FeatureSpec& s : type.features()) {
        const Binding& b = mapping.binding(s.feature);
        if (b.kind != Binding::Kind::Dimension || b.column >= table.columnCount()) continue;
        const Column& c = table.column(b.column);
        const ColumnTransform& t = transforms[b.column];
        if (s.feature == Feature::X || s.feature == Feature::Y || s.feature == Feature::Z) {
            AxisGuide a;
            a.feature = s.feature;
            a.column = b.column;
            a.dimension = c.name;
            a.kind = c.kind;
            a.scale = t.kind();
            a.inverted = t.inverted();
            a.ticks = niceTicks(c, t, 6);
            g.axes[index(s.feature)] = std::move(a);
            continue;
        }
        LegendEntry e;
        e.feature = s.feature;
        e.column = b.column;
        e.dimension = c.name;
        e.kind = c.kind;
        e.scale = t.kind();
        if (isColourFeature(s.feature)) {
            e.legend = c.kind == ColumnKind::Nominal ? LegendKind::Swatches : LegendKind::Ramp;
            e.ticks = niceTicks(c, t, 4);
            if (e.legend == LegendKind::Ramp) {
                // the ends as well, so the ramp says its whole range
                const std::vector<Tick> ends = samples(c, t, 2);
                for (const Tick& k : ends)
                    if (std::none_of(e.ticks.begin(), e.ticks.end(), [&](const Tick& x) { return std::abs(x.position - k.position) < 0.02f; }))
                        e.ticks.push_back(k);
                std::sort(e.ticks.begin(), e.ticks.end(), [](const Tick& a, const Tick& b2) { return a.position < b2.position; });
            }
        } else if (s.feature == Feature::Sound || s.feature == Feature::Vibration) {
            e.legend = LegendKind::Tones;
            e.ticks = samples(c, t, 2);
        } else {
            e.legend = LegendKind::Samples;
            e.ticks = samples(c, t, 3);
        }
        g.legend.push_back(std::move(e));
    }
    return g;
}

RecordAccount accountRecords(const InstanceReport& rep, const Table& table, const Mapping& mapping, MissingMode mode) {
    RecordAccount a;
    a.total = rep.total;
    a.drawn = rep.drawn();
    a.missing = mode;
    a.marked = rep.marked.size();
    a.shelved = rep.shelved;
    // Dimensions in the order the features they drive come.
    std::vector<std::size_t> columns;
    for (const FeatureSpec& s : mapping.type().features()) {
        const Binding& b = mapping.binding(s.feature);
        if (b.kind == Binding::Kind::Dimension && std::find(columns.begin(), columns.end(), b.column) == columns.end()) columns.push_back(b.column);
    }
    for (std::size_t c : columns) {
        const std::string& name = table.column(c).name;
        if (c < rep.missing.size() && rep.missing[c]) {
            if (mode == MissingMode::Skip) a.notDrawn.emplace_back(name + " missing", rep.missing[c]);
            else a.drawnMissing.emplace_back(name, rep.missing[c]);
        }
        if (c < rep.outside.size() && rep.outside[c]) a.notDrawn.emplace_back(name + " outside --range", rep.outside[c]);
    }
    if (rep.filtered) a.notDrawn.emplace_back("filtered out by --where", rep.filtered);
    return a;
}

}  // namespace vol
