#pragma once
// The scene description shared by the CPU and OpenGL renderers: the glyph instances of one mapping,
// the preferences that shape and place them, and where each glyph sits in the world.
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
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
};

/// Level of detail in both directions (DESIGN 10), from the size of a glyph's cube on screen:
/// - far: below impostorPixels, an impostor (the glyph composited once per template, pose and view);
/// - near (HD): when the HD stack's planes would lie more than nearSpacing pixels apart, the glyph is
///   sliced from its template volume with planes planePixels apart on screen, up to maxPlanes;
/// - in between: the HD stack (slicing.planes) or, navigating, the navigation ladder (NavigationLod).
struct LevelOfDetail {
    float impostorPixels = 12.0f;  // 0: never draw impostors
    float nearSpacing = 2.5f;      // 0: never add planes
    float planePixels = 1.0f;
    int maxPlanes = 512;
};

struct ScenePreferences {
    float glyphSize = 0.04f;     // half-extent of a glyph of size feature 0.5, in world units (unit cube)
    int resolution = 64;         // d: template volume resolution
    int templateLevels = 32;     // K: quantization levels per shape parameter (seed 11.5)
    int poseLevels = 16;         // quantization levels of the pose tilt, so poses share slices
    SliceSettings slicing;       // planes, texture size, shading, slab samples
    SliceSettings navigation{.planes = 16, .textureSize = 64, .shading = Shading::None, .slabSamples = 1};
    NavigationLod navigationLod;
    LevelOfDetail lod;
    ColourSettings colours;
    float ambient = 0.3f;        // Lambert ambient term
    float specularExponent = 16; // m in (n.V)^m
    bool grid = true;            // white grid on the xy, xz, yz planes and labelled axes
};

struct Scene {
    const GlyphType* type = nullptr;
    std::vector<GlyphInstance> glyphs;
    ScenePreferences prefs;
};

/// Where one glyph sits: world = centre + halfSize * rotation * g for glyph point g in [-1,1]^3.
struct Placement {
    glm::vec3 centre{0.5f};
    float halfSize = 0.035f;
    int poseLevel = 0;           // quantized tilt
    glm::mat3 rotation{1.0f};    // tilt about the glyph's a axis

    glm::vec3 toWorld(const glm::vec3& g) const { return centre + halfSize * (rotation * g); }
    glm::vec3 toGlyph(const glm::vec3& w) const { return glm::transpose(rotation) * ((w - centre) / halfSize); }
    glm::vec3 directionToGlyph(const glm::vec3& w) const { return glm::transpose(rotation) * w / halfSize; }
};

/// The pose level of a pose value in [0,1], and its tilt in radians (0..90 degrees).
int poseLevel(float pose, int levels);
float poseAngle(int level, int levels);

Placement placeGlyph(const GlyphInstance& glyph, const ScenePreferences& prefs);

}  // namespace vol
