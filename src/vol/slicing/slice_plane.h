#pragma once
// Slice planes through the glyph cube [-1,1]^3 (seed 10.1, DESIGN 5). All coordinates here are in
// the glyph's own frame (a, b, c), b up; `n` is the unit view direction in that frame, pointing from
// the viewer into the scene.
#include <array>
#include <utility>
#include <glm/vec3.hpp>
#include <vector>

namespace vol {

/// Support half-extent of [-1,1]^3 along unit n: |n_a| + |n_b| + |n_c| (replaces the seed's eq 10.6).
float supportExtent(const glm::vec3& n);

/// Offsets t_i of I planes n.p = t_i, evenly spaced across [-L, L]: t_i = -L + (2i + 1) L / I,
/// ordered back to front (t descending: the plane farthest along n, i.e. farthest from the viewer, first).
std::vector<float> planeOffsets(const glm::vec3& n, int planes);

/// The exact polygon where the plane n.p = t cuts [-1,1]^3, with the rectangle its texture spans.
struct SlicePolygon {
    int count = 0;                     // 3..6 vertices; 0 when the plane misses the cube
    std::array<glm::vec3, 6> vertices; // glyph frame, sorted by angle around their centroid (seed 10.1.4)
    float offset = 0;                  // t: signed distance of the plane along n
    // Texture rectangle (seed eq 10.9): texel (x, y), 0-based, has its centre at
    // origin + (x + 0.5) / s * axisX + (y + 0.5) / s * axisY; the rectangle bounds the polygon.
    glm::vec3 origin{0}, axisX{0}, axisY{0};
};

/// Intersects the plane n.p = t with the cube and fits the texture rectangle.
SlicePolygon cutCube(const glm::vec3& n, float t);

/// Centre of texel (x, y) of an s x s texture on the polygon: the seed's eq 10.9 with v_x = axisX / (2s),
/// v_y = axisY / (2s) and 1-based pixel numbers x + 1, y + 1.
glm::vec3 texelCentre(const SlicePolygon& p, int x, int y, int s);

/// Area of the polygon (glyph units^2).
float polygonArea(const SlicePolygon& p);

/// Where a slice texture's occupied texels lie: their bounding rectangle in texel units, 0-based,
/// inclusive. Empty until a texel is added.
struct TexelBounds {
    int minX = 1 << 30, maxX = -(1 << 30), minY = 1 << 30, maxY = -(1 << 30);

    bool empty() const { return minX > maxX; }
    /// Adds the occupied texels first..last (inclusive) of row y.
    void addRun(int y, int first, int last) {
        minX = first < minX ? first : minX, maxX = last > maxX ? last : maxX;
        minY = y < minY ? y : minY, maxY = y > maxY ? y : maxY;
    }
};

/// Where a renderer draws a slice: the rectangle of its occupied texels, with a quarter-texel margin,
/// in the plane. It draws the polygon's picture with fewer fragments: every point of the polygon
/// outside it samples an empty texel. Points of it outside the polygon sample empty texels too, but for
/// the texels the polygon's edge cuts through, and (with slab samples) texels just outside the cube
/// whose slab reaches into it: there the rectangle draws up to a texel beyond the polygon, the same in
/// both renderers. Measured on llvmpipe, a rectangle (two triangles)
/// beats the polygon clipped to it (up to eight triangles, fewer fragments), which beats an octagon
/// clipping the corners too: there, a triangle costs more than the fragments it saves.
struct SliceFootprint {
    static constexpr int kMaxVertices = 4;
    int count = 0;                                 // 4, or 0 when no texel is occupied
    std::array<glm::vec3, kMaxVertices> vertices;  // glyph frame, a rectangle in the polygon's plane
};

/// The footprint of polygon `p` whose s x s texture has its occupied texels in `bounds`.
SliceFootprint footprint(const SlicePolygon& p, const TexelBounds& bounds, int s);

/// Area of the footprint (glyph units^2).
float footprintArea(const SliceFootprint& f);

}  // namespace vol
