#include "vol/slicing/slicer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "vol/base/assert.h"
#include "vol/slicing/shading/ray_cube.h"
#include "vol/slicing/shading/shading.h"
#include "vol/slicing/shading/shading_tables.h"
#include "vol/slicing/shading/slab_sampler.h"

namespace vol {

namespace {

namespace sh = vol::shading;

// The range [x0, x1) of texels x >= 0 whose centre p + x * dx lies strictly inside [-1,1]^3 on every axis.
void insideRange(const glm::vec3& p, const glm::vec3& dx, int s, int& x0, int& x1) {
    float lo = 0.0f, hi = static_cast<float>(s);
    if (!clipRayToCube(p, dx, lo, hi)) lo = hi;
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
    const int shading = shadingCode(st.shading);
    const float grade = sh::depthGrade(static_cast<float>(planeIndex), static_cast<float>(planeCount));
    auto intensity = [&](std::uint16_t voxel) {
        return static_cast<std::uint8_t>(sh::storedIntensity(shading, static_cast<float>(lambert[voxel >> 8]), grade));
    };
    auto sampler = sh::slabSampler([&vol](const glm::ivec3& v) -> std::uint32_t { return vol.voxel(vol.brickIndex(v.x, v.y, v.z)); });
    // Voxel coordinates advance by dx * scale per texel: work in voxel units directly.
    const glm::vec3 vdx = dx * scale;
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
                texel.intensity = intensity(voxel);
            }
            if (firstOccupied >= 0) bounds.addRun(y, firstOccupied, lastOccupied);
            continue;
        }
        // Slab samples leave the plane: check every sample.
        int firstOccupied = -1, lastOccupied = -1;
        for (int x = 0; x < s; ++x) {
            const glm::uvec2 slab = sampler.sampleSlab(p + dx * static_cast<float>(x), slabStep, k, d);
            if (slab.y == 0) continue;
            if (firstOccupied < 0) firstOccupied = x;
            lastOccupied = x;
            SliceTexel& texel = row[x];
            texel.material = static_cast<std::uint8_t>(slab.x & 0xFF);  // the front-most occupied sample
            texel.coverage = static_cast<int>(slab.y) == k ? 255 : static_cast<std::uint8_t>(sh::toByte(static_cast<float>(slab.y) / static_cast<float>(k)));
            texel.intensity = intensity(static_cast<std::uint16_t>(slab.x));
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
    // Lambert intensity per normal code: n . V with the light at the viewer (V = -n).
    const std::array<std::uint8_t, 256> lambert = sh::lambertBytes(normalTable(), n);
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
