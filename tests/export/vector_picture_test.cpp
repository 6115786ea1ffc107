// SVG and PDF pictures (DESIGN 14): the overlay taken from the frame list the raster renderers draw,
// its text kept as text (SVG <text> elements, PDF text pdftotext finds), and the glyph layer: the PNG's
// pixels without the overlay, so that rsvg-convert's rendering of the SVG is the PNG wherever no line
// or text lies (tolerance below).
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "../reading/reading_test_util.h"
#include "vol/data/two_sphere.h"
#include "export/export_test_util.h"
#include "support/paths.h"
#include "support/temp_dir.h"
#include "vol/backend/backend.h"
#include "vol/export/picture_output.h"
#include "vol/io/png.h"
#include "vol/render_cpu/cpu_renderer.h"
#include "vol/scene/overlay/plot_overlay.h"
#include "vol/scene/plot_scene.h"

namespace vol {
namespace {

using test::TempDir;

constexpr int kW = 480, kH = 360;

// Where the vector picture may differ from the PNG: anti-aliased strokes instead of the raster's
// one-pixel lines, within 2 pixels of a line, and text rasterized by another engine (rsvg's Pango
// against FreeType), within 4 pixels of a sprite's box. Elsewhere only rounding: the glyph layer goes through
// premultiplied 8 bits, Cairo's straight-alpha PNG and rsvg's premultiplication again.
constexpr int kLayerTolerance = 4;     // levels per channel, away from the overlay
constexpr double kMeanTolerance = 5;   // levels, the mean over the whole picture (text included)
constexpr int kOverlayMargin = 2;      // pixels around what the overlay's lines touch
constexpr int kTextMargin = 4;         // pixels around its sprites' boxes

struct CarPlot {
    Table table = test::carTable();
    Scene scene;
    CarPlot() {
        const std::vector<std::string> map{"x=Power (kW)", "y=Consumption", "z=Weight", "colour1=Make", "size=Price", "shape=Doors"};
        makePlotScene(scene, applyAssignments(Mapping(*findGlyphType("diamond")), table, map), table);
    }
};

// 300 records of the 2sphere data as hourglasses, the seed's table H.1: glyphs enough to compare.
struct SpherePlot {
    Table table = generateTwoSphere({.records = 300, .seed = 2});
    Scene scene;
    SpherePlot() {
        const std::vector<std::string> map{"x=X", "y=Y", "z=Z", "shape=W", "sand_height=Z", "sand_colour1=X", "sand_colour2=Y", "head_colour1=X"};
        makePlotScene(scene, applyAssignments(Mapping(*findGlyphType("hourglass")), table, map), table);
    }
};

struct Drawn {
    FrameList frame;
    RgbaImage png;
};

template <class Plot>
Drawn draw(const Plot& p, GlyphResources& res, FrameBackend& backend) {
    Drawn d;
    const Camera cam = frameCamera(Camera{}, p.scene, kW, kH);
    buildFrameList(d.frame, p.scene, cam, res, kW, kH);
    d.png = backend.render(d.frame);
    return d;
}

std::unique_ptr<FrameBackend> cpuBackend() {
    std::string why;
    auto b = makeBackend("cpu", kW, kH, why);
    if (!b) ADD_FAILURE() << why;
    return b;
}

TEST(VectorOverlay, TakesTheFramesLinesAndSpritesWithTheTextTheyShow) {
    CarPlot p;
    GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
    const auto backend = cpuBackend();
    Drawn d = draw(p, res, *backend);
    const std::size_t lines = d.frame.lines.size(), sprites = d.frame.sprites.sprites.size();
    ASSERT_GT(lines, 10u);
    const VectorOverlay o = takeOverlay(d.frame);
    EXPECT_TRUE(d.frame.lines.empty());
    EXPECT_TRUE(d.frame.sprites.empty());
    EXPECT_FALSE(d.frame.items.empty()) << "the glyphs stay";
    EXPECT_EQ(o.under.size() + o.over.size(), lines);
    EXPECT_EQ(o.sprites.sprites.size(), sprites);
    std::multiset<std::string> texts;
    for (const Sprite& s : o.sprites.sprites)
        if (s.kind == SpriteKind::Text) {
            const SpriteText& t = o.sprites.texts[s.text];
            texts.insert(t.utf8);
            EXPECT_GE(t.baseline, 1);
            EXPECT_LE(t.baseline, s.height);
            EXPECT_GE(t.originX, 0);
        }
    // the layout's strings are the sprites' (one source): every tick label and legend label, every dimension
    ASSERT_EQ(d.frame.layout.axesPlaced.size(), 3u);
    for (const PlacedAxis& a : d.frame.layout.axesPlaced) {
        EXPECT_TRUE(std::any_of(texts.begin(), texts.end(), [&](const std::string& t) { return t.find(a.dimension) != std::string::npos; }))
            << a.dimension;
        for (const PlacedTick& t : a.ticks) EXPECT_GT(texts.count(t.label), 0u) << a.dimension << ": " << t.label;
    }
    for (const PlacedLegend& e : d.frame.layout.entries)
        for (const PlacedTick& t : e.ticks) EXPECT_GT(texts.count(t.label), 0u) << e.dimension << ": " << t.label;
    EXPECT_GT(texts.count("Alder"), 0u) << "a category's name in the legend";
}

// The glyph layer over black and the lines under it, then the sprites, blended as the renderers blend
// them, is the PNG: the layer holds the PNG's pixels less the overlay.
TEST(VectorPicture, TheGlyphLayerIsThePngLessItsOverlay) {
    CarPlot p;
    GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
    const auto backend = cpuBackend();
    Drawn d = draw(p, res, *backend);
    const std::vector<LineSegment> lines = d.frame.lines;
    const SpriteLayer sprites = d.frame.sprites;
    const VectorOverlay o = takeOverlay(d.frame);
    const RgbaImage layer = backend->renderLayer(d.frame);
    EXPECT_TRUE(std::any_of(layer.pixels.begin() + 3, layer.pixels.end(), [](std::uint8_t a) { return a > 0 && a < 255; }))
        << "a translucent glyph keeps its alpha";
    RgbaImage composed(kW, kH);
    for (std::size_t i = 3; i < composed.pixels.size(); i += 4) composed.pixels[i] = 255;
    drawLines(lines, d.frame.camera, composed);
    for (std::size_t i = 0; i < composed.pixels.size(); i += 4) {
        const float a = static_cast<float>(layer.pixels[i + 3]) / 255.0f;
        for (int c = 0; c < 3; ++c)
            composed.pixels[i + c] = static_cast<std::uint8_t>(std::min(255.0f, layer.pixels[i + c] + composed.pixels[i + c] * (1.0f - a) + 0.5f));
    }
    drawSprites(sprites, composed);
    int worst = 0;
    for (std::size_t i = 0; i < composed.pixels.size(); ++i)
        if (i % 4 != 3) worst = std::max(worst, std::abs(composed.pixels[i] - d.png.pixels[i]));
    EXPECT_LE(worst, 2) << "levels (8-bit rounding of the layer)";
}

// Pixels within `margin` of any a line touches, or `textMargin` of a sprite's box (rsvg places text by
// its own advances, which drift from FreeType's hinted ones along a long line).
std::vector<bool> overlayMask(const FrameList& frame, int margin, int textMargin) {
    RgbaImage m(frame.width, frame.height);
    drawLines(frame.lines, frame.camera, m);
    std::vector<bool> near(static_cast<std::size_t>(frame.width) * frame.height, false);
    auto mark = [&](int x0, int y0, int x1, int y1) {
        for (int v = std::max(0, y0); v <= std::min(frame.height - 1, y1); ++v)
            for (int u = std::max(0, x0); u <= std::min(frame.width - 1, x1); ++u) near[static_cast<std::size_t>(v) * frame.width + u] = true;
    };
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x)
            if (m.at(x, y)[3] != 0) mark(x - margin, y - margin, x + margin, y + margin);
    for (const Sprite& s : frame.sprites.sprites) mark(s.x - textMargin, s.y - textMargin, s.x + s.width - 1 + textMargin, s.y + s.height - 1 + textMargin);
    return near;
}

TEST(VectorPicture, RsvgRendersTheSvgAsThePngWhereNoLineOrTextLies) {
    if (const std::string why = formatUnavailable(PictureFormat::Svg); !why.empty()) GTEST_SKIP() << why;
    SpherePlot p;
    GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
    const auto backend = cpuBackend();
    Drawn d = draw(p, res, *backend);
    const std::vector<bool> near = overlayMask(d.frame, kOverlayMargin, kTextMargin);
    const VectorOverlay o = takeOverlay(d.frame);
    TempDir dir("svg-raster");
    PictureOutput out(dir / "cars.svg", PictureFormat::Svg, 1);
    out.addVector(0, backend->renderLayer(d.frame), o);
    const test::CliResult r = test::runTool({"rsvg-convert", "-o", dir / "cars_svg.png", dir / "cars.svg"});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const RgbaImage svg = readPng(dir / "cars_svg.png");
    ASSERT_EQ(svg.width, kW);
    ASSERT_EQ(svg.height, kH);
    int worstAway = 0;
    double sum = 0;
    std::size_t away = 0, lit = 0;
    for (std::size_t i = 0; i < near.size(); ++i) {
        int delta = 0;
        for (int c = 0; c < 3; ++c) delta = std::max(delta, std::abs(svg.pixels[4 * i + c] - d.png.pixels[4 * i + c]));
        sum += delta;
        if (near[i]) continue;
        ++away;
        worstAway = std::max(worstAway, delta);
        if (d.png.pixels[4 * i] + d.png.pixels[4 * i + 1] + d.png.pixels[4 * i + 2] > 0) ++lit;
    }
    if (const char* keep = std::getenv("VOL_TEST_KEEP")) {
        writePng(std::string(keep) + "/png.png", d.png);
        writePng(std::string(keep) + "/svg.png", svg);
        RgbaImage m(kW, kH);
        for (std::size_t i = 0; i < near.size(); ++i) m.pixels[4 * i] = near[i] ? 255 : 0, m.pixels[4 * i + 3] = 255;
        writePng(std::string(keep) + "/mask.png", m);
    }
    EXPECT_GT(lit, 2000u) << "glyph pixels away from the overlay, to compare";
    EXPECT_GT(away, near.size() / 2);
    EXPECT_LE(worstAway, kLayerTolerance) << "levels, away from the overlay";
    EXPECT_LE(sum / static_cast<double>(near.size()), kMeanTolerance) << "mean levels over the picture";
}

// End to end: render -o NAME.svg / NAME.pdf, every axis title, tick label and legend label of
// --describe found as text (SVG: a <text> element; PDF: pdftotext's output).
TEST(VectorPicture, RenderWritesAxisTitlesAndTickLabelsAsText) {
    for (const char* ext : {".svg", ".pdf"}) {
        SCOPED_TRACE(ext);
        const PictureFormat format = ext == std::string(".svg") ? PictureFormat::Svg : PictureFormat::Pdf;
        if (const std::string why = formatUnavailable(format); !why.empty()) GTEST_SKIP() << why;
        TempDir dir("vector-text");
        const std::string out = dir / (std::string("cars") + ext);
        const test::CliResult r = test::runCli({"render", "--data", test::sourceDir() + "/docs/examples/used_cars.csv", "--glyph", "diamond", "--map",
                                                "x=First registered", "--map", "y=Price (USD)", "--map", "z=Power (kW)", "--map", "colour1=Make",
                                                "--scale", "Price (USD)=log", "--width", "480", "--height", "360", "-o", out, "--describe", dir / "cars.json"});
        ASSERT_EQ(r.exitCode, 0) << r.describe();
        std::vector<std::string> texts;
        std::string all;
        if (format == PictureFormat::Svg) {
            const std::string svg = test::readFile(out);
            texts = test::svgTexts(svg);
            const test::CliResult png = test::runTool({"rsvg-convert", "-o", dir / "cars_svg.png", out});
            ASSERT_EQ(png.exitCode, 0) << png.describe();
            EXPECT_EQ(readPng(dir / "cars_svg.png").width, 480);
        } else {
            const test::CliResult pdf = test::runTool({"pdftotext", out, dir / "cars.txt"});
            ASSERT_EQ(pdf.exitCode, 0) << pdf.describe();
            all = test::readFile(dir / "cars.txt");
        }
        for (const std::string& t : texts) all += t + "\n";
        auto hasText = [&](const std::string& s) {
            return format == PictureFormat::Svg ? std::find(texts.begin(), texts.end(), s) != texts.end() : all.find(s) != std::string::npos;
        };
        const nlohmann::json d = nlohmann::json::parse(test::readFile(dir / "cars.json"));
        ASSERT_EQ(d["axes"].size(), 3u);
        std::size_t labels = 0;
        for (const auto& a : d["axes"]) {
            EXPECT_NE(all.find(a["dimension"].get<std::string>()), std::string::npos) << a["dimension"];
            for (const auto& t : a["ticks"]) {
                EXPECT_TRUE(hasText(t["label"].get<std::string>())) << t["label"];
                ++labels;
            }
        }
        for (const auto& e : d["legend"]) {
            EXPECT_NE(all.find(e["dimension"].get<std::string>()), std::string::npos) << e["dimension"];
            for (const auto& t : e["entries"]) {
                EXPECT_TRUE(hasText(t["label"].get<std::string>())) << t["label"];
                ++labels;
            }
        }
        EXPECT_GT(labels, 10u);
        EXPECT_NE(all.find("2014"), std::string::npos) << "a date tick";
    }
}

}  // namespace
}  // namespace vol
