#pragma once
// The CPU slicer (seed 10.2.1, DESIGN 5): slice textures by coordinate transformation, holding
// material, shading intensity and coverage, not final colour, so one stack serves every glyph that
// shares its template and view; the glyph's palette is applied when drawing.
#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <utility>
#include <vector>

#include "vol/slicing/shading/shading_mode.h"
#include "vol/slicing/shading/texel_layout.h"
#include "vol/slicing/shading_volume.h"
#include "vol/slicing/slice_plane.h"

namespace vol {

struct SliceSettings {
    int planes = 16;          // I: planes per glyph
    int textureSize = 128;    // s: texels per side of each slice texture
    Shading shading = Shading::Lambert;
    int slabSamples = 1;      // k: samples per texel across the slab up to the next plane (eq 10.10); 1 = off
    bool operator==(const SliceSettings&) const = default;
};

/// An allocator that default-initializes (leaves trivial values unset) instead of zeroing.
template <class T>
struct UninitializedAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = UninitializedAllocator<U>;
    };
    UninitializedAllocator() = default;
    template <class U>
    UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        if constexpr (sizeof...(Args) == 0) ::new (static_cast<void*>(p)) U;
        else ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

/// The slices of one volume for one view direction, back to front.
struct SliceStack {
    glm::vec3 direction{0, 0, 1};        // unit view direction in the glyph frame
    Shading shading = Shading::Lambert;  // what the texels' intensity means
    int textureSize = 0;
    float spacing = 0;                   // distance between neighbouring planes (glyph units)
    std::vector<SlicePolygon> polygons;  // back to front
    int slabSamples = 1;                 // k it was made with: above 1, coverage may be partial
    std::vector<TexelBounds> occupied;   // per polygon: the rectangle of its occupied texels
    std::vector<SliceFootprint> footprints;  // per polygon: the part holding occupied texels (what renderers draw)
    std::vector<SliceTexel, UninitializedAllocator<SliceTexel>> texels;  // polygons.size() * s * s, polygon-major, then y, then x

    const SliceTexel& texel(std::size_t polygon, int x, int y) const {
        return texels[(polygon * textureSize + static_cast<std::size_t>(y)) * textureSize + x];
    }
    std::size_t bytes() const {
        return texels.size() * sizeof(SliceTexel) + polygons.size() * (sizeof(SlicePolygon) + sizeof(TexelBounds) + sizeof(SliceFootprint));
    }
};

/// Slices a volume for view direction `n` (unit, glyph frame). Parallel over planes (oneTBB).
SliceStack sliceVolume(const ShadingVolume& volume, const glm::vec3& n, const SliceSettings& settings);

/// The navigation stack along axis 0 (a), 1 (b) or 2 (c), looking along +axis, unshaded (seed 10.2.3).
/// Seen along -axis, the same stack is drawn in reverse order.
SliceStack axisStack(const ShadingVolume& volume, int axis, const SliceSettings& settings);

}  // namespace vol
