// The performance protocol's paths (bench/protocol, DESIGN 8): where the fly and orbit cameras go, how
// frame times become percentiles, and `volumetrics bench --path` end to end (its JSON fields, its stop
// pictures, its refusals).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <numeric>
#include <sstream>

#include "closeup.h"
#include "protocol.h"
#include "scene/scene_test_util.h"
#include "support/cli_run.h"
#include "support/temp_dir.h"

namespace vol {
namespace {

TEST(BenchProtocol, PercentilesAreByNearestRank) {
    std::vector<double> v(60);
    std::iota(v.begin(), v.end(), 1.0);
    std::reverse(v.begin(), v.end());  // order does not matter
    EXPECT_EQ(bench::percentile(v, 0.5), 30.0);
    EXPECT_EQ(bench::percentile(v, 0.95), 57.0);
    EXPECT_EQ(bench::percentile(v, 1.0), 60.0);
    EXPECT_EQ(bench::percentile(v, 0.0), 1.0);
    EXPECT_EQ(bench::percentile({}, 0.95), 0.0);
    EXPECT_EQ(bench::percentile({7.0}, 0.95), 7.0);
}

TEST(BenchProtocol, TheDensestPointIsTheFullestCellsMean) {
    Scene s;
    s.type = findGlyphType("hourglass");
    for (int i = 0; i < 10; ++i) s.glyphs.push_back(test::defaultGlyph(*s.type, glm::vec3(0.1f + 0.001f * static_cast<float>(i), 0.1f, 0.1f)));
    for (int i = 0; i < 3; ++i) s.glyphs.push_back(test::defaultGlyph(*s.type, glm::vec3(0.9f, 0.9f, 0.9f)));
    s.glyphs.push_back(test::defaultGlyph(*s.type, glm::vec3(std::nanf(""), 0.1f, 0.1f)));  // no position: not counted
    const glm::vec3 d = bench::densestPoint(s);
    EXPECT_NEAR(d.x, 0.1045f, 1e-4f);
    EXPECT_NEAR(d.y, 0.1f, 1e-6f);
    EXPECT_NEAR(d.z, 0.1f, 1e-6f);
}

TEST(BenchProtocol, TheFlyGoesFromOutsideThroughTheDensestPointTurningNinetyDegrees) {
    const Scene s = test::twoSphereScene("hourglass", 1000);
    const glm::vec3 densest = bench::densestPoint(s);
    const bench::CameraPath p = bench::pathCameras(bench::Path::Fly, Projection::Orthographic, s);
    ASSERT_EQ(p.cameras.size(), static_cast<std::size_t>(bench::kPathFrames));
    EXPECT_EQ(p.stops, (std::vector<int>{11, 23, 35, 47, 59}));
    auto inside = [](const glm::vec3& e) { return glm::all(glm::greaterThanEqual(e, glm::vec3(0.0f))) && glm::all(glm::lessThanEqual(e, glm::vec3(1.0f))); };
    EXPECT_FALSE(inside(p.cameras.front().eye())) << "the fly starts outside the data's box";
    float nearest = 1e9f;
    for (const Camera& c : p.cameras) {
        EXPECT_EQ(c.projection, Projection::Perspective);
        nearest = std::min(nearest, glm::length(c.eye() - densest));
    }
    EXPECT_LT(nearest, 0.02f) << "the fly passes through the densest point";
    EXPECT_TRUE(inside(p.cameras.back().eye())) << "and ends inside the data";
    EXPECT_NEAR(p.cameras.back().azimuth - p.cameras.front().azimuth, 90.0f, 1e-3f);
    // Steady: no jump between frames longer than twice the mean step.
    float total = 0.0f, longest = 0.0f;
    for (std::size_t i = 1; i < p.cameras.size(); ++i) {
        const float step = glm::length(p.cameras[i].eye() - p.cameras[i - 1].eye());
        total += step, longest = std::max(longest, step);
    }
    EXPECT_LT(longest, 2.0f * total / static_cast<float>(p.cameras.size() - 1));
}

TEST(BenchProtocol, TheOrbitTurnsTwoDegreesAFrameInTheProjectionAsked) {
    const Scene s = test::twoSphereScene("hourglass", 50);
    for (Projection proj : {Projection::Orthographic, Projection::Perspective}) {
        const bench::CameraPath p = bench::pathCameras(bench::Path::Orbit, proj, s);
        ASSERT_EQ(p.cameras.size(), static_cast<std::size_t>(bench::kPathFrames));
        for (std::size_t i = 0; i < p.cameras.size(); ++i) {
            EXPECT_EQ(p.cameras[i].projection, proj);
            EXPECT_FLOAT_EQ(p.cameras[i].azimuth, Camera{}.azimuth + 2.0f * static_cast<float>(i));
        }
    }
    EXPECT_TRUE(bench::pathCameras(bench::Path::Overview, Projection::Orthographic, s).cameras.empty());
}

TEST(BenchCli, TheFlyPathPrintsItsFiguresAndWritesItsStops) {
    test::TempDir dir;
    const auto stops = dir.path() / "stop.png";
    const test::CliRun r = test::runCli("bench -n 50 --backend cpu --path fly --width 96 --height 72 --json --stop-pictures " + test::shellQuote(stops.string()));
    ASSERT_EQ(r.status, 0) << r.output;
    std::istringstream lines(r.output);
    std::string line;
    std::optional<bench::Figures> f;
    while (std::getline(lines, line))
        if (!line.empty() && line[0] == '{') f = bench::Figures::fromJson(line);
    ASSERT_TRUE(f) << r.output;
    EXPECT_EQ(f->path, bench::Path::Fly);
    EXPECT_EQ(f->projection, Projection::Perspective);
    EXPECT_GT(f->navMsP50, 0.0);
    EXPECT_LE(f->navMsP50, f->navMsP95);
    EXPECT_LE(f->navMsP95, f->navMsMax);
    EXPECT_GT(f->hdMsP50, 0.0);
    EXPECT_LE(f->hdMsP50, f->hdMsP95);
    EXPECT_LE(f->hdMsP95, f->hdMsMax);
    EXPECT_GT(f->settleMsMax, 0.0);
    EXPECT_EQ(f->impostors + f->stacks + f->volumes + f->culled, 50u);
    for (int k = 0; k < bench::kPathStops; ++k) EXPECT_TRUE(std::filesystem::is_regular_file(dir.path() / ("stop_00" + std::to_string(k) + ".png"))) << k;
}

TEST(BenchCli, PathFlagsThatCannotHoldAreRefused) {
    test::CliRun r = test::runCli("bench -n 50 --backend cpu --path fly --projection orthographic");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--projection orthographic: the fly path is perspective"), std::string::npos) << r.output;
    r = test::runCli("bench -n 50 --backend cpu --stop-pictures /tmp/never.png");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--stop-pictures: the overview path has no stops"), std::string::npos) << r.output;
    r = test::runCli("bench -n 50 --path orbit --stop-pictures /tmp/never.png");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("one backend"), std::string::npos) << r.output;
    r = test::runCli("bench -n 50 --path sideways");
    EXPECT_EQ(r.status, 2) << r.output;
    r = test::runCli("bench -n 50 --path closeup");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("-n: the closeup path draws one glyph"), std::string::npos) << r.output;
    r = test::runCli("bench --path closeup --unshared");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--unshared, --no-lod: the closeup path"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace vol

namespace vol {
namespace {

// The close-up's comparison: over the pixels lit in either picture, the largest channel difference.
TEST(BenchProtocol, TheCloseupComparesThePixelsLitInEither) {
    RgbaImage a(4, 3), b(4, 3);
    auto px = [](RgbaImage& im, int x, int y) { return &im.pixels[(static_cast<std::size_t>(y) * 4 + x) * 4]; };
    px(a, 1, 1)[0] = 100, px(b, 1, 1)[0] = 70;  // 30 apart
    px(a, 2, 1)[1] = 10;                         // 10 apart, lit in one
    px(b, 3, 2)[2] = 5, px(a, 3, 2)[2] = 5;      // the same
    const bench::PictureDifference d = bench::litDifference(a, b);
    EXPECT_EQ(d.lit, 3u);
    EXPECT_NEAR(d.mean, 40.0 / 3.0, 1e-9);
    EXPECT_NEAR(d.overPercent, 100.0 / 3.0, 1e-9);
    EXPECT_EQ(bench::litExtent(a), 3);  // x 1..3
    EXPECT_EQ(bench::litExtent(RgbaImage(5, 5)), 0);
}

// `bench --path closeup`: one glyph, its figures against both references, the formula far closer
// than the voxels; the pictures it writes; one backend and one glyph count only for the pictures.
TEST(BenchCli, TheCloseupPathPrintsItsFiguresAndWritesItsPictures) {
    test::TempDir dir;
    const std::string out = (dir.path() / "cu.png").string();
    test::CliRun r = test::runCli("bench --path closeup --glyph diamond --backend cpu --near-formula --json --width 160 --height 160 --stop-pictures " + out);
    ASSERT_EQ(r.status, 0) << r.output;
    const auto f = bench::Figures::fromJson(r.output.substr(r.output.find('{')));
    ASSERT_TRUE(f) << r.output;
    EXPECT_EQ(f->path, bench::Path::Closeup);
    EXPECT_NEAR(f->closeupPixels, 96, 6);
    EXPECT_GE(f->closeupLevels, 0.0);
    EXPECT_LT(f->closeupLevels, 4.0);
    EXPECT_GT(f->closeupVoxelLevels, f->closeupLevels);
    EXPECT_GT(f->hdMsP50, 0.0);
    EXPECT_EQ(f->volumes, 1u);
    for (const char* name : {"cu_000.png", "cu_001.png", "cu_002.png"}) EXPECT_TRUE(std::filesystem::is_regular_file(dir.path() / name)) << name;
    r = test::runCli("bench --path closeup --glyph diamond --backend cpu --json --width 160 --height 160");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto voxels = bench::Figures::fromJson(r.output.substr(r.output.find('{')));
    ASSERT_TRUE(voxels) << r.output;
    EXPECT_GT(voxels->closeupLevels, f->closeupLevels + 2.0);  // the voxels' steps against the formula's reference
}

}  // namespace
}  // namespace vol
