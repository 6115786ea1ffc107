// Cluster glyphs (scene/cluster/clusters.h): generated data with known clusters is grouped back into them;
// each group's glyph sits at its members' mean and holds their cubes; from afar the members are not
// drawn (the picture is that of the cluster glyphs alone), from inside a cluster glyph its members
// show and its shell does not; picking a cluster glyph names the group.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <string>

#include <fmt/format.h>

#include "vol/base/error.h"
#include "vol/data/csv_reader.h"
#include "vol/render_cpu/cpu_renderer.h"
#include "vol/scene/cluster/clusters.h"
#include "vol/scene/frame/frame_list.h"
#include "vol/scene/picking.h"
#include "vol/scene/overlay/plot_overlay.h"
#include "vol/scene/plot_scene.h"

namespace {

using namespace vol;

constexpr int kW = 320, kH = 240;

// K blobs of `each` records: X, Y, Z about well-apart centres, V = the blob's number + noise, and the
// blob's name in Blob (nominal), so that the truth is in the table.
Table blobTable(int k, int each, std::uint64_t seed) {
    const float centres[][3] = {{0.2f, 0.2f, 0.2f}, {0.8f, 0.3f, 0.7f}, {0.3f, 0.8f, 0.6f}, {0.7f, 0.75f, 0.2f}};
    std::mt19937_64 rng(seed);
    std::normal_distribution<float> noise(0.0f, 0.03f);
    std::string csv = "X,Y,Z,V,Blob\n";
    for (int i = 0; i < each; ++i)
        for (int c = 0; c < k; ++c)
            csv += fmt::format("{},{},{},{},b{}\n", centres[c][0] + noise(rng), centres[c][1] + noise(rng), centres[c][2] + noise(rng),
                               c + noise(rng), c);
    return parseCsv(csv, "blobs.csv");
}

struct ClusterScene {
    Table table;
    Scene scene;
    PlotData plot;
};

ClusterScene makeClusterScene(const std::string& spec, int k = 3, int each = 40, std::vector<std::string> map = {}) {
    ClusterScene c{blobTable(k, each, 5), {}, {}};
    const GlyphType& type = *findGlyphType("cross");
    map.insert(map.end(), {"x=X", "y=Y", "z=Z", "colour1=V"});
    const Mapping m = applyAssignments(Mapping(type), c.table, map);
    ClusterSpec cs = parseClusterSpec(spec);
    c.scene.prefs.glyphSize = 0.02f;
    c.plot = makePlotScene(c.scene, m, c.table, {.cluster = &cs});
    return c;
}

Camera farCamera(const Scene& s) { return frameCamera(Camera{}, s, kW, kH); }

// A perspective camera inside a cluster glyph, looking at its centre.
Camera insideCamera(const Scene& s, const ClusterGroup& g) {
    const Placement shell = placeGlyph(s.glyphs[g.shell], s.prefs);
    Camera c;
    c.projection = Projection::Perspective;
    c.target = shell.centre;
    c.distance = 0.9f * shell.halfSize;
    c.fovY = 60.0f;
    return c;
}

RgbaImage render(const Scene& s, const Camera& cam) {
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    FrameList f = buildFrameList(s, cam, res, kW, kH, {.grid = false});
    CpuTarget t(kW, kH);
    draw(f, t);
    return t.image();
}

std::size_t differingPixels(const RgbaImage& a, const RgbaImage& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4)
        n += !std::equal(a.pixels.begin() + static_cast<std::ptrdiff_t>(i), a.pixels.begin() + static_cast<std::ptrdiff_t>(i + 4),
                         b.pixels.begin() + static_cast<std::ptrdiff_t>(i));
    return n;
}

TEST(ClusterSpec, ParsesKMeansAndColumns) {
    ClusterSpec s = parseClusterSpec("k-means:4");
    EXPECT_EQ(s.method, ClusterSpec::Method::KMeans);
    EXPECT_EQ(s.k, 4);
    EXPECT_TRUE(s.dimensions.empty());
    s = parseClusterSpec("k-means:12:A,B c,D");
    EXPECT_EQ(s.k, 12);
    EXPECT_EQ(s.dimensions, (std::vector<std::string>{"A", "B c", "D"}));
    s = parseClusterSpec("Origin");
    EXPECT_EQ(s.method, ClusterSpec::Method::Column);
    EXPECT_EQ(s.dimensions, std::vector<std::string>{"Origin"});
    for (const char* bad : {"k-means:", "k-means:0", "k-means:-2", "k-means:4x", "k-means:99999", "k-means:3:", "k-means:3:A,,B", ""}) {
        try {
            parseClusterSpec(bad);
            ADD_FAILURE() << bad << " was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("--cluster"), std::string::npos) << e.what();
        }
    }
}

TEST(ClusterGlyphs, KMeansRecoversTheGeneratedClusters) {
    const ClusterScene c = makeClusterScene("k-means:3");
    ASSERT_TRUE(c.scene.clusters);
    const ClusterSet& set = *c.scene.clusters;
    ASSERT_EQ(set.groups.size(), 3u);
    EXPECT_EQ(set.firstShell, 120u);
    EXPECT_EQ(c.scene.glyphs.size(), 123u);
    const Column& blob = c.table.column(*c.table.find("Blob"));
    std::set<double> seen;
    for (const ClusterGroup& g : set.groups) {
        EXPECT_EQ(g.members.size(), 40u);
        // every member of a group comes from one blob, and each blob makes one group
        const double first = blob.values[c.scene.glyphs[g.members[0]].record];
        for (std::uint32_t m : g.members) EXPECT_EQ(blob.values[c.scene.glyphs[m].record], first);
        EXPECT_TRUE(seen.insert(first).second);
        EXPECT_EQ(c.scene.glyphs[g.shell].record, kNoRecord);
        EXPECT_EQ(set.groupOfShell(g.shell), &g);
    }
    EXPECT_EQ(set.groupOfShell(0), nullptr);
    EXPECT_NE(c.scene.guides->records.clusters.find("k-means++ (K = 3"), std::string::npos) << c.scene.guides->records.clusters;
}

TEST(ClusterGlyphs, AClusterGlyphShowsItsMembersMeansAndHoldsThem) {
    const ClusterScene c = makeClusterScene("Blob");
    const ClusterSet& set = *c.scene.clusters;
    ASSERT_EQ(set.groups.size(), 3u);
    EXPECT_EQ(set.groups[0].label, "Blob = b0");
    for (const ClusterGroup& g : set.groups) {
        const GlyphInstance& shell = c.scene.glyphs[g.shell];
        for (Feature f : {Feature::X, Feature::Y, Feature::Z, Feature::Colour1}) {
            double mean = 0;
            for (std::uint32_t m : g.members) mean += c.scene.glyphs[m][f];
            EXPECT_NEAR(shell[f], mean / static_cast<double>(g.members.size()), 1e-5) << featureName(f);
        }
        // its cube holds every member's cube
        const Placement p = placeGlyph(shell, c.scene.prefs);
        for (std::uint32_t m : g.members) {
            const Placement q = placeGlyph(c.scene.glyphs[m], c.scene.prefs);
            for (int a = 0; a < 3; ++a) {
                EXPECT_LE(q.centre[a] + q.halfSize, p.centre[a] + p.halfSize + 1e-5f);
                EXPECT_GE(q.centre[a] - q.halfSize, p.centre[a] - p.halfSize - 1e-5f);
            }
        }
        // and it is much larger than a member (the blobs' spread is 0.03, a member 0.02)
        EXPECT_GT(p.halfSize, 3.0f * c.scene.prefs.glyphSize);
    }
}

TEST(ClusterGlyphs, ANominalFeatureShowsTheMostFrequentCategory) {
    // Two blobs split by X; colour2 by the nominal Blob: each group's glyph takes its blob's category.
    ClusterScene c = makeClusterScene("k-means:2", 2, 30, {"colour2=Blob"});
    const ClusterSet& set = *c.scene.clusters;
    ASSERT_EQ(set.groups.size(), 2u);
    for (const ClusterGroup& g : set.groups)
        EXPECT_EQ(c.scene.glyphs[g.shell][Feature::Colour2], c.scene.glyphs[g.members[0]][Feature::Colour2]);
    EXPECT_NE(c.scene.glyphs[set.groups[0].shell][Feature::Colour2], c.scene.glyphs[set.groups[1].shell][Feature::Colour2]);
}

TEST(ClusterGlyphs, MembersAreHiddenFromOutsideAndShowFromInside) {
    ClusterScene c = makeClusterScene("k-means:3");
    const ClusterSet& set = *c.scene.clusters;
    // The same scene without members: only the cluster glyphs.
    Scene shells = c.scene;
    shells.glyphs.erase(shells.glyphs.begin(), shells.glyphs.begin() + static_cast<std::ptrdiff_t>(set.firstShell));

    const Camera far = farCamera(c.scene);
    EXPECT_TRUE(openClusters(c.scene, far, kW, kH));
    for (const ClusterGroup& g : set.groups) {
        EXPECT_EQ(clusterOpenness(placeGlyph(c.scene.glyphs[g.shell], c.scene.prefs), far, kW, kH), 0.0f);
        EXPECT_EQ(c.scene.glyphs[g.shell].opacity, 1.0f);
        for (std::uint32_t m : g.members) EXPECT_EQ(c.scene.glyphs[m].opacity, 0.0f);
    }
    const RgbaImage outside = render(c.scene, far);
    EXPECT_EQ(differingPixels(outside, render(shells, far)), 0u) << "a member shows from outside";
    EXPECT_GT(differingPixels(outside, RgbaImage(kW, kH)), 1000u) << "the cluster glyphs are drawn";

    // Inside the first cluster's glyph: its members show, its shell does not.
    const ClusterGroup& g0 = set.groups[0];
    const Camera inside = insideCamera(c.scene, g0);
    EXPECT_EQ(clusterOpenness(placeGlyph(c.scene.glyphs[g0.shell], c.scene.prefs), inside, kW, kH), 1.0f);
    openClusters(c.scene, inside, kW, kH);
    EXPECT_EQ(c.scene.glyphs[g0.shell].opacity, 0.0f);
    for (std::uint32_t m : g0.members) EXPECT_EQ(c.scene.glyphs[m].opacity, 1.0f);
    GlyphResources res(c.scene.prefs.resolution, c.scene.prefs.templateLevels);
    const FrameList f = buildFrameList(c.scene, inside, res, kW, kH, {.grid = false});
    std::size_t members = 0;
    for (const FrameItem& it : f.items) {
        EXPECT_NE(it.glyph, g0.shell);
        members += std::binary_search(g0.members.begin(), g0.members.end(), it.glyph);
    }
    EXPECT_GT(members, 5u);
    // The picture from inside is that of the members: without them it would differ.
    Scene noMembers = c.scene;
    for (std::uint32_t m : g0.members) noMembers.glyphs[m].opacity = 0.0f;
    EXPECT_GT(differingPixels(render(c.scene, inside), render(noMembers, inside)), 2000u);
    // and a click at the middle of the view finds a member, not the cluster glyph
    const auto hit = pick(c.scene, inside, res, kW / 2.0f, kH / 2.0f, kW, kH);
    if (hit) {
        EXPECT_NE(hit->record, kNoRecord);
    }
}

TEST(ClusterGlyphs, OpennessGrowsAsTheGlyphFillsTheView) {
    ClusterScene c = makeClusterScene("k-means:3");
    const ClusterGroup& g = c.scene.clusters->groups[0];
    const Placement shell = placeGlyph(c.scene.glyphs[g.shell], c.scene.prefs);
    Camera cam;
    cam.target = shell.centre;
    float last = -1.0f;
    std::set<float> values;
    for (float zoom = 0.5f; zoom <= 64.0f; zoom *= 1.25f) {
        cam.zoom = zoom;
        const float o = clusterOpenness(shell, cam, kW, kH);
        EXPECT_GE(o, last);
        last = o;
        values.insert(o);
        // the members appear as the shell fades, by the same steps
        openClusters(c.scene, cam, kW, kH);
        EXPECT_EQ(c.scene.glyphs[g.shell].opacity, 1.0f - o);
        EXPECT_EQ(c.scene.glyphs[g.members[0]].opacity, o);
    }
    EXPECT_EQ(*values.begin(), 0.0f);
    EXPECT_EQ(*values.rbegin(), 1.0f);
    EXPECT_GT(values.size(), 3u);  // fades in steps, not at once
}

TEST(ClusterGlyphs, PickingAClusterGlyphReportsItsGroup) {
    ClusterScene c = makeClusterScene("k-means:3");
    const Camera far = farCamera(c.scene);
    openClusters(c.scene, far, kW, kH);
    const ClusterGroup& g = c.scene.clusters->groups[1];
    const glm::vec3 at = far.project(placeGlyph(c.scene.glyphs[g.shell], c.scene.prefs).centre, kW, kH);
    GlyphResources res(c.scene.prefs.resolution, c.scene.prefs.templateLevels);
    // the cross is solid through its centre
    const auto hit = pick(c.scene, far, res, at.x, at.y, kW, kH);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->glyph, g.shell);
    EXPECT_EQ(hit->record, kNoRecord);
    const GroupSummary s = summarizeGroup(g, c.scene, c.table);
    EXPECT_EQ(s.count, 40u);
    const Column& x = c.table.column(0);
    double mean = 0, lo = 1e9, hi = -1e9;
    for (std::uint32_t m : g.members) {
        const double v = x.values[c.scene.glyphs[m].record];
        mean += v, lo = std::min(lo, v), hi = std::max(hi, v);
    }
    EXPECT_NEAR(s.columns[0].mean, mean / 40, 1e-9);
    EXPECT_EQ(s.columns[0].min, lo);
    EXPECT_EQ(s.columns[0].max, hi);
    EXPECT_EQ(s.columns[4].categories, 1u);  // one blob
    EXPECT_EQ(s.columns[4].modeCount, 40u);
    const std::vector<std::string> lines = describeGroup(s);
    EXPECT_EQ(lines[0], g.label + ": 40 records");
    EXPECT_NE(lines[5].find("mostly b"), std::string::npos) << lines[5];
    // A member is not picked while its cluster is closed.
    for (std::uint32_t m : g.members) EXPECT_FALSE(locateGlyph(c.scene, far, res, m, kW, kH).visible);
}

TEST(ClusterGlyphs, RecordsMissingAClusteredValueStayOutAndAreDrawn) {
    Table t = parseCsv("X,Y,Z\n0.1,0.1,0.1\n0.12,0.1,0.1\n0.9,0.9,0.9\n0.88,0.9,0.9\n0.5,,0.5\n", "gaps.csv");
    const GlyphType& type = *findGlyphType("cross");
    const Mapping m = applyAssignments(Mapping(type), t, std::vector<std::string>{"x=X", "y=Z", "z=Y"});
    Scene s;
    const ClusterSpec spec = parseClusterSpec("k-means:2:X,Y");
    makePlotScene(s, m, t, {.missing = MissingMode::Default, .cluster = &spec});
    const ClusterSet& set = *s.clusters;
    EXPECT_EQ(set.unclustered, 1u);
    EXPECT_EQ(set.groups.size(), 2u);
    openClusters(s, farCamera(s), kW, kH);
    EXPECT_EQ(s.glyphs[4].opacity, 1.0f);  // in no cluster: always drawn
    EXPECT_NE(s.guides->records.clusters.find("1 not in a cluster"), std::string::npos);
}

TEST(ClusterGlyphs, BadGroupingsAreInputErrors) {
    const Table t = blobTable(2, 600, 1);  // V: 1200 distinct values
    const Mapping m = applyAssignments(Mapping(*findGlyphType("cross")), t, std::vector<std::string>{"x=X"});
    auto fails = [&](const char* text, const char* says) {
        Scene s;
        const ClusterSpec spec = parseClusterSpec(text);
        try {
            makePlotScene(s, m, t, {.cluster = &spec});
            ADD_FAILURE() << text << " was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
        }
    };
    fails("k-means:1201", "more clusters than the 1200 records");
    fails("k-means:2:Blob", "nominal");
    fails("k-means:2:Nope", "no dimension \"Nope\"");
    fails("Nope", "no dimension \"Nope\"");
    fails("V", "more than 1024 distinct values");
    // 1200 records x 1 dimension x 4096 clusters is little work, but more clusters than records; the
    // work bound needs more records: 400,000 x 3 x 1000 > 2^30.
    Table big = blobTable(1, 400'000, 2);
    const Mapping bm = applyAssignments(Mapping(*findGlyphType("cross")), big, std::vector<std::string>{"x=X", "y=Y", "z=Z"});
    Scene s;
    const ClusterSpec heavy = parseClusterSpec("k-means:1000");
    try {
        makePlotScene(s, bm, big, {.cluster = &heavy});
        ADD_FAILURE() << "k-means:1000 on 400,000 records was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("too much work"), std::string::npos) << e.what();
    }
}

}  // namespace
