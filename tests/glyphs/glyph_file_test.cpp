// Glyph types from JSON files (glyph_file.h): the two example files, voxel checks that pin their
// shapes, materials and combinators, and the position (line, column, field) of every kind of error.
#include <gmock/gmock.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "vol/base/error.h"
#include "vol/glyphs/file_glyph.h"
#include "vol/glyphs/glyph_file.h"
#include "vol/base/json_document.h"
#include "support/paths.h"

using ::testing::HasSubstr;
using vol::Feature;
using vol::FileGlyph;
using vol::LabelVolume;

namespace {

std::string examplePath(const std::string& name) { return vol::test::sourceDir() + "/glyphs/" + name; }

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

FileGlyph parse(const std::string& text) { return FileGlyph(vol::parseGlyphFile(text, "test.json")); }
FileGlyph example(const std::string& name) { return FileGlyph(vol::parseGlyphFile(readText(examplePath(name)), name)); }

// A glyph of one material whose solid is `solid` (JSON text).
std::string oneSolid(const std::string& solid) {
    return R"({"name": "t", "materials": [{"name": "m", "colour": ["colour1", "colour2"], "solid": )" + solid + "}]}";
}

std::string errorOf(const std::string& text) {
    try {
        vol::parseGlyphFile(text, "bad.json");
    } catch (const vol::InputError& e) {
        return e.what();
    }
    return "(no error)";
}

LabelVolume flipB(const LabelVolume& v) {
    const int d = v.dim();
    LabelVolume f(d);
    for (int k = 0; k < d; ++k)
        for (int j = 0; j < d; ++j)
            for (int i = 0; i < d; ++i) f.set(i, d - 1 - j, k, v.at(i, j, k));
    return f;
}

}  // namespace

TEST(GlyphFile, ParsesTheExamples) {
    const FileGlyph sq = example("superquadric.json");
    EXPECT_EQ(sq.name(), "superquadric");
    ASSERT_EQ(sq.materials().size(), 1u);
    EXPECT_EQ(sq.materials()[0], "body");
    EXPECT_EQ(sq.symmetry(), vol::Symmetry::None);
    EXPECT_TRUE(sq.accepts(Feature::Shape));
    EXPECT_FALSE(sq.accepts(Feature::SandHeight));
    EXPECT_TRUE(sq.accepts(Feature::Colour1));
    EXPECT_FALSE(sq.accepts(Feature::HeadColour1));
    EXPECT_FALSE(sq.sampledFromFormula());  // its near glyphs are drawn from voxels

    const FileGlyph arrow = example("arrow.json");
    EXPECT_EQ(arrow.name(), "arrow");
    ASSERT_EQ(arrow.materials().size(), 2u);
    EXPECT_EQ(arrow.materials()[0], "shaft");
    EXPECT_EQ(arrow.materials()[1], "head");
    for (Feature f : {Feature::X, Feature::Size, Feature::Spin, Feature::Shape, Feature::Colour1, Feature::Colour2, Feature::HeadColour1,
                      Feature::HeadColour2, Feature::Transparency, Feature::Texture, Feature::TextureOrientation, Feature::Specular, Feature::Sound})
        EXPECT_TRUE(arrow.accepts(f)) << vol::featureName(f);
    EXPECT_FALSE(arrow.accepts(Feature::SandHeight));
    EXPECT_FALSE(arrow.accepts(Feature::FootColour1));
    EXPECT_EQ(arrow.defaultValue(Feature::HeadColour1), 0.5f);
}

TEST(GlyphFile, ConstantShapeHasNoShapeFeature) {
    const FileGlyph g = parse(oneSolid(R"({"type": "box", "radii": [0.5, 0.5, 0.5]})"));
    EXPECT_FALSE(g.accepts(Feature::Shape));
    EXPECT_EQ(g.shapeOf(vol::FeatureValues{}), vol::ShapeParams{});
}

// With both exponents 1, Barr's superquadric is the ellipsoid (a/ra)^2 + (b/rb)^2 + (c/rc)^2 <= 1.
TEST(GlyphFile, SuperquadricWithExponentOneIsTheEllipsoid) {
    const FileGlyph g = parse(oneSolid(R"({"type": "superquadric", "radii": [0.8, 0.5, 0.6], "centre": [0.1, -0.2, 0],
                                           "exponents": [1, 1]})"));
    for (int d : {15, 32}) {
        const LabelVolume v = g.voxelize({}, d);
        std::size_t inside = 0;
        for (int k = 0; k < d; ++k)
            for (int j = 0; j < d; ++j)
                for (int i = 0; i < d; ++i) {
                    const double u = (vol::voxelCentre(i, d) - 0.1) * (1.0 / 0.8), w = vol::voxelCentre(k, d) * (1.0 / 0.6),
                                 t = (vol::voxelCentre(j, d) + 0.2) * (1.0 / 0.5);
                    const bool expected = (u * u + w * w) + t * t <= 1.0;
                    inside += expected;
                    ASSERT_EQ(v.at(i, j, k), expected ? 1 : 0) << d << ": (" << i << "," << j << "," << k << ")";
                }
        // and about the ellipsoid's volume, 4/3 pi ra rb rc of the cube's 8
        EXPECT_NEAR(static_cast<double>(inside) / v.voxelCount(), 4.0 / 3.0 * M_PI * 0.8 * 0.5 * 0.6 / 8.0, 0.02) << d;
    }
}

// Shape drives the exponents from 0.25 (cube-like) to 3 (star-like).
TEST(GlyphFile, SuperquadricShapeGoesFromCubeToStar) {
    const FileGlyph g = example("superquadric.json");
    const int d = 32;
    const LabelVolume cube = g.voxelize({.shape = 0.0f}, d), star = g.voxelize({.shape = 1.0f}, d);
    const LabelVolume sphere = parse(oneSolid(R"({"type": "superquadric", "radii": [0.9, 0.9, 0.9], "exponents": [1, 1]})")).voxelize({}, d);
    EXPECT_GT(cube.count(1), sphere.count(1));
    EXPECT_LT(star.count(1), sphere.count(1) / 3);
    // near a corner of the cube: inside the cube-like glyph, outside the sphere and the star
    EXPECT_EQ(cube.sampleNearest(0.8f, 0.8f, 0.8f), 1);
    EXPECT_EQ(sphere.sampleNearest(0.8f, 0.8f, 0.8f), 0);
    EXPECT_EQ(star.sampleNearest(0.8f, 0.8f, 0.8f), 0);
    // the star keeps its points along the axes
    EXPECT_EQ(star.sampleNearest(0.5f, 0.0f, 0.0f), 1);
    EXPECT_EQ(star.sampleNearest(0.0f, 0.5f, 0.0f), 1);
    EXPECT_EQ(star.sampleNearest(0.4f, 0.4f, 0.0f), 0);
}

TEST(GlyphFile, ArrowHeadLiesAboveTheCentreAndTheArrowIsNotMirrorSymmetric) {
    const FileGlyph g = example("arrow.json");
    for (float shape : {0.0f, 0.5f, 1.0f}) {
        const int d = 32;
        const LabelVolume v = g.voxelize({.shape = shape}, d);
        ASSERT_GT(v.count(1), 0u);
        ASSERT_GT(v.count(2), 0u);
        for (int k = 0; k < d; ++k)
            for (int j = 0; j < d; ++j)
                for (int i = 0; i < d; ++i)
                    if (v.at(i, j, k) == 2) {
                        ASSERT_GT(vol::voxelCentre(j, d), 0.0) << shape << ": head voxel at row " << j;
                    }
        EXPECT_EQ(v.sampleNearest(0.0f, -0.8f, 0.0f), 1) << shape;  // shaft below
        EXPECT_EQ(v.sampleNearest(0.0f, 0.8f, 0.0f), 2) << shape;   // near the tip: head
        EXPECT_EQ(v.sampleNearest(0.0f, 0.99f, 0.0f), 0) << shape;
        EXPECT_NE(flipB(v), v) << shape;
    }
}

TEST(GlyphFile, ShapeFeatureChangesTheVoxels) {
    for (const char* name : {"arrow.json", "superquadric.json"}) {
        const FileGlyph g = example(name);
        const LabelVolume a = g.voxelize({.shape = 0.0f}, 24), b = g.voxelize({.shape = 0.5f}, 24), c = g.voxelize({.shape = 1.0f}, 24);
        EXPECT_NE(a, b) << name;
        EXPECT_NE(b, c) << name;
        EXPECT_EQ(g.voxelize({.shape = 0.5f, .sand = 0.9f}, 24), b) << name << ": sand_height is not used";
    }
    // the arrow's head grows longer and wider with shape
    const FileGlyph arrow = example("arrow.json");
    EXPECT_GT(arrow.voxelize({.shape = 1.0f}, 32).count(2), 2 * arrow.voxelize({.shape = 0.0f}, 32).count(2));
}

TEST(GlyphFile, SandHeightDrivesWhatNamesIt) {
    const FileGlyph g = parse(oneSolid(R"({"type": "box", "radii": [0.5, {"from": 0.1, "to": 0.9, "by": "sand_height"}, 0.5]})"));
    EXPECT_TRUE(g.accepts(Feature::SandHeight));
    EXPECT_FALSE(g.accepts(Feature::Shape));
    EXPECT_LT(g.voxelize({.sand = 0.0f}, 16).count(1), g.voxelize({.sand = 1.0f}, 16).count(1));
}

TEST(GlyphFile, LaterMaterialsWinAndPalettesFollowTheirColourSources) {
    const FileGlyph g = parse(R"({"name": "two", "materials": [
        {"name": "big", "colour": ["foot_colour1", "foot_colour2"], "solid": {"type": "box", "radii": [0.8, 0.8, 0.8]}},
        {"name": "small", "colour": [1, 0, 0.5], "opacity": 0.5, "textured": false, "solid": {"type": "box", "radii": [0.3, 0.3, 0.3]}}]})");
    const LabelVolume v = g.voxelize({}, 16);
    EXPECT_EQ(v.sampleNearest(0, 0, 0), 2);
    EXPECT_EQ(v.sampleNearest(0.6f, 0, 0), 1);
    EXPECT_EQ(v.sampleNearest(0.9f, 0, 0), 0);
    EXPECT_TRUE(g.textured(1));
    EXPECT_FALSE(g.textured(2));
    vol::FeatureValues values{};
    values[vol::index(Feature::FootColour1)] = 1.0f;
    values[vol::index(Feature::Transparency)] = 0.0f;
    const vol::ColourSettings settings;
    const vol::Palette p = g.palette(values, settings);
    const vol::Rgb foot = vol::partColour(Feature::FootColour1, Feature::FootColour2, values, settings);
    EXPECT_EQ(p[1], (vol::Rgba{foot.r, foot.g, foot.b, 1.0f}));
    EXPECT_EQ(p[2], (vol::Rgba{1.0f, 0.0f, 0.5f, 0.5f}));
    EXPECT_EQ(p[0].a, 0.0f);
}

TEST(GlyphFile, CombinatorsAndRevolution) {
    // a unit box minus a ball, intersected with the half b >= 0
    const FileGlyph g = parse(oneSolid(R"({"type": "intersection", "of": [
        {"type": "difference", "of": [{"type": "box", "radii": [0.9, 0.9, 0.9]}, {"type": "superquadric", "radii": [0.5, 0.5, 0.5], "exponents": [1, 1]}]},
        {"type": "box", "radii": [1, 0.5, 1], "centre": [0, 0.5, 0]}]})"));
    const LabelVolume v = g.voxelize({}, 20);
    EXPECT_EQ(v.sampleNearest(0.0f, 0.2f, 0.0f), 0);   // in the ball
    EXPECT_EQ(v.sampleNearest(0.8f, 0.2f, 0.8f), 1);   // box corner, upper half
    EXPECT_EQ(v.sampleNearest(0.8f, -0.2f, 0.8f), 0);  // lower half
    // a cone of revolution: radius 1 - b over b in [0, 1]
    const FileGlyph cone = parse(oneSolid(R"({"type": "union", "of": [{"type": "revolution", "profile": [[0, 1], [1, 0]]}]})"));
    const LabelVolume c = cone.voxelize({}, 20);
    EXPECT_EQ(c.sampleNearest(0.0f, 0.05f, 0.8f), 1);
    EXPECT_EQ(c.sampleNearest(0.0f, 0.55f, 0.6f), 0);
    EXPECT_EQ(c.sampleNearest(0.3f, 0.55f, 0.0f), 1);
    EXPECT_EQ(c.sampleNearest(0.0f, -0.05f, 0.0f), 0);
}

TEST(JsonPositions, LineAndColumnOfAnOffset) {
    const std::string text = "{\n  \"a\": [1,\n    2]}";
    EXPECT_EQ(vol::lineColumnAt(text, 0).line, 1u);
    EXPECT_EQ(vol::lineColumnAt(text, 4).line, 2u);
    EXPECT_EQ(vol::lineColumnAt(text, 4).column, 3u);
    std::size_t duplicate = 0;
    const vol::JsonPosition p = vol::scanJsonPositions(text, duplicate);
    EXPECT_EQ(duplicate, std::string::npos);
    ASSERT_NE(p.member("a"), nullptr);
    ASSERT_EQ(p.member("a")->children.size(), 2u);
    const vol::LineColumn two = vol::lineColumnAt(text, p.member("a")->children[1].offset);
    EXPECT_EQ(two.line, 3u);
    EXPECT_EQ(two.column, 5u);
    EXPECT_EQ(vol::findNestingBeyond("[[[\"[[[[\"]]]", 3), std::string::npos);
    EXPECT_EQ(vol::findNestingBeyond("[[[[]]]]", 3), 3u);
}

// Every error names the file, the line and column, the field and what was expected.
struct BadFile {
    std::string text;
    std::string expected;  // a substring of the message
};

TEST(GlyphFile, ErrorsNameLineColumnAndField) {
    const std::string head = "{\"name\": \"t\",\n \"materials\": [\n  {\"name\": \"m\", \"colour\": [\"colour1\", \"colour2\"],\n   \"solid\": ";
    const std::string tail = "}]}";
    const std::vector<BadFile> bad = {
        {"{\"name\": \"t\",\n \"materials\": [\n  {\"name\" \"m\"}]}", "bad.json:3: column 13: not valid JSON: syntax error while parsing object separator"},
        {"{\"name\": \"t\",\n \"materials\": []\n", "bad.json:3: column 1: not valid JSON:"},
        {head + "{\"type\": \"teapot\"}" + tail, "bad.json:4: column 22: materials[0].solid.type: unknown solid type \"teapot\""},
        {head + "{\"type\": \"box\"}" + tail, "bad.json:4: column 13: materials[0].solid: missing \"radii\""},
        {head + "{\"type\": \"superquadric\", \"radii\": [1, 1, 1],\n    \"exponents\": [1, 0]}" + tail,
         "bad.json:5: column 22: materials[0].solid.exponents[1]: expected an exponent in [0.05, 10] (> 0; 1 is an ellipsoid), got 0"},
        {head + "{\"type\": \"superquadric\", \"radii\": [1, 1, 1],\n    \"exponents\": [{\"from\": 1, \"to\": -2, \"by\": \"shape\"}, 1]}" + tail,
         "bad.json:5: column 37: materials[0].solid.exponents[0].to: expected an exponent"},
        {head + "{\"type\": \"box\", \"radii\": [1, 1e300, 1]}" + tail, "bad.json:4: column 42: materials[0].solid.radii[1]: expected a positive number (1e-6 to 10), got 1e+300"},
        {head + "{\"type\": \"box\", \"radii\": [1, 1, 1e400]}" + tail, "bad.json:4: column 45: not valid JSON: number overflow parsing '1e400'"},
        {head + "{\"type\": \"box\", \"radii\": [1, -0.5, 1]}" + tail, "bad.json:4: column 42: materials[0].solid.radii[1]: expected a positive number (1e-6 to 10), got -0.5"},
        {head + "{\"type\": \"box\", \"radii\": [1, 1e-320, 1]}" + tail, "materials[0].solid.radii[1]: expected a positive number (1e-6 to 10), got 1e-320"},
        {head + "{\"type\": \"box\", \"radii\": [1, 1]}" + tail, "bad.json:4: column 38: materials[0].solid.radii: expected an array of 3 numbers"},
        {head + "{\"type\": \"box\", \"radii\": [1, 1, 1], \"size\": 2}" + tail, "bad.json:4: column 49: materials[0].solid: unknown key \"size\""},
        {head + "{\"type\": \"box\", \"radii\": [1, 1, 1], \"type\": \"box\"}" + tail, "bad.json:4: column 49: key \"type\" appears twice"},
        {head + "{\"type\": \"box\", \"radii\": [1, 1, {\"from\": 0.5, \"to\": 1, \"by\": \"size\"}]}" + tail,
         "materials[0].solid.radii[2].by: expected \"shape\" or \"sand_height\""},
        {head + "{\"type\": \"revolution\", \"profile\": [[0, 1],\n [-0.5, 1]]}" + tail, "bad.json:5: column 3: materials[0].solid.profile[1][0]: expected b at least"},
        {head + "{\"type\": \"revolution\", \"profile\": [[0, 1]]}" + tail, "bad.json:4: column 47: materials[0].solid.profile: expected an array of 2 to 64"},
        {"{\"name\": \"t\",\n \"materials\": [{\"name\": \"m\", \"colour\": [\"colour1\", \"size\"], \"solid\": {}}]}",
         "bad.json:2: column 52: materials[0].colour[1]: expected a colour feature"},
        {"{\"name\": \"t\",\n \"materials\": [{\"name\": \"m\", \"colour\": [\"colour1\", \"colour2\"]}]}", "bad.json:2: column 16: materials[0]: missing \"solid\""},
        {"{\"name\": \"no spaces\", \"materials\": []}", "bad.json:1: column 10: name: expected a name of 1 to 40 letters"},
        {"[1, 2]", "bad.json:1: column 1: expected a glyph"},
        {"{\"name\": \"t\", \"materials\": [], \"extra\": 1}", "bad.json:1: column 32: unknown key \"extra\""},
        {"{\"name\": \"t\",\n \"materials\": []}", "bad.json:2: column 15: materials: expected an array of 1 to 7 materials"},
    };
    for (const BadFile& b : bad) EXPECT_THAT(errorOf(b.text), HasSubstr(b.expected)) << b.text;
}

TEST(GlyphFile, TooManyMaterialsForThePalette) {
    std::string text = "{\"name\": \"t\", \"materials\": [\n";
    for (int m = 0; m < 8; ++m)
        text += fmt::format("{}{{\"name\": \"m{}\", \"colour\": [1, 1, 1], \"solid\": {{\"type\": \"box\", \"radii\": [1, 1, 1]}}}}\n", m ? "," : "", m);
    text += "]}";
    EXPECT_THAT(errorOf(text), HasSubstr("bad.json:1: column 28: materials: expected an array of 1 to 7 materials (the palette's size), got an array of 8"));
}

TEST(GlyphFile, NestingAndSizeAreBounded) {
    // solids nested 33 deep: each level on its own line, so the line names the 33rd
    std::string solid = "{\"type\": \"box\", \"radii\": [1, 1, 1]}";
    for (int n = 0; n < 32; ++n) solid = "{\"type\": \"union\", \"of\": [\n" + solid + "]}";
    EXPECT_THAT(errorOf(oneSolid(solid)), HasSubstr("bad.json:33: column 1: materials[0].solid.of[0]"));
    EXPECT_THAT(errorOf(oneSolid(solid)), HasSubstr("solids nested deeper than 32"));
    // JSON nested beyond any solid: refused before it is parsed, at the bracket that goes too deep
    const std::string deep = "{\"name\": \"t\",\n \"x\": " + std::string(200, '[') + std::string(200, ']') + "}";
    EXPECT_THAT(errorOf(deep), HasSubstr("bad.json:2: column 106: JSON nested deeper than 100 levels"));
    // 65 solids in a union
    std::string many = "{\"type\": \"union\", \"of\": [";
    for (int n = 0; n < 64; ++n) many += std::string(n ? "," : "") + "{\"type\": \"box\", \"radii\": [1, 1, 1]}";
    many += "]}";
    EXPECT_THAT(errorOf(oneSolid(many)), HasSubstr("more than 64 solids"));
    // a huge text
    EXPECT_THAT(errorOf(std::string(vol::kMaxGlyphFileBytes + 1, ' ')), HasSubstr("at most 262144 bytes"));
}

TEST(GlyphFile, LoadRegistersOnceAndRefusesClashes) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("vol-glyph-file-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    auto write = [&](const std::string& name, const std::string& text) {
        std::ofstream(dir / name) << text;
        return (dir / name).string();
    };
    const std::string a = write("mine.json", "{\"name\": \"mine-test\", \"materials\": [{\"name\": \"m\", \"colour\": [1, 1, 1],\n"
                                             " \"solid\": {\"type\": \"box\", \"radii\": [0.5, 0.5, 0.5]}}]}");
    const vol::GlyphType& t = vol::loadGlyphFile(a);
    EXPECT_EQ(vol::findGlyphType("mine-test"), &t);
    EXPECT_THAT(vol::glyphTypeNames(), HasSubstr("hourglass, "));
    EXPECT_THAT(vol::glyphTypeNames(), HasSubstr("mine-test"));
    EXPECT_EQ(vol::glyphTypes().back(), &t);
    EXPECT_EQ(t.voxelize({}, 8).count(1), 64u);
    try {
        vol::loadGlyphFile(write("again.json", readText(a)));
        ADD_FAILURE() << "a second type of the same name was accepted";
    } catch (const vol::InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("again.json:1: column 10: name: glyph type \"mine-test\" is defined already, by "));
        EXPECT_THAT(e.what(), HasSubstr("mine.json"));
    }
    try {
        vol::loadGlyphFile(write("cross.json", "{\"name\": \"cross\", \"materials\": [{\"name\": \"m\", \"colour\": [1, 1, 1], \"solid\": "
                                               "{\"type\": \"box\", \"radii\": [0.5, 0.5, 0.5]}}]}"));
        ADD_FAILURE() << "a type named as a built-in one was accepted";
    } catch (const vol::InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("cross.json:1: column 10: name: glyph type \"cross\" is defined already, a built-in type"));
    }
    try {
        vol::loadGlyphFile(dir.string());
        ADD_FAILURE() << "a directory was read";
    } catch (const vol::InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("is a directory, expected a glyph file"));
    }
    std::filesystem::remove_all(dir);
}

// The README's example ("Glyphs of your own", the first json block) is a valid glyph file.
TEST(GlyphFile, ReadmeExampleParses) {
    const std::string readme = readText(vol::test::sourceDir() + "/README.md");
    const std::size_t section = readme.find("### Glyphs of your own");
    ASSERT_NE(section, std::string::npos);
    const std::size_t begin = readme.find("```json\n", section);
    ASSERT_NE(begin, std::string::npos);
    const std::size_t end = readme.find("```", begin + 8);
    ASSERT_NE(end, std::string::npos);
    const FileGlyph g = parse(readme.substr(begin + 8, end - begin - 8));
    EXPECT_EQ(g.name(), "arrow");
    EXPECT_EQ(g.maxLabel(), 2);
    EXPECT_EQ(g.voxelize({.shape = 0.3f}, 24), example("arrow.json").voxelize({.shape = 0.3f}, 24));
}
