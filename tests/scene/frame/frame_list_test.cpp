// The frame list (DESIGN 10): culled to the view, back to front, each glyph at the level of detail its
// size on screen asks for, sharing stacks and impostors; and the depth sort it is built with.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <random>
#include <map>
#include <numeric>
#include <set>

#include "scene/scene_test_util.h"
#include "vol/base/error.h"
#include "vol/base/limits.h"
#include "vol/slicing/slice_plane.h"
#include "vol/scene/frame/depth_sort.h"
#include "vol/scene/frame/frame_list.h"

namespace vol {
namespace {

constexpr int kW = 640, kH = 480;

float depthOf(const Scene& s, const Camera& cam, std::size_t g) {
    const glm::vec3 c(s.glyphs[g][Feature::X], s.glyphs[g][Feature::Y], s.glyphs[g][Feature::Z]);
    return glm::dot(c - cam.eye(), cam.forward());
}

TEST(FrameList, ItemsAreBackToFrontAndGlyphsOutsideTheViewAreCulled) {
    Scene s = test::twoSphereScene("hourglass", 300);
    // Ten glyphs far outside the plot: never in the list.
    for (std::size_t g = 0; g < 10; ++g) s.glyphs[g].values[index(Feature::X)] = 6.0f;
    Camera cam;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const FrameList f = buildFrameList(s, cam, res, kW, kH, {.interleaveOverlaps = false});
    EXPECT_EQ(f.counts.glyphs, 300u);
    EXPECT_EQ(f.counts.culled, 10u);
    ASSERT_EQ(f.items.size(), 290u);
    std::set<std::uint32_t> drawn;
    for (std::size_t i = 0; i < f.items.size(); ++i) {
        drawn.insert(f.items[i].glyph);
        EXPECT_GE(f.items[i].glyph, 10u);
        if (i > 0) {
            EXPECT_GE(depthOf(s, cam, f.items[i - 1].glyph), depthOf(s, cam, f.items[i].glyph)) << "item " << i;
        }
    }
    EXPECT_EQ(drawn.size(), 290u);
    EXPECT_EQ(f.counts.impostors + f.counts.stacks + f.counts.volumes, 290u);
    // The lines of the grid, axes and labels come with the list, and go with the grid.
    EXPECT_GT(f.lines.size(), 20u);
    EXPECT_TRUE(buildFrameList(s, cam, res, kW, kH, {.grid = false}).lines.empty());
    // A perspective eye inside the plot: glyphs behind it are culled, the rest far to near.
    Camera p;
    p.projection = Projection::Perspective;
    p.distance = 0.3f;
    const FrameList fp = buildFrameList(s, p, res, kW, kH, {.interleaveOverlaps = false});
    EXPECT_GT(fp.counts.culled, 10u);
    for (std::size_t i = 1; i < fp.items.size(); ++i) {
        const auto centre = [&](std::uint32_t g) { return glm::vec3(s.glyphs[g][Feature::X], s.glyphs[g][Feature::Y], s.glyphs[g][Feature::Z]); };
        EXPECT_GE(glm::length(centre(fp.items[i - 1].glyph) - p.eye()) + 1e-6f, glm::length(centre(fp.items[i].glyph) - p.eye()));
    }
}

TEST(FrameList, ASubsetDrawsOnlyItsGlyphs) {
    Scene s = test::twoSphereScene("diamond", 100);
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const std::vector<std::size_t> subset{3, 50, 7, 99};
    const FrameList f = buildFrameList(s, Camera{}, res, kW, kH, {.subset = subset});
    std::set<std::uint32_t> drawn;
    for (const FrameItem& it : f.items) drawn.insert(it.glyph);
    EXPECT_EQ(drawn, (std::set<std::uint32_t>{3, 7, 50, 99}));
}

// Two glyphs whose cubes intersect are drawn slice by slice, their slices merged by depth; a glyph
// apart from them stays whole.
TEST(FrameList, OverlappingGlyphsAreCompositedSliceBySlice) {
    Scene s = test::singleGlyphScene("diamond", 0.04f, {0.5f, 0.5f, 0.5f});
    s.glyphs.push_back(test::defaultGlyph(*s.type, {0.52f, 0.5f, 0.51f}));
    s.glyphs.push_back(test::defaultGlyph(*s.type, {0.9f, 0.1f, 0.2f}));
    s.prefs.lod.impostorPixels = 0, s.prefs.lod.nearSpacing = 0;
    const Camera cam;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const FrameList f = buildFrameList(s, cam, res, kW, kH);
    EXPECT_EQ(f.counts.interleaved, 2u);
    std::map<std::uint32_t, std::vector<std::uint16_t>> slices;
    for (const FrameItem& it : f.items) slices[it.glyph].push_back(it.slice);
    ASSERT_EQ(slices.size(), 3u);
    EXPECT_EQ(slices[2], std::vector<std::uint16_t>{FrameItem::kWhole});
    for (std::uint32_t g : {0u, 1u}) {
        ASSERT_EQ(slices[g].size(), 16u);
        // Each glyph's own slices stay back to front (0 is the farthest plane).
        for (std::size_t k = 0; k < 16; ++k) EXPECT_EQ(slices[g][k], k);
    }
    // And the two glyphs' slices alternate where their depths do: the first item is glyph 0's or 1's
    // farthest plane, and neither glyph's slices all come before the other's.
    std::vector<std::uint32_t> sequence;
    for (const FrameItem& it : f.items)
        if (it.glyph < 2) sequence.push_back(it.glyph);
    std::size_t switches = 0;
    for (std::size_t k = 1; k < sequence.size(); ++k) switches += sequence[k] != sequence[k - 1];
    EXPECT_GT(switches, 4u);
    // Off: whole glyphs.
    EXPECT_EQ(buildFrameList(s, cam, res, kW, kH, {.interleaveOverlaps = false}).items.size(), 3u);
    // A crowd beyond the bounds (here lowered to the three glyphs' pair tests) keeps whole glyphs, counted.
    const FrameList crowded = buildFrameList(s, cam, res, kW, kH, {.maxOverlapPairs = 1});
    EXPECT_EQ(crowded.items.size(), 3u);
    EXPECT_EQ(crowded.counts.interleaved, 0u);
    EXPECT_EQ(crowded.counts.interleaveSkipped, 3u);
    const FrameList many = buildFrameList(s, cam, res, kW, kH, {.maxInterleavedGlyphs = 2});
    EXPECT_EQ(many.counts.interleaveSkipped, 3u);
    EXPECT_EQ(f.counts.interleaveSkipped, 0u);
}

// The level of one glyph at the centre as it grows on screen.
DrawKind levelAt(Scene s, float zoom, RenderMode mode, int* planes = nullptr) {
    Camera cam;
    cam.zoom = zoom;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const FrameList f = buildFrameList(s, cam, res, kW, kH, {.mode = mode});
    EXPECT_EQ(f.items.size(), 1u);
    if (f.items.empty()) return DrawKind::Stack;
    const FrameItem& it = f.items[0];
    if (planes) {
        if (it.kind == DrawKind::Volume) *planes = f.volumes[it.resource].planes;
        else if (it.kind == DrawKind::Stack) *planes = static_cast<int>(f.stacks[it.resource]->polygons.size());
        else *planes = 0;
    }
    return it.kind;
}

TEST(FrameList, LevelOfDetailFollowsTheGlyphsSizeOnScreen) {
    Scene s = test::singleGlyphScene("hourglass", 0.04f);  // a cube side of 20 px at zoom 1 (640x480)
    s.prefs.lod = {.impostorPixels = 12.0f, .nearSpacing = 2.5f, .planePixels = 1.0f, .maxPlanes = 512};
    int planes = 0;
    EXPECT_EQ(levelAt(s, 0.5f, RenderMode::HighDetail), DrawKind::Impostor);   // 10 px
    EXPECT_EQ(levelAt(s, 0.5f, RenderMode::Navigation), DrawKind::Impostor);
    EXPECT_EQ(levelAt(s, 1.0f, RenderMode::HighDetail, &planes), DrawKind::Stack);  // 20 px, 16 planes about 2 px apart
    EXPECT_EQ(planes, 16);
    EXPECT_EQ(levelAt(s, 4.0f, RenderMode::HighDetail, &planes), DrawKind::Volume);  // 80 px: more planes
    EXPECT_GT(planes, 80);
    int nearer = 0;
    EXPECT_EQ(levelAt(s, 8.0f, RenderMode::HighDetail, &nearer), DrawKind::Volume);
    EXPECT_GT(nearer, planes);
    EXPECT_EQ(levelAt(s, 8.0f, RenderMode::Navigation), DrawKind::Stack);  // navigating: never more than the stack
    s.prefs.lod.maxPlanes = 100;
    EXPECT_EQ(levelAt(s, 40.0f, RenderMode::HighDetail, &planes), DrawKind::Volume);
    EXPECT_EQ(planes, 100);
    // Off both ways.
    s.prefs.lod.impostorPixels = 0.0f;
    s.prefs.lod.nearSpacing = 0.0f;
    EXPECT_EQ(levelAt(s, 0.2f, RenderMode::HighDetail), DrawKind::Stack);
    EXPECT_EQ(levelAt(s, 8.0f, RenderMode::HighDetail), DrawKind::Stack);
}

// The two thresholds at their edges: a glyph exactly as wide as --impostor-pixels is sliced (an impostor
// only below it), and one whose stack planes lie exactly --near-spacing apart keeps its stack (the near
// level only beyond it).
TEST(FrameList, LevelThresholdsHoldAtTheirEdges) {
    Scene s = test::singleGlyphScene("hourglass", 0.04f);
    Camera cam;
    cam.zoom = 2.0f;
    cam.azimuth = 0.0f, cam.elevation = 0.0f;  // looking along an axis: the cube's depth extent is its side, exactly
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    auto first = [&](const LevelOfDetail& lod) {
        s.prefs.lod = lod;
        FrameList f = buildFrameList(s, cam, res, kW, kH, {});
        EXPECT_EQ(f.items.size(), 1u);
        return f;
    };
    const FrameList off = first({.impostorPixels = 0.0f, .nearSpacing = 0.0f, .planePixels = 1.0f, .maxPlanes = 512});
    ASSERT_EQ(off.items[0].kind, DrawKind::Stack);
    const float side = 2.0f * off.items[0].scale;  // the glyph's cube on screen, pixels
    ASSERT_GT(side, 30.0f);
    EXPECT_EQ(first({.impostorPixels = side, .nearSpacing = 0.0f}).items[0].kind, DrawKind::Stack);
    EXPECT_EQ(first({.impostorPixels = std::nextafter(side, 1e9f), .nearSpacing = 0.0f}).items[0].kind, DrawKind::Impostor);
    // the planes' spacing: the cube's depth extent along the view (its side) over the stack's planes
    const FrameList nearest = first({.impostorPixels = 0.0f, .nearSpacing = 0.01f, .planePixels = 1.0f, .maxPlanes = 512});
    ASSERT_EQ(nearest.items[0].kind, DrawKind::Volume);
    ASSERT_FLOAT_EQ(supportExtent(nearest.volumes[nearest.items[0].resource].direction), 1.0f);
    const float spacing = side / static_cast<float>(s.prefs.slicing.planes);
    EXPECT_EQ(first({.impostorPixels = 0.0f, .nearSpacing = spacing, .planePixels = 1.0f, .maxPlanes = 512}).items[0].kind, DrawKind::Stack);
    EXPECT_EQ(first({.impostorPixels = 0.0f, .nearSpacing = std::nextafter(spacing, 0.0f), .planePixels = 1.0f, .maxPlanes = 512}).items[0].kind,
              DrawKind::Volume);
    // the near level needs more planes than the stack: --max-planes at the stack's count keeps the stack
    EXPECT_EQ(first({.impostorPixels = 0.0f, .nearSpacing = 0.01f, .planePixels = 1.0f, .maxPlanes = s.prefs.slicing.planes}).items[0].kind,
              DrawKind::Stack);
    EXPECT_EQ(first({.impostorPixels = 0.0f, .nearSpacing = 0.01f, .planePixels = 1.0f, .maxPlanes = s.prefs.slicing.planes + 1}).items[0].kind,
              DrawKind::Volume);
}

TEST(FrameList, GlyphsOfOneShapeAndPoseShareOneImpostorAndOneStack) {
    Scene s = test::twoSphereScene("cross", 400, 4, {"shape=0.3", "size=0.5"});
    s.prefs.glyphSize = 0.01f;  // 5 px: impostors
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    FrameList f = buildFrameList(s, Camera{}, res, kW, kH);
    ASSERT_EQ(f.counts.impostors, 400u);
    std::set<const Impostor*> distinct(f.impostors.begin(), f.impostors.end());
    EXPECT_EQ(distinct.size(), 1u);
    EXPECT_EQ(res.impostorCount(), 1u);
    s.prefs.glyphSize = 0.04f;  // 20 px: stacks
    f = buildFrameList(s, Camera{}, res, kW, kH);
    ASSERT_EQ(f.counts.stacks, 400u);
    EXPECT_EQ(f.stacks.size(), 1u);
    EXPECT_EQ(res.sliceStackCount(), 1u);
    // Another frame of the same view makes nothing new.
    const auto generation = res.generation();
    f = buildFrameList(s, Camera{}, res, kW, kH);
    EXPECT_EQ(res.sliceStackCount(), 1u);
    EXPECT_EQ(res.generation(), generation);
}

// In perspective every glyph sees its own view: stacks are sliced for views snapped as finely as the
// glyph's size needs (GlyphResources::stackDirectionSteps), so that neighbours share them and a camera
// turning by a degree finds most of them made (at 64 steps, 400 glyphs made 230-odd stacks).
TEST(FrameList, PerspectiveNeighboursAndConsecutiveFramesShareStacks) {
    Scene s = test::twoSphereScene("cross", 400, 4, {"shape=0.3", "size=0.5"});
    s.prefs.glyphSize = 0.04f;
    Camera cam;
    cam.projection = Projection::Perspective;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    FrameList f = buildFrameList(s, cam, res, kW, kH);
    ASSERT_EQ(f.counts.stacks, 400u);
    const std::set<const SliceStack*> distinct(f.stacks.begin(), f.stacks.end());
    EXPECT_LE(distinct.size(), 12u) << "400 glyphs of one template in a 40-degree view";
    const std::size_t made = res.sliceStackCount();
    cam.azimuth += 1.0f;
    f = buildFrameList(s, cam, res, kW, kH);
    EXPECT_LE(res.sliceStackCount() - made, made / 2) << "a degree's turn resliced most of the view";
    // Each stack is sliced within the error its glyph's size allows of the glyph's own view.
    for (const FrameItem& it : f.items) {
        const GlyphTable& t = res.table(s);
        const GlyphPlace& g = t.places[it.glyph];
        const glm::vec3 view = glm::normalize(glm::transpose(t.rotations[g.rotation]) * glm::normalize(g.centre - cam.eye()));
        const float steps = GlyphResources::stackDirectionSteps(2.0f * it.scale * supportExtent(view), s.prefs.slicing.planes);
        EXPECT_GT(glm::dot(view, f.stacks[it.resource]->direction), std::cos(0.87f / steps)) << "glyph " << it.glyph;
    }
}

TEST(FrameList, StackDirectionStepsFollowTheGlyphsPlaneSpacing) {
    EXPECT_EQ(GlyphResources::stackDirectionSteps(20.0f, 16), GlyphResources::kMinStackSteps);
    EXPECT_EQ(GlyphResources::stackDirectionSteps(40.0f * 16.0f / 1.74f, 16), 64.0f) << "40 px between planes";
    EXPECT_EQ(GlyphResources::stackDirectionSteps(1e9f, 16), GlyphResources::kHdDirectionSteps);
    float last = 0.0f;
    for (float extent = 1.0f; extent < 2000.0f; extent *= 1.3f) {
        const float steps = GlyphResources::stackDirectionSteps(extent, 16);
        EXPECT_GE(steps, last);
        // The planes' edges move by at most half a pixel (or the finest steps are used).
        const float spacing = extent / 16.0f;
        EXPECT_TRUE(spacing * std::tan(0.87f / steps) <= 0.5f + 1e-4f || steps == GlyphResources::kHdDirectionSteps) << extent;
        last = steps;
    }
}

// What is held of the shared HD stacks follows what is drawn: over its budget, the stacks the frame
// before did not draw are dropped (a fly-through held every view it had seen: 2.6 GB at 1000 glyphs).
TEST(FrameList, HdStacksHeldStayWithinTheirBudget) {
    Scene s = test::twoSphereScene("hourglass", 300);
    Camera cam;
    cam.projection = Projection::Perspective;
    cam.distance = 1.5f;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const std::size_t budget = std::size_t{2} << 20;
    res.setHdStackBudget(budget);
    std::size_t before = 0, made = 0, stacks = res.sliceStackCount();
    FrameList f;
    for (int frame = 0; frame < 24; ++frame) {
        cam.azimuth += 4.0f;
        const auto generation = res.generation();
        buildFrameList(f, s, cam, res, kW, kH);
        std::size_t drawn = 0;
        for (const SliceStack* st : std::set<const SliceStack*>(f.stacks.begin(), f.stacks.end())) drawn += st->bytes();
        EXPECT_LE(res.hdStackBytes(), budget + before + drawn) << "frame " << frame;
        if (res.sliceStackCount() < stacks) {
            EXPECT_NE(res.generation(), generation) << "stacks dropped without a new generation";
        }
        stacks = res.sliceStackCount();
        before = drawn;
        made += drawn;
    }
    EXPECT_GT(made, 6 * budget) << "the frames drew too little to test the budget";
}

// A frame list built again in place (the viewer's and the benchmark's way) holds the items a fresh
// one would, whatever the frame before held; a frame refused half-way (the memory budget) holds none.
TEST(FrameList, AFrameBuiltInPlaceHoldsOnlyItsOwnItems) {
    Scene s = test::twoSphereScene("cross", 400, 4, {"shape=0.3", "size=0.5"});
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    FrameList f;
    auto expectSameItems = [&](const FrameList& fresh, const char* what) {
        ASSERT_EQ(f.items.size(), fresh.items.size()) << what;
        for (std::size_t k = 0; k < fresh.items.size(); ++k) {
            const FrameItem &a = f.items[k], &b = fresh.items[k];
            ASSERT_EQ(a.glyph, b.glyph) << what << " item " << k;
            ASSERT_EQ(a.kind, b.kind) << what << " item " << k;
            ASSERT_EQ(a.slice, b.slice) << what << " item " << k;
            ASSERT_EQ(a.reversed, b.reversed) << what << " item " << k;
            ASSERT_EQ(a.x, b.x) << what << " item " << k;
            ASSERT_EQ(a.radius, b.radius) << what << " item " << k;
            if (a.kind == DrawKind::Impostor) {
                ASSERT_EQ(f.impostors[a.resource], fresh.impostors[b.resource]) << what << " item " << k;
            }
            if (a.kind == DrawKind::Stack) {
                ASSERT_EQ(f.stacks[a.resource], fresh.stacks[b.resource]) << what << " item " << k;
            }
        }
    };
    s.prefs.glyphSize = 0.04f;  // 20 px: stacks, sliced together where they overlap
    buildFrameList(f, s, Camera{}, res, kW, kH, {});
    ASSERT_GT(f.counts.interleaved, 0u);
    const std::size_t many = f.items.size();
    s.prefs.glyphSize = 0.01f;  // 5 px: orthographic impostors only, fewer items than before
    buildFrameList(f, s, Camera{}, res, kW, kH, {});
    expectSameItems(buildFrameList(s, Camera{}, res, kW, kH), "impostors after stacks");
    ASSERT_LT(f.items.size(), many);
    ASSERT_EQ(f.counts.impostors, f.items.size());
    Camera perspective;
    perspective.projection = Projection::Perspective;
    buildFrameList(f, s, perspective, res, kW, kH, {});
    expectSameItems(buildFrameList(s, perspective, res, kW, kH), "perspective impostors");
    const std::vector<std::size_t> subset{3, 50, 51, 399};
    buildFrameList(f, s, Camera{}, res, kW, kH, {.subset = subset});
    expectSameItems(buildFrameList(s, Camera{}, res, kW, kH, {.subset = subset}), "a subset");
    // Stacks that do not fit the budget: refused before any is made, and the frame holds no items.
    s.prefs.glyphSize = 0.04f;
    s.prefs.slicing.textureSize = 512;
    const ResourceLimits before = resourceLimits();
    ResourceLimits tight = before;
    tight.memoryBudget = residentBytes() + (std::size_t{1} << 20);
    setResourceLimits(tight);
    EXPECT_THROW(buildFrameList(f, s, Camera{}, res, kW, kH, {}), InputError);
    setResourceLimits(before);
    EXPECT_TRUE(f.items.empty());
}

// Navigation level of detail (DESIGN 5): the planes of a glyph's navigation stack follow its size on
// screen, one plane per pixelsPerPlane pixels of its side, rounded up the ladder 16, 8, 4, 2.
TEST(NavigationLod, PlanesFollowTheGlyphsSizeOnScreen) {
    Scene s = test::singleGlyphScene("hourglass", 0.04f);
    s.prefs.navigation.planes = 16;
    s.prefs.navigationLod = {.enabled = true, .pixelsPerPlane = 3.0f, .minPlanes = 2};
    const Placement pl = placeGlyph(s.glyphs[0], s.prefs);
    Camera cam;
    const auto side = [&](const Camera& c, int h) { return pl.halfSize / c.halfHeight() * static_cast<float>(h); };
    auto planesAt = [&](const Camera& c, int h) {
        return GlyphResources::navigationPlanes(s.prefs, GlyphResources::navigationLevel(c, pl, s.prefs, h));
    };
    // 480 px high: the glyph's side is about 20 px, so 16 planes would be 1.3 px apart and 8 are 2.5 px.
    EXPECT_NEAR(side(cam, 480), 20.2f, 0.1f);
    EXPECT_EQ(planesAt(cam, 480), 8);
    EXPECT_EQ(planesAt(cam, 240), 4);   // 10 px
    EXPECT_EQ(planesAt(cam, 120), 2);   // 5 px
    EXPECT_EQ(planesAt(cam, 1080), 16); // 45 px: the most there are
    cam.zoom = 8.0f;
    EXPECT_EQ(planesAt(cam, 480), 16);
    cam.zoom = 1.0f;
    EXPECT_EQ(planesAt(cam, 0), 16);  // no image size: full detail
    s.prefs.navigationLod.minPlanes = 8;
    EXPECT_EQ(planesAt(cam, 120), 8);  // never below minPlanes
    s.prefs.navigationLod.enabled = false;
    EXPECT_EQ(planesAt(cam, 120), 16);
    // Perspective: the nearer of two equal glyphs gets at least as many planes.
    s.prefs.navigationLod = {.enabled = true, .pixelsPerPlane = 3.0f, .minPlanes = 2};
    Camera p;
    p.projection = Projection::Perspective;
    Placement nearer = pl, farther = pl;
    nearer.centre = p.eye() + p.forward() * 0.5f;
    farther.centre = p.eye() + p.forward() * 4.0f;
    EXPECT_GT(GlyphResources::navigationPlanes(s.prefs, GlyphResources::navigationLevel(p, nearer, s.prefs, 480)),
              GlyphResources::navigationPlanes(s.prefs, GlyphResources::navigationLevel(p, farther, s.prefs, 480)));
}

TEST(NavigationLod, EachGlyphDrawsTheStackOfItsLevel) {
    Scene s = test::twoSphereScene("hourglass", 60, 2, {"size=Z"});  // sides of about 10 to 30 px
    s.prefs.navigation.planes = 16;
    s.prefs.navigationLod = {.enabled = true, .pixelsPerPlane = 3.0f, .minPlanes = 4};
    s.prefs.lod.impostorPixels = 0;  // stacks at every size
    Camera cam;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const FrameList f = buildFrameList(s, cam, res, 640, 480, {.mode = RenderMode::Navigation, .interleaveOverlaps = false});
    ASSERT_EQ(f.items.size(), 60u);
    std::set<std::size_t> planes;
    std::map<std::uint32_t, const SliceStack*> stackOf;
    for (const FrameItem& it : f.items) {
        ASSERT_EQ(it.kind, DrawKind::Stack);
        const int level = GlyphResources::navigationLevel(cam, placeGlyph(s.glyphs[it.glyph], s.prefs), s.prefs, 480);
        EXPECT_EQ(f.stacks[it.resource]->polygons.size(), static_cast<std::size_t>(GlyphResources::navigationPlanes(s.prefs, level)));
        planes.insert(f.stacks[it.resource]->polygons.size());
        stackOf[it.glyph] = f.stacks[it.resource];
    }
    EXPECT_GE(planes.size(), 2u);  // the sizes spread over more than one level
    // The stacks stay: a second frame of the same view reuses every one.
    const FrameList again = buildFrameList(s, cam, res, 640, 480, {.mode = RenderMode::Navigation, .interleaveOverlaps = false});
    for (const FrameItem& it : again.items) EXPECT_EQ(again.stacks[it.resource], stackOf[it.glyph]);
}

// The first navigation frame that needs a template's stack at a level makes its three axes, so that a
// view turning past 45 degrees draws at once instead of slicing in the middle of an orbit.
TEST(NavigationLod, TurningTheViewMakesNoNewStack) {
    Scene s = test::twoSphereScene("hourglass", 60, 2, {"size=Z"});
    s.prefs.lod.impostorPixels = 0;  // stacks at every size
    Camera cam;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const FrameList first = buildFrameList(s, cam, res, 640, 480, {.mode = RenderMode::Navigation, .interleaveOverlaps = false});
    ASSERT_FALSE(first.items.empty());
    const std::size_t bytes = res.sliceBytes();
    std::map<std::uint32_t, glm::vec3> directionOf;
    for (const FrameItem& it : first.items) directionOf[it.glyph] = first.stacks[it.resource]->direction;
    std::size_t turned = 0;
    for (float azimuth : {30.0f, 60.0f, 90.0f, 135.0f}) {
        Camera c = cam;
        c.azimuth += azimuth;
        c.elevation += azimuth / 3.0f;
        const FrameList f = buildFrameList(s, c, res, 640, 480, {.mode = RenderMode::Navigation, .interleaveOverlaps = false});
        EXPECT_EQ(res.sliceBytes(), bytes) << "azimuth +" << azimuth;
        for (const FrameItem& it : f.items) {
            ASSERT_NE(f.stacks[it.resource], nullptr);
            if (directionOf.contains(it.glyph) && f.stacks[it.resource]->direction != directionOf[it.glyph]) ++turned;
        }
    }
    EXPECT_GT(turned, 30u);  // the views did cross to other axes
}

// The other axes are made only where they fit the memory budget: a budget with room for the one axis
// a view needs draws that view (and makes the others at the next frame that needs them).
TEST(NavigationLod, TheOtherAxesNeverRefuseAFrame) {
    Scene s = test::singleGlyphScene("hourglass", 0.2f);
    s.prefs.navigation.planes = 64, s.prefs.navigation.textureSize = 512;  // a navigation stack of about 64 MiB
    s.prefs.navigationLod.enabled = false;
    Camera cam;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    buildFrameList(s, cam, res, 640, 480, {.mode = RenderMode::HighDetail});  // the template made first
    const std::vector<GlyphResources::StackJob> one{{nullptr, {}, 0, 0, nullptr}};
    const std::vector<GlyphResources::StackJob> three(3, one[0]);
    const ResourceLimits before = resourceLimits();
    ResourceLimits limits = before;
    limits.memoryBudget = residentBytes() + (std::size_t{128} << 20);  // one stack and its margin, not three
    setResourceLimits(limits);
    const bool oneFits = GlyphResources::stackMemoryFits(one, s.prefs.navigation, s.prefs);
    const bool threeFit = GlyphResources::stackMemoryFits(three, s.prefs.navigation, s.prefs);
    FrameList f;
    EXPECT_NO_THROW(buildFrameList(f, s, cam, res, 640, 480, {.mode = RenderMode::Navigation}));
    const std::size_t bytes = res.sliceBytes();
    setResourceLimits(before);
    ASSERT_TRUE(oneFits);
    ASSERT_FALSE(threeFit);
    ASSERT_EQ(f.items.size(), 1u);
    EXPECT_GT(bytes, std::size_t{32} << 20);
    EXPECT_LT(bytes, std::size_t{100} << 20);  // the one axis only
    // With room, a frame makes all three.
    GlyphResources roomy(s.prefs.resolution, s.prefs.templateLevels);
    buildFrameList(s, cam, roomy, 640, 480, {.mode = RenderMode::Navigation});
    EXPECT_GT(roomy.sliceBytes(), 3 * bytes - (std::size_t{1} << 20));
}

TEST(DepthSort, RadixSortIsAStableSortByKey) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-50.0f, 50.0f);
    // 70,000 and more: sorted in chunks on all threads
    for (std::size_t n : {0u, 1u, 2u, 17u, 1000u, 70000u, 1000003u}) {
        std::vector<float> depth(n);
        for (float& d : depth) d = std::round(u(rng) * 4.0f) / 4.0f;  // many equal keys
        if (n > 3) depth[1] = -0.0f, depth[2] = 0.0f;
        std::vector<std::uint32_t> keys(n), values(n);
        std::vector<std::uint64_t> scratch;
        for (std::size_t i = 0; i < n; ++i) keys[i] = orderedBits(depth[i]), values[i] = static_cast<std::uint32_t>(i);
        radixSort(keys, values, scratch);
        std::vector<std::uint32_t> expected(n);
        std::iota(expected.begin(), expected.end(), 0u);
        std::stable_sort(expected.begin(), expected.end(), [&](std::uint32_t a, std::uint32_t b) {
            return orderedBits(depth[a]) < orderedBits(depth[b]);
        });
        EXPECT_EQ(values, expected) << n;
        for (std::size_t i = 1; i < n; ++i) EXPECT_LE(depth[values[i - 1]], depth[values[i]]);
        for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(keys[i], orderedBits(depth[values[i]])) << i;  // the keys moved with them
    }
}

TEST(DepthSort, OrderedBitsKeepTheOrderOfFloats) {
    const float v[] = {-1e30f, -3.5f, -1.0f, -1e-30f, 0.0f, 1e-30f, 0.25f, 1.0f, 7.0f, 1e30f};
    for (std::size_t i = 1; i < std::size(v); ++i) EXPECT_LT(orderedBits(v[i - 1]), orderedBits(v[i])) << v[i];
    EXPECT_EQ(orderedBits(-0.0f), orderedBits(0.0f));
}

}  // namespace
}  // namespace vol
