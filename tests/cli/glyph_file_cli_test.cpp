// --glyph-file through the volumetrics executable: render, volume and pick load the example glyph
// files, a mapping file may name a loaded type, and a bad file exits 2 with its line in the message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/process.h"
#include "vol/io/png.h"
#include "support/paths.h"

using ::testing::HasSubstr;
using vol::test::CliResult;
using vol::test::runCli;

namespace {

std::string examplePath(const std::string& name) { return vol::test::sourceDir() + "/glyphs/" + name; }

// Pixels brighter than the black background (the glyphs and the grid).
std::size_t litPixels(const vol::RgbaImage& image) {
    std::size_t n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            n += p[0] + p[1] + p[2] > 60;
        }
    return n;
}

class GlyphFileCli : public ::testing::Test {
protected:
    vol::test::TempDir dir_{"glyph-file-cli"};
};

}  // namespace

TEST_F(GlyphFileCli, RenderDrawsTheArrow) {
    const std::string out = dir_ / "arrow.png";
    const CliResult r = runCli({"render", "--glyph-file", examplePath("arrow.json"), "--glyph", "arrow", "-n", "60", "--no-legend", "-o", out});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const vol::RgbaImage image = vol::readPng(out);
    EXPECT_GT(litPixels(image), 2000u);
    // the same scene without glyphs (transparency 1 still leaves a faint glyph: compare with no file at all)
    const std::string none = dir_ / "none.png";
    const CliResult r2 = runCli({"render", "--glyph-file", examplePath("arrow.json"), "--glyph", "arrow", "-n", "60", "--no-legend",
                                 "--map", "size=0", "--map", "transparency=1", "-o", none});
    ASSERT_EQ(r2.exitCode, 0) << r2.describe();
    EXPECT_LT(litPixels(vol::readPng(none)), litPixels(image));
}

TEST_F(GlyphFileCli, SeveralFilesAndAMappingFileNamingALoadedType) {
    const std::string mapping = dir_.file("m.json", R"({"glyph": "superquadric", "features": {"shape": "X", "colour1": "Y"}})");
    const std::string out = dir_ / "sq.png";
    const CliResult r = runCli({"render", "--glyph-file", examplePath("arrow.json"), "--glyph-file", examplePath("superquadric.json"),
                                "--mapping", mapping, "-n", "40", "-o", out});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_GT(litPixels(vol::readPng(out)), 1000u);
}

TEST_F(GlyphFileCli, VolumeStatsOfAGlyphWithoutSymmetry) {
    const CliResult r = runCli({"volume", "--glyph-file", examplePath("arrow.json"), "--glyph", "arrow", "--stats", "-d", "32"});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_THAT(r.out, HasSubstr("arrow glyph, shape 0.5"));
    EXPECT_THAT(r.out, HasSubstr("shaft"));
    EXPECT_THAT(r.out, HasSubstr("head"));
    EXPECT_THAT(r.out, HasSubstr("reduced form: none (no symmetry), 32x1024"));
    EXPECT_THAT(r.out, HasSubstr("bit-exact"));
}

TEST_F(GlyphFileCli, BadFileExitsWithItsLine) {
    const std::string bad = dir_.file("bad.json", "{\"name\": \"b\",\n \"materials\": [{\"name\": \"m\", \"colour\": [1, 1, 1],\n"
                                                  "  \"solid\": {\"type\": \"cone\"}}]}\n");
    const std::string out = dir_ / "never.png";
    const CliResult r = runCli({"render", "--glyph-file", bad, "--glyph", "b", "-o", out});
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_THAT(r.err, HasSubstr("bad.json:3: column 21: materials[0].solid.type: unknown solid type \"cone\""));
    EXPECT_FALSE(std::filesystem::exists(out));
    // a directory and a missing file are refused as every other input
    EXPECT_THAT(runCli({"render", "--glyph-file", dir_.path().string(), "-o", out}).err, HasSubstr("is a directory, expected a glyph file"));
    const CliResult missing = runCli({"pick", "--glyph-file", dir_ / "nope.json", "--glyph", "arrow", "--record", "1"});
    EXPECT_EQ(missing.exitCode, 2) << missing.describe();
    EXPECT_THAT(missing.err, HasSubstr("nope.json: no such file"));
    // a second file of the same name
    const CliResult twice = runCli({"render", "--glyph-file", examplePath("arrow.json"), "--glyph-file", examplePath("arrow.json"), "-o", out});
    EXPECT_EQ(twice.exitCode, 2) << twice.describe();
    EXPECT_THAT(twice.err, HasSubstr("glyph type \"arrow\" is defined already"));
    // without the file the type is unknown
    const CliResult unknown = runCli({"render", "--glyph", "arrow", "-o", out});
    EXPECT_EQ(unknown.exitCode, 2) << unknown.describe();
    EXPECT_THAT(unknown.err, HasSubstr("unknown glyph type"));
}

// The viewer's glyph type selector lists the loaded types: a click on "arrow" switches to it.
TEST_F(GlyphFileCli, ViewerSelectorListsTheLoadedTypes) {
    const std::string script = dir_.file("s.script", "mark\nclick glyph:arrow\nexpect-mapping colour1 X\nexpect-mapping head_colour1 X\n"
                                                     "wait-hd\nexpect-view-changed\nexpect-not-blank\n");
    const CliResult r = runCli({"view", "--headless", "-n", "50", "--glyph-file", examplePath("arrow.json"), "--script", script});
    if (r.exitCode == 4) GTEST_SKIP() << "no EGL display: " << r.err;
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    // without the file there is no such button
    const CliResult without = runCli({"view", "--headless", "-n", "50", "--script", script});
    EXPECT_EQ(without.exitCode, 1) << without.describe();
    EXPECT_THAT(without.err, HasSubstr("no widget or glyph \"glyph:arrow\""));
}
