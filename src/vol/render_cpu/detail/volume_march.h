#pragma once
// Internals of the CPU backend: a volume item's planes along one pixel's ray, front to back (the
// planes lie back to front, offsets descending, so front to back is plane index descending). One
// step samples a plane and composites it under the pixel, stepping over the planes whose samples stay
// in an empty voxel or in the cube of empty bricks round the sample's (ShadingVolume::emptyReach: most
// of a near glyph's cube is empty, crossed in a few steps, not one per brick), and, where allowed,
// compositing at once the planes whose samples stay in one voxel (one slab as thick as all of them: the
// same sum as one by one). A volume item with a formula (VolumeDraw::formula) samples its glyph type's
// formula at each plane instead of the voxels (materials and normals as smooth as the shape), stepping
// over the empty bricks whose neighbours are empty too and the voxels with no material among their 26
// neighbours (the formula's surface may reach up to a voxel beyond the voxels that hold it), and taking
// the voxel's material inside a material (a voxel of normal code 0). Used by a volume item drawn
// whole (drawVolume) and by interleaved volume items drawn together, ray by ray (drawVolumeRun).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <glm/geometric.hpp>

#include "vol/glyphs/glyph_formulas.h"
#include "vol/render_cpu/detail/cpu_draw.h"
#include "vol/slicing/shading/ray_cube.h"
#include "vol/slicing/shading/shading.h"
#include "vol/slicing/shading/slab_sampler.h"

namespace vol::cpu {

// What every ray of one volume item shares.
struct VolumeMarch {
    const FrameContext* c = nullptr;
    const SlicedGlyph* g = nullptr;
    const ShadingVolume* vol = nullptr;
    glm::vec3 n{0, 0, 1};
    int d = 1, k = 1, planes = 0, shading = 0;
    float fd = 1, scale = 0.5f, inverseSpacing = 0, ambient = 0;
    glm::vec3 slabStep{0};
    bool textured = false, runs = false, depthGraded = false;
    const GlyphType* type = nullptr;  // sampled from its formula (VolumeDraw::formula); null: the voxels
    bool interiorRuns = false;        // formula: runs of planes inside a material's uniform voxels
    ShapeParams params;
    float surfaceReach = 0;           // formula: within this of its region's boundary a sample has a normal

    VolumeMarch() = default;
    VolumeMarch(const FrameContext& context, const VolumeDraw& vd, const SlicedGlyph& glyph)
        : c(&context), g(&glyph), vol(vd.volume), n(vd.direction), d(vd.volume->dim()), k(std::max(1, vd.slabSamples)),
          planes(static_cast<int>(glyph.planes.size())), shading(shadingCode(vd.shading)) {
        fd = static_cast<float>(d), scale = 0.5f * fd;
        slabStep = -n * (g->alphaExponent * shading::referenceSpacing() / static_cast<float>(k));
        inverseSpacing = planes > 1 ? 1.0f / (g->planes[0] - g->planes[1]) : 0.0f;  // planes are evenly spaced
        ambient = context.frame->ambient;
        textured = g->texture > 0.0f && g->texturedMask != 0;
        depthGraded = vd.shading == Shading::DepthGrading;
        // Runs of planes in one voxel composited at once: not where the colour depends on the point
        // (clipping, texture, depth grading), nor with slabs of several samples.
        runs = k == 1 && !g->clipped && !textured && !depthGraded;
        if (vd.formula && k == 1) {
            type = vd.formula->key.type, params = vd.formula->params, interiorRuns = runs, runs = false;
            surfaceReach = formulaSurfaceReach(vd);
        }
    }

    /// The intensity byte of a formula sample of material m at q: Lambert of its region's outward
    /// normal (the field's gradient) near the boundary, 255 deeper inside (ShadingVolume's normal code 0).
    float formulaLambert(std::uint8_t m, const glm::vec3& q) const {
        const double a = q.x, b = q.y, c = q.z, h = formula::kFieldStep;
        auto field = [&](double x, double y, double z) { return type->regionField(m, params, x, y, z); };
        const double f0 = field(a, b, c);
        const double cosine = formula::fieldLambert(f0, field(a + h, b, c), field(a, b + h, c), field(a, b, c + h), h, surfaceReach, n.x, n.y, n.z);
        return cosine > 1.5 ? 255.0f : shading::toByte(static_cast<float>(cosine));
    }

    // One pixel's ray in the glyph frame, and the part of it inside the cube as plane offsets.
    struct Ray {
        glm::vec3 o{0}, r{0}, dv{0}, inverse{0};
        float no = 0, invNr = 0, tNear = -1e30f, tFar = 1e30f;
    };

    /// Sets up the ray through pixel (x, y); clip: narrowed to the cube (false: a single plane's sample,
    /// which tests itself). False where the ray misses the cube or runs along the planes.
    bool setUp(Ray& ray, int x, int y, bool clip) const {
        ray.o = g->ray.origin(static_cast<float>(x), static_cast<float>(y));
        ray.r = g->ray.direction(static_cast<float>(x), static_cast<float>(y));
        const float nr = glm::dot(n, ray.r);
        if (std::abs(nr) < 1e-12f) return false;
        ray.no = glm::dot(n, ray.o);
        ray.tNear = -1e30f, ray.tFar = 1e30f;
        if (clip) {
            float s0 = -1e30f, s1 = 1e30f;
            if (!clipRayToCube(ray.o, ray.r, s0, s1)) return false;
            ray.tNear = ray.no + nr * s0, ray.tFar = ray.no + nr * s1;
            if (ray.tNear > ray.tFar) std::swap(ray.tNear, ray.tFar);
        }
        ray.invNr = 1.0f / nr;
        ray.dv = ray.r * (ray.invNr * scale);  // voxel coordinates per unit of plane offset
        ray.inverse = glm::vec3(ray.dv.x != 0.0f ? 1.0f / ray.dv.x : 0.0f, ray.dv.y != 0.0f ? 1.0f / ray.dv.y : 0.0f,
                                ray.dv.z != 0.0f ? 1.0f / ray.dv.z : 0.0f);
        return true;
    }

    /// The front-most plane at or beyond the ray's entry (by bisection); -1: none.
    int firstPlane(const Ray& ray) const {
        return static_cast<int>(std::upper_bound(g->planes.begin(), g->planes.end(), ray.tNear - 1e-4f, std::greater<float>()) - g->planes.begin()) - 1;
    }

    // The plane offset where the ray, at offset t and voxel coordinates v, leaves the cell of 2^shift
    // voxels holding it (less a margin: a plane just past the edge is sampled, not skipped).
    float leave(const Ray& ray, float t, const glm::vec3& v, int shift) const {
        float exit = 1e30f;
        const float size = static_cast<float>(1 << shift);
        for (int a = 0; a < 3; ++a) {
            const float lo = static_cast<float>((static_cast<int>(v[a]) >> shift) << shift);
            if (ray.dv[a] > 0.0f) exit = std::min(exit, t + (lo + size - v[a]) * ray.inverse[a]);
            else if (ray.dv[a] < 0.0f) exit = std::min(exit, t + (lo - v[a]) * ray.inverse[a]);
        }
        return exit - 1e-4f;
    }
    // The same for the cube of empty bricks round brick b reaching r bricks (ShadingVolume::emptyReach):
    // voxels 4 (b - r + 1) to 4 (b + r) along each axis.
    float leaveEmpty(const Ray& ray, float t, const glm::vec3& v, const glm::ivec3& b, int r) const {
        float exit = 1e30f;
        for (int a = 0; a < 3; ++a) {
            if (ray.dv[a] > 0.0f) exit = std::min(exit, t + (static_cast<float>(4 * (b[a] + r)) - v[a]) * ray.inverse[a]);
            else if (ray.dv[a] < 0.0f) exit = std::min(exit, t + (static_cast<float>(4 * (b[a] - r + 1)) - v[a]) * ray.inverse[a]);
        }
        return exit - 1e-4f;
    }
    // From plane i, the last plane before `exit` (at least `last`; the next step is the first at or
    // beyond it): a guess from the even spacing, corrected against the offsets.
    int skipTo(int i, float exit, int last) const {
        const std::vector<float>& p = g->planes;
        const float ahead = (exit - p[static_cast<std::size_t>(i)]) * inverseSpacing;
        int j = std::max(last, i - (ahead > 0.0f ? static_cast<int>(std::min(ahead, 1e6f)) : 0));
        while (j - 1 >= last && p[static_cast<std::size_t>(j - 1)] < exit) --j;
        while (j < i && p[static_cast<std::size_t>(j)] >= exit) ++j;
        return j;
    }

    /// Plane i of the ray composited under dst; returns the next plane to step to (below `last`: none
    /// left). A run of planes in one voxel reaches no lower than runLast (>= last).
    int step(const Ray& ray, int i, int last, int runLast, const Band& band, int x, glm::vec4& dst) const {
        const SlicedGlyph& gl = *g;
        const float t = gl.planes[static_cast<std::size_t>(i)];
        if (t < ray.tNear - 1e-4f) return i - 1;
        if (t > ray.tFar + 1e-4f) return last - 1;
        const glm::vec3 q = ray.o + ray.r * ((t - ray.no) * ray.invNr);
        if (!gl.keeps(q)) return i - 1;
        int occupied = 0, run = 1;
        std::uint16_t voxel = 0;
        float lambertByte = 0;
        // One sample a plane: its voxel (v in voxel coordinates), or none outside the volume.
        const glm::vec3 v = (q + 1.0f) * scale;
        const bool inVolume = v.x >= 0.0f && v.y >= 0.0f && v.z >= 0.0f && v.x < fd && v.y < fd && v.z < fd;
        if (k == 1 && !inVolume) return i - 1;
        const int vi = inVolume ? static_cast<int>(v.x) : 0, vj = inVolume ? static_cast<int>(v.y) : 0, vk = inVolume ? static_cast<int>(v.z) : 0;
        const glm::ivec3 brick(vi >> 2, vj >> 2, vk >> 2);
        if (type) {
            if (const int reach = vol->emptyReach(brick.x, brick.y, brick.z); reach > 1) return skipTo(i, leaveEmpty(ray, t, v, brick, reach - 1), last) - 1;
            if (!vol->nearMaterial(vi, vj, vk)) return skipTo(i, leave(ray, t, v, 0), last) - 1;  // no surface in this voxel
            const std::uint16_t inside = vol->voxel(vol->brickIndex(vi, vj, vk));
            if ((inside & 0xFF) != 0 && (inside >> 8) == 0) {
                // A voxel whose 26 neighbours hold its material (normal code 0): no surface near, the
                // formula's material is the voxel's; its planes composited at once where allowed.
                voxel = inside, occupied = 1, lambertByte = 255.0f;
                if (interiorRuns && runLast < i) {
                    const int j = skipTo(i, std::min(leave(ray, t, v, 0), ray.tFar + 1e-4f), runLast);
                    run += i - j;
                    i = j;
                }
                return composite(i, voxel, occupied, run, lambertByte, q, band, x, dst);
            }
            const std::uint8_t m = type->materialAt(params, q.x, q.y, q.z);
            if (m == 0) return i - 1;
            voxel = m, occupied = 1;
            lambertByte = formulaLambert(m, q);
        } else if (k == 1) {
            if (const int reach = vol->emptyReach(brick.x, brick.y, brick.z)) return skipTo(i, leaveEmpty(ray, t, v, brick, reach), last) - 1;
            voxel = vol->voxel(vol->brickIndex(vi, vj, vk));
            if ((voxel & 0xFF) == 0) return skipTo(i, leave(ray, t, v, 0), last) - 1;  // the voxel's other planes too
            occupied = 1;
            if (runs && runLast < i) {
                const int j = skipTo(i, std::min(leave(ray, t, v, 0), ray.tFar + 1e-4f), runLast);
                run += i - j;
                i = j;
            }
        } else {
            auto sampler = shading::slabSampler([this](const glm::ivec3& p) -> std::uint32_t { return vol->voxel(vol->brickIndex(p.x, p.y, p.z)); });
            const glm::uvec2 slab = sampler.sampleSlab(q, slabStep, k, d);
            if (slab.y == 0) return i - 1;
            voxel = static_cast<std::uint16_t>(slab.x);  // the front-most occupied sample
            occupied = static_cast<int>(slab.y);
        }
        if (!type) lambertByte = static_cast<float>(gl.lambert[voxel >> 8]);
        return composite(i, voxel, occupied, run, lambertByte, q, band, x, dst);
    }

    // A sample of material voxel & 0xFF (covering `occupied` of the slab's k samples, or a run of `run`
    // planes) with this intensity byte, composited under dst; returns the next plane.
    int composite(int i, std::uint16_t voxel, int occupied, int run, float lambertByte, const glm::vec3& q, const Band& band, int x, glm::vec4& dst) const {
        const SlicedGlyph& gl = *g;
        namespace sh = vol::shading;
        const int m = voxel & 0xFF;
        const float coverage = occupied == k ? 1.0f : sh::toByte(static_cast<float>(occupied) / static_cast<float>(k)) / 255.0f;
        float alpha = occupied == k ? gl.sliceAlpha[m] : sh::coveredSlabAlpha(gl.opacity[m], coverage, gl.alphaExponent);
        if (alpha <= 0.0f) return i - 1;
        if (run > 1) alpha = sh::slabAlpha(gl.log2Transmit[m], gl.alphaExponent * static_cast<float>(run));
        const auto intensity = static_cast<std::size_t>(
            sh::storedIntensity(shading, lambertByte, sh::depthGrade(static_cast<float>(i), static_cast<float>(planes))));
        float light = sh::texelLight(shading, ambient, static_cast<float>(intensity), gl.specular, c->specular[intensity]);
        if (textured && ((gl.texturedMask >> m) & 1u)) light *= sh::textureFactor(gl.texture, gl.textureOrientation, gl.texturePattern, q);
        band.under(x, dst, sh::litColour(gl.colour[m], sh::glyphLight(gl.params, light)) * alpha, alpha);
        return i - 1;
    }
};

}  // namespace vol::cpu
