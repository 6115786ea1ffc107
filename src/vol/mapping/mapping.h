#pragma once
// A mapping: a glyph type and, per feature, a dimension of the table or a constant (DESIGN 1-2).
// A dimension may drive several features; a feature takes at most one dimension.
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vol/data/table.h"
#include "vol/glyphs/glyph_type.h"

namespace vol {

struct Binding {
    enum class Kind : std::uint8_t { Default, Dimension, Constant };
    Kind kind = Kind::Default;  // Default: the glyph type's documented constant
    std::size_t column = 0;     // Dimension: column index in the table
    float constant = 0.0f;      // Constant: value in [0,1]
    bool operator==(const Binding&) const = default;
};

class Mapping {
public:
    explicit Mapping(const GlyphType& type) : type_(&type) {}

    const GlyphType& type() const { return *type_; }
    const Binding& binding(Feature f) const { return bindings_[index(f)]; }
    /// @pre type().accepts(f)
    void bind(Feature f, Binding b);
    void unbind(Feature f) { bindings_[index(f)] = {}; }
    /// The value of a feature no dimension or constant drives: the type's default, except texture
    /// while texture_orientation is bound (kTextureForOrientation, so the turn shows).
    float defaultValue(Feature f) const;
    /// Keeps the bindings the new type accepts, drops the rest.
    Mapping withType(const GlyphType& type) const;
    bool operator==(const Mapping& o) const { return type_ == o.type_ && bindings_ == o.bindings_; }

private:
    const GlyphType* type_;
    std::array<Binding, kFeatureCount> bindings_{};
};

/// The mapping of the seed's table H.1 where the table has X, Y, Z and W: x=X, y=Y, z=Z, shape=W,
/// sand height=Z, sand colours X and Y, head colour X, foot colour Y (cross and diamond: colours X, Y).
/// Other tables: the first three numeric (not nominal) columns drive x, y, z and the next one that is
/// not a time column drives shape, preferring columns with few missing values: those missing at most
/// kFewMissing of their values in table order, then the others by how many they miss; a column with
/// no values, or one that looks like an identifier (looksLikeIdentifier), is left out. The first
/// nominal column of 2 to kDefaultColourCategories categories drives the glyph's main colour
/// (colour1; the hourglass's sand_colour1 and head_colour1), so that its groups read apart.
inline constexpr double kFewMissing = 0.05;
inline constexpr std::size_t kDefaultColourCategories = 12;
Mapping defaultMapping(const GlyphType& type, const Table& table);

// The rules of the default mapping that keep a column off a feature, shared with the suggestion
// (mapping/suggest.h), so that both keep them alike:
/// A column any feature may take: it has values and does not look like an identifier.
bool usableDimension(const Column& column);
/// A usable column that may drive shape: not a time column (a morph read off a date says little).
bool fitsShape(const Column& column);
/// A nominal column whose groups a colour reads apart: 2 to kDefaultColourCategories categories.
bool colourGroups(const Column& column);

/// A column that names records rather than measuring them: text with a different value in every
/// record, or at least kIdentifierRun whole numbers that are every value of a run (1, 2, ..., N in any
/// order), each once.
inline constexpr std::size_t kIdentifierRun = 10;
bool looksLikeIdentifier(const Column& column);

/// Applies "feature=target" assignments on top of base. target: a dimension name, a constant in
/// [0,1], or "none" to unmap. @throws InputError for an unknown feature or dimension (listing the
/// valid names), a feature this glyph lacks, a feature assigned twice, or a bad constant.
Mapping applyAssignments(Mapping base, const Table& table, std::span<const std::string> assignments);

/// Parses a mapping file: {"glyph": "hourglass", "features": {"x": "X", "shape": 0.7, "pose": null}}.
/// Features absent from the file are unmapped (they take their defaults).
/// @throws InputError naming the file and what was expected.
Mapping parseMappingJson(std::string_view json, const std::string& fileName, const Table& table);
Mapping readMappingFile(const std::string& path, const Table& table);
/// The JSON form of a mapping (what parseMappingJson reads).
std::string mappingToJson(const Mapping& mapping, const Table& table);

/// "X -> x, sand_colour1; Y -> y, ..." per dimension, then constants.
std::vector<std::string> describeMapping(const Mapping& mapping, const Table& table);

/// Names of the features a glyph type accepts, joined by ", ".
std::string featureNames(const GlyphType& type);

}  // namespace vol
