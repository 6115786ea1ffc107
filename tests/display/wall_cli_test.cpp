// `volumetrics wall`: one PNG per wall of a configuration, of the wall's pixel size; bad
// configurations exit 2 naming the file and the field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/cli_run.h"
#include "vol/io/png.h"

using ::testing::HasSubstr;
using vol::test::runCli;
using vol::test::shellQuote;

namespace {

std::filesystem::path outDir() { return vol::test::testOutputDir("walls"); }

const std::string kCave = std::string(VOL_SOURCE_DIR) + "/docs/displays/cave3.json";

TEST(WallCli, WritesOnePicturePerWall) {
    const std::string prefix = (outDir() / "cave").string();
    for (const char* name : {"left", "front", "right"}) std::filesystem::remove(prefix + "-" + name + ".png");
    const auto r = runCli("wall --config " + shellQuote(kCave) + " -n 200 -o " + shellQuote(prefix));
    ASSERT_EQ(r.status, 0) << r.output;
    std::size_t litWalls = 0;
    for (const char* name : {"left", "front", "right"}) {
        const vol::RgbaImage img = vol::readPng(prefix + "-" + name + ".png");
        EXPECT_EQ(img.width, 480);
        EXPECT_EQ(img.height, 480);
        std::size_t lit = 0;
        for (std::size_t i = 0; i < img.pixels.size(); i += 4) lit += img.pixels[i] + img.pixels[i + 1] + img.pixels[i + 2] > 60;
        litWalls += lit > 1000;
        EXPECT_THAT(r.output, HasSubstr(std::string("wall ") + name));
    }
    EXPECT_GE(litWalls, 2u);
    // The head moved: another picture.
    const auto moved = runCli("wall --config " + shellQuote(kCave) + " -n 200 --head 0.3,0,0.2 -o " + shellQuote(prefix + "-moved"));
    ASSERT_EQ(moved.status, 0) << moved.output;
    EXPECT_NE(vol::readPng(prefix + "-front.png").pixels, vol::readPng(prefix + "-moved-front.png").pixels);
}

TEST(WallCli, BadConfigurationsExitTwo) {
    const auto dir = outDir();
    const std::string bad = (dir / "bad.json").string();
    std::ofstream(bad) << R"({"walls": [{"name": "w", "lower_left": [-1, -1, -1], "lower_right": [1, -1, -1], "upper_left": [-1, 1, -1], "pixels": [300, 100]}]})";
    const auto r = runCli("wall --config " + shellQuote(bad) + " -n 20 -o " + shellQuote((dir / "x").string()));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr("bad.json: walls[0] (w).pixels"));
    EXPECT_EQ(runCli("wall -n 20").status, 2);  // --config is required
    const auto dirAsConfig = runCli("wall --config " + shellQuote(dir.string()) + " -n 20 -o " + shellQuote((dir / "x").string()));
    EXPECT_EQ(dirAsConfig.status, 2) << dirAsConfig.output;
}

}  // namespace
