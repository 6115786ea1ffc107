// The full pose (DESIGN 2, seed 2.2.1: pan, tilt, rotation): `pose` tilts the glyph's up axis, `heading`
// turns the tilt about the vertical, `spin` turns the glyph about its own axis. Each one changes the
// picture, and because each is quantized (poseLevels per angle) glyphs still share slice stacks.
// The full texture (seed 2.2.1: granularity, orientation, pattern): `texture`, `texture_orientation` and
// the pattern preference each change the picture; being drawn, not sliced, they share every stack.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>
#include <set>
#include <tuple>

#include "support/image_compare.h"
#include "render/render_helpers.h"
#include "vol/slicing/shading/shading.h"
#include "support/paths.h"

namespace vol {
namespace {

constexpr int kW = 320, kH = 240;
constexpr float kPi = std::numbers::pi_v<float>;

// A row of five glyphs across the plot, every feature at its default except the ones given.
Scene row(const char* type, std::initializer_list<std::pair<Feature, float>> values) {
    Scene s;
    s.type = findGlyphType(type);
    for (int i = 0; i < 5; ++i) {
        GlyphInstance g;
        g.record = static_cast<std::uint32_t>(i);
        for (std::size_t f = 0; f < kFeatureCount; ++f) g.values[f] = s.type->defaultValue(static_cast<Feature>(f));
        g.values[index(Feature::X)] = 0.1f + 0.2f * static_cast<float>(i);
        g.values[index(Feature::Y)] = g.values[index(Feature::Z)] = 0.5f;
        g.values[index(Feature::Shape)] = 0.8f;
        for (const auto& [f, v] : values) g.values[index(f)] = v;
        s.glyphs.push_back(g);
    }
    s.prefs.glyphSize = 0.07f;
    s.prefs.grid = false;
    s.prefs.slicing = {.planes = 32, .textureSize = 64, .shading = Shading::Lambert, .slabSamples = 1};
    return s;
}

RgbaImage draw(const Scene& s) {
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    Camera cam;  // the default view: azimuth 35, elevation 25
    return renderCpu(s, cam, res, kW, kH, {.frame = {.mode = RenderMode::HighDetail, .grid = false}});
}

// "Visibly different": more than 5% of the glyph pixels differ by more than 24 levels in a channel.
double changedPercentOfGlyphPixels(const RgbaImage& a, const RgbaImage& b) {
    std::size_t lit = 0, changed = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
        const bool on = a.pixels[i] + a.pixels[i + 1] + a.pixels[i + 2] > 12 || b.pixels[i] + b.pixels[i + 1] + b.pixels[i + 2] > 12;
        if (!on) continue;
        ++lit;
        for (int c = 0; c < 3; ++c)
            if (std::abs(a.pixels[i + c] - b.pixels[i + c]) > 24) {
                ++changed;
                break;
            }
    }
    return lit ? 100.0 * static_cast<double>(changed) / static_cast<double>(lit) : 0.0;
}

constexpr double kVisible = 5.0;  // percent of glyph pixels

TEST(Pose, RotationOfTheLevels) {
    // Tilt alone leans b towards +z; heading turns that lean about the world's vertical; spin leaves b alone.
    const int L = 5;  // tilt levels 0..4 = 0, 22.5, ..., 90 degrees; heading steps 72 degrees; spin steps 18 degrees
    const glm::vec3 b(0, 1, 0), a(1, 0, 0);
    auto near = [](const glm::vec3& p, const glm::vec3& q) { return glm::length(p - q) < 1e-5f; };
    EXPECT_TRUE(near(poseRotation(0, 0, 0, L) * b, b));
    EXPECT_TRUE(near(poseRotation(4, 0, 0, L) * b, glm::vec3(0, 0, 1)));
    const float t = 0.5f * kPi * 2.0f / 4.0f, h = 2.0f * kPi / 5.0f;
    EXPECT_TRUE(near(poseRotation(2, 0, 0, L) * b, glm::vec3(0, std::cos(t), std::sin(t))));
    EXPECT_TRUE(near(poseRotation(2, 1, 0, L) * b, glm::vec3(std::sin(t) * std::sin(h), std::cos(t), std::sin(t) * std::cos(h))));
    for (int spin = 0; spin < L; ++spin) EXPECT_TRUE(near(poseRotation(2, 1, spin, L) * b, poseRotation(2, 1, 0, L) * b)) << spin;
    const float sp = 0.5f * kPi * 3.0f / 5.0f;
    EXPECT_TRUE(near(poseRotation(0, 0, 3, L) * a, glm::vec3(std::cos(sp), 0, -std::sin(sp))));
    // Heading without tilt is a turn about the vertical too; the ends of heading and spin stay apart.
    EXPECT_FALSE(near(poseRotation(0, 4, 0, L) * a, a));
    EXPECT_FALSE(near(poseRotation(0, 0, 4, L) * a, a));
    // Rotations stay rotations.
    const glm::mat3 r = poseRotation(3, 2, 1, L);
    EXPECT_NEAR(glm::determinant(r), 1.0f, 1e-5);
    EXPECT_NEAR(glm::length(r * glm::normalize(glm::vec3(1, 2, 3))), 1.0f, 1e-5);
}

TEST(Pose, PlacementQuantizesEachAngle) {
    Scene s = row("cross", {{Feature::Pose, 0.49f}, {Feature::Heading, 0.26f}, {Feature::Spin, 1.0f}});
    s.prefs.poseLevels = 5;
    const Placement p = placeGlyph(s.glyphs[0], s.prefs);
    EXPECT_EQ(p.poseLevel, 2);
    EXPECT_EQ(p.headingLevel, 1);
    EXPECT_EQ(p.spinLevel, 4);
    const glm::mat3 r = poseRotation(2, 1, 4, 5);
    for (int c = 0; c < 3; ++c) EXPECT_LT(glm::length(p.rotation[c] - r[c]), 1e-6f);
    // A value a little off the level lands on the same level: the same rotation.
    GlyphInstance g = s.glyphs[0];
    g.values[index(Feature::Pose)] = 0.52f;
    g.values[index(Feature::Heading)] = 0.24f;
    EXPECT_EQ(placeGlyph(g, s.prefs).rotation, p.rotation);
}

TEST(Pose, EachAngleChangesThePicture) {
    struct Case {
        const char* type;
        Feature feature;
        std::initializer_list<std::pair<Feature, float>> base;
    };
    // The cross is not a solid of revolution, so heading and spin show on it alone; on the hourglass
    // heading shows once the glyph is tilted, and spin turns the sand's texture with it (untextured, a
    // spun solid of revolution differs only in the grain of its voxels).
    const Case cases[] = {
        {"cross", Feature::Pose, {}},
        {"hourglass", Feature::Pose, {}},
        {"diamond", Feature::Pose, {}},
        {"cross", Feature::Heading, {}},
        {"hourglass", Feature::Heading, {{Feature::Pose, 0.5f}}},
        {"cross", Feature::Spin, {}},
        {"hourglass", Feature::Spin, {{Feature::Texture, 1.0f}, {Feature::SandHeight, 1.0f}}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(std::string(c.type) + " " + std::string(featureName(c.feature)));
        // 0.3: level 4 or 5 of 16, so the turn is no multiple of the cross's quarter-turn symmetry.
        Scene lo = row(c.type, c.base), hi = row(c.type, c.base);
        for (GlyphInstance& g : hi.glyphs) g.values[index(c.feature)] = 0.3f;
        const RgbaImage a = draw(lo), b = draw(hi);
        const double changed = changedPercentOfGlyphPixels(a, b);
        std::printf("[ pose     ] %s %s 0 -> 0.3: %.1f%% of glyph pixels changed\n", c.type, std::string(featureName(c.feature)).c_str(),
                    changed);
        EXPECT_GT(changed, kVisible);
        // Same values, same picture (the comparison is not noise).
        EXPECT_EQ(changedPercentOfGlyphPixels(a, draw(lo)), 0.0);
        if (changed <= kVisible) {
            writePng(std::filesystem::path(vol::test::binaryDir()) / "pose_a.png", a);
            writePng(std::filesystem::path(vol::test::binaryDir()) / "pose_b.png", b);
        }
    }
}

// 2sphere records with the three angles driven by three dimensions.
Scene sphereScene(int poseLevels) {
    const Table t = generateTwoSphere({.records = 400, .seed = 3});
    const NormalizedTable nt(t);
    Scene s;
    s.type = findGlyphType("cross");
    Mapping m = defaultMapping(*s.type, t);
    m.bind(Feature::Pose, {.kind = Binding::Kind::Dimension, .column = *t.find("Trend")});
    m.bind(Feature::Heading, {.kind = Binding::Kind::Dimension, .column = *t.find("Radius")});
    m.bind(Feature::Spin, {.kind = Binding::Kind::Dimension, .column = *t.find("Z")});
    m.bind(Feature::Shape, {.kind = Binding::Kind::Constant, .constant = 0.5f});
    s.glyphs = makeInstances(m, nt);
    s.prefs.poseLevels = poseLevels;
    s.prefs.slicing = {.planes = 8, .textureSize = 32, .shading = Shading::Lambert, .slabSamples = 1};
    s.prefs.lod.impostorPixels = 0, s.prefs.lod.nearSpacing = 0;  // every glyph from its stack
    s.prefs.navigationLod.enabled = false;                          // one navigation level
    return s;
}

TEST(Pose, GlyphsStillShareSlicesPerQuantizedPose) {
    for (int levels : {2, 3, 4}) {
        SCOPED_TRACE("pose levels " + std::to_string(levels));
        const Scene s = sphereScene(levels);
        std::set<std::tuple<int, int, int>> poses;
        for (const GlyphInstance& g : s.glyphs) {
            const Placement p = placeGlyph(g, s.prefs);
            poses.insert({p.poseLevel, p.headingLevel, p.spinLevel});
        }
        GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
        buildFrameList(s, Camera{}, res, 640, 480, {.mode = RenderMode::HighDetail});
        // One template (constant shape): one stack per distinct quantized pose at most, far fewer than glyphs.
        EXPECT_EQ(res.templates().stats().templates, 1u);
        EXPECT_LE(res.sliceStackCount(), poses.size());
        EXPECT_LE(poses.size(), static_cast<std::size_t>(levels * levels * levels));
        EXPECT_GT(res.sliceStackCount(), 1u);
        EXPECT_LT(res.sliceStackCount(), s.glyphs.size() / 4);
        // Without sharing every glyph has its own stack: the bound above is the sharing, not the scene.
        GlyphResources unshared(s.prefs.resolution, s.prefs.templateLevels);
        buildFrameList(s, Camera{}, unshared, 640, 480, {.mode = RenderMode::HighDetail, .shareSlices = false, .interleaveOverlaps = false});
        EXPECT_EQ(unshared.sliceStackCount(), s.glyphs.size());
    }
    // Navigation stacks are per template, whatever the pose: three axes at one level of detail.
    const Scene s = sphereScene(16);
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const FrameList f = buildFrameList(s, Camera{}, res, 640, 480, {.mode = RenderMode::Navigation});
    std::set<const SliceStack*> distinct(f.stacks.begin(), f.stacks.end());
    EXPECT_LE(distinct.size(), 3u);
}


// --- texture ---

namespace sh = shading;

constexpr int kNoise = static_cast<int>(TexturePattern::Noise), kStripes = static_cast<int>(TexturePattern::Stripes),
              kDots = static_cast<int>(TexturePattern::Dots);

TEST(Texture, EachPatternAveragesToTheFactorImpostorsUse) {
    // Points spread over a glyph's cube (a fixed pseudo-random sequence): the mean brightness factor is
    // what an impostor, too small to show cells, is drawn with.
    std::uint32_t state = 12345u;
    auto next = [&] {
        state = state * 1664525u + 1013904223u;
        return static_cast<float>(state >> 8) / static_cast<float>(1u << 24) * 2.0f - 1.0f;
    };
    for (int pattern : {kNoise, kStripes, kDots})
        for (float texture : {0.25f, 1.0f})
            for (float orientation : {0.0f, 0.6f}) {
                double sum = 0;
                const int n = 200000;
                for (int i = 0; i < n; ++i) {
                    const glm::vec3 p(next(), next(), next());
                    sum += sh::textureFactor(texture, orientation, pattern, p);
                }
                EXPECT_NEAR(sum / n, sh::meanTextureFactor(texture, pattern), 0.01) << pattern << " " << texture << " " << orientation;
            }
    // no texture, no pattern
    for (int pattern : {kNoise, kStripes, kDots}) EXPECT_EQ(sh::textureFactor(0.0f, 0.4f, pattern, glm::vec3(0.3f, -0.2f, 0.7f)), 1.0f);
}

TEST(Texture, OrientationTurnsThePatternAboutTheDepthAxis) {
    // Stripes at orientation 0 are layers across the up axis b: the same along a and c, alternating
    // along b; at 1 they run along b; at 0.5 along the diagonal a = b.
    const float texture = 0.5f;
    const float cell = 1.0f / sh::textureCells(texture);
    auto along = [&](float orientation, glm::vec3 from, glm::vec3 step) {
        std::set<float> seen;
        for (int i = 0; i < 40; ++i) seen.insert(sh::textureFactor(texture, orientation, kStripes, from + step * (0.37f * cell * static_cast<float>(i))));
        return seen.size();
    };
    const glm::vec3 o(0.013f, 0.021f, 0.017f), a(1, 0, 0), b(0, 1, 0), c(0, 0, 1), diagonal = glm::normalize(glm::vec3(1, 1, 0)),
                    across = glm::normalize(glm::vec3(1, -1, 0));
    EXPECT_EQ(along(0.0f, o, a), 1u);
    EXPECT_EQ(along(0.0f, o, c), 1u);
    EXPECT_EQ(along(0.0f, o, b), 2u);
    EXPECT_EQ(along(1.0f, o, b), 1u);
    EXPECT_EQ(along(1.0f, o, a), 2u);
    EXPECT_EQ(along(0.5f, o, diagonal), 1u);
    EXPECT_EQ(along(0.5f, o, across), 2u);
    // Dots: dark at a cell's centre, not at its corners; noise: a new value in (most) new cells.
    EXPECT_LT(sh::textureFactor(texture, 0.0f, kDots, glm::vec3(0.5f * cell)), 0.9f);
    EXPECT_EQ(sh::textureFactor(texture, 0.0f, kDots, glm::vec3(0.02f * cell)), 1.0f);
    std::set<float> noise;
    for (int i = 0; i < 20; ++i) noise.insert(sh::textureFactor(texture, 0.0f, kNoise, o + a * (cell * static_cast<float>(i))));
    EXPECT_GT(noise.size(), 10u);
}

TEST(Texture, OrientationAndPatternChangeThePicture) {
    struct Case {
        const char* type;
        TexturePattern pattern;
    };
    const Case cases[] = {{"cross", TexturePattern::Noise},     {"cross", TexturePattern::Stripes},
                          {"hourglass", TexturePattern::Stripes}, {"diamond", TexturePattern::Dots}};
    for (const Case& c : cases) {
        SCOPED_TRACE(std::string(c.type) + " " + std::string(texturePatternName(c.pattern)));
        const auto base = {std::pair{Feature::Texture, 0.8f}, std::pair{Feature::SandHeight, 1.0f}};
        Scene lo = row(c.type, base), hi = row(c.type, base);
        lo.prefs.texturePattern = hi.prefs.texturePattern = c.pattern;
        for (GlyphInstance& g : hi.glyphs) g.values[index(Feature::TextureOrientation)] = 0.5f;
        const RgbaImage a = draw(lo), b = draw(hi);
        const double turned = changedPercentOfGlyphPixels(a, b);
        std::printf("[ texture  ] %s %s: orientation 0 -> 0.5 changes %.1f%% of glyph pixels\n", c.type,
                    std::string(texturePatternName(c.pattern)).c_str(), turned);
        EXPECT_GT(turned, kVisible);
        if (c.pattern != TexturePattern::Noise) {
            Scene noise = lo;
            noise.prefs.texturePattern = TexturePattern::Noise;
            const double other = changedPercentOfGlyphPixels(a, draw(noise));
            std::printf("[ texture  ] %s %s against noise: %.1f%% of glyph pixels\n", c.type, std::string(texturePatternName(c.pattern)).c_str(), other);
            EXPECT_GT(other, kVisible);
        }
        // without texture, neither the orientation nor the pattern has anything to change
        Scene plain = row(c.type, {}), plainTurned = row(c.type, {{Feature::TextureOrientation, 0.5f}});
        plainTurned.prefs.texturePattern = c.pattern;
        EXPECT_EQ(changedPercentOfGlyphPixels(draw(plain), draw(plainTurned)), 0.0);
    }
}

TEST(Texture, MappingOrientationAloneShowsATexture) {
    const Table t = generateTwoSphere({.records = 20, .seed = 5});
    const NormalizedTable nt(t);
    Mapping m = defaultMapping(*findGlyphType("cross"), t);
    EXPECT_EQ(makeInstances(m, nt)[0][Feature::Texture], 0.0f);
    m.bind(Feature::TextureOrientation, {.kind = Binding::Kind::Dimension, .column = *t.find("Radius")});
    EXPECT_EQ(makeInstances(m, nt)[0][Feature::Texture], kTextureForOrientation);
    m.bind(Feature::Texture, {.kind = Binding::Kind::Constant, .constant = 0.7f});
    EXPECT_EQ(makeInstances(m, nt)[0][Feature::Texture], 0.7f);
}

TEST(Texture, GlyphsShareStacksWhateverTheirTexture) {
    // The same scene with texture, its orientation and the pattern driven or not: the same stacks.
    Scene plain = sphereScene(4), textured = sphereScene(4);
    for (std::size_t i = 0; i < textured.glyphs.size(); ++i) {
        textured.glyphs[i].values[index(Feature::Texture)] = static_cast<float>(i % 7) / 6.0f;
        textured.glyphs[i].values[index(Feature::TextureOrientation)] = static_cast<float>(i % 5) / 4.0f;
    }
    textured.prefs.texturePattern = TexturePattern::Stripes;
    GlyphResources a(plain.prefs.resolution, plain.prefs.templateLevels), b(plain.prefs.resolution, plain.prefs.templateLevels);
    buildFrameList(plain, Camera{}, a, 640, 480, {.mode = RenderMode::HighDetail});
    buildFrameList(textured, Camera{}, b, 640, 480, {.mode = RenderMode::HighDetail});
    EXPECT_EQ(a.sliceStackCount(), b.sliceStackCount());
    EXPECT_EQ(a.templates().stats().templates, b.templates().stats().templates);
    EXPECT_LT(b.sliceStackCount(), textured.glyphs.size() / 4);
}

}  // namespace
}  // namespace vol
