// The picture reads alone (DESIGN 11): axis titles and ticks, a legend entry for every mapped feature,
// the account of records, text drawn with FreeType, and a camera that frames the plot clear of the legend.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <algorithm>

#include "reading_test_util.h"
#include "vol/data/column_builder.h"
#include "vol/render_cpu/cpu_renderer.h"
#include "vol/scene/overlay/legend_samples.h"
#include "vol/scene/overlay/plot_overlay.h"
#include "vol/scene/picking.h"
#include "vol/scene/plot_scene.h"
#include "vol/scene/overlay/text.h"

namespace vol {
namespace {

constexpr int kW = 640, kH = 480;

struct Plot {
    Table table = test::carTable();
    Scene scene;
    PlotData data;
    Plot(std::vector<std::string> map, const char* glyph = "diamond") {
        const Mapping m = applyAssignments(Mapping(*findGlyphType(glyph)), table, map);
        data = makePlotScene(scene, m, table);
    }
};

const std::vector<std::string> kMap{"x=Power (kW)", "y=Consumption", "z=Weight", "colour1=Make", "size=Price", "shape=Doors"};

FrameList frameOf(const Scene& s, GlyphResources& res, const Camera& cam) { return buildFrameList(s, cam, res, kW, kH); }

TEST(PlotOverlay, AxesCarryTitlesAndTicksInDataUnits) {
    Plot p(kMap);
    GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
    const FrameList f = frameOf(p.scene, res, frameCamera(Camera{}, p.scene, kW, kH));
    ASSERT_EQ(f.layout.axesPlaced.size(), 3u);
    EXPECT_EQ(f.layout.axesPlaced[0].dimension, "Power (kW)");
    EXPECT_EQ(f.layout.axesPlaced[1].dimension, "Consumption");
    EXPECT_EQ(f.layout.axesPlaced[2].dimension, "Weight");
    std::vector<std::string> labels;
    for (const PlacedTick& t : f.layout.axesPlaced[0].ticks) labels.push_back(t.label);
    EXPECT_THAT(labels, ::testing::ElementsAre("50", "100", "150", "200"));
    // each tick sits on its axis where its value is: t = (value - 46) / (230 - 46) along from..to
    const PlacedAxis& x = f.layout.axesPlaced[0];
    for (const PlacedTick& t : x.ticks) {
        const float u = static_cast<float>((t.value - 46) / (230 - 46));
        EXPECT_NEAR(t.px.x, x.from.x + u * (x.to.x - x.from.x), 0.05f);
        EXPECT_NEAR(t.px.y, x.from.y + u * (x.to.y - x.from.y), 0.05f);
    }
    EXPECT_FALSE(f.sprites.empty());
}

// The overlay of a frame built on its own (the viewer navigating at a smaller size makes its labels
// at the view's size): built again into the same frame it replaces what the frame held.
TEST(PlotOverlay, BuildingAgainReplacesTheOverlay) {
    Plot p(kMap);
    GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
    FrameList f;
    f.camera = frameCamera(Camera{}, p.scene, kW, kH), f.width = kW, f.height = kH;
    buildOverlay(f, p.scene, res);
    const std::size_t sprites = f.sprites.sprites.size(), texels = f.sprites.texels.size(), lines = f.lines.size();
    const std::size_t axes = f.layout.axesPlaced.size();
    ASSERT_GT(sprites, 10u);
    ASSERT_GT(lines, 10u);
    buildOverlay(f, p.scene, res);
    EXPECT_EQ(f.sprites.sprites.size(), sprites);
    EXPECT_EQ(f.sprites.texels.size(), texels);
    EXPECT_EQ(f.lines.size(), lines);
    EXPECT_EQ(f.layout.axesPlaced.size(), axes);
}

TEST(PlotOverlay, NoAxesLeavesOutTitlesTicksAndLabels) {
    Plot p(kMap);
    p.scene.prefs.axes = false;
    GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
    const FrameList f = frameOf(p.scene, res, Camera{});
    EXPECT_TRUE(f.layout.axesPlaced.empty());
    EXPECT_FALSE(f.layout.entries.empty());  // the legend stays
}

TEST(PlotOverlay, LegendHasAnEntryForEveryMappedFeatureKind) {
    Plot p({"x=Power (kW)", "y=Consumption", "z=Weight", "colour1=Make", "colour2=Price", "size=Price", "shape=Doors", "pose=Weight",
            "transparency=Consumption", "sound=Power (kW)"});
    GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
    const FrameList f = buildFrameList(p.scene, Camera{}, res, 800, 900);
    std::map<std::string, std::string> kinds;
    for (const PlacedLegend& e : f.layout.entries) kinds[std::string(featureName(e.feature))] = e.kind;
    EXPECT_EQ(kinds["colour1"], "swatches");
    EXPECT_EQ(kinds["colour2"], "ramp");
    EXPECT_EQ(kinds["size"], "samples");
    EXPECT_EQ(kinds["shape"], "samples");
    EXPECT_EQ(kinds["pose"], "samples");
    EXPECT_EQ(kinds["transparency"], "samples");
    EXPECT_EQ(kinds["sound"], "tones");
    for (const PlacedLegend& e : f.layout.entries) {
        if (e.kind == "swatches") {
            EXPECT_EQ(e.ticks.size(), 4u);  // the four makes
        }
        if (e.kind == "samples" && std::string(featureName(e.feature)) == "shape") {
            std::vector<std::string> v;
            for (const PlacedTick& k : e.ticks) v.push_back(k.label);
            EXPECT_THAT(v, ::testing::ElementsAre("3", "4", "5"));  // the three door counts
        }
        if (e.kind == "ramp") {
            EXPECT_EQ(e.ticks.front().label, "3550");
            EXPECT_EQ(e.ticks.back().label, "90,750");
        }
        // inside the legend's column, which lies right of the plot
        EXPECT_GE(e.x, f.layout.legendX);
        EXPECT_LE(e.x + e.width, 800);
    }
}

TEST(PlotOverlay, NotesCountTheRecordsNotDrawn) {
    Plot p(kMap);
    GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
    const FrameList f = frameOf(p.scene, res, Camera{});
    ASSERT_GE(f.layout.notes.size(), 2u);
    EXPECT_EQ(f.layout.notes[0], "8 of 10 records drawn");
    EXPECT_EQ(f.layout.notes[1], "2 records not drawn: Power (kW) missing (1), Consumption missing (1)");
}

// Pixels of a CPU render that are not black inside a box.
int litPixels(const RgbaImage& img, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x)
            n += img.at(x, y)[0] + img.at(x, y)[1] + img.at(x, y)[2] > 150;
    return n;
}

RgbaImage render(const Scene& s, GlyphResources& res, const Camera& cam, FrameList* out = nullptr) {
    FrameList f = buildFrameList(s, cam, res, kW, kH);
    CpuTarget t(kW, kH);
    draw(f, t);
    if (out) *out = std::move(f);
    return t.image();
}

TEST(PlotOverlay, TickLabelsAreVisibleInThePicture) {
    Plot p(kMap);
    p.scene.prefs.legend = false;
    GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
    const Camera cam = frameCamera(Camera{}, p.scene, kW, kH);
    FrameList f;
    const RgbaImage with = render(p.scene, res, cam, &f);
    p.scene.prefs.axes = false;
    const RgbaImage without = render(p.scene, res, cam);
    const int h = overlayTextPixels(kH);
    int shown = 0, hidden = 0, labels = 0;
    for (const PlacedAxis& a : f.layout.axesPlaced)
        for (const PlacedTick& t : a.ticks) {
            const int w = static_cast<int>(Font::standard().width(t.label, h));
            const int x0 = static_cast<int>(t.labelPx.x) - w / 2, y0 = static_cast<int>(t.labelPx.y) - h / 2;
            ++labels;
            shown += litPixels(with, x0, y0, x0 + w, y0 + h) >= 3;
            hidden += litPixels(without, x0, y0, x0 + w, y0 + h) >= 3;
        }
    EXPECT_GE(labels, 10);
    EXPECT_EQ(shown, labels);  // every label has text pixels where the layout says it is
    EXPECT_LE(hidden, labels / 5);  // without axes they are gone (a glyph or grid line may cross a few)
}

TEST(PlotOverlay, FramedPlotFillsTheImageAndTheLegendCoversNoData) {
    Plot p(kMap);
    GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
    const Camera cam = frameCamera(Camera{}, p.scene, kW, kH);
    FrameList f;
    render(p.scene, res, cam, &f);
    ASSERT_GT(f.layout.legendWidth, 0);
    // the cube's corners lie left of the legend's column and fill most of the height
    float minY = 1e9f, maxY = -1e9f, maxX = -1e9f;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 s = cam.project(glm::vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1), kW, kH);
        minY = std::min(minY, s.y), maxY = std::max(maxY, s.y), maxX = std::max(maxX, s.x);
        EXPECT_GE(s.x, 0.0f);
        EXPECT_GE(s.y, 0.0f);
        EXPECT_LE(s.y, static_cast<float>(kH));
    }
    EXPECT_LT(maxX, static_cast<float>(f.layout.legendX));
    EXPECT_GT(maxY - minY, 0.6f * kH);
    // with the legend off, nothing is drawn in its column: no glyph lies under it
    p.scene.prefs.legend = false;
    const RgbaImage bare = render(p.scene, res, cam);
    EXPECT_EQ(litPixels(bare, f.layout.legendX, 0, kW, kH), 0);
}

// A tall narrow image (one eye of a side-by-side pair in the viewer): the plot gets smaller, and still
// lies left of the legend's column, wholly in the image.
TEST(PlotOverlay, ANarrowImageKeepsThePlotClearOfTheLegend) {
    Plot p(kMap);
    for (Projection projection : {Projection::Orthographic, Projection::Perspective}) {
        const int w = 405, h = 774;
        Camera c;
        c.projection = projection;
        const Camera cam = frameCamera(c, p.scene, w, h);
        GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
        const FrameList f = buildFrameList(p.scene, cam, res, w, h);
        ASSERT_GT(f.layout.legendWidth, 0);
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 s = cam.project(glm::vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1), w, h);
            EXPECT_GE(s.x, 0.0f);
            EXPECT_LT(s.x, static_cast<float>(f.layout.legendX)) << "corner " << i;
            EXPECT_GE(s.y, 0.0f);
            EXPECT_LE(s.y, static_cast<float>(h));
        }
    }
}

// The RGB values around each legend sample of a feature, (2 half + 1)^2 pixels each.
std::vector<std::vector<int>> samplePatches(const RgbaImage& img, const FrameList& f, Feature feature, int half) {
    std::vector<std::vector<int>> out;
    for (const PlacedLegend& e : f.layout.entries) {
        if (e.feature != feature) continue;
        for (const PlacedTick& t : e.ticks) {
            std::vector<int> patch;
            for (int y = -half; y <= half; ++y)
                for (int x = -half; x <= half; ++x)
                    for (int c = 0; c < 3; ++c) patch.push_back(img.at(static_cast<int>(t.px.x) + x, static_cast<int>(t.px.y) + y)[c]);
            out.push_back(std::move(patch));
        }
    }
    return out;
}

// The texture features' legend shows the pattern itself: its samples at low, middle and high values
// differ (granularity: finer; orientation: turned), and follow the pattern preference.
TEST(PlotOverlay, TextureLegendShowsThePattern) {
    for (const char* feature : {"texture", "texture_orientation"}) {
        SCOPED_TRACE(feature);
        Plot p({"x=Power (kW)", "y=Consumption", "z=Weight", std::string(feature) + "=Price"});
        GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
        auto patches = [&](TexturePattern pattern) {
            p.scene.prefs.texturePattern = pattern;
            FrameList f;
            const RgbaImage img = render(p.scene, res, Camera{}, &f);
            for (const PlacedLegend& e : f.layout.entries)
                if (std::string(featureName(e.feature)) == feature) {
                    EXPECT_EQ(e.kind, "samples");
                }
            return samplePatches(img, f, *parseFeature(feature), 5);
        };
        const auto stripes = patches(TexturePattern::Stripes), dots = patches(TexturePattern::Dots);
        ASSERT_EQ(stripes.size(), 3u);
        EXPECT_NE(stripes[0], stripes[1]);
        EXPECT_NE(stripes[1], stripes[2]);
        EXPECT_NE(stripes[2], dots[2]);
        int lit = 0;
        for (int v : stripes[2]) lit += v > 40;
        EXPECT_GT(lit, 30);  // a patch of colour, not black
    }
}

// The heading legend's samples lean (a heading turns a tilt; upright glyphs would all look alike), so
// its low, middle and high samples differ.
TEST(PlotOverlay, HeadingLegendSamplesLean) {
    Plot p({"x=Power (kW)", "y=Consumption", "z=Weight", "heading=Price"});
    GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
    FrameList f;
    const RgbaImage img = render(p.scene, res, Camera{}, &f);
    const std::vector<std::vector<int>> samples = samplePatches(img, f, Feature::Heading, 9);
    ASSERT_EQ(samples.size(), 3u);
    // values off by more than 24 levels, of the patch's
    auto differs = [](const std::vector<int>& a, const std::vector<int>& b) {
        std::size_t n = 0;
        for (std::size_t i = 0; i < a.size(); ++i) n += std::abs(a[i] - b[i]) > 24;
        return 100.0 * static_cast<double>(n) / static_cast<double>(a.size());
    };
    std::printf("heading samples: low/middle %.1f%%, middle/high %.1f%% of values differ\n", differs(samples[0], samples[1]),
                differs(samples[1], samples[2]));
    EXPECT_GT(differs(samples[0], samples[1]), 20.0);
    EXPECT_GT(differs(samples[1], samples[2]), 20.0);
}

// colour2 lightens what colour1 gives: with both driven, colour2's ramp shows the mix the picture shows,
// in three rows (colour1 low, middle, high), not colour1's low end alone; --describe says mixed_with.
TEST(PlotOverlay, ASecondColoursRampShowsItMixedWithTheFirst) {
    Plot p({"x=Power (kW)", "y=Consumption", "z=Weight", "colour1=Price", "colour2=Weight"}, "cross");
    GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
    const FrameList f = frameOf(p.scene, res, frameCamera(Camera{}, p.scene, kW, kH));
    const PlacedLegend* c1 = nullptr;
    const PlacedLegend* c2 = nullptr;
    for (const PlacedLegend& e : f.layout.entries) {
        if (e.feature == Feature::Colour1) c1 = &e;
        if (e.feature == Feature::Colour2) c2 = &e;
    }
    ASSERT_TRUE(c1 && c2);
    EXPECT_EQ(c1->mixedWith, "");
    EXPECT_EQ(c2->mixedWith, "colour1");
    ASSERT_FALSE(c2->ticks.empty());
    CpuTarget target(kW, kH);
    draw(f, target);
    const RgbaImage img = target.image();
    // the ramp's rows at its low end: colour1 low, middle and high, each as the palette mixes them
    const int band = std::max(6, overlayTextPixels(kH) * 3 / 4);
    const int x = c2->x + 2, yMid = static_cast<int>(c2->ticks.front().px.y);
    const ColourSettings& cs = p.scene.prefs.colours;
    for (int k = 0; k < 3; ++k) {
        const int y = yMid + (k - 1) * band;
        const Rgb want = legend::mixedColour(*p.scene.type, cs, Feature::Colour2, (2.0f + 0.5f) / static_cast<float>(c2->width), 0.5f * static_cast<float>(k));
        const std::uint8_t* px = &img.pixels[(static_cast<std::size_t>(y) * kW + x) * 4];
        EXPECT_NEAR(px[0], want.r * 255.0f, 3.0f) << "row " << k;
        EXPECT_NEAR(px[1], want.g * 255.0f, 3.0f) << "row " << k;
        EXPECT_NEAR(px[2], want.b * 255.0f, 3.0f) << "row " << k;
    }
    const std::uint8_t* top = &img.pixels[(static_cast<std::size_t>(yMid - band) * kW + x) * 4];
    const std::uint8_t* bottom = &img.pixels[(static_cast<std::size_t>(yMid + band) * kW + x) * 4];
    EXPECT_GT(std::abs(top[0] - bottom[0]) + std::abs(top[1] - bottom[1]) + std::abs(top[2] - bottom[2]), 60) << "the rows differ as colour1 does";
}

// A nominal colour lists up to 24 categories by name, in two columns beyond 12, before "N more"; each
// swatch inside the legend's column and none on another (a 12-category legend showed 9 and "3 more").
TEST(PlotOverlay, ALegendListsUpTo24CategoriesInColumns) {
    for (int n : {12, 20, 24, 30}) {
        ColumnBuilder x("x"), kind("Species");
        for (int r = 0; r < 3 * n; ++r) {
            x.addNumber(r);
            kind.addText(fmt::format("Species {:02}", r % n));
        }
        Table table("s.csv", {std::move(x).finish(), std::move(kind).finish()});
        Scene scene;
        const std::vector<std::string> map{"x=x", "colour1=Species"};
        makePlotScene(scene, applyAssignments(Mapping(*findGlyphType("cross")), table, map), table);
        GlyphResources res(scene.prefs.resolution, scene.prefs.templateLevels);
        const FrameList f = frameOf(scene, res, frameCamera(Camera{}, scene, kW, kH));
        const auto it = std::find_if(f.layout.entries.begin(), f.layout.entries.end(), [](const PlacedLegend& e) { return e.kind == "swatches"; });
        ASSERT_NE(it, f.layout.entries.end()) << n;
        const std::size_t listed = std::min(n, 24) - (n > 24 ? 1 : 0);
        EXPECT_EQ(it->ticks.size(), listed) << n;
        EXPECT_EQ(it->hiddenCategories, static_cast<std::size_t>(n) - listed) << n;
        for (std::size_t a = 0; a < it->ticks.size(); ++a) {
            const PlacedTick& t = it->ticks[a];
            EXPECT_EQ(t.label, fmt::format("Species {:02}", a)) << "in order, by name";
            EXPECT_TRUE(t.px.x >= it->x && t.px.x <= it->x + it->width && t.px.y >= it->y && t.px.y <= it->y + it->height)
                << n << ": " << t.label << " outside its entry";
            for (std::size_t b = 0; b < a; ++b)
                EXPECT_FALSE(std::abs(t.px.x - it->ticks[b].px.x) < 4 && std::abs(t.px.y - it->ticks[b].px.y) < 4) << t.label << " on " << it->ticks[b].label;
        }
        EXPECT_LE(it->y + it->height, kH) << n;
    }
}

// The legend never covers a glyph: zoomed in, glyphs reach the legend's column, and there nothing of
// them is drawn (the picture there is the overlay's alone) nor picked; left of it they are drawn.
TEST(PlotOverlay, TheLegendNeverCoversAGlyph) {
    Plot p(kMap);
    GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
    Camera cam = frameCamera(Camera{}, p.scene, kW, kH);
    cam.zoom *= 2.5f;
    cam.target -= 0.5f * cam.right();  // the plot moved right, under where the legend is
    const int right = glyphAreaRight(p.scene, kW, kH);
    ASSERT_LT(right, kW - 60) << "a legend column";
    auto picture = [&](std::optional<int> glyphRight, bool glyphs) {
        FrameList f = buildFrameList(p.scene, cam, res, kW, kH, {.glyphRight = glyphRight});
        if (!glyphs) f.items.clear();
        CpuTarget target;
        RgbaImage image;
        draw(f, target, image);
        return std::pair{image, f.layout.legendX};
    };
    const auto [cut, legendX] = picture(std::nullopt, true);
    const RgbaImage overlayOnly = picture(std::nullopt, false).first, uncut = picture(kW, true).first;
    EXPECT_LT(right, legendX);
    auto differing = [&](const RgbaImage& a, const RgbaImage& b, int x0, int x1) {
        int n = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = x0; x < x1; ++x) n += !std::equal(a.at(x, y), a.at(x, y) + 4, b.at(x, y));
        return n;
    };
    EXPECT_EQ(differing(cut, overlayOnly, right, kW), 0) << "nothing of a glyph in the legend's column";
    EXPECT_GT(differing(uncut, overlayOnly, right, kW), 200) << "zoomed in, glyphs reach the legend's column (the case the cut is for)";
    EXPECT_GT(differing(cut, overlayOnly, 0, right), 300) << "glyphs drawn left of it";
    // a pixel where an uncut picture shows a glyph in the legend's column: nothing is picked there
    int tried = 0;
    for (int y = 0; y < kH && tried < 20; y += 3)
        for (int x = right; x < kW && tried < 20; x += 3)
            if (!std::equal(uncut.at(x, y), uncut.at(x, y) + 4, overlayOnly.at(x, y))) {
                ++tried;
                EXPECT_FALSE(pick(p.scene, cam, res, x + 0.5f, y + 0.5f, kW, kH)) << x << "," << y;
            }
    EXPECT_GT(tried, 0);
}

// A sample legend's labels never run into each other (the size legend of the car plot at 640x480
// read "47,00090,750": the middle label and the last, pushed left of the column's edge, touched).
TEST(PlotOverlay, SampleLabelsLeaveRoomBetweenThem) {
    for (const int width : {640, 480, 1280}) {
        Plot p(kMap);
        GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
        const FrameList f = buildFrameList(p.scene, frameCamera(Camera{}, p.scene, width, kH), res, width, kH);
        int checked = 0;
        for (const PlacedLegend& e : f.layout.entries) {
            if (e.kind != "samples") continue;
            for (std::size_t i = 0; i < e.ticks.size(); ++i) {
                const PlacedTick& a = e.ticks[i];
                ASSERT_GT(a.labelWidth, 0) << e.title;
                EXPECT_GE(a.labelPx.x - 0.5f * a.labelWidth, e.x - 0.5f) << e.title;
                EXPECT_LE(a.labelPx.x + 0.5f * a.labelWidth, e.x + e.width + 0.5f) << e.title;
                if (i + 1 < e.ticks.size()) {
                    const PlacedTick& b = e.ticks[i + 1];
                    EXPECT_GE((b.labelPx.x - 0.5f * b.labelWidth) - (a.labelPx.x + 0.5f * a.labelWidth), 2.0f)
                        << width << ": " << e.title << ": " << a.label << " runs into " << b.label;
                    ++checked;
                }
            }
        }
        EXPECT_GE(checked, 4) << "size and shape, three samples each";
    }
}

// A selection in the viewer changes the highlight alone: the scene's marks, the legend's account and
// the labels made again without making the glyphs again are what making the scene gives.
TEST(PlotScene, RehighlightingGivesWhatMakingTheSceneAgainGives) {
    const Table table = test::carTable();
    const Mapping m = applyAssignments(Mapping(*findGlyphType("diamond")), table, kMap);
    std::vector<std::uint8_t> mask(table.rows(), 0);
    mask[1] = mask[3] = mask[6] = 1;
    const std::optional<std::size_t> make = table.find("Make");
    Scene made, again;
    makePlotScene(made, m, table, {.missing = MissingMode::Default, .highlight = mask, .highlightText = "three", .labelColumn = make});
    makePlotScene(again, m, table, {.missing = MissingMode::Default, .labelColumn = make});
    const std::vector<GlyphInstance> glyphs = again.glyphs;
    ASSERT_TRUE(rehighlightPlotScene(again, table, {.highlight = mask, .highlightText = "three", .labelColumn = make}));
    EXPECT_EQ(again.marks, made.marks);
    EXPECT_EQ(again.guides->records.highlight, "three");
    EXPECT_EQ(again.guides->records.highlighted, made.guides->records.highlighted);
    EXPECT_EQ(again.guides->labels, made.guides->labels);
    EXPECT_EQ(again.glyphs.size(), glyphs.size());
    std::size_t defaulted = 0;
    for (std::uint8_t k : made.marks) defaulted += (k & kMarkDefaulted) != 0;
    ASSERT_GT(defaulted, 0u) << "missing values at a default: their marks stay";
    // the highlight taken away: no glyph highlighted or dimmed, the defaulted marks kept, every label back
    ASSERT_TRUE(rehighlightPlotScene(again, table, {.labelColumn = make}));
    Scene plain;
    makePlotScene(plain, m, table, {.missing = MissingMode::Default, .labelColumn = make});
    for (std::size_t g = 0; g < again.marks.size(); ++g) EXPECT_EQ(again.marks[g], plain.marks.empty() ? 0 : plain.marks[g]) << g;
    EXPECT_EQ(again.guides->records.highlight, "");
    EXPECT_EQ(again.guides->labels, plain.guides->labels);
    // cluster glyphs: made again instead
    const ClusterSpec spec = parseClusterSpec("k-means:2");
    Scene clustered;
    makePlotScene(clustered, m, table, {.missing = MissingMode::Default, .cluster = &spec});
    EXPECT_FALSE(rehighlightPlotScene(clustered, table, {.highlight = mask}));
}

TEST(Text, FreeTypeRastersTextAndCutsItShort) {
    const Font& font = Font::standard();
    const AlphaBitmap a = font.render("Power (kW)", 12);
    EXPECT_GT(a.width, 40);
    EXPECT_EQ(a.height, font.ascent(12) + font.descent(12));
    EXPECT_GT(*std::max_element(a.alpha.begin(), a.alpha.end()), 200);
    EXPECT_EQ(a.width, font.width("Power (kW)", 12));
    EXPECT_LT(font.width("Engine_di", 12), font.width("Engine_displacement", 12));
    const std::string cut = fitText(font, "Engine_displacement", 12, 60);
    EXPECT_LE(font.width(cut, 12), 60);
    EXPECT_EQ(cut.substr(cut.size() - 3), "\u2026");
    EXPECT_EQ(decodeUtf8("a\u00e9\u2026\xff"), (std::vector<char32_t>{U'a', U'\u00e9', U'\u2026', U'\uFFFD'}));
}

// Cutting a label measures what it shows, once: a label of a megabyte costs what 60 pixels of it cost.
// (Cutting one code point at a time and measuring each try took 7 s for 10 KB, minutes for 40 KB.)
TEST(Text, FittingMeasuresOnlyThePartShownAndEachCodePointOnce) {
    const Font& font = Font::standard();
    const std::string label(1u << 20, 'W');
    const std::size_t before = font.measuredCodePoints();
    const std::string cut = fitText(font, label, 12, 60);
    const std::size_t measured = font.measuredCodePoints() - before;
    const int wide = font.width("W", 12);
    ASSERT_GT(wide, 0);
    // the code points that fit, the one that does not, and no second pass
    EXPECT_LE(measured, static_cast<std::size_t>(60 / wide + 2)) << measured << " code points measured";
    EXPECT_LE(font.width(cut, 12), 60);
    EXPECT_EQ(cut, std::string(cut.size() - 3, 'W') + "\u2026");
    // the longest start that fits: one more W and the ellipsis would not
    EXPECT_GT(font.width(std::string(cut.size() - 2, 'W') + "\u2026", 12), 60);
    // a text that fits comes back whole; an invalid byte as U+FFFD, as drawn
    EXPECT_EQ(fitText(font, "Price", 12, 200), "Price");
    EXPECT_EQ(fitText(font, "a\xff", 12, 200), "a\uFFFD");
    // no room even for the ellipsis: the ellipsis alone
    EXPECT_EQ(fitText(font, label, 12, 1), "\u2026");
}

}  // namespace
}  // namespace vol
