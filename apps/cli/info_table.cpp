// `volumetrics info`'s account of a table, shared by the command and the Python module's info().
#include "info_table.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <numeric>

#include "commands.h"
#include "vol/base/text.h"
#include "vol/data/time.h"
#include "vol/glyphs/glyph_type.h"
#include "vol/mapping/mapping.h"
#include "vol/mapping/suggest.h"

#include <nlohmann/json.hpp>

namespace vol::cli {


// Long names and categories (a 10 MB field is valid CSV) are shown cut to a few dozen bytes, at a
// UTF-8 character boundary and with control characters escaped, so that info prints a table and not megabytes.
namespace {
constexpr std::size_t kShownBytes = 40;
std::string shorten(std::string_view s) { return shownText(s, kShownBytes); }
}  // namespace

// Full precision: numbers in shortest round-trip form (every digit the value has, no more), dates
// at the finest unit either end needs.
std::string describeRange(const Column& c) {
    auto r = c.range();
    if (!r) return "(all missing)";
    if (c.kind == ColumnKind::Nominal) return plural(c.categories.size(), "category", "categories");
    if (c.kind == ColumnKind::Time) {
        const TimeUnit unit = std::max(timeUnitOf(r->first), timeUnitOf(r->second));
        return fmt::format("[{}, {}]", formatDateTime(r->first, unit), formatDateTime(r->second, unit));
    }
    return fmt::format("[{}, {}]", r->first, r->second);
}

// The most frequent categories with their counts (ties in category order), then how many more.
std::string describeCategories(const Column& c) {
    if (c.kind != ColumnKind::Nominal) return {};
    constexpr std::size_t kShown = 5;
    std::vector<std::size_t> counts(c.categories.size(), 0);
    for (std::size_t i = 0; i < c.size(); ++i)
        if (!c.missing[i]) ++counts[static_cast<std::size_t>(c.values[i])];
    std::vector<std::size_t> order(counts.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    const std::size_t shown = std::min(kShown, order.size());
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(shown), order.end(),
                      [&](std::size_t a, std::size_t b) { return counts[a] != counts[b] ? counts[a] > counts[b] : a < b; });
    std::vector<std::string> first;
    for (std::size_t i = 0; i < shown; ++i)
        first.push_back(fmt::format("{} ({})", shorten(c.categories[order[i]]), plural(counts[order[i]], "record", "records")));
    std::string s = fmt::format("{}", fmt::join(first, ", "));
    if (c.categories.size() > kShown) s += fmt::format(", ... ({} more)", c.categories.size() - kShown);
    return s;
}

std::string infoText(const Table& t) {
    std::string out;
    out += fmt::format("source: {}\nrows: {}\ncolumns: {}\n", shownText(t.source(), 256), t.rows(), t.columnCount());
    std::size_t w = 4, rw = 5;  // the name and range columns as wide as their widest entry
    std::vector<std::string> ranges;
    for (const Column& c : t.columns()) {
        w = std::max(w, std::min(c.name.size(), kShownBytes));
        ranges.push_back(describeRange(c));
        rw = std::max(rw, ranges.back().size());
    }
    out += fmt::format("  {:<{}}  {:<12}  {:<{}}  {:>8}  {}\n", "name", w, "kind", "range", rw, "missing", "categories (most records first)");
    for (std::size_t i = 0; i < t.columnCount(); ++i) {
        const Column& c = t.column(i);
        out += fmt::format("  {:<{}}  {:<12}  {:<{}}  {:>8}  {}\n", shorten(c.name), w, kindName(c.kind), ranges[i], rw, c.missingCount(),
                   describeCategories(c));
    }
    // what render and view draw when no --map is given (the default glyph type's default mapping)
    const GlyphType* type = findGlyphType(kDefaultGlyphType);
    if (!type || t.columnCount() == 0) return out;
    const std::vector<std::string> mapping = describeMapping(defaultMapping(*type, t), t);
    out += fmt::format("default mapping ({} glyph; --map FEATURE=COLUMN changes it):{}\n", type->name(), mapping.empty() ? " none" : "");
    for (const std::string& line : mapping) out += fmt::format("  {}\n", line);
    return out;
}


namespace {

std::string featuresOf(const FeatureProposal& p) {
    std::vector<std::string> names;
    for (Feature f : p.features) names.emplace_back(featureName(f));
    return fmt::format("{}", fmt::join(names, ", "));
}

}  // namespace

std::string suggestionText(const Table& t, const GlyphType& type) {
    const MappingSuggestion s = suggestMapping(type, t);
    std::string out = fmt::format("suggested mapping ({} glyph): the strongest features for the most telling dimensions\n", type.name());
    out += "dimensions, most telling first (score = spread x share present):\n";
    for (const DimensionRank& d : s.dimensions) {
        const std::string name = shorten(t.column(d.column).name);
        if (d.leftOut.empty())
            out += fmt::format("  {:.2f}  {} (spread {:.2f}, {} distinct, {:.0f}% missing)\n", d.score, name, d.spread, d.distinct, 100.0 * d.missingShare);
        else out += fmt::format("     -  {}: left out, {}\n", name, d.leftOut);
    }
    for (const std::string& line : s.passedOver) out += fmt::format("     -  {}\n", shownText(line, 200));
    out += "features, strongest first:\n";
    std::string flags;
    for (const FeatureProposal& p : s.proposals) {
        const std::string dim = shorten(t.column(p.column).name);
        out += fmt::format("  {} <- {}: {}\n", featuresOf(p), dim, p.reason);
        for (Feature f : p.features) flags += fmt::format(" --map \"{}={}\"", featureName(f), t.column(p.column).name);
    }
    if (s.proposals.empty()) out += "  none (no column suits a feature)\n";
    else out += fmt::format("to draw it: volumetrics render --glyph {}{}\n", type.name(), shownText(flags, 2000));
    return out;
}

std::string suggestionJson(const Table& t, const GlyphType& type) {
    const MappingSuggestion s = suggestMapping(type, t);
    nlohmann::ordered_json j;
    j["glyph"] = std::string(type.name());
    nlohmann::ordered_json dims = nlohmann::ordered_json::array();
    for (const DimensionRank& d : s.dimensions) {
        nlohmann::ordered_json e = {{"name", t.column(d.column).name}, {"kind", std::string(kindName(t.column(d.column).kind))},
                                    {"score", d.score}, {"spread", d.spread}, {"distinct", d.distinct}, {"missing_share", d.missingShare}};
        if (!d.leftOut.empty()) e["left_out"] = d.leftOut;
        dims.push_back(std::move(e));
    }
    j["dimensions"] = std::move(dims);
    j["passed_over"] = s.passedOver;
    nlohmann::ordered_json features = nlohmann::ordered_json::array();
    nlohmann::ordered_json map = nlohmann::ordered_json::array();
    for (const FeatureProposal& p : s.proposals) {
        for (Feature f : p.features) {
            features.push_back({{"feature", std::string(featureName(f))}, {"dimension", t.column(p.column).name}, {"reason", p.reason}});
            map.push_back(fmt::format("{}={}", featureName(f), t.column(p.column).name));
        }
    }
    j["features"] = std::move(features);
    j["map"] = std::move(map);
    return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace vol::cli
