// Under mpirun (DESIGN 12): `render` drawn sort-last on 1, 2 and 4 ranks (oversubscribed) equals the
// one-process picture, glyphs straddling the k-d planes included; `wall` on several ranks draws each
// wall as one process does; bad input ends every rank with one message and exit status 2.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "support/cli_run.h"
#include "support/image_compare.h"
#include "vol/io/png.h"
#include "support/paths.h"
#include "mpi_run.h"

using ::testing::HasSubstr;
using vol::test::runCli;
using vol::test::shellQuote;

namespace vol {
namespace {

std::filesystem::path outDir() { return test::testOutputDir("mpi"); }

using test::runMpi;

// The GL-vs-CPU tolerance of the renderer tests (tests/gl/gl_renderer_test.cpp kTolerance).
constexpr test::ImageTolerance kTolerance{.pixelDelta = 24, .maxDifferingPercent = 1.0, .maxMeanDelta = 0.6};

TEST(MpiRender, RanksComposeTheOneProcessPicture) {
    // big glyphs (many straddle the planes) at every level of detail; HD and navigation
    for (const std::string mode : {"hd", "nav"}) {
        const std::string scene = "-n 500 --glyph-size 0.07 --width 400 --height 300 --azimuth 30 --elevation 25 --mode " + mode;
        const std::string single = (outDir() / ("single_" + mode + ".png")).string();
        const auto one = runCli("render " + scene + " -o " + shellQuote(single));
        ASSERT_EQ(one.status, 0) << one.output;
        const RgbaImage expected = readPng(single);
        for (int ranks : {1, 2, 4}) {
            const std::string path = (outDir() / fmt::format("np{}_{}.png", ranks, mode)).string();
            std::filesystem::remove(path);
            const auto r = runMpi(ranks, "render " + scene + " -o " + shellQuote(path));
            ASSERT_EQ(r.status, 0) << r.output;
            EXPECT_THAT(r.output, HasSubstr(fmt::format("sort-last on {} ranks", ranks)));
            std::smatch m;
            ASSERT_TRUE(std::regex_search(r.output, m, std::regex("(\\d+) glyphs in two parts or more"))) << r.output;
            if (ranks > 1) {
                EXPECT_GT(std::stoi(m[1]), 20) << "the test needs glyphs across the split planes";
            }
            const RgbaImage actual = readPng(path);
            const auto d = test::compareImages(actual, expected, kTolerance);
            EXPECT_GT(d.nonBlackPercent, 5.0);
            EXPECT_TRUE(d.within(kTolerance)) << ranks << " ranks, " << mode << ": " << d.differingPercent << "% differ, mean " << d.meanDelta
                                              << "; see " << test::writeComparison(outDir(), fmt::format("np{}_{}", ranks, mode), actual, expected);
            // In fact far closer: float compositing in visibility order. Where glyphs that intersect (composited slice
            // by slice in one process, by their slices' depths) meet a split plane, a few pixels may composite in
            // another order; at most 1 in 10,000 differs by more than 2 (in this scene none does).
            const test::ImageTolerance strict{.pixelDelta = 2, .maxDifferingPercent = 0.01, .maxMeanDelta = 0.01};
            EXPECT_TRUE(test::compareImages(actual, expected, strict).within(strict)) << ranks << " ranks, " << mode << ": max " << d.maxDelta;
        }
    }
}

// The ranks draw with OpenGL (each its own EGL context), cut by clip planes: as one OpenGL process draws it.
TEST(MpiRender, OpenGLRanksComposeTheOneProcessPicture) {
    const std::string scene = "-n 400 --glyph-size 0.07 --width 320 --height 240 --azimuth 30 --elevation 25 --backend gl";
    const std::string single = (outDir() / "single_gl.png").string();
    const auto one = runCli("render " + scene + " -o " + shellQuote(single));
    if (one.status == 4 || one.output.find("built without OpenGL") != std::string::npos) GTEST_SKIP() << "no OpenGL: " << one.output;
    ASSERT_EQ(one.status, 0) << one.output;
    const std::string path = (outDir() / "np2_gl.png").string();
    const auto r = runMpi(2, "render " + scene + " -o " + shellQuote(path));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("gl: "));
    const RgbaImage actual = readPng(path), expected = readPng(single);
    const test::ImageTolerance strict{.pixelDelta = 2, .maxDifferingPercent = 0.02, .maxMeanDelta = 0.01};
    const auto d = test::compareImages(actual, expected, strict);
    EXPECT_GT(d.nonBlackPercent, 5.0);
    EXPECT_TRUE(d.within(strict)) << d.differingPercent << "% differ, mean " << d.meanDelta << "; see "
                                  << test::writeComparison(outDir(), "np2_gl", actual, expected);
}

// --composite rgba8: a quarter of the traffic, each part rounded to bytes: within a few levels.
TEST(MpiRender, EightBitCompositingStaysWithinRounding) {
    const std::string scene = "-n 400 --glyph-size 0.07 --width 320 --height 240 --azimuth 30 --elevation 25";
    const std::string single = (outDir() / "single_rgba8.png").string(), path = (outDir() / "np2_rgba8.png").string();
    ASSERT_EQ(runCli("render " + scene + " -o " + shellQuote(single)).status, 0);
    const auto r = runMpi(2, "render " + scene + " --composite rgba8 -o " + shellQuote(path));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("rgba8 composite"));
    const auto d = test::compareImages(readPng(path), readPng(single), kTolerance);
    EXPECT_TRUE(d.within(kTolerance));
    EXPECT_LE(d.maxDelta, 3);  // two roundings of each part, at most
    // without mpirun the flag would change nothing: refused
    const auto alone = runCli("render -n 10 --composite rgba8 -o " + shellQuote((outDir() / "never.png").string()));
    EXPECT_EQ(alone.status, 2) << alone.output;
    EXPECT_THAT(alone.output, HasSubstr("--composite rgba8: goes with mpirun"));
}

TEST(MpiRender, BadInputEndsEveryRankWithOneMessage) {
    const auto r = runMpi(2, "render --data /nonexistent/data.csv -o " + shellQuote((outDir() / "never.png").string()));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr("/nonexistent/data.csv"));
    std::size_t messages = 0;
    for (std::size_t at = r.output.find("error:"); at != std::string::npos; at = r.output.find("error:", at + 1)) ++messages;
    EXPECT_EQ(messages, 1u) << r.output;
    const auto info = runMpi(2, "info");
    EXPECT_EQ(info.status, 2) << info.output;
    EXPECT_THAT(info.output, HasSubstr("info: runs in one process"));
    const auto describe = runMpi(2, "render -n 10 --describe " + shellQuote((outDir() / "never.json").string()) + " -o " +
                                        shellQuote((outDir() / "never.png").string()));
    EXPECT_EQ(describe.status, 2) << describe.output;
    EXPECT_THAT(describe.output, HasSubstr("--describe: under mpirun"));
    EXPECT_FALSE(std::filesystem::exists(outDir() / "never.png"));
}

TEST(MpiWall, EachRankDrawsItsWallsAsOneProcessDoes) {
    const std::string cave = std::string(vol::test::sourceDir()) + "/docs/displays/cave3.json";
    const std::string one = (outDir() / "cave1").string(), three = (outDir() / "cave3").string(), two = (outDir() / "cave2").string();
    const auto r1 = runCli("wall --config " + shellQuote(cave) + " -n 120 -o " + shellQuote(one));
    ASSERT_EQ(r1.status, 0) << r1.output;
    const auto r3 = runMpi(3, "wall --config " + shellQuote(cave) + " -n 120 -o " + shellQuote(three));
    ASSERT_EQ(r3.status, 0) << r3.output;
    const auto r2 = runMpi(2, "wall --config " + shellQuote(cave) + " -n 120 -o " + shellQuote(two));  // rank 0 draws two walls
    ASSERT_EQ(r2.status, 0) << r2.output;
    int rank = 0;
    for (const char* name : {"left", "front", "right"}) {
        EXPECT_THAT(r3.output, HasSubstr(fmt::format("wall {}, 480x480, 120 glyphs, head 0,0,0.6, rank {}", name, rank++)));
        const RgbaImage expected = readPng(one + "-" + name + ".png");
        for (const std::string& prefix : {three, two}) {
            const auto d = test::compareImages(readPng(prefix + "-" + name + ".png"), expected, {.pixelDelta = 0, .maxDifferingPercent = 0, .maxMeanDelta = 0});
            EXPECT_EQ(d.maxDelta, 0) << prefix << " " << name;
        }
    }
}

}  // namespace
}  // namespace vol
