// Automatic clustering of far regions (scene/cluster/clusters.h, ScenePreferences::autoCluster): off by
// default; on, the records are grouped by the cells of a grid over their extent, and a cell is drawn as
// one cluster glyph exactly while its records would be denser on screen than the threshold: in a
// perspective view across the data the far cells close and the near ones open; the account under the
// picture and --describe say so; the flag is refused with --cluster or out of range.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include <glm/geometric.hpp>

#include "support/cli_run.h"
#include "vol/data/csv_reader.h"
#include "vol/render_cpu/cpu_renderer.h"
#include "vol/scene/cluster/clusters.h"
#include "vol/scene/frame/frame_list.h"
#include "vol/scene/overlay/guides.h"
#include "vol/scene/overlay/plot_overlay.h"
#include "vol/scene/plot_scene.h"

using ::testing::HasSubstr;

namespace {

using namespace vol;

constexpr int kW = 320, kH = 240;

// n records spread evenly through the unit cube.
Table uniformTable(int n) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::string csv = "X,Y,Z,V\n";
    for (int i = 0; i < n; ++i) csv += fmt::format("{},{},{},{}\n", u(rng), u(rng), u(rng), u(rng));
    return parseCsv(csv, "uniform.csv");
}

Scene autoScene(const Table& table, float glyphsPerPixel) {
    Scene s;
    s.prefs.glyphSize = 0.01f;
    s.prefs.autoCluster = glyphsPerPixel;
    const std::vector<std::string> map = {"x=X", "y=Y", "z=Z", "colour1=V"};
    const Mapping m = applyAssignments(Mapping(*findGlyphType("cross")), table, map);
    makePlotScene(s, m, table, {});
    return s;
}

// A perspective camera at the front of the data looking in along it: the near cells large, the far ones small.
Camera acrossCamera() {
    Camera c;
    c.projection = Projection::Perspective;
    c.fovY = 60.0f;
    c.azimuth = 0.0f, c.elevation = 0.0f;
    c.target = glm::vec3(0.5f, 0.5f, 0.5f);
    c.distance = 0.75f;  // the eye inside the front of the cube's extent, at z = 1.25
    return c;
}

RgbaImage render(const Scene& s, const Camera& cam) {
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    FrameList f = buildFrameList(s, cam, res, kW, kH, {.grid = false});
    CpuTarget t(kW, kH);
    draw(f, t);
    return t.image();
}

TEST(AutoCluster, TheGridAimsAtEightRecordsACell) {
    EXPECT_EQ(autoClusterGridCells(0), 2);
    EXPECT_EQ(autoClusterGridCells(2000), 6);    // cbrt(250) = 6.3
    EXPECT_EQ(autoClusterGridCells(64000), 20);  // cbrt(8000)
    EXPECT_EQ(autoClusterGridCells(10000000), kMaxGridCells);
    EXPECT_EQ(ScenePreferences{}.autoCluster, 0.0f);  // off by default
}

TEST(AutoCluster, OffByDefaultNothingIsGrouped) {
    const Table t = uniformTable(500);
    const Scene s = autoScene(t, 0.0f);
    EXPECT_FALSE(s.clusters);
    EXPECT_EQ(s.glyphs.size(), 500u);
}

TEST(AutoCluster, RecordsAreGroupedByTheCellsOfTheGrid) {
    const Table t = uniformTable(2000);
    const Scene s = autoScene(t, 0.01f);
    ASSERT_TRUE(s.clusters);
    const ClusterSet& set = *s.clusters;
    EXPECT_EQ(set.gridCells, 6);
    EXPECT_FLOAT_EQ(set.glyphsPerPixel, 0.01f);
    EXPECT_THAT(set.method, HasSubstr("automatic"));
    EXPECT_EQ(set.firstShell, 2000u);
    EXPECT_EQ(s.glyphs.size(), 2000u + set.groups.size());
    std::size_t members = 0;
    std::set<std::uint32_t> seen;
    for (const ClusterGroup& g : set.groups) {
        ASSERT_GE(g.members.size(), 2u);
        members += g.members.size();
        // every member in the one cell: their centres within a cell's width of each other on each axis
        glm::vec3 lo(1e9f), hi(-1e9f);
        for (std::uint32_t m : g.members) {
            EXPECT_TRUE(seen.insert(m).second);
            const glm::vec3 c = placeGlyph(s.glyphs[m], s.prefs).centre;
            lo = glm::min(lo, c), hi = glm::max(hi, c);
        }
        for (int a = 0; a < 3; ++a) EXPECT_LE(hi[a] - lo[a], 1.0f / 6.0f + 0.01f) << g.label;
        EXPECT_THAT(g.label, HasSubstr("of the 6 x 6 x 6 grid"));
    }
    EXPECT_EQ(members + set.alone, 2000u);
    EXPECT_GT(set.groups.size(), 150u);  // 216 cells, ~9 records each
}

TEST(AutoCluster, FarRegionsDenserThanTheThresholdCloseAndNearOnesOpen) {
    const Table t = uniformTable(2000);
    const float threshold = 0.004f;
    Scene s = autoScene(t, threshold);
    ASSERT_TRUE(s.clusters);
    const Camera cam = acrossCamera();
    openClusters(s, cam, kW, kH);
    std::size_t closed = 0, open = 0;
    double closedDepth = 0, openDepth = 0;
    for (const ClusterGroup& g : s.clusters->groups) {
        const Placement p = placeGlyph(s.glyphs[g.shell], s.prefs);
        const float opacity = s.glyphs[g.shell].opacity;
        for (std::uint32_t m : g.members) ASSERT_FLOAT_EQ(s.glyphs[m].opacity, 1.0f - opacity);
        const glm::vec3 sc = cam.project(p.centre, kW, kH);
        const bool inside = glm::length(cam.eye() - p.centre) <= p.halfSize * 1.7320508f;
        if (inside) {
            EXPECT_EQ(opacity, 0.0f) << g.label;  // the camera inside a region: open
            continue;
        }
        if (!(sc.z > 0.0f)) continue;  // behind the eye
        const float side = 2.0f * p.halfSize * cam.pixelsPerUnit(sc.z, kH);
        const float density = static_cast<float>(g.members.size()) / std::max(1.0f, side * side);
        if (density >= threshold) {
            EXPECT_EQ(opacity, 1.0f) << g.label << " density " << density;
        }
        if (density <= 0.5f * threshold) {
            EXPECT_EQ(opacity, 0.0f) << g.label << " density " << density;
        }
        const double depth = glm::dot(p.centre - cam.eye(), cam.forward());
        if (opacity >= 1.0f) ++closed, closedDepth += depth;
        if (opacity <= 0.0f) ++open, openDepth += depth;
    }
    ASSERT_GT(closed, 10u);
    ASSERT_GT(open, 10u);
    EXPECT_GT(closedDepth / static_cast<double>(closed), 1.5 * openDepth / static_cast<double>(open));  // the far part closes
    // The account under the picture says how many this view closes.
    ASSERT_TRUE(s.guides);
    EXPECT_THAT(s.guides->records.clusters,
                HasSubstr(fmt::format("clustered over 0.004 glyphs/pixel: {} of {} regions closed here", closed, s.clusters->groups.size())));
    // Nearer (the camera moved to the back of the data, turned round), others close: the account follows.
    Camera back = cam;
    back.azimuth = 180.0f;
    openClusters(s, back, kW, kH);
    std::size_t swapped = 0;
    for (const ClusterGroup& g : s.clusters->groups) swapped += s.glyphs[g.shell].opacity >= 1.0f;
    EXPECT_THAT(s.guides->records.clusters, HasSubstr(fmt::format(": {} of {} regions closed here", swapped, s.clusters->groups.size())));
    EXPECT_GT(swapped, 10u);
}

TEST(AutoCluster, AThresholdNoRegionReachesDrawsTheRecordsAsWithout) {
    const Table t = uniformTable(600);
    Scene plain = autoScene(t, 0.0f), clustered = autoScene(t, 1000.0f), dense = autoScene(t, 0.001f);
    const Camera cam = frameCamera(Camera{}, plain, kW, kH);
    openClusters(clustered, cam, kW, kH);
    openClusters(dense, cam, kW, kH);
    const RgbaImage a = render(plain, cam), b = render(clustered, cam), c = render(dense, cam);
    EXPECT_EQ(a.pixels, b.pixels);  // every region open: the records, and no shell
    EXPECT_NE(a.pixels, c.pixels);  // from afar at 0.001 glyphs per pixel the regions close
    std::size_t closed = 0;
    for (const ClusterGroup& g : dense.clusters->groups) closed += dense.glyphs[g.shell].opacity >= 1.0f;
    EXPECT_EQ(closed, dense.clusters->groups.size());
}

std::filesystem::path outDir() { return vol::test::testOutputDir("clusters"); }

TEST(AutoClusterCli, RenderSaysWhatItClosedAndTheFlagIsChecked) {
    const std::string png = (outDir() / "auto.png").string(), json = (outDir() / "auto.json").string();
    const auto r = vol::test::runCli("render -n 3000 --perspective --zoom 3 --auto-cluster 0.002 -o " + png + " --describe " + json);
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream in(json);
    const auto j = nlohmann::json::parse(in);
    ASSERT_TRUE(j.contains("clusters")) << j.dump(1);
    EXPECT_THAT(j["clusters"]["method"].get<std::string>(), HasSubstr("automatic: far regions over 0.002 glyphs per pixel"));
    ASSERT_TRUE(j["clusters"].contains("automatic")) << j["clusters"].dump();
    EXPECT_FLOAT_EQ(j["clusters"]["automatic"]["glyphs_per_pixel"].get<float>(), 0.002f);
    EXPECT_EQ(j["clusters"]["automatic"]["grid_cells"], 7);  // cbrt(3000 / 8) = 7.2
    std::size_t members = 0;
    for (const auto& g : j["clusters"]["groups"]) members += g["records"].get<std::size_t>();
    EXPECT_EQ(members + j["clusters"]["automatic"]["alone"].get<std::size_t>(), 3000u);
    const std::size_t inClosed = j["records"]["in_closed_clusters"].get<std::size_t>();
    EXPECT_GT(inClosed, 0u);
    EXPECT_LT(inClosed, 3000u);
    std::string notes;  // the lines under the picture, as one
    for (const auto& n : j["notes"]) notes += n.get<std::string>();
    std::size_t closed = 0;
    for (const auto& g : j["clusters"]["groups"]) closed += g["openness"].get<double>() <= 0.0;
    EXPECT_THAT(notes, HasSubstr(fmt::format("clustered over 0.002 glyphs/pixel: {} of {} regions closed here", closed, j["clusters"]["groups"].size())));
    EXPECT_THAT(notes, HasSubstr(fmt::format("holding {} records, opening nearer", inClosed)));
    // Without the flag: nothing grouped.
    const auto plain = vol::test::runCli("render -n 3000 --perspective --zoom 3 -o " + png + " --describe " + json);
    ASSERT_EQ(plain.status, 0) << plain.output;
    std::ifstream again(json);
    EXPECT_FALSE(nlohmann::json::parse(again).contains("clusters"));
    for (const char* bad : {"0", "-1", "nan", "x", "5000"}) {
        const auto b = vol::test::runCli(fmt::format("render -n 50 --auto-cluster {} -o {}", bad, png));
        EXPECT_EQ(b.status, 2) << bad << ": " << b.output;
        EXPECT_THAT(b.output, HasSubstr("--auto-cluster")) << bad;
    }
    const auto both = vol::test::runCli("render -n 50 --auto-cluster 1 --cluster k-means:2 -o " + png);
    EXPECT_EQ(both.status, 2) << both.output;
    EXPECT_THAT(both.output, HasSubstr("give one of them"));
}

}  // namespace
