#include "vol/mapping/mapping.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <optional>
#include <cmath>
#include <charconv>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "vol/base/assert.h"
#include "vol/base/error.h"
#include "vol/base/input_file.h"
#include "vol/base/json_document.h"
#include "vol/base/limits.h"
#include "vol/base/text.h"

namespace vol {

float Mapping::defaultValue(Feature f) const {
    if (f == Feature::Texture && binding(Feature::TextureOrientation).kind != Binding::Kind::Default) return kTextureForOrientation;
    return type_->defaultValue(f);
}

void Mapping::bind(Feature f, Binding b) {
    VOL_ASSERT(type_->accepts(f), "Mapping::bind(): the glyph type does not have this feature");
    bindings_[index(f)] = b;
}

Mapping Mapping::withType(const GlyphType& type) const {
    Mapping m(type);
    for (const FeatureSpec& s : type.features()) m.bindings_[index(s.feature)] = bindings_[index(s.feature)];
    return m;
}

std::string featureNames(const GlyphType& type) {
    std::vector<std::string_view> names;
    for (const FeatureSpec& s : type.features()) names.push_back(featureName(s.feature));
    return fmt::format("{}", fmt::join(names, ", "));
}

namespace {

// The table's dimensions for a message: the first few, shortened, and how many more there are.
std::string dimensionNames(const Table& table) {
    if (table.columnCount() == 0) return "(none)";
    constexpr std::size_t kListed = 20;
    std::vector<std::string> names;
    for (std::size_t c = 0; c < table.columnCount() && c < kListed; ++c) names.push_back(shownText(table.column(c).name));
    std::string s = fmt::format("{}", fmt::join(names, ", "));
    if (table.columnCount() > kListed) s += fmt::format(", ... ({} more)", table.columnCount() - kListed);
    return s;
}

Feature requireFeature(const GlyphType& type, std::string_view name, const std::string& where) {
    auto f = parseFeature(name);
    if (!f || !type.accepts(*f))
        throw InputError(fmt::format("{}unknown feature {} for the {} glyph; valid features: {}", where, quotedText(name),
                                     type.name(), featureNames(type)));
    return *f;
}

std::size_t requireDimension(const Table& table, std::string_view name, const std::string& where) {
    auto c = table.find(name);
    if (!c) throw InputError(fmt::format("{}unknown dimension {}; dimensions: {}", where, quotedText(name), dimensionNames(table)));
    return *c;
}

Binding constantBinding(double v, std::string_view feature, const std::string& where) {
    if (!(v >= 0.0 && v <= 1.0))
        throw InputError(fmt::format("{}constant for {} must lie in [0,1], got {}", where, quotedText(feature), v));
    return {.kind = Binding::Kind::Constant, .column = 0, .constant = static_cast<float>(v)};
}

}  // namespace

Mapping defaultMapping(const GlyphType& type, const Table& table) {
    Mapping m(type);
    auto bindIf = [&](Feature f, std::optional<std::size_t> column) {
        if (column && type.accepts(f)) m.bind(f, {.kind = Binding::Kind::Dimension, .column = *column, .constant = 0});
    };
    auto x = table.find("X"), y = table.find("Y"), z = table.find("Z"), w = table.find("W");
    if (x && y && z) {
        bindIf(Feature::X, x);
        bindIf(Feature::Y, y);
        bindIf(Feature::Z, z);
        bindIf(Feature::Shape, w);
        bindIf(Feature::SandHeight, z);  // seed table H.1
        bindIf(Feature::SandColour1, x);
        bindIf(Feature::SandColour2, y);
        bindIf(Feature::HeadColour1, x);
        bindIf(Feature::FootColour1, y);
        bindIf(Feature::Colour1, x);
        bindIf(Feature::Colour2, y);
        return m;
    }
    // Columns with few missing values first: a column missing more than kFewMissing of its values
    // comes after every column that is not, those in order of how many they miss; a column with no
    // value at all is never chosen. Ties keep the table's order.
    std::vector<std::size_t> numeric;
    std::vector<std::size_t> missing(table.columnCount(), 0);
    std::optional<std::size_t> groups;  // the first nominal column with a few categories
    for (std::size_t c = 0; c < table.columnCount(); ++c) {
        const Column& col = table.column(c);
        missing[c] = col.missingCount();
        if (!usableDimension(col)) continue;
        if (col.kind != ColumnKind::Nominal) numeric.push_back(c);
        else if (!groups && colourGroups(col)) groups = c;
    }
    const auto rank = [&](std::size_t c) {
        const bool few = static_cast<double>(missing[c]) <= kFewMissing * static_cast<double>(table.rows());
        return few ? std::size_t{0} : missing[c];
    };
    std::stable_sort(numeric.begin(), numeric.end(), [&](std::size_t a, std::size_t b) { return rank(a) < rank(b); });
    const Feature order[] = {Feature::X, Feature::Y, Feature::Z};
    for (std::size_t n = 0; n < numeric.size() && n < 3; ++n) bindIf(order[n], numeric[n]);
    // shape: the next column that is not a date (a morph read off a date says little)
    for (std::size_t n = 3; n < numeric.size(); ++n)
        if (fitsShape(table.column(numeric[n]))) {
            bindIf(Feature::Shape, numeric[n]);
            break;
        }
    if (groups) {
        bindIf(Feature::Colour1, groups);
        bindIf(Feature::SandColour1, groups);
        bindIf(Feature::HeadColour1, groups);
    }
    return m;
}

bool usableDimension(const Column& column) { return column.missingCount() < column.size() && !looksLikeIdentifier(column); }

bool fitsShape(const Column& column) { return usableDimension(column) && column.kind != ColumnKind::Time; }

bool colourGroups(const Column& column) {
    return column.kind == ColumnKind::Nominal && column.categories.size() >= 2 && column.categories.size() <= kDefaultColourCategories;
}

bool looksLikeIdentifier(const Column& column) {
    const std::size_t present = column.size() - column.missingCount();
    if (present < 2) return false;
    if (column.kind == ColumnKind::Nominal) return column.categories.size() == present;
    // numbers: a run of at least kIdentifierRun whole numbers (fewer may well be a measurement)
    if (column.kind == ColumnKind::Time || present < kIdentifierRun) return false;
    const auto range = column.range();
    if (!range || range->second - range->first + 1.0 != static_cast<double>(present)) return false;
    std::vector<std::uint8_t> seen(present, 0);
    for (std::size_t r = 0; r < column.size(); ++r) {
        if (column.isMissing(r)) continue;
        const double v = column.values[r];
        if (v != std::floor(v)) return false;
        std::uint8_t& s = seen[static_cast<std::size_t>(v - range->first)];
        if (s) return false;
        s = 1;
    }
    return true;
}

Mapping applyAssignments(Mapping m, const Table& table, std::span<const std::string> assignments) {
    std::map<Feature, std::string> seen;
    for (const std::string& a : assignments) {
        const std::string where = fmt::format("--map {}: ", shownText(a));
        const auto eq = a.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == a.size())
            throw InputError(fmt::format("{}expected FEATURE=DIMENSION, FEATURE=CONSTANT or FEATURE=none", where));
        const std::string fname = a.substr(0, eq), target = a.substr(eq + 1);
        const Feature f = requireFeature(m.type(), fname, where);
        if (auto it = seen.find(f); it != seen.end())
            throw InputError(fmt::format("{}feature \"{}\" is mapped twice (to {} and {}); a feature takes at most one dimension",
                                         where, featureName(f), quotedText(it->second), quotedText(target)));
        seen.emplace(f, target);
        if (target == "none") {
            m.unbind(f);
        } else if (auto c = table.find(target)) {
            m.bind(f, {.kind = Binding::Kind::Dimension, .column = *c, .constant = 0});
        } else {
            double v = 0;
            auto [p, ec] = std::from_chars(target.data(), target.data() + target.size(), v);
            if (ec != std::errc() || p != target.data() + target.size())
                throw InputError(fmt::format("{}unknown dimension {}; dimensions: {} (or a constant in [0,1], or none)",
                                             where, quotedText(target), dimensionNames(table)));
            m.bind(f, constantBinding(v, featureName(f), where));
        }
    }
    return m;
}

namespace {
// A mapping is an object of two levels: {"glyph": ..., "features": {...}}.
constexpr int kMaxMappingJsonDepth = 8;
}  // namespace

Mapping parseMappingJson(std::string_view text, const std::string& fileName, const Table& table) {
    using nlohmann::json;
    const std::string where = shownText(fileName, 256) + ": ";
    // Syntax errors and keys given twice (nlohmann would keep the last silently) name their line and column.
    const json doc = parseJsonDocument(text, fileName, kMaxMappingJsonDepth).value;
    if (!doc.is_object()) throw InputError(where + "expected a JSON object with \"glyph\" and \"features\"");
    for (const auto& [key, value] : doc.items())
        if (key != "glyph" && key != "features")
            throw InputError(fmt::format("{}unknown key {}; expected \"glyph\" and \"features\"", where, quotedText(key)));
    if (!doc.contains("glyph") || !doc["glyph"].is_string())
        throw InputError(fmt::format("{}expected \"glyph\": one of {}", where, glyphTypeNames()));
    const std::string glyph = doc["glyph"].get<std::string>();
    const GlyphType* type = findGlyphType(glyph);
    if (!type) throw InputError(fmt::format("{}unknown glyph {}; glyphs: {}", where, quotedText(glyph), glyphTypeNames()));
    Mapping m(*type);
    if (!doc.contains("features")) return m;
    const json& features = doc["features"];
    if (!features.is_object()) throw InputError(where + "\"features\" must be an object of feature: dimension");
    std::set<Feature> seen;
    for (const auto& [key, value] : features.items()) {
        const Feature f = requireFeature(*type, key, where);
        if (!seen.insert(f).second)
            throw InputError(fmt::format("{}feature \"{}\" is mapped twice", where, featureName(f)));
        if (value.is_null()) continue;
        if (value.is_string()) {
            m.bind(f, {.kind = Binding::Kind::Dimension, .column = requireDimension(table, value.get<std::string>(), where), .constant = 0});
        } else if (value.is_number()) {
            m.bind(f, constantBinding(value.get<double>(), key, where));
        } else {
            throw InputError(fmt::format("{}feature {}: expected a dimension name, a constant in [0,1] or null", where, quotedText(key)));
        }
    }
    return m;
}

Mapping readMappingFile(const std::string& path, const Table& table) {
    return parseMappingJson(readSmallInputFile(path, "a mapping file", kMaxMappingFileBytes), path, table);
}

std::string mappingToJson(const Mapping& m, const Table& table) {
    nlohmann::ordered_json features = nlohmann::ordered_json::object();
    for (const FeatureSpec& s : m.type().features()) {
        const Binding& b = m.binding(s.feature);
        const std::string name(featureName(s.feature));
        if (b.kind == Binding::Kind::Dimension) features[name] = table.column(b.column).name;
        else if (b.kind == Binding::Kind::Constant) features[name] = b.constant;
    }
    nlohmann::ordered_json doc;
    doc["glyph"] = std::string(m.type().name());
    doc["features"] = features;
    return doc.dump(2) + "\n";
}

std::vector<std::string> describeMapping(const Mapping& m, const Table& table) {
    std::map<std::size_t, std::vector<std::string_view>> byColumn;
    std::vector<std::string> lines;
    for (const FeatureSpec& s : m.type().features()) {
        const Binding& b = m.binding(s.feature);
        if (b.kind == Binding::Kind::Dimension) byColumn[b.column].push_back(featureName(s.feature));
    }
    for (const auto& [c, fs] : byColumn) lines.push_back(fmt::format("{} -> {}", shownText(table.column(c).name, 200), fmt::join(fs, ", ")));
    for (const FeatureSpec& s : m.type().features()) {
        const Binding& b = m.binding(s.feature);
        if (b.kind == Binding::Kind::Constant) lines.push_back(fmt::format("{} = {}", featureName(s.feature), b.constant));
    }
    return lines;
}

}  // namespace vol
