// Sort-last rendering (scene/frame/kd_split.h, render_cpu/sort_last.h): the k-d boxes tile space, hold about
// equal shares of the glyphs and are ordered front to back for any eye; the parts' pictures, each cut
// to its box and composited in that order, equal the picture of the whole, glyphs that straddle the
// split planes included.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "support/cli_run.h"
#include "support/image_compare.h"
#include "vol/data/normalize.h"
#include "vol/data/source.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/mapping/mapping.h"
#include "vol/render_cpu/sort_last.h"

namespace vol {
namespace {

int partOf(const KdSplit& s, const glm::vec3& p) {
    int found = -1;
    for (std::size_t i = 0; i < s.parts(); ++i)
        if (s.boxes[i].contains(p)) {
            EXPECT_EQ(found, -1) << "two boxes hold (" << p.x << ", " << p.y << ", " << p.z << ")";
            found = static_cast<int>(i);
        }
    return found;
}

std::vector<glm::vec3> randomPoints(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<glm::vec3> p(n);
    for (auto& q : p) q = {u(rng), u(rng), u(rng)};
    return p;
}

TEST(KdSplit, BoxesTileSpaceAndShareTheGlyphs) {
    const std::vector<glm::vec3> c = randomPoints(1000, 1);
    const std::vector<float> r(c.size(), 0.01f);
    for (int parts : {1, 2, 3, 4, 7, 16}) {
        const KdSplit s = splitGlyphs(c, r, parts);
        ASSERT_EQ(s.parts(), static_cast<std::size_t>(parts));
        for (const glm::vec3& p : randomPoints(2000, 2)) EXPECT_GE(partOf(s, p * 3.0f - 1.0f), 0);  // inside and outside the data
        EXPECT_GE(partOf(s, glm::vec3(1e30f, -1e30f, 0.0f)), 0);
        std::size_t held = 0;
        for (std::size_t i = 0; i < c.size(); ++i) {
            const int home = partOf(s, c[i]);
            ASSERT_GE(home, 0);
            const auto& m = s.members[static_cast<std::size_t>(home)];
            EXPECT_TRUE(std::binary_search(m.begin(), m.end(), i)) << "glyph " << i << " not in the part holding its centre";
        }
        for (std::size_t k = 0; k < s.parts(); ++k) {
            std::size_t centres = 0;
            for (const glm::vec3& p : c) centres += s.boxes[k].contains(p);
            held += centres;
            // about equal shares: the quantile split of distinct coordinates
            EXPECT_NEAR(static_cast<double>(centres), 1000.0 / parts, 1.0 + parts) << parts << " parts, part " << k;
            EXPECT_GE(s.members[k].size(), centres);
        }
        EXPECT_EQ(held, c.size());
    }
}

TEST(KdSplit, AGlyphCrossingAPlaneBelongsToBothSides) {
    const std::vector<glm::vec3> c{{0.1f, 0.5f, 0.5f}, {0.2f, 0.5f, 0.5f}, {0.8f, 0.5f, 0.5f}, {0.9f, 0.5f, 0.5f}};
    const KdSplit s = splitGlyphs(c, std::vector<float>{0.01f, 0.01f, 0.7f, 0.01f}, 2);
    ASSERT_EQ(s.nodes.size(), 1u);
    EXPECT_EQ(s.nodes[0].axis, 0);
    EXPECT_FLOAT_EQ(s.nodes[0].split, 0.8f);
    EXPECT_EQ(s.members[0], (std::vector<std::size_t>{0, 1, 2}));
    EXPECT_EQ(s.members[1], (std::vector<std::size_t>{2, 3}));
    // non-finite centres are in no part; nothing at all still makes the parts
    const KdSplit n = splitGlyphs(std::vector<glm::vec3>{glm::vec3(NAN)}, std::vector<float>{0.1f}, 3);
    ASSERT_EQ(n.parts(), 3u);
    for (const auto& m : n.members) EXPECT_TRUE(m.empty());
    EXPECT_EQ(n.frontToBack(Camera{}).size(), 3u);
}

// At the plane exactly: a sphere touching it from below reaches the high side too (what lies on the
// plane is drawn by the high part), one touching it from above does not reach the low side.
TEST(KdSplit, ASphereTouchingThePlaneFromBelowBelongsToBothSides) {
    const std::vector<glm::vec3> c{{0.125f, 0.5f, 0.5f}, {0.25f, 0.5f, 0.5f}, {0.75f, 0.5f, 0.5f}, {0.875f, 0.5f, 0.5f}};
    const KdSplit s = splitGlyphs(c, std::vector<float>{0.0f, 0.5f, 0.0f, 0.125f}, 2);
    ASSERT_EQ(s.nodes.size(), 1u);
    ASSERT_EQ(s.nodes[0].split, 0.75f);  // the third centre: every sum below is exact
    EXPECT_EQ(s.members[0], (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(s.members[1], (std::vector<std::size_t>{1, 2, 3}));
    EXPECT_EQ(s.straddling, 1u);
    // just short of the plane: the low side only
    const KdSplit t = splitGlyphs(c, std::vector<float>{0.0f, 0.4999f, 0.0f, 0.125f}, 2);
    EXPECT_EQ(t.members[0], (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(t.members[1], (std::vector<std::size_t>{2, 3}));
}

// For any eye, a point in front of another on the same ray lies in a part no later in the order.
TEST(KdSplit, FrontToBackOrdersThePartsAsAnyEyeSeesThem) {
    const KdSplit s = splitGlyphs(randomPoints(500, 3), std::vector<float>(500, 0.0f), 7);
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(-1.0f, 2.0f), t(0.01f, 0.99f);
    for (int view = 0; view < 40; ++view) {
        Camera cam;
        cam.projection = view % 4 == 3 ? Projection::Orthographic : Projection::Perspective;
        cam.azimuth = 9.0f * static_cast<float>(view);
        cam.elevation = static_cast<float>(view % 9) * 10.0f - 40.0f;
        cam.distance = 0.2f + 0.1f * static_cast<float>(view % 20);  // inside the data and outside
        const std::vector<int> order = s.frontToBack(cam);
        ASSERT_EQ(order.size(), 7u);
        std::vector<int> rank(7);
        for (int k = 0; k < 7; ++k) rank[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])] = k;
        for (int i = 0; i < 200; ++i) {
            const glm::vec3 q(u(rng), u(rng), u(rng));
            const glm::vec3 p = cam.projection == Projection::Orthographic ? q - cam.forward() * t(rng)
                                                                           : cam.eye() + (q - cam.eye()) * t(rng);
            EXPECT_LE(rank[static_cast<std::size_t>(partOf(s, p))], rank[static_cast<std::size_t>(partOf(s, q))]) << "view " << view;
        }
    }
}

struct TestScene {
    Table table;
    std::unique_ptr<NormalizedTable> normalized;
    std::unique_ptr<Mapping> mapping;
    Scene scene;
};

TestScene makeScene(std::size_t records, const std::string& glyph) {
    TestScene t;
    t.table = openSource(SourceSpec{.records = records});
    const GlyphType* type = findGlyphType(glyph);
    t.mapping = std::make_unique<Mapping>(defaultMapping(*type, t.table));
    t.normalized = std::make_unique<NormalizedTable>(t.table);
    t.scene.type = type;
    t.scene.glyphs = makeInstances(*t.mapping, *t.normalized);
    return t;
}

// The parts composited front to back (or, to show the order matters, back to front), then the overlay.
RgbaImage sortLast(const Scene& s, const Camera& cam, int parts, RenderMode mode, bool reversed, std::size_t* straddling) {
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const KdSplit split = splitScene(s, res, parts);
    std::vector<int> order = split.frontToBack(cam);
    if (reversed) std::reverse(order.begin(), order.end());
    std::size_t members = 0;
    for (const auto& m : split.members) members += m.size();
    *straddling = members - s.glyphs.size();
    CpuTarget acc(320, 240), part;
    for (int p : order) {
        drawPart(s, cam, res, 320, 240, split, p, {.mode = mode}, part);
        compositeUnder(acc, part);
    }
    drawOverlay(s, cam, res, acc);
    return acc.image();
}

TEST(SortLast, PartsCompositedInOrderEqualTheWhole) {
    TestScene t = makeScene(400, "hourglass");
    t.scene.prefs.glyphSize = 0.08f;       // big enough to straddle
    t.scene.prefs.lod.impostorPixels = 0;  // all sliced
    Camera cam;
    cam.azimuth = 35.0f;
    cam.elevation = 20.0f;
    cam.distance = 1.6f;
    const test::ImageTolerance tolerance{.pixelDelta = 2, .maxDifferingPercent = 0.05, .maxMeanDelta = 0.02};
    for (RenderMode mode : {RenderMode::HighDetail, RenderMode::Navigation})
        for (int parts : {2, 3, 4}) {
            GlyphResources res(t.scene.prefs.resolution, t.scene.prefs.templateLevels);
            const FrameList whole = buildFrameList(t.scene, cam, res, 320, 240, {.mode = mode});
            CpuTarget target(320, 240);
            draw(whole, target);
            const RgbaImage expected = target.image();
            std::size_t straddling = 0;
            const RgbaImage actual = sortLast(t.scene, cam, parts, mode, false, &straddling);
            EXPECT_GT(straddling, 10u) << parts << " parts: the test needs glyphs across the planes";
            const std::string name = fmt::format("sort_last_{}_{}", mode == RenderMode::HighDetail ? "hd" : "nav", parts);
            const auto d = test::compareImages(actual, expected, tolerance);
            EXPECT_GT(d.nonBlackPercent, 10.0);
            std::printf("%s: %zu glyphs straddle; max delta %d, %.4f%% differ by more than 2, mean %.4f\n", name.c_str(), straddling, d.maxDelta,
                        d.differingPercent, d.meanDelta);
            EXPECT_TRUE(d.within(tolerance)) << name << ": " << d.differingPercent << "% differ by more than 2, mean " << d.meanDelta
                                             << ", max " << d.maxDelta << "; see "
                                             << test::writeComparison(test::testOutputDir("sort_last"), name, actual, expected);
            // The order matters: back to front, the same parts are another picture (checked once a mode).
            if (parts != 4) continue;
            const auto wrong = test::compareImages(sortLast(t.scene, cam, parts, mode, true, &straddling), expected, tolerance);
            EXPECT_FALSE(wrong.within(tolerance)) << name << " reversed";
        }
}

// Far glyphs drawn as impostors are not cut: each is drawn by the part holding its centre, once.
TEST(SortLast, ImpostorsAreDrawnOnce) {
    TestScene t = makeScene(600, "cross");
    t.scene.prefs.lod.impostorPixels = 1e6f;  // every glyph an impostor
    const Camera cam;
    GlyphResources res(t.scene.prefs.resolution, t.scene.prefs.templateLevels);
    const KdSplit split = splitScene(t.scene, res, 4);
    std::size_t drawn = 0;
    CpuTarget part;
    for (int p = 0; p < 4; ++p) drawn += drawPart(t.scene, cam, res, 320, 240, split, p, {}, part).impostors;
    const FrameList whole = buildFrameList(t.scene, cam, res, 320, 240);
    EXPECT_EQ(drawn, whole.counts.impostors);
    EXPECT_GT(drawn, 500u);
}

}  // namespace
}  // namespace vol
