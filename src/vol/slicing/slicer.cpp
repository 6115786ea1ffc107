#include "vol/slicing/slicer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "vol/base/assert.h"

namespace vol {

namespace {

constexpr std::uint8_t toByte(float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

// Fills the s x s texels of one polygon. No allocation: everything lives on the stack.
void fillPolygon(const ShadingVolume& vol, const SlicePolygon& poly, const glm::vec3& n, std::size_t planeIndex,
                 int planeCount, float spacing, const SliceSettings& st, SliceTexel* out) {
    const int s = st.textureSize;
    const int d = vol.dim();
    const float scale = 0.5f * static_cast<float>(d);
    const std::uint8_t* labels = vol.labels().data().data();
    const glm::vec3 dx = poly.axisX / static_cast<float>(s), dy = poly.axisY / static_cast<float>(s);
    const glm::vec3 first = texelCentre(poly, 0, 0, s);
    const glm::vec3 toViewer = -n;
    const int k = std::max(1, st.slabSamples);
    // Slab samples from the plane towards the viewer, up to (not including) the next plane.
    const glm::vec3 slabStep = toViewer * (spacing / static_cast<float>(k));
    const std::uint8_t grade = toByte((static_cast<float>(planeIndex) + 1.0f) / static_cast<float>(planeCount));
    for (int y = 0; y < s; ++y) {
        glm::vec3 p = first + dy * static_cast<float>(y);
        SliceTexel* row = out + static_cast<std::size_t>(y) * s;
        for (int x = 0; x < s; ++x, p += dx) {
            SliceTexel texel{};
            int occupied = 0;
            std::size_t frontVoxel = 0;
            glm::vec3 q = p;
            for (int m = 0; m < k; ++m, q += slabStep) {
                const int i = static_cast<int>(std::floor((q.x + 1.0f) * scale));
                const int j = static_cast<int>(std::floor((q.y + 1.0f) * scale));
                const int kk = static_cast<int>(std::floor((q.z + 1.0f) * scale));
                if (static_cast<unsigned>(i) >= static_cast<unsigned>(d) || static_cast<unsigned>(j) >= static_cast<unsigned>(d) ||
                    static_cast<unsigned>(kk) >= static_cast<unsigned>(d))
                    continue;
                const std::size_t at = static_cast<std::size_t>(i) + static_cast<std::size_t>(d) * (j + static_cast<std::size_t>(d) * kk);
                const std::uint8_t label = labels[at];
                if (label == 0) continue;
                ++occupied;
                texel.material = label;  // the front-most occupied sample wins
                frontVoxel = at;
            }
            if (occupied > 0) {
                texel.coverage = toByte(static_cast<float>(occupied) / static_cast<float>(k));
                switch (st.shading) {
                    case Shading::None: texel.intensity = 255; break;
                    case Shading::DepthGrading: texel.intensity = grade; break;
                    case Shading::Lambert: {
                        const std::uint8_t code = vol.normalCode(frontVoxel);
                        // A voxel inside a uniform region faces the viewer (a cut face).
                        texel.intensity = code == 0 ? 255 : toByte(glm::dot(normalTable()[code], toViewer));
                        break;
                    }
                }
            }
            row[x] = texel;
        }
    }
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
    const std::vector<float> offsets = planeOffsets(n, st.planes);
    stack.spacing = 2.0f * supportExtent(n) / static_cast<float>(st.planes);
    stack.polygons.reserve(offsets.size());
    for (float t : offsets) {
        SlicePolygon p = cutCube(n, t);
        if (p.count >= 3) stack.polygons.push_back(p);
    }
    const std::size_t perPolygon = static_cast<std::size_t>(st.textureSize) * st.textureSize;
    stack.texels.resize(stack.polygons.size() * perPolygon);
    tbb::parallel_for(std::size_t{0}, stack.polygons.size(), [&](std::size_t i) {
        fillPolygon(vol, stack.polygons[i], n, i, static_cast<int>(stack.polygons.size()), stack.spacing, st,
                    stack.texels.data() + i * perPolygon);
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
