#pragma once
// A glyph type: its features, its voxelizer, its reduced form and its palette (DESIGN 3).
// Adding a type means writing one class derived from GlyphType (or from RevolutionGlyph /
// ThreePlaneGlyph, which supply voxelize() and reduce() from a 2D label function) and adding
// one line to registry.cpp. Types described in JSON files (glyph_file.h) are registered at run time.
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "vol/glyphs/feature.h"
#include "vol/glyphs/palette.h"
#include "vol/volume/label_volume.h"
#include "vol/volume/reduced_form.h"

namespace vol {

/// The parameters that change a glyph's voxels; everything else is appearance.
struct ShapeParams {
    float shape = 0.0f;  // Feature::Shape
    float sand = 0.0f;   // Feature::SandHeight (hourglass only)
    bool operator==(const ShapeParams&) const = default;
};

class GlyphType {
public:
    virtual ~GlyphType() = default;

    virtual std::string_view name() const = 0;
    virtual std::string_view description() const = 0;
    /// The features this type accepts, each with the constant it takes when unmapped.
    virtual std::span<const FeatureSpec> features() const = 0;
    /// Names of the materials, for labels 1..materials().size().
    virtual std::span<const std::string_view> materials() const = 0;
    virtual Symmetry symmetry() const = 0;

    /// Direct voxelization at resolution d (8..256 in practice; any 1..1024 works).
    virtual LabelVolume voxelize(const ShapeParams& params, int d) const = 0;
    /// The basic slice from which decode() rebuilds voxelize(params, d) exactly.
    virtual ReducedForm reduce(const ShapeParams& params, int d) const = 0;
    /// Material -> RGBA from the glyph's feature values.
    virtual Palette palette(const FeatureValues& values, const ColourSettings& settings) const = 0;

    /// Whether the texture feature's pattern modulates this material (default: every material).
    virtual bool textured(std::uint8_t material) const { return material != 0; }

    /// Whether the type's formula can be sampled at any point (materialAt, regionField): near glyphs
    /// are then drawn from it instead of their voxels. Types without (files of shapes) draw voxels.
    virtual bool sampledFromFormula() const { return false; }
    /// The material at a point (a, b, c) of the glyph's cube, from the formula that voxelize() samples
    /// at voxel centres: the same label at every voxel centre.
    virtual std::uint8_t materialAt(const ShapeParams& params, double a, double b, double c) const;
    /// A field of material m's region: <= 0 inside, > 0 outside, its gradient pointing outward where
    /// the region's boundary is (the near level's normals). Far from the boundary only its sign counts.
    virtual double regionField(std::uint8_t material, const ShapeParams& params, double a, double b, double c) const;
    /// The number of the type's formula in glyphs/glyph_formulas.inc (formulaMaterial: 1 cross, 2 diamond,
    /// 3 hourglass), for renderers that compile those formulas (OpenGL); 0: none there.
    virtual int formula() const { return 0; }

    bool accepts(Feature f) const;
    /// The default constant of a feature this type accepts (0 for others).
    float defaultValue(Feature f) const;
    /// The shape parameters of a glyph; parameters this type ignores are 0 so that templates are shared.
    ShapeParams shapeOf(const FeatureValues& values) const;
    int maxLabel() const { return static_cast<int>(materials().size()); }
};

/// A solid of revolution about b: the label is a function of the squared radius a^2 + c^2 and of b.
class RevolutionGlyph : public GlyphType {
public:
    Symmetry symmetry() const final { return Symmetry::Revolution; }
    LabelVolume voxelize(const ShapeParams& params, int d) const final;
    ReducedForm reduce(const ShapeParams& params, int d) const final;
    /// Label at squared radius rho2 = a^2 + c^2 and height b, both in glyph units.
    virtual std::uint8_t profile(double rho2, double b, const ShapeParams& params) const = 0;
    /// regionField of a material in the same terms.
    virtual double profileField(std::uint8_t material, double rho2, double b, const ShapeParams& params) const = 0;

    bool sampledFromFormula() const final { return true; }
    std::uint8_t materialAt(const ShapeParams& params, double a, double b, double c) const final { return profile(a * a + c * c, b, params); }
    double regionField(std::uint8_t material, const ShapeParams& params, double a, double b, double c) const final {
        return profileField(material, a * a + c * c, b, params);
    }
};

/// The registered glyph types, in a stable order: the built-in ones, then those registered at run time.
/// The span is valid until the next registerGlyphType().
std::span<const GlyphType* const> glyphTypes();
/// The type of this name, or nullptr.
const GlyphType* findGlyphType(std::string_view name);
/// The names of all types joined by ", " (for messages).
std::string glyphTypeNames();
/// Adds a type to the registry, which owns it until the process ends. Call it at start-up, before any
/// thread renders or reads glyphTypes() (lookups by name are locked; the span is not).
/// @throws InputError when a type of the same name is registered already.
const GlyphType& registerGlyphType(std::unique_ptr<const GlyphType> type);

}  // namespace vol
