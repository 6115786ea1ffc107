#pragma once
// Picking (seed 13.3.1): the ray through a pixel, marched through each glyph's template volume; the
// nearest visible voxel wins. The CLI's `pick` and the viewer's click use this one function.
#include <optional>

#include "vol/scene/camera.h"
#include "vol/scene/glyph_resources.h"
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
/// A voxel counts when its palette opacity is above 0.
std::optional<PickHit> pick(const Scene& scene, const Camera& camera, GlyphResources& resources, float px, float py,
                            int width, int height);

}  // namespace vol
