#pragma once
// The scene description shared by the CPU and OpenGL renderers: the glyph instances of one mapping,
// the preferences that shape and place them, and where each glyph sits in the world.
#include <glm/mat3x3.hpp>
#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "vol/glyphs/palette.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/slicing/slicer.h"

namespace vol {

enum class RenderMode : unsigned char {
    HighDetail,  // view-aligned slices per (template, pose, view), shaded
    Navigation,  // the three pre-made axis stacks per template, unshaded (seed 10.2.3, 12.1)
};

/// Navigation level of detail (DESIGN 5, seed 11.4): a glyph's navigation stack has fewer planes the
/// smaller it appears, down the ladder navigation.planes, /2, /4, /8 (not below minPlanes): the fewest
/// that keep planes at most pixelsPerPlane apart across the glyph on screen.
struct NavigationLod {
    bool enabled = true;
    float pixelsPerPlane = 3.0f;
    int minPlanes = 8;
    static constexpr int kLevels = 4;
    bool operator==(const NavigationLod&) const = default;
};

/// Level of detail in both directions (DESIGN 10), from the size of a glyph's cube on screen:
/// - far: below impostorPixels, an impostor (the glyph composited once per template, pose and view);
/// - near (HD): when the HD stack's planes would lie more than nearSpacing pixels apart, the glyph is
///   sliced from its template volume with planes planePixels apart on screen, up to maxPlanes; with
///   nearFormula, each sample is taken from the glyph type's formula where it has one (materials and
///   normals as smooth as the shape at any size), not from the template's voxels;
/// - in between: the HD stack (slicing.planes) or, navigating, the navigation ladder (NavigationLod).
struct LevelOfDetail {
    float impostorPixels = 12.0f;  // 0: never draw impostors
    float nearSpacing = 2.5f;      // 0: never add planes
    float planePixels = 1.0f;
    int maxPlanes = 512;
    bool nearFormula = false;
    bool operator==(const LevelOfDetail&) const = default;
};

/// The texture feature's pattern (slicing/shading/shading_formulas.inc: patternDarkness).
enum class TexturePattern : std::uint8_t { Noise, Stripes, Dots };
std::string_view texturePatternName(TexturePattern p);
/// "noise", "stripes" or "dots"; nullopt otherwise.
std::optional<TexturePattern> parseTexturePattern(std::string_view name);

/// The picture's background (seed 2.2.1); the legend, axes and text follow it (scene/overlay/backdrop.h).
enum class Background : std::uint8_t { Black, White, Grey };
std::string_view backgroundName(Background b);
/// "black", "white" or "grey" ("gray" too); nullopt otherwise.
std::optional<Background> parseBackground(std::string_view name);
/// The glyph rim, a thin outline of the background's opposite colour where a glyph's coverage falls off
/// (seed 2.2.1: black on white or the reverse). Auto: drawn on a white or grey background, not on black.
enum class Rim : std::uint8_t { Auto, On, Off };
std::string_view rimName(Rim r);
/// "auto", "on" or "off"; nullopt otherwise.
std::optional<Rim> parseRim(std::string_view name);

/// The glyph size a plot of N glyphs gets by default: 0.04 up to 1000, then 0.04 (1000 / N)^(1/3), so
/// that N glyphs fill as much of the plot as 1000 do (the performance protocol's rule, DESIGN 8).
float defaultGlyphSize(std::size_t glyphs);

struct ScenePreferences {
    float glyphSize = 0.04f;     // half-extent of a glyph of size feature 0.5, in world units (unit cube)
    int resolution = 64;         // d: template volume resolution
    int templateLevels = 32;     // K: quantization levels per shape parameter (seed 11.5)
    int poseLevels = 16;         // quantization levels of each pose angle (tilt, heading, spin), so poses share slices
    SliceSettings slicing;       // planes, texture size, shading, slab samples
    SliceSettings navigation{.planes = 16, .textureSize = 64, .shading = Shading::None, .slabSamples = 1};
    NavigationLod navigationLod;
    LevelOfDetail lod;
    ColourSettings colours;
    float ambient = 0.3f;        // Lambert ambient term
    float specularExponent = 16; // m in (n.V)^m
    TexturePattern texturePattern = TexturePattern::Noise;
    bool grid = true;            // white grid on the xy, xz, yz planes and labelled axes
    bool axes = true;            // with guides: axis titles, ticks and their labels (DESIGN 11)
    bool legend = true;          // with guides: the legend, the account of records, marks around glyphs
    Background background = Background::Black;
    Rim rim = Rim::Auto;
    bool topRight = false;       // the seed's top-right rule: impostors' texture and specular only in their top-right quarter (shading_formulas.inc)
    float autoCluster = 0.0f;    // > 0: far regions denser on screen than this many glyphs per pixel become cluster glyphs (scene/cluster/clusters.h)
    bool operator==(const ScenePreferences&) const = default;
};

struct PlotGuides;
struct ClusterSet;

/// Per-glyph marks (Scene::marks), bits.
enum GlyphMark : std::uint8_t {
    kMarkDefaulted = 1,    // drawn at a feature's default for a missing value: ringed
    kMarkHighlighted = 2,  // matches the highlight: ringed
    kMarkDimmed = 4,       // does not match the highlight: drawn faint
};

struct Scene {
    const GlyphType* type = nullptr;
    std::vector<GlyphInstance> glyphs;
    ScenePreferences prefs;
    std::shared_ptr<const PlotGuides> guides;  // axis titles, ticks and the legend (scene/overlay/guides.h); null: plain X, Y, Z axes
    std::vector<std::uint8_t> marks;           // GlyphMark bits per glyph; empty: none
    std::shared_ptr<const ClusterSet> clusters;  // the groups of the cluster glyphs (scene/cluster/clusters.h); null: none
};

/// Where one glyph sits: world = centre + halfSize * rotation * g for glyph point g in [-1,1]^3.
struct Placement {
    glm::vec3 centre{0.5f};
    float halfSize = 0.035f;
    int poseLevel = 0;           // quantized tilt
    int headingLevel = 0;        // quantized direction of the tilt about the vertical
    int spinLevel = 0;           // quantized turn about the glyph's own axis
    glm::mat3 rotation{1.0f};    // heading(y) * tilt(a axis) * spin(b axis), from the glyph frame to the world

    glm::vec3 toWorld(const glm::vec3& g) const { return centre + halfSize * (rotation * g); }
    glm::vec3 toGlyph(const glm::vec3& w) const { return glm::transpose(rotation) * ((w - centre) / halfSize); }
    glm::vec3 directionToGlyph(const glm::vec3& w) const { return glm::transpose(rotation) * w / halfSize; }
};

/// The level of a pose value in [0,1] (tilt, heading or spin; levels per angle), and the tilt of a
/// level in radians (0..90 degrees, both ends reached).
int poseLevel(float pose, int levels);
float poseAngle(int level, int levels);
/// Heading of a level in radians: 0..360 degrees in `levels` equal steps (level levels - 1 is one step short
/// of a full turn, so the ends of the range stay apart).
float headingAngle(int level, int levels);
/// Spin of a level in radians: 0..90 degrees in `levels` equal steps (a quarter turn is the cross's
/// symmetry about its axis, and maps the texture's lattice onto itself).
float spinAngle(int level, int levels);
/// The rotation of quantized tilt, heading and spin levels: spin about the glyph's b axis, then the tilt
/// of b towards +z about the a axis, then the heading about the world's vertical.
glm::mat3 poseRotation(int tilt, int heading, int spin, int levels);

Placement placeGlyph(const GlyphInstance& glyph, const ScenePreferences& prefs);

}  // namespace vol
