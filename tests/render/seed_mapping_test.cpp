// The seed's functional test (appendix H.1): 50 2sphere records drawn as hourglasses with the mapping
// of table H.1, then remapped to table H.2; checked numerically through pixels and picking.
#include <gtest/gtest.h>

#include <cmath>

#include "render/render_helpers.h"
#include "vol/glyphs/hourglass.h"
#include "vol/io/png.h"
#include "vol/scene/picking.h"
#include "support/paths.h"

namespace vol {
namespace {

constexpr int kW = 800, kH = 600;

struct SeedScene {
    Table table = generateTwoSphere({.records = 50, .seed = 1});
    NormalizedTable norm{table};
    const GlyphType* type = findGlyphType("hourglass");
    Mapping h1 = defaultMapping(*type, table);
    Mapping h2 = applyAssignments(h1, table,
                                  std::vector<std::string>{"x=Y", "y=Z", "z=X", "shape=Z", "sand_height=W", "sand_colour1=Z",
                                                           "sand_colour2=Z", "head_colour1=Y", "foot_colour1=X"});
    float col(const char* name, std::size_t row) const { return norm.value(*table.find(name), row); }

    Scene scene(const Mapping& m, Shading shading, float glassOpacity) const {
        Scene s;
        s.type = type;
        s.glyphs = makeInstances(m, norm);
        s.prefs.glyphSize = 0.025f;
        s.prefs.slicing = {.planes = 24, .textureSize = 64, .shading = shading, .slabSamples = 1};
        s.prefs.colours.glassOpacity = glassOpacity;
        return s;
    }
};

Camera sideCamera() {
    Camera c;
    c.azimuth = 30.0f;
    c.elevation = 0.0f;  // b is vertical on screen
    return c;
}

// The image colour of the sand, sampled where the glyph's axis meets its lower bulb.
glm::vec3 sandColour(const Scene& s, const Camera& cam, GlyphResources& res, const RgbaImage& img, std::size_t g) {
    const glm::vec3 sp = cam.project(placeGlyph(s.glyphs[g], s.prefs).toWorld({0.0f, -0.75f, 0.0f}), kW, kH);
    const auto hit = pick(s, cam, res, sp.x, sp.y, kW, kH);
    EXPECT_TRUE(hit && hit->record == s.glyphs[g].record && hit->material == HourglassGlyph::Sand) << "glyph " << g;
    const std::uint8_t* p = img.at(static_cast<int>(sp.x), static_cast<int>(sp.y));
    return glm::vec3(p[0], p[1], p[2]) / 255.0f;
}

TEST(SeedMapping, TableH1SandColourFollowsXAndY) {
    SeedScene d;
    // Unshaded, glass hidden: a sand pixel shows the palette colour exactly.
    const Scene s = d.scene(d.h1, Shading::None, 0.0f);
    const Camera cam = sideCamera();
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const RgbaImage img = renderCpu(s, cam, res, kW, kH, {});
    writePng(vol::test::binaryDir() + "/seed_h1_unshaded.png", img);
    const auto alone = test::isolatedGlyphs(s, cam, kW, kH);
    ASSERT_GE(alone.size(), 8u);
    for (std::size_t g : alone) {
        const glm::vec3 c = sandColour(s, cam, res, img, g);
        // sand colour 1 (green) = X, sand colour 2 (red) = Y, over the grey base 0.2
        EXPECT_NEAR(c.g, std::min(1.0f, kBaseGrey + d.col("X", g)), 2.0f / 255) << g;
        EXPECT_NEAR(c.r, std::min(1.0f, kBaseGrey + d.col("Y", g)), 2.0f / 255) << g;
        EXPECT_NEAR(c.b, kBaseGrey, 2.0f / 255) << g;
    }
}

TEST(SeedMapping, TableH1SandHeightFollowsZAndShapeFollowsCluster) {
    SeedScene d;
    const Camera cam = sideCamera();
    // Sand height: the highest pixel on the glyph's axis that picks sand (glass hidden).
    const Scene sand = d.scene(d.h1, Shading::Lambert, 0.0f);
    GlyphResources res(sand.prefs.resolution, sand.prefs.templateLevels);
    const auto alone = test::isolatedGlyphs(sand, cam, kW, kH);
    ASSERT_GE(alone.size(), 8u);
    std::vector<double> measured, expected;
    for (std::size_t g : alone) {
        const Placement pl = placeGlyph(sand.glyphs[g], sand.prefs);
        const glm::vec3 bottom = cam.project(pl.toWorld({0, -1, 0}), kW, kH), top = cam.project(pl.toWorld({0, 1, 0}), kW, kH);
        double highest = -2;
        for (float y = bottom.y; y >= top.y; y -= 0.5f) {
            const auto hit = pick(sand, cam, res, bottom.x, y, kW, kH);
            if (hit && hit->record == sand.glyphs[g].record && hit->material == HourglassGlyph::Sand)
                highest = -1.0 + 2.0 * (bottom.y - y) / (bottom.y - top.y);
        }
        measured.push_back(highest);
        expected.push_back(HourglassGlyph::sandTop(d.col("Z", g)));
        EXPECT_NEAR(highest, expected.back(), 0.15) << "glyph " << g;  // about one pixel of this small glyph
    }
    EXPECT_GT(test::correlation(measured, expected), 0.95);

    // Shape: at the glyph centre the ray meets the glass wall at the waist radius, r = 15/16 for the
    // cylinder (cluster W = 0) and 1/8 for the full hourglass (W = 1: its wall around an opening of 1/16).
    const Scene glass = d.scene(d.h1, Shading::Lambert, 0.15f);
    GlyphResources res2(glass.prefs.resolution, glass.prefs.templateLevels);
    int seen[2] = {0, 0};
    for (std::size_t g : alone) {
        const Placement pl = placeGlyph(glass.glyphs[g], glass.prefs);
        const glm::vec3 c = cam.project(pl.centre, kW, kH);
        const auto hit = pick(glass, cam, res2, c.x, c.y, kW, kH);
        ASSERT_TRUE(hit && hit->record == glass.glyphs[g].record);
        const double radius = (c.z - hit->distance) / pl.halfSize;  // how far in front of the centre
        const int cluster = static_cast<int>(d.table.column(*d.table.find("W")).values[g]);
        ++seen[cluster];
        if (cluster == 0) EXPECT_NEAR(radius, 15.0 / 16, 0.08) << g;
        else EXPECT_NEAR(radius, 2.0 / 16, 0.04) << g;
    }
    EXPECT_GT(seen[0], 0);
    EXPECT_GT(seen[1], 0);
}

TEST(SeedMapping, RemapFromTableH1ToH2ChangesExactlyTheRemappedFeatures) {
    SeedScene d;
    const Scene a = d.scene(d.h1, Shading::None, 0.0f), b = d.scene(d.h2, Shading::None, 0.0f);
    ASSERT_EQ(a.glyphs.size(), b.glyphs.size());
    const std::pair<Feature, const char*> h2[] = {{Feature::X, "Y"},           {Feature::Y, "Z"},           {Feature::Z, "X"},
                                                  {Feature::Shape, "Z"},       {Feature::SandHeight, "W"},  {Feature::SandColour1, "Z"},
                                                  {Feature::SandColour2, "Z"}, {Feature::HeadColour1, "Y"}, {Feature::FootColour1, "X"}};
    for (std::size_t g = 0; g < a.glyphs.size(); ++g) {
        for (std::size_t f = 0; f < kFeatureCount; ++f) {
            const Feature feature = static_cast<Feature>(f);
            const char* dim = nullptr;
            for (const auto& [hf, hd] : h2)
                if (hf == feature) dim = hd;
            if (dim) EXPECT_FLOAT_EQ(b.glyphs[g][feature], d.col(dim, g)) << featureName(feature);
            else EXPECT_FLOAT_EQ(b.glyphs[g][feature], a.glyphs[g][feature]) << featureName(feature) << " must not change";
        }
    }
    // The two renders: in the second, glyphs sit at (Y, Z, X) and their sand shows Z in both hues.
    const Camera cam = sideCamera();
    GlyphResources res(b.prefs.resolution, b.prefs.templateLevels);
    const RgbaImage first = renderCpu(a, cam, res, kW, kH, {});
    const RgbaImage second = renderCpu(b, cam, res, kW, kH, {});
    writePng(vol::test::binaryDir() + "/seed_h2_unshaded.png", second);
    EXPECT_NE(first.pixels, second.pixels);
    const auto alone = test::isolatedGlyphs(b, cam, kW, kH);
    ASSERT_GE(alone.size(), 5u);
    for (std::size_t g : alone) {
        const glm::vec3 placed = placeGlyph(b.glyphs[g], b.prefs).centre;
        EXPECT_FLOAT_EQ(placed.x, d.col("Y", g));
        EXPECT_FLOAT_EQ(placed.y, d.col("Z", g));
        EXPECT_FLOAT_EQ(placed.z, d.col("X", g));
        const glm::vec3 c = sandColour(b, cam, res, second, g);
        EXPECT_NEAR(c.g, std::min(1.0f, kBaseGrey + d.col("Z", g)), 2.0f / 255);
        EXPECT_NEAR(c.r, std::min(1.0f, kBaseGrey + d.col("Z", g)), 2.0f / 255);
    }
}

}  // namespace
}  // namespace vol
