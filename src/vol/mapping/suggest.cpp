#include "vol/mapping/suggest.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "vol/glyphs/glyph_type.h"

namespace vol {

namespace {

// Entropy of counts over that of `bins` equal ones: 1 when the values fill kSpreadBins bins alike, 0 when
// they sit in one; a dimension of few values (or categories) tells less than one that spreads.
double entropyOf(const std::vector<std::size_t>& counts, std::size_t bins) {
    const double total = static_cast<double>(std::accumulate(counts.begin(), counts.end(), std::size_t{0}));
    if (total <= 0 || bins < 2) return 0;
    double h = 0;
    for (std::size_t n : counts)
        if (n) h -= (static_cast<double>(n) / total) * std::log(static_cast<double>(n) / total);
    return h / std::log(static_cast<double>(bins));
}

DimensionRank rankOf(const Table& table, std::size_t c) {
    const Column& col = table.column(c);
    DimensionRank d;
    d.column = c;
    d.missingShare = col.size() ? static_cast<double>(col.missingCount()) / static_cast<double>(col.size()) : 1.0;
    std::vector<double> present;
    present.reserve(col.size() - col.missingCount());
    for (std::size_t r = 0; r < col.size(); ++r)
        if (!col.isMissing(r)) present.push_back(col.values[r]);
    std::sort(present.begin(), present.end());
    d.distinct = static_cast<std::size_t>(std::unique(present.begin(), present.end()) - present.begin());
    present.resize(d.distinct);
    if (!usableDimension(col)) d.leftOut = col.missingCount() >= col.size() ? "no values" : "an identifier (a different value in every record)";
    else if (d.distinct < 2) d.leftOut = "a single value";
    if (!d.leftOut.empty()) return d;
    if (col.kind == ColumnKind::Nominal) {
        std::vector<std::size_t> counts(col.categories.size(), 0);
        for (std::size_t r = 0; r < col.size(); ++r)
            if (!col.isMissing(r)) ++counts[static_cast<std::size_t>(col.values[r])];
        d.spread = entropyOf(counts, kSpreadBins);
    } else {
        const double lo = present.front(), hi = present.back();
        std::vector<std::size_t> counts(kSpreadBins, 0);
        for (std::size_t r = 0; r < col.size(); ++r)
            if (!col.isMissing(r))
                ++counts[std::min<std::size_t>(kSpreadBins - 1, static_cast<std::size_t>((col.values[r] - lo) / (hi - lo) * kSpreadBins))];
        d.spread = entropyOf(counts, kSpreadBins);
    }
    d.score = d.spread * (1.0 - d.missingShare);
    return d;
}

// Pearson r of two numeric columns over the records both have.
double correlation(const Column& a, const Column& b) {
    double n = 0, ma = 0, mb = 0;
    for (std::size_t r = 0; r < a.size(); ++r)
        if (!a.isMissing(r) && !b.isMissing(r)) n += 1, ma += a.values[r], mb += b.values[r];
    if (n < 3) return 0;
    ma /= n, mb /= n;
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t r = 0; r < a.size(); ++r)
        if (!a.isMissing(r) && !b.isMissing(r)) {
            const double da = a.values[r] - ma, db = b.values[r] - mb;
            sab += da * db, saa += da * da, sbb += db * db;
        }
    return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
}

std::string numbers(const DimensionRank& d) {
    return fmt::format("spread {:.2f}, {} distinct values, {:.0f}% missing", d.spread, d.distinct, 100.0 * d.missingShare);
}

struct Slot {
    std::vector<Feature> features;
    const char* strength;  // why the feature comes where it does
    bool (*fits)(const Column&);
};

bool anyNumeric(const Column& c) { return c.kind != ColumnKind::Nominal; }
bool numericNotTime(const Column& c) { return anyNumeric(c) && fitsShape(c); }

}  // namespace

MappingSuggestion suggestMapping(const GlyphType& type, const Table& table) {
    MappingSuggestion s{.mapping = Mapping(type), .dimensions = {}, .proposals = {}, .passedOver = {}};
    for (std::size_t c = 0; c < table.columnCount(); ++c) s.dimensions.push_back(rankOf(table, c));
    std::stable_sort(s.dimensions.begin(), s.dimensions.end(), [](const DimensionRank& a, const DimensionRank& b) {
        if (a.leftOut.empty() != b.leftOut.empty()) return a.leftOut.empty();
        return a.score > b.score;
    });
    // The features by strength (seed 2.2.1; Cleveland and McGill 1984, Mackinlay 1986): position, then
    // colour (a nominal dimension's groups; the seed finds more than six colours confusing), size, shape,
    // texture (seen only close up, on few objects).
    std::vector<Feature> colour;
    for (Feature f : {Feature::Colour1, Feature::SandColour1, Feature::HeadColour1})
        if (type.accepts(f)) colour.push_back(f);
    const std::vector<Slot> slots = {
        {{Feature::X}, "position, the strongest feature", anyNumeric},
        {{Feature::Y}, "position", anyNumeric},
        {{Feature::Z}, "position (depth)", anyNumeric},
        {colour, "colour, next after position: groups read apart", colourGroups},
        {{Feature::Size}, "size, after colour", numericNotTime},
        {{Feature::Shape}, "shape, after size (never an identifier or a date)", numericNotTime},
        {{Feature::Texture}, "texture, the weakest: seen only close up", numericNotTime},
    };
    std::vector<std::size_t> chosen;
    std::vector<bool> taken(table.columnCount(), false), duplicate(table.columnCount(), false);
    for (const Slot& slot : slots) {
        if (slot.features.empty() || !type.accepts(slot.features.front())) continue;
        for (const DimensionRank& d : s.dimensions) {
            const Column& col = table.column(d.column);
            if (!d.leftOut.empty() || taken[d.column] || duplicate[d.column] || !slot.fits(col)) continue;
            // a near-duplicate of a dimension already shown tells nothing new: passed over for good
            std::optional<std::size_t> twin;
            double r = 0;
            if (anyNumeric(col))
                for (std::size_t other : chosen)
                    if (anyNumeric(table.column(other)) && std::abs(r = correlation(col, table.column(other))) >= kNearDuplicate) {
                        twin = other;
                        break;
                    }
            if (twin) {
                duplicate[d.column] = true;
                s.passedOver.push_back(fmt::format("{}: a near-duplicate of {} (r = {:.2f})", col.name, table.column(*twin).name, r));
                continue;
            }
            taken[d.column] = true;
            chosen.push_back(d.column);
            for (Feature f : slot.features) s.mapping.bind(f, {.kind = Binding::Kind::Dimension, .column = d.column, .constant = 0});
            std::string why = fmt::format("{}, for the most telling dimension left ({})", slot.strength, numbers(d));
            if (col.kind == ColumnKind::Nominal && col.categories.size() > 6) why += "; over six categories (the seed finds more than six colours confusing)";
            s.proposals.push_back({slot.features, d.column, std::move(why)});
            break;
        }
    }
    return s;
}

}  // namespace vol
