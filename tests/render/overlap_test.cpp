// Overlap done right (DESIGN 10): two intersecting translucent glyphs composited slice by slice look
// like one volume; composited glyph after glyph (the nearer one's centre last) they do not. The
// reference is an independent ray march through both template volumes at once, in fine steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "render/render_helpers.h"
#include "support/image_compare.h"
#include "vol/slicing/shading/shading.h"
#include "vol/slicing/shading/ray_cube.h"
#include "vol/slicing/slice_plane.h"
#include "support/paths.h"

namespace vol {
namespace {

constexpr int kW = 240, kH = 240;

// Two cylinders (diamonds at shape 0), one red, one blue, each reaching halfway into the other along
// the view.
Scene intersectingPair() {
    Scene s;
    s.type = findGlyphType("diamond");
    GlyphInstance a = test::defaultGlyph(*s.type, {0.46f, 0.5f, 0.49f}), b = test::defaultGlyph(*s.type, {0.54f, 0.5f, 0.51f});
    for (GlyphInstance* g : {&a, &b}) {
        g->values[index(Feature::Transparency)] = 1.0f;  // opacity 0.15 a reference spacing
        g->values[index(Feature::Shape)] = 0.0f;  // cylinders
        g->values[index(Feature::Size)] = 0.5f;
    }
    a.values[index(Feature::Colour1)] = 1.0f, a.values[index(Feature::Colour2)] = 0.0f;
    b.values[index(Feature::Colour1)] = 0.0f, b.values[index(Feature::Colour2)] = 1.0f;
    s.glyphs = {a, b};
    s.prefs.glyphSize = 0.1f;
    s.prefs.grid = false;
    s.prefs.slicing.shading = Shading::None;
    return s;
}

Camera pairCamera() {
    Camera cam;
    cam.zoom = 3.0f;
    cam.azimuth = 70.0f;  // looking along the pair: each one's far half lies behind the other's near half
    cam.elevation = 10.0f;
    return cam;
}

// Both template volumes sampled together along each pixel's ray, every 1/8 voxel, front to back.
RgbaImage reference(const Scene& s, const Camera& cam, GlyphResources& res) {
    const GlyphTable& table = res.table(s);
    RgbaImage out(kW, kH);
    const float step = 0.002f;  // world units
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const Ray ray = cam.ray(x + 0.5f, y + 0.5f, kW, kH);
            // March only where the ray crosses a glyph's cube, on the same grid of steps from t = 1.5.
            float first = 4.5f, last = 1.5f;
            for (std::size_t g = 0; g < s.glyphs.size(); ++g) {
                const Placement pl = table.placement(g);
                float t0 = 1.5f, t1 = 4.5f;
                if (!clipRayToCube(pl.toGlyph(ray.origin), pl.directionToGlyph(ray.direction), t0, t1)) continue;
                first = std::min(first, t0), last = std::max(last, t1);
            }
            glm::vec3 sum(0.0f);
            float covered = 0.0f;
            const int k0 = std::max(0, static_cast<int>(std::floor((first - 1.5f) / step)));
            for (int k = k0; 1.5f + k * step < last && covered < 0.999f; ++k) {
                const float t = 1.5f + k * step;
                const glm::vec3 p = ray.origin + ray.direction * t;
                for (std::size_t g = 0; g < s.glyphs.size(); ++g) {
                    const Placement pl = table.placement(g);
                    const glm::vec3 q = pl.toGlyph(p);
                    const GlyphTemplate& v = *res.templateOf(*s.type, s.glyphs[g]).glyph;
                    const std::uint8_t m = v.sampleNearest(q.x, q.y, q.z);
                    if (m == 0) continue;
                    const std::uint32_t rgba = table.palettes[g][m];
                    const float alpha = shading::slabAlpha(shading::log2Transmittance(channel(rgba, 3)), step / pl.halfSize / shading::referenceSpacing());
                    sum += (1.0f - covered) * alpha * glm::vec3(channel(rgba, 0), channel(rgba, 1), channel(rgba, 2));
                    covered += (1.0f - covered) * alpha;
                }
            }
            for (int c = 0; c < 3; ++c) out.at(x, y)[c] = static_cast<std::uint8_t>(std::min(1.0f, sum[c]) * 255.0f + 0.5f);
            out.at(x, y)[3] = 255;
        }
    return out;
}

void check(const char* name, ScenePreferences prefs, double maxMean) {
    Scene s = intersectingPair();
    s.prefs.lod = prefs.lod;
    s.prefs.slicing.planes = prefs.slicing.planes;
    s.prefs.slicing.textureSize = prefs.slicing.textureSize;
    const Camera cam = pairCamera();
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const RgbaImage truth = reference(s, cam, res);
    const FrameList f = buildFrameList(s, cam, res, kW, kH);
    EXPECT_EQ(f.counts.interleaved, 2u) << name;
    const RgbaImage together = renderCpu(s, cam, res, kW, kH, {.frame = {.grid = false}});
    const RgbaImage apart = renderCpu(s, cam, res, kW, kH, {.frame = {.grid = false, .interleaveOverlaps = false}});
    const test::LitDifference t = test::compareLit(together, truth), a = test::compareLit(apart, truth);
    std::printf("[ overlap ] %s: slice by slice mean %.2f (%.1f%% > 24); glyph by glyph mean %.2f (%.1f%% > 24)\n", name, t.mean,
                t.overPercent, a.mean, a.overPercent);
    if (std::getenv("VOL_LOD_TEST_IMAGES")) {
        const auto dir = std::filesystem::path(vol::test::binaryDir()) / "image-diffs";
        test::writeComparison(dir, std::string(name) + "_together", together, truth);
        test::writeComparison(dir, std::string(name) + "_apart", apart, truth);
    }
    EXPECT_GT(t.lit, 5000u);
    EXPECT_LE(t.mean, maxMean) << name;
    EXPECT_LE(t.overPercent, 1.0) << name;
    EXPECT_GT(a.mean, 2.0 * t.mean) << name << ": glyph by glyph should be visibly wrong";
    EXPECT_GT(a.overPercent, t.overPercent + 1.0) << name;
}

TEST(Overlap, IntersectingStacksLookLikeOneVolume) {
    ScenePreferences p;
    p.lod.impostorPixels = 0, p.lod.nearSpacing = 0;
    p.slicing.planes = 64, p.slicing.textureSize = 128;
    check("stacks", p, 3.0);
}

TEST(Overlap, IntersectingNearGlyphsLookLikeOneVolume) {
    check("near", ScenePreferences{}, 2.0);  // the default level of detail: planes about a pixel apart
}

// A crowd of hourglasses seen from inside it in perspective: near glyphs whose cubes intersect, so that
// their planes are interleaved items that follow one another. Drawn together ray by ray (the
// default) they give the picture that drawing them one by one gives.
TEST(Overlap, InterleavedNearGlyphsDrawnRayByRayAsOneByOne) {
    Scene s;
    s.type = findGlyphType("hourglass");
    std::uint32_t seed = 12345u;
    auto next = [&seed] { return (seed = seed * 1664525u + 1013904223u) / 4294967296.0f; };
    for (int i = 0; i < 60; ++i) {
        GlyphInstance g = test::defaultGlyph(*s.type, {0.4f + 0.2f * next(), 0.4f + 0.2f * next(), 0.4f + 0.2f * next()});
        g.values[index(Feature::Transparency)] = 0.5f * next();
        g.values[index(Feature::Shape)] = next();
        s.glyphs.push_back(g);
    }
    s.prefs.glyphSize = 0.08f;
    s.prefs.grid = false;
    Camera cam;
    cam.projection = Projection::Perspective;
    cam.distance = 0.35f;
    cam.azimuth = 20.0f;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const FrameList f = buildFrameList(s, cam, res, kW, kH);
    EXPECT_GE(f.counts.volumes, 10u);
    EXPECT_GE(f.counts.interleaved, 10u);
    const RgbaImage runs = renderCpu(s, cam, res, kW, kH, {.frame = {.grid = false}});
    const RgbaImage oneByOne = renderCpu(s, cam, res, kW, kH, {.frame = {.grid = false}, .draw = {.volumeRuns = false}});
    int worst = 0;
    std::size_t lit = 0, off = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            int d = 0;
            for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(static_cast<int>(runs.at(x, y)[c]) - static_cast<int>(oneByOne.at(x, y)[c])));
            worst = std::max(worst, d);
            lit += oneByOne.at(x, y)[0] + oneByOne.at(x, y)[1] + oneByOne.at(x, y)[2] > 0;
            off += d > 1;
        }
    std::printf("[ overlap ] ray by ray against one by one: largest difference %d, %zu of %zu lit pixels off by more than 1\n", worst, off, lit);
    EXPECT_GT(lit, static_cast<std::size_t>(kW * kH / 4));
    EXPECT_LE(worst, 3);  // a voxel's planes composited at once: float rounding
    EXPECT_LE(off, lit / 1000);
}

}  // namespace
}  // namespace vol
