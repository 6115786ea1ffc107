#pragma once
// Picking (seed 13.3.1): the ray through a pixel, marched through each glyph's template volume; the
// nearest visible voxel wins. The CLI's `pick` and the viewer's click use this one function; finding
// a record on screen (`pick --record`) asks it where a glyph wins.
#include <glm/vec2.hpp>
#include <optional>
#include <span>
#include <vector>

#include "vol/scene/camera/camera.h"
#include "vol/scene/frame/glyph_resources.h"
#include "vol/scene/scene.h"

namespace vol {

struct PickHit {
    std::size_t glyph = 0;      // index into scene.glyphs
    std::uint32_t record = 0;   // row in the table
    std::uint8_t material = 0;  // label hit
    float distance = 0;         // along the ray, world units
    glm::vec3 world{0};         // the hit point
};

/// The glyph seen at image point (px, py) (pixels, top left origin), or nullopt on the background.
/// A voxel counts when its palette opacity is above 0. Nothing is seen in the legend's column
/// (glyphAreaRight(): glyphs are not drawn there).
std::optional<PickHit> pick(const Scene& scene, const Camera& camera, GlyphResources& resources, float px, float py,
                            int width, int height);

/// Where a glyph shows in the image.
struct GlyphLocation {
    glm::vec2 px{0};     // visible: a pixel (whole numbers, top left origin) where pick() returns the glyph, the
                         // one nearest its projected centre; hidden: the first pixel its voxels cover; else the
                         // pixel of its centre (outside the image when off-screen)
    float depth = 0;     // along the camera's view direction to the glyph's nearest visible voxel at px (to its
                         // centre when none is hit), world units
    bool behind = false;    // perspective: its centre is behind the eye (px is then meaningless)
    bool onScreen = false;  // its cube covers some pixel centre of the image
    bool visible = false;   // pick() returns it at px
    bool covers = false;    // hidden: its voxels cover px, behind `front`
    std::optional<PickHit> front;  // not visible: what pick() returns at px (nullopt: the background)
};

/// Finds where glyph `glyph` is seen: the pixels its cube covers are tried nearest its projected
/// centre first (at most 128 x 128 of them, evenly spaced); it is visible when at one of them no
/// other glyph's voxel lies in front, and hidden behind `front` when at every pixel it covers one does.
GlyphLocation locateGlyph(const Scene& scene, const Camera& camera, GlyphResources& resources, std::size_t glyph, int width,
                          int height);

/// Selecting by region (a box or a lasso in the view): the glyphs whose centres project inside a closed
/// polygon of image points (pixels, top left origin; the even-odd rule; a box is its four corners),
/// hidden ones included, none behind a perspective camera; in scene order. Fewer than 3 points: none.
std::vector<std::size_t> glyphsInPolygon(const Scene& scene, const Camera& camera, int width, int height,
                                         std::span<const glm::vec2> polygon);

}  // namespace vol
