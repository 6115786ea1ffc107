#pragma once
// Impostors (DESIGN 10, far level of detail): a glyph seen from one direction, composited once into a
// small square image. A texel holds what the ray through it meets, not a colour: up to three
// segments of one material each, front to back, with the segment's thickness and its shading (for
// three opacities: how deep into a segment the composite reaches depends on the glyph's opacity, and
// the shading of a part varies with depth), so that the glyph's own palette, opacity and specular
// weight still apply when it is drawn. One impostor serves every glyph of its template, pose and
// (quantized) view direction.
#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "vol/slicing/shading_volume.h"
#include "vol/slicing/slice_plane.h"
#include "vol/slicing/slicer.h"

namespace vol {

struct Impostor {
    int size = 0;             // s: texels per side
    float extent = 0;         // E: the image spans [-E, E]^2 glyph units about the glyph's centre
    glm::vec3 direction{0, 0, 1}, right{1, 0, 0}, up{0, 1, 0};  // glyph frame; right x up = -direction
    Shading shading = Shading::Lambert;
    std::vector<ImpostorTexel> texels;  // s * s, row 0 at the top (+up), x along +right
    TexelBounds occupied;               // the rectangle of texels with a segment (drawing skips the rest)

    const ImpostorTexel& texel(int x, int y) const { return texels[static_cast<std::size_t>(y) * size + x]; }
    std::size_t bytes() const { return texels.size() * sizeof(ImpostorTexel) + sizeof(Impostor); }
};

/// The impostor of `volume` seen along `direction` (unit, glyph frame) with `up` (glyph frame, not
/// parallel to direction) towards the top of the image: one ray per texel centre, sampled every
/// half voxel (nearest voxel, as the slicer samples). Shading as the slicer's (Lambert: the
/// segment's front voxel normal against the view; depth grading: the segment's front depth; none: 255).
Impostor makeImpostor(const ShadingVolume& volume, const glm::vec3& direction, const glm::vec3& up, int size, Shading shading);

/// The impostor sizes (texels per side) of the far level of detail, smallest first.
inline constexpr std::array<int, 4> kImpostorSizes{8, 16, 32, 64};
/// The smallest impostor size whose texels are no larger than a pixel for a glyph whose cube is `side`
/// pixels wide (the image is up to sqrt(3) sides wide); the largest when none is.
int impostorSizeFor(float side);
/// The volume resolution an impostor of this size is made from: about a voxel per texel, no finer than
/// the scene's (far glyphs do not need full templates).
int impostorResolution(int size, int sceneResolution);
/// The most levels per shape parameter impostor templates keep (TemplateCache::coarser).
inline constexpr int kImpostorShapeLevels = 16;

}  // namespace vol
