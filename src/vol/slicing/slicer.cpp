#include "vol/slicing/slicer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "vol/base/assert.h"

namespace vol {

namespace {

constexpr std::uint8_t toByte(float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

// The range [x0, x1) of texels x >= 0 whose centre p + x * dx lies strictly inside [-1,1]^3 on every axis.
void insideRange(const glm::vec3& p, const glm::vec3& dx, int s, int& x0, int& x1) {
    float lo = 0.0f, hi = static_cast<float>(s);
    for (int a = 0; a < 3; ++a) {
        if (dx[a] == 0.0f) {
            if (p[a] <= -1.0f || p[a] >= 1.0f) lo = hi;
            continue;
        }
        float ta = (-1.0f - p[a]) / dx[a], tb = (1.0f - p[a]) / dx[a];
        if (ta > tb) std::swap(ta, tb);
        lo = std::max(lo, ta), hi = std::min(hi, tb);
    }
    x0 = std::clamp(static_cast<int>(std::ceil(lo)), 0, s);
    x1 = std::clamp(static_cast<int>(std::ceil(hi)), x0, s);
}

// Per-axis parts of a voxel's dense index (ShadingVolume::denseIndex split by axis), indexed by
// voxel coordinate + 1 so that the coordinates -1 and d, reachable by rounding at the cube's faces,
// clamp to the edge voxels.
struct BrickTables {
    std::vector<std::size_t> a, b, c;
    explicit BrickTables(const ShadingVolume& vol) {
        const int d = vol.dim();
        a.resize(d + 2), b.resize(d + 2), c.resize(d + 2);
        for (int t = -1; t <= d; ++t) {
            const int e = std::clamp(t, 0, d - 1);
            a[t + 1] = vol.denseIndex(e, 0, 0);
            b[t + 1] = vol.denseIndex(0, e, 0);
            c[t + 1] = vol.denseIndex(0, 0, e);
        }
    }
    std::size_t at(std::int64_t i, std::int64_t j, std::int64_t k) const { return a[i + 1] + b[j + 1] + c[k + 1]; }
};

// Fills the s x s texels of one polygon and returns where the occupied ones are. No allocation:
// everything lives on the stack.
TexelBounds fillPolygon(const ShadingVolume& vol, const SlicePolygon& poly, const glm::vec3& n, std::size_t planeIndex,
                 int planeCount, float spacing, const SliceSettings& st, const std::array<std::uint8_t, 256>& lambert,
                 const BrickTables& tables, SliceTexel* out) {
    const int s = st.textureSize;
    const int d = vol.dim();
    const float scale = 0.5f * static_cast<float>(d);
    const glm::vec3 dx = poly.axisX / static_cast<float>(s), dy = poly.axisY / static_cast<float>(s);
    const glm::vec3 first = texelCentre(poly, 0, 0, s);
    const int k = std::max(1, st.slabSamples);
    // Slab samples from the plane towards the viewer, up to (not including) the next plane.
    const glm::vec3 slabStep = -n * (spacing / static_cast<float>(k));
    const std::uint8_t grade = toByte((static_cast<float>(planeIndex) + 1.0f) / static_cast<float>(planeCount));
    // Voxel coordinates advance by dx * scale per texel: work in voxel units directly.
    const glm::vec3 vdx = dx * scale, vslab = slabStep * scale;
    // Fast path without slab samples: the texels inside the cube step through the volume in 32.32
    // fixed point, each index read through per-axis tables of brick offsets (no bounds checks: the
    // row is clipped to the cube first; the tables clamp the one-voxel rounding margin).
    constexpr double kOne = 4294967296.0;  // 2^32
    TexelBounds bounds;
    for (int y = 0; y < s; ++y) {
        const glm::vec3 p = first + dy * static_cast<float>(y);
        SliceTexel* row = out + static_cast<std::size_t>(y) * s;  // uninitialized: every texel is written here
        std::fill(row, row + s, SliceTexel{0, 0, 0});
        if (k == 1) {
            int x0 = 0, x1 = 0;
            insideRange(p, dx, s, x0, x1);
            if (x0 >= x1) continue;
            const glm::dvec3 start = (glm::dvec3(p) + 1.0) * static_cast<double>(scale) + glm::dvec3(vdx) * static_cast<double>(x0);
            std::int64_t fx = static_cast<std::int64_t>(start.x * kOne), fy = static_cast<std::int64_t>(start.y * kOne),
                         fz = static_cast<std::int64_t>(start.z * kOne);
            const std::int64_t sx = static_cast<std::int64_t>(static_cast<double>(vdx.x) * kOne),
                               sy = static_cast<std::int64_t>(static_cast<double>(vdx.y) * kOne),
                               sz = static_cast<std::int64_t>(static_cast<double>(vdx.z) * kOne);
            int firstOccupied = -1, lastOccupied = -1;
            for (int x = x0; x < x1; ++x, fx += sx, fy += sy, fz += sz) {
                const std::uint16_t voxel = vol.voxelAtDense(tables.at(fx >> 32, fy >> 32, fz >> 32));
                const std::uint8_t label = static_cast<std::uint8_t>(voxel & 0xFF);
                if (label == 0) continue;
                if (firstOccupied < 0) firstOccupied = x;
                lastOccupied = x;
                SliceTexel& texel = row[x];
                texel.material = label;
                texel.coverage = 255;
                texel.intensity = st.shading == Shading::Lambert ? lambert[voxel >> 8]
                                  : st.shading == Shading::DepthGrading ? grade
                                                                        : std::uint8_t{255};
            }
            if (firstOccupied >= 0) bounds.addRun(y, firstOccupied, lastOccupied);
            continue;
        }
        // Slab samples leave the plane: check every sample.
        const glm::vec3 v0 = (p + 1.0f) * scale;
        int firstOccupied = -1, lastOccupied = -1;
        for (int x = 0; x < s; ++x) {
            const glm::vec3 v = v0 + vdx * static_cast<float>(x);  // not accumulated: no drift along the row
            SliceTexel& texel = row[x];
            int occupied = 0;
            std::uint8_t frontNormal = 0;
            glm::vec3 q = v;
            for (int m = 0; m < k; ++m, q += vslab) {
                if (q.x < 0.0f || q.y < 0.0f || q.z < 0.0f) continue;
                const int i = static_cast<int>(q.x), j = static_cast<int>(q.y), kk = static_cast<int>(q.z);
                if (i >= d || j >= d || kk >= d) continue;
                const std::uint16_t voxel = vol.voxel(vol.brickIndex(i, j, kk));
                const std::uint8_t label = static_cast<std::uint8_t>(voxel & 0xFF);
                if (label == 0) continue;
                ++occupied;
                texel.material = label;  // the front-most occupied sample wins
                frontNormal = static_cast<std::uint8_t>(voxel >> 8);
            }
            if (occupied == 0) continue;
            if (firstOccupied < 0) firstOccupied = x;
            lastOccupied = x;
            texel.coverage = occupied == k ? 255 : toByte(static_cast<float>(occupied) / static_cast<float>(k));
            texel.intensity = st.shading == Shading::Lambert ? lambert[frontNormal]
                              : st.shading == Shading::DepthGrading ? grade
                                                                    : std::uint8_t{255};
        }
        if (firstOccupied >= 0) bounds.addRun(y, firstOccupied, lastOccupied);
    }
    return bounds;
}

}  // namespace

SliceStack sliceVolume(const ShadingVolume& vol, const glm::vec3& dir, const SliceSettings& st) {
    VOL_ASSERT(st.planes >= 1 && st.planes <= 4096, "sliceVolume(): planes outside [1, 4096]");
    VOL_ASSERT(st.textureSize >= 1 && st.textureSize <= 4096, "sliceVolume(): texture size outside [1, 4096]");
    const glm::vec3 n = glm::normalize(dir);
    SliceStack stack;
    stack.direction = n;
    stack.textureSize = st.textureSize;
    stack.shading = st.shading;
    stack.slabSamples = std::max(1, st.slabSamples);
    const std::vector<float> offsets = planeOffsets(n, st.planes);
    stack.spacing = 2.0f * supportExtent(n) / static_cast<float>(st.planes);
    stack.polygons.reserve(offsets.size());
    for (float t : offsets) {
        SlicePolygon p = cutCube(n, t);
        if (p.count >= 3) stack.polygons.push_back(p);
    }
    const std::size_t perPolygon = static_cast<std::size_t>(st.textureSize) * st.textureSize;
    stack.texels.resize(stack.polygons.size() * perPolygon);
    // Lambert intensity per normal code: n . V with the light at the viewer (V = -n); a voxel deep
    // inside a part without a propagated normal faces the viewer (a cut face).
    std::array<std::uint8_t, 256> lambert{};
    lambert[0] = 255;
    for (int c = 1; c < 256; ++c) lambert[c] = toByte(glm::dot(normalTable()[c], -n));
    const BrickTables tables(vol);
    stack.occupied.resize(stack.polygons.size());
    stack.footprints.resize(stack.polygons.size());
    tbb::parallel_for(std::size_t{0}, stack.polygons.size(), [&](std::size_t i) {
        const TexelBounds& bounds = stack.occupied[i] = fillPolygon(vol, stack.polygons[i], n, i, static_cast<int>(stack.polygons.size()),
                                               stack.spacing, st, lambert, tables, stack.texels.data() + i * perPolygon);
        stack.footprints[i] = footprint(stack.polygons[i], bounds, st.textureSize);
    });
    return stack;
}

SliceStack axisStack(const ShadingVolume& vol, int axis, const SliceSettings& settings) {
    VOL_ASSERT(axis >= 0 && axis <= 2, "axisStack(): axis outside 0..2");
    glm::vec3 n(0);
    n[axis] = 1.0f;
    SliceSettings st = settings;
    st.shading = Shading::None;
    st.slabSamples = 1;
    return sliceVolume(vol, n, st);
}

}  // namespace vol
