// `mpirun -np 3 volumetrics view --walls CONFIG` (apps/cli/view_walls.h): rank 0's headless viewer runs a
// script that changes the mapping and turns and zooms the camera; ranks 1 and 2 draw a front wall and a
// floor each frame. Each wall's picture of a frame equals `wall --config CONFIG --state` of the state
// written with it; bad flags, files and a failing wall rank end every rank with one clear message.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "mpi_run.h"
#include "support/cli_run.h"
#include "support/image_compare.h"
#include "support/temp_dir.h"
#include "vol/io/png.h"

using ::testing::HasSubstr;
using vol::test::runCli;
using vol::test::runMpi;
using vol::test::shellQuote;

namespace vol {
namespace {

constexpr const char* kCave = R"({
  "walls": [
    {"name": "front", "lower_left": [-1, -1, -1], "lower_right": [1, -1, -1], "upper_left": [-1, 1, -1], "pixels": [64, 64]},
    {"name": "floor", "lower_left": [-1, -1, 1], "lower_right": [1, -1, 1], "upper_left": [-1, -1, -1], "pixels": [64, 64]}
  ],
  "head": [0, 0, 0.6],
  "room_to_world": {"scale": 0.6, "offset": [0.5, 0.5, 0.5]}
})";

// The frames: 0-1 home, the mapping changed at frame 2, the camera turned 2 degrees a frame in frames
// 3-12 (key Right held 10 frames), zoomed in by the wheel at frame 15; 17 frames.
constexpr const char* kScript = "wait 1\nmap head_colour1 Y\nwait 1\nkey Right 10\nwheel 2\nwait 1\n";
constexpr const char* kScene = "-n 40 --glyph-size 0.06";

bool noContext(const test::CliRun& r) { return r.output.find("no OpenGL context") != std::string::npos; }

nlohmann::json stateOf(const test::TempDir& dir, int frame) {
    return nlohmann::json::parse(test::readFile(dir.path() / "frames" / fmt::format("state-{:05d}.json", frame)));
}

TEST(MpiViewWalls, EachWallDrawsWhatWallDrawsOfTheSameState) {
    test::TempDir dir("view-walls");
    const std::string cave = dir.file("cave.json", kCave), script = dir.file("s.txt", kScript);
    std::filesystem::create_directory(dir.path() / "frames");
    const auto r = runMpi(3, fmt::format("view --walls {} --wall-frames {} --headless --script {} {} --width 640 --height 480", shellQuote(cave),
                                         shellQuote(dir / "frames"), shellQuote(script), kScene));
    if (noContext(r)) GTEST_SKIP() << r.output;
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("view: 2 walls of"));
    EXPECT_THAT(r.output, HasSubstr("frames drawn on the walls"));
    // the states say what the script did: the mapping, then the turn and the zoom, frame by frame
    const nlohmann::json first = stateOf(dir, 0), turned = stateOf(dir, 8), last = stateOf(dir, 16);
    EXPECT_EQ(first["frame"], 0);
    EXPECT_EQ(last["frame"], 16);
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "frames" / "state-00017.json"));
    EXPECT_EQ(first["state"]["mapping"]["features"]["head_colour1"], "X");
    EXPECT_EQ(last["state"]["mapping"]["features"]["head_colour1"], "Y");
    EXPECT_NEAR(turned["state"]["camera"]["azimuth"].get<double>() - first["state"]["camera"]["azimuth"].get<double>(), 12.0, 1e-3);
    EXPECT_GT(last["state"]["camera"]["zoom"].get<double>(), 1.2 * first["state"]["camera"]["zoom"].get<double>());
    for (const int frame : {0, 2, 8, 16}) {
        const std::string state = (dir.path() / "frames" / fmt::format("state-{:05d}.json", frame)).string();
        const std::string prefix = dir / fmt::format("one{}", frame);
        const auto one = runCli(fmt::format("wall --config {} --state {} {} -o {}", shellQuote(cave), shellQuote(state), kScene, shellQuote(prefix)));
        ASSERT_EQ(one.status, 0) << one.output;
        for (const char* wall : {"front", "floor"}) {
            const RgbaImage shown = readPng(dir.path() / "frames" / fmt::format("{}-{:05d}.png", wall, frame));
            const RgbaImage expected = readPng(prefix + "-" + wall + ".png");
            const auto d = test::compareImages(shown, expected, {.pixelDelta = 0, .maxDifferingPercent = 0, .maxMeanDelta = 0});
            EXPECT_EQ(d.maxDelta, 0) << "frame " << frame << ", wall " << wall;
            EXPECT_GT(d.nonBlackPercent, 2.0) << "frame " << frame << ", wall " << wall;
        }
    }
    // The home view is no navigation: frame 0 is what `wall` draws; the remap, the turn and the zoom each change the walls.
    const auto plain = runCli(fmt::format("wall --config {} {} -o {}", shellQuote(cave), kScene, shellQuote(dir / "plain")));
    ASSERT_EQ(plain.status, 0) << plain.output;
    auto frameWall = [&](int frame, const char* wall) { return readPng(dir.path() / "frames" / fmt::format("{}-{:05d}.png", wall, frame)); };
    for (const char* wall : {"front", "floor"}) {
        const test::ImageTolerance exact{.pixelDelta = 0, .maxDifferingPercent = 0, .maxMeanDelta = 0};
        EXPECT_EQ(test::compareImages(frameWall(0, wall), readPng(dir / (std::string("plain-") + wall + ".png")), exact).maxDelta, 0) << wall;
        EXPECT_GT(test::compareImages(frameWall(2, wall), frameWall(0, wall), exact).differingPercent, 0.5) << "remap, " << wall;
        EXPECT_GT(test::compareImages(frameWall(8, wall), frameWall(2, wall), exact).differingPercent, 2.0) << "turn, " << wall;
        EXPECT_GT(test::compareImages(frameWall(16, wall), frameWall(14, wall), exact).differingPercent, 2.0) << "zoom, " << wall;
    }
}

TEST(MpiViewWalls, BadFlagsAndFilesAreRefusedOnEveryRank) {
    test::TempDir dir("view-walls-bad");
    const std::string cave = dir.file("cave.json", kCave), script = dir.file("s.txt", "wait 1\n");
    const std::string run = fmt::format("view --headless --script {} -n 20 ", shellQuote(script));
    auto expectRefused = [](const test::CliRun& r, const std::string& says) {
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_THAT(r.output, HasSubstr(says));
    };
    // the flags and files are checked before the ranks are counted: one process says what is wrong
    expectRefused(runCli(run + "--walls " + shellQuote(cave)), "runs under mpirun with 2 ranks or more (rank 0 the viewer");
    expectRefused(runCli(run + "--walls"), "--walls");
    expectRefused(runCli(run + "--walls " + shellQuote(dir / "none.json")), "none.json");
    expectRefused(runCli(run + "--walls " + dir.file("bad.json", "{\"walls\": [")), "bad.json");
    expectRefused(runCli(run + "--wall-frames " + shellQuote(dir.path().string())), "--wall-frames");
    expectRefused(runCli(run + "--walls " + shellQuote(cave) + " --wall-frames " + shellQuote(dir / "no-such-folder")), "--wall-frames");
    expectRefused(runCli(run + "--walls " + shellQuote(cave) + " --stereo anaglyph"), "--stereo");
    // under mpirun: one rank is not enough; without --walls the viewer runs alone
    expectRefused(runMpi(1, run + "--walls " + shellQuote(cave)), "not 1 rank");
    const auto alone = runMpi(2, run);
    expectRefused(alone, "view: runs in one process");
    std::size_t messages = 0;
    for (std::size_t at = alone.output.find("error:"); at != std::string::npos; at = alone.output.find("error:", at + 1)) ++messages;
    EXPECT_EQ(messages, 1u) << alone.output;
    expectRefused(runCli("wall --config " + shellQuote(cave) + " --state " + dir.file("state.json", "{\"frame\": 1}") + " -n 20 -o " +
                         shellQuote(dir / "never")),
                  "state.json: expected a field \"state\"");
    EXPECT_FALSE(std::filesystem::exists(dir / "never-front.png"));
}

TEST(MpiViewWalls, AWallRanksErrorEndsEveryRankNamingIt) {
    test::TempDir dir("view-walls-fail");
    const std::string cave = dir.file("cave.json", kCave), script = dir.file("s.txt", "wait 5\n");
    std::filesystem::create_directories(dir.path() / "frames" / "floor-00000.png");  // rank 2's first picture cannot be written
    const auto r = runMpi(3, fmt::format("view --walls {} --wall-frames {} --headless --script {} -n 20", shellQuote(cave),
                                         shellQuote(dir / "frames"), shellQuote(script)));
    if (noContext(r)) GTEST_SKIP() << r.output;
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr("(rank 2): error:"));
    EXPECT_THAT(r.output, HasSubstr("floor-00000.png"));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "frames" / "state-00001.json"));  // nothing after the failed frame
}

}  // namespace
}  // namespace vol
