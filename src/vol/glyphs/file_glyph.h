#pragma once
// A glyph type described by data rather than by a class: a list of materials, each an implicit solid
// (implicit_shape.h) with a colour source. Glyph files (glyph_file.h) are parsed into one of these.
// The type has no symmetry, so its reduced form is the whole volume (reduced_form.h).
#include <optional>
#include <string>
#include <vector>

#include "vol/glyphs/glyph_type.h"
#include "vol/glyphs/implicit_shape.h"

namespace vol {

struct FileMaterial {
    std::string name;
    ShapeNode solid;
    std::optional<std::array<Feature, 2>> colourFeatures;  // partColour(first, second), as the built-in types
    Rgb fixedColour;                                       // when no colour features drive it
    float opacity = 1.0f;                                  // times the glyph's opacity (transparency feature)
    bool textured = true;                                  // whether the texture pattern modulates it
};

struct FileGlyphSpec {
    std::string name;
    std::string description;
    std::vector<FileMaterial> materials;  // label = index + 1; where solids overlap, the later material wins
};

class FileGlyph final : public GlyphType {
public:
    /// The spec must be valid (glyph_file.cpp checks it): 1..kMaxMaterials materials, positive radii and exponents.
    explicit FileGlyph(FileGlyphSpec spec);

    std::string_view name() const override { return spec_.name; }
    std::string_view description() const override { return spec_.description; }
    std::span<const FeatureSpec> features() const override { return features_; }
    std::span<const std::string_view> materials() const override { return materialNames_; }
    Symmetry symmetry() const override { return Symmetry::None; }
    LabelVolume voxelize(const ShapeParams& params, int d) const override;
    ReducedForm reduce(const ShapeParams& params, int d) const override;
    Palette palette(const FeatureValues& values, const ColourSettings& settings) const override;
    bool textured(std::uint8_t material) const override;

    const FileGlyphSpec& spec() const { return spec_; }

private:
    FileGlyphSpec spec_;
    std::vector<FeatureSpec> features_;
    std::vector<std::string_view> materialNames_;  // views into spec_
};

}  // namespace vol
