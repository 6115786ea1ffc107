#include "vol/scene/frame/impostor.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "vol/slicing/shading/shading.h"
#include "vol/slicing/shading/shading_tables.h"
#include "vol/slicing/shading/ray_cube.h"
#include "vol/slicing/slice_plane.h"

namespace vol {

int impostorSizeFor(float side) {
    const float needed = 1.7320508f * side;
    for (int s : kImpostorSizes)
        if (static_cast<float>(s) >= needed) return s;
    return kImpostorSizes.back();
}

int impostorResolution(int size, int sceneResolution) { return std::min(sceneResolution, std::max(32, size)); }

Impostor makeImpostor(const ShadingVolume& volume, const glm::vec3& direction, const glm::vec3& upHint, int size, Shading shading) {
    Impostor im;
    im.size = size;
    im.shading = shading;
    im.direction = glm::normalize(direction);
    im.right = glm::normalize(glm::cross(im.direction, upHint));
    im.up = glm::cross(im.right, im.direction);
    // The cube's support along right and up: the image holds the whole glyph.
    im.extent = std::max(supportExtent(im.right), supportExtent(im.up));
    im.texels.resize(static_cast<std::size_t>(size) * size);
    const int d = volume.dim();
    const float scale = 0.5f * static_cast<float>(d);  // voxels per glyph unit
    const float step = 1.0f / static_cast<float>(d);   // half a voxel, glyph units
    const float L = supportExtent(im.direction);
    const float unit = step / shading::referenceSpacing() * ImpostorTexel::kThicknessScale;  // thickness per sample
    // The opacity of one sample (half a voxel) at each shading opacity.
    std::array<float, 3> stepAlpha{};
    for (int k = 0; k < 3; ++k)
        stepAlpha[static_cast<std::size_t>(k)] = shading::slabAlpha(shading::log2Transmittance(shading::impostorShadingOpacity(k)), step / shading::referenceSpacing());
    const std::array<std::uint8_t, 256> lambert = shading::lambertBytes(normalTable(), im.direction);
    const int code = shadingCode(shading);
    const glm::vec3 n = im.direction;
    tbb::parallel_for(0, size, [&](int y) {
        for (int x = 0; x < size; ++x) {
            const float u = -im.extent + (static_cast<float>(x) + 0.5f) * 2.0f * im.extent / static_cast<float>(size);
            const float v = im.extent - (static_cast<float>(y) + 0.5f) * 2.0f * im.extent / static_cast<float>(size);
            const glm::vec3 o = im.right * u + im.up * v;  // on the plane through the centre, n . o = 0
            // The ray o + t n inside [-1,1]^3.
            float t0 = -L, t1 = L;
            ImpostorTexel& out = im.texels[static_cast<std::size_t>(y) * size + x];
            if (!clipRayToCube(o, n, t0, t1)) continue;
            // March front to back; a run of one material is a segment. Beyond three runs a sample goes
            // to the last segment of its own material (or the last segment): a thin wall crossed at a
            // grazing angle alternates materials, and must not recolour what lies behind it.
            // Per segment and shading opacity: the composite's transmittance so far, and the weighted sums.
            std::array<float, ImpostorTexel::kMaxSegments> samples{};
            std::array<std::array<float, 3>, ImpostorTexel::kMaxSegments> transmit{}, weighted{}, weight{};
            for (auto& t : transmit) t = {1.0f, 1.0f, 1.0f};
            std::uint8_t runMaterial = 0;
            int slot = -1;
            for (float t = t0 + 0.5f * step; t < t1; t += step) {
                const glm::vec3 p = (o + n * t + 1.0f) * scale;
                const int i = std::clamp(static_cast<int>(p.x), 0, d - 1), j = std::clamp(static_cast<int>(p.y), 0, d - 1),
                          k = std::clamp(static_cast<int>(p.z), 0, d - 1);
                const std::uint16_t voxel = volume.voxel(volume.brickIndex(i, j, k));
                const std::uint8_t m = static_cast<std::uint8_t>(voxel & 0xFF);
                if (m != runMaterial) {
                    runMaterial = m;
                    if (m == 0) continue;
                    if (out.segments < ImpostorTexel::kMaxSegments) {
                        slot = out.segments++;
                        out.material[static_cast<std::size_t>(slot)] = m;
                    } else {
                        slot = ImpostorTexel::kMaxSegments - 1;
                        for (int q = ImpostorTexel::kMaxSegments - 1; q >= 0; --q)
                            if (out.material[static_cast<std::size_t>(q)] == m) {
                                slot = q;
                                break;
                            }
                    }
                }
                if (m == 0) continue;
                const auto q = static_cast<std::size_t>(slot);
                samples[q] += 1.0f;
                const float intensity = shading::storedIntensity(code, static_cast<float>(lambert[voxel >> 8]), (L - t) / (2.0f * L));
                for (std::size_t k = 0; k < 3; ++k) {
                    const float w = transmit[q][k] * stepAlpha[k];
                    weighted[q][k] += w * intensity;
                    weight[q][k] += w;
                    transmit[q][k] -= w;
                }
            }
            for (int q = 0; q < out.segments; ++q) {
                const auto u = static_cast<std::size_t>(q);
                out.thickness[u] = static_cast<std::uint8_t>(std::min(255.0f, std::round(samples[u] * unit)));
                for (std::size_t k = 0; k < 3; ++k)
                    out.intensity[u][k] = static_cast<std::uint8_t>(std::round(weight[u][k] > 0.0f ? weighted[u][k] / weight[u][k] : 255.0f));
            }
        }
    });
    for (int y = 0; y < size; ++y) {
        int first = -1, last = -1;
        for (int x = 0; x < size; ++x)
            if (im.texel(x, y).segments) last = x, first = first < 0 ? x : first;
        if (first >= 0) im.occupied.addRun(y, first, last);
    }
    return im;
}

}  // namespace vol
