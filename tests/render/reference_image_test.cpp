// The CPU renderer against reference pictures kept in the tree (tests/reference/). The CPU renderer
// is deterministic; the tolerance allows for floating-point differences between compilers and CPUs:
// at most 0.5% of the pixels may differ by more than 16 levels in a channel, mean difference <= 0.5.
// Set VOL_UPDATE_REFERENCES=1 to rewrite the references after an intended change (then look at them).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "support/image_compare.h"
#include "vol/data/normalize.h"
#include "vol/data/two_sphere.h"
#include "vol/io/png.h"
#include "vol/render_cpu/software_renderer.h"
#include "support/paths.h"

namespace vol {
namespace {

const std::filesystem::path kReferenceDir = std::filesystem::path(vol::test::testDataDir()).parent_path().parent_path() / "reference";
constexpr test::ImageTolerance kTolerance{.pixelDelta = 16, .maxDifferingPercent = 0.5, .maxMeanDelta = 0.5};

void checkAgainstReference(const std::string& name, const RgbaImage& actual) {
    const auto path = kReferenceDir / (name + ".png");
    if (std::getenv("VOL_UPDATE_REFERENCES")) {
        writePng(path, actual);
        GTEST_SKIP() << "wrote reference " << path;
    }
    ASSERT_TRUE(std::filesystem::exists(path)) << path << " is missing; run with VOL_UPDATE_REFERENCES=1";
    const RgbaImage expected = readPng(path);
    const test::ImageDifference d = test::compareImages(actual, expected, kTolerance);
    EXPECT_GT(d.nonBlackPercent, 1.0) << "reference looks blank";
    if (!d.within(kTolerance)) {
        const auto diff = test::writeComparison(std::filesystem::path(vol::test::binaryDir()) / "image-diffs", name, actual, expected);
        ADD_FAILURE() << name << ": " << d.differingPercent << "% of pixels differ (max " << kTolerance.maxDifferingPercent
                      << "%), mean delta " << d.meanDelta << " (max " << kTolerance.maxMeanDelta << "); see " << diff;
    }
}

Scene seedScene(const char* glyph) {
    const Table t = generateTwoSphere({.records = 50, .seed = 1});
    const NormalizedTable nt(t);
    Scene s;
    s.type = findGlyphType(glyph);
    s.glyphs = makeInstances(defaultMapping(*s.type, t), nt);
    s.prefs.slicing = {.planes = 16, .textureSize = 64, .shading = Shading::Lambert, .slabSamples = 1};
    s.prefs.lod.impostorPixels = 0;  // these pin the slice stacks (the levels of detail have their own tests)
    return s;
}

TEST(ReferenceImage, HourglassesTableH1HighDetail) {
    const Scene s = seedScene("hourglass");
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    checkAgainstReference("h1_hourglass_hd", renderCpu(s, Camera{}, res, 320, 240, {.frame = {.mode = RenderMode::HighDetail}}));
}

TEST(ReferenceImage, HourglassesTableH1Navigation) {
    const Scene s = seedScene("hourglass");
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    checkAgainstReference("h1_hourglass_nav", renderCpu(s, Camera{}, res, 320, 240, {.frame = {.mode = RenderMode::Navigation}}));
}

TEST(ReferenceImage, CrossesPerspectiveDepthGrading) {
    Scene s = seedScene("cross");
    s.prefs.slicing.shading = Shading::DepthGrading;
    Camera cam;
    cam.projection = Projection::Perspective;
    cam.azimuth = 120.0f;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    checkAgainstReference("cross_perspective_depth", renderCpu(s, cam, res, 320, 240, {}));
}

}  // namespace
}  // namespace vol
