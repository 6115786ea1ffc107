// A flag is refused rather than ignored: an empty value for any option of any command (the options
// read from each command's own --help, so a new one is covered the day it is added), the camera and
// image flags of `wall` (its walls and head decide both), and impossible counts (bench -n 0). Each exits
// 2 with a message naming the flag, before any work.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.h"

namespace vol {
namespace {

using test::CliResult;
using test::runCli;
using test::TempDir;

void expectRefused(const CliResult& r, const std::string& expected) {
    EXPECT_EQ(r.signal, 0) << r.describe();
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find(expected), std::string::npos) << "expected \"" << expected << "\" in\n" << r.describe();
}

// The options of a command that take a value, from its help: "  --flag TYPE" or "  -d,--flag TYPE" (a
// flag without a value has its description after two or more spaces).
std::vector<std::string> valueOptions(const std::vector<std::string>& command) {
    std::vector<std::string> args = command;
    args.push_back("--help");
    const CliResult help = runCli(args);
    EXPECT_EQ(help.exitCode, 0) << help.describe();
    static const std::regex option(R"(^  (?:-\w,)?(--[\w-]+)(?:,--[\w-]+)* \S)");
    std::vector<std::string> out;
    std::istringstream lines(help.out);
    for (std::string line; std::getline(lines, line);) {
        std::smatch m;
        if (std::regex_search(line, m, option)) out.push_back(m[1]);
    }
    return out;
}

TEST(RefusedFlags, EveryOptionOfEveryCommandRefusesAnEmptyValue) {
    // Each flag name once, in the first command that lists it (the scene flags are the same options on
    // render, pick, view and wall, all given the check by one pass over the commands).
    std::size_t checked = 0;
    std::set<std::string> seen;
    for (const std::vector<std::string>& command :
         {std::vector<std::string>{"info"}, {"generate"}, {"volume"}, {"render"}, {"pick"}, {"bench"}, {"wall"}, {"view"}}) {
        const std::vector<std::string> options = valueOptions(command);
        EXPECT_GE(options.size(), command[0] == "generate" ? 3u : 4u) << command[0] << ": its help lists too few options";
        for (const std::string& flag : options) {
            if (!seen.insert(flag).second) continue;
            SCOPED_TRACE(command[0] + " " + flag);
            std::vector<std::string> args = command;
            args.push_back(flag);
            args.push_back("");
            // "FLAG: an empty string", or a number flag's own "FLAG: expected ..., got """
            const CliResult r = runCli(args, 20.0);
            expectRefused(r, flag + ": ");
            EXPECT_TRUE(r.err.find(flag + ": an empty string") != std::string::npos || r.err.find("got \"\"") != std::string::npos) << r.describe();
            ++checked;
        }
    }
    EXPECT_GT(checked, 60u);  // render alone has over 60
    // and positional file names
    expectRefused(runCli({"info", ""}), "an empty string");
    expectRefused(runCli({"generate", "2sphere", "-o", ""}), "an empty string");
}

TEST(RefusedFlags, WallTakesNoCameraOrImageFlags) {
    TempDir dir("flags");
    const std::string config = dir.file("walls.json", R"({"walls": [{"name": "front", "lower_left": [-1, 0, -1], "lower_right": [1, 0, -1],
        "upper_left": [-1, 2, -1], "pixels": [64, 64]}], "head": [0, 1, 1]})");
    for (const std::vector<std::string>& flag : {std::vector<std::string>{"--width", "800"}, {"--height", "600"}, {"--azimuth", "30"},
                                                 {"--elevation", "10"}, {"--zoom", "2"}, {"--perspective"}, {"--fov", "50"},
                                                 {"--target", "0.5,0.5,0.5"}}) {
        SCOPED_TRACE(flag[0]);
        std::vector<std::string> args = {"wall", "--config", config, "-o", dir / "w", "-n", "20"};
        args.insert(args.end(), flag.begin(), flag.end());
        expectRefused(runCli(args), flag[0]);
        EXPECT_EQ(test::filesIn(dir.path()), std::vector<std::string>{"walls.json"});
    }
    // without them the same command draws
    const CliResult r = runCli({"wall", "--config", config, "-o", dir / "w", "-n", "20"});
    EXPECT_EQ(r.exitCode, 0) << r.describe();
}

// Flags the work would not use: each refused, naming itself, before any work.
TEST(RefusedFlags, FlagsTheWorkWouldIgnore) {
    TempDir dir("flags");
    const std::string csv = dir.file("a.csv", "Name,X,Y,Z,Day\na,1,2,3,2020-01-01\nb,2,3,4,2020-02-01\nc,3,5,6,2020-03-01\n");
    const std::string png = dir / "p.png";
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"render", "--fov", "30"}, "--fov: the field of view of a perspective"},
        {{"render", "--focal-distance", "3"}, "--focal-distance: a setting of the stereo pair"},
        {{"render", "--eye-separation", "0.1"}, "--eye-separation: a setting of the stereo pair"},
        {{"render", "--gpu-slicing"}, "--gpu-slicing: samples the volumes in OpenGL"},
        {{"render", "--cluster-seed", "9"}, "--cluster-seed: seeds k-means"},
        {{"render", "--cluster", "Name", "--cluster-seed", "9"}, "--cluster-seed: seeds k-means"},
        {{"render", "--mode", "nav", "--slab", "4"}, "--slab: sets HD slicing"},
        {{"render", "--mode", "nav", "--near-spacing", "3"}, "--near-spacing: sets HD slicing"},
        {{"render", "--mode", "nav", "--planes", "32"}, "--planes: sets HD slicing"},
        {{"render", "--nav-planes", "8"}, "--nav-planes: sets the navigation stacks"},
        {{"render", "--nav-texture", "32"}, "--nav-texture: sets the navigation stacks"},
        {{"render", "-n", "5"}, "--records: sizes and seeds the 2sphere generator"},
        {{"pick", "--at", "10,10", "--seed", "5"}, "--seed: sizes and seeds the 2sphere generator"},
        {{"pick", "--at", "10,10", "--timbre", "organ"}, "--timbre requires --sound"},
        {{"render", "--range", "Day=2020-01-15,2020-04-01"}, "--range Day=2020-01-15,2020-04-01: column \"Day\" drives no feature"},
        {{"render", "--scale", "Day=rank"}, "--scale Day=rank: column \"Day\" drives no feature"},
        {{"render", "--scale", "Day=linear"}, "--scale Day=linear: column \"Day\" drives no feature"},
        {{"pick", "--record", "0", "--invert", "Day"}, "--invert Day: column \"Day\" drives no feature"},
    };
    for (const auto& [flags, says] : cases) {
        std::vector<std::string> args = {flags[0], "--data", csv, "--width", "80", "--height", "60"};
        if (flags[0] == "render") args.insert(args.end(), {"-o", png});
        args.insert(args.end(), flags.begin() + 1, flags.end());
        SCOPED_TRACE(args[0] + " " + flags.back());
        expectRefused(runCli(args), says);
        EXPECT_FALSE(std::filesystem::exists(png));
    }
    // the same flags where the work uses them are taken
    for (const std::vector<std::string>& used : {std::vector<std::string>{"--perspective", "--fov", "30"}, {"--stereo", "anaglyph", "--focal-distance", "3"},
                                                 {"--mode", "nav", "--nav-planes", "8"}, {"--map", "x=Day", "--range", "Day=2020-01-15,2020-04-01"},
                                                 {"--cluster", "k-means:2:X,Day", "--scale", "Day=rank"}}) {
        std::vector<std::string> args = {"render", "--data", csv, "--width", "80", "--height", "60", "-o", png};
        args.insert(args.end(), used.begin(), used.end());
        const CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 0) << r.describe();
    }
    // volume: the source flags without --templates, --sand on a glyph without sand, the one glyph's shape with --templates alone
    expectRefused(runCli({"volume", "--data", csv, "--stats"}), "--data: reads a data source for --templates");
    expectRefused(runCli({"volume", "-n", "50", "--stats"}), "--records: reads a data source for --templates");
    expectRefused(runCli({"volume", "--glyph", "cross", "--sand", "0.3"}), "--sand: the cross glyph has no sand");
    expectRefused(runCli({"volume", "--templates", "-n", "20", "-d", "8", "--shape", "0.5"}), "--shape: shapes the one glyph");
    EXPECT_EQ(runCli({"volume", "--templates", "-n", "20", "-d", "8", "--shape", "0.5", "--stats"}).exitCode, 0);
#ifdef VOL_TEST_HAVE_VIEWER
    // the viewer: --frames needs --headless and goes without a script; 0 frames would run none
    expectRefused(runCli({"view", "--headless", "--frames", "0", "-n", "5"}), "--frames");
    expectRefused(runCli({"view", "--frames", "3", "-n", "5"}), "--frames requires --headless");
    expectRefused(runCli({"view", "--headless", "--frames", "3", "--script", csv, "-n", "5"}), "excludes");
#endif
}

// A head on or behind a wall's plane has no frustum: refused for --head and a head file's positions;
// the head flag takes the room's range, as head files and trackers do.
TEST(RefusedFlags, AHeadBehindAWallIsRefused) {
    TempDir dir("flags");
    const std::string config = dir.file("walls.json", R"({"walls": [{"name": "front", "lower_left": [-1, 0, -1], "lower_right": [1, 0, -1],
        "upper_left": [-1, 2, -1], "pixels": [48, 48]}], "head": [0, 1, 1]})");
    for (const char* head : {"0,0,-1.5", "0,1,-1", "0.5,1,-1"})
        expectRefused(runCli({"wall", "--config", config, "-o", dir / "w", "-n", "10", "--head", head}), "--head: the head");
    const std::string heads = dir.file("heads.txt", "0 1 0.5\n0 1 -2\n");
    expectRefused(runCli({"wall", "--config", config, "-o", dir / "w", "-n", "10", "--head-file", heads}), "heads.txt: position 2: the head 0,1,-2 is on or behind wall front");
    EXPECT_FALSE(std::filesystem::exists(dir / "w-front_000.png"));
    EXPECT_EQ(runCli({"wall", "--config", config, "-o", dir / "w", "-n", "10", "--head", "0,1,500"}).exitCode, 0);
    expectRefused(runCli({"wall", "--config", config, "-o", dir / "w", "-n", "10", "--head", "0,1,1001"}), "--head");
}

TEST(RefusedFlags, BenchRefusesAZeroCountBeforeMeasuring) {
    const CliResult r = runCli({"bench", "-n", "0", "--backend", "cpu", "--frames", "1"});
    expectRefused(r, "-n 0: expected a glyph count of at least 1");
    EXPECT_EQ(r.out.find("bench"), std::string::npos) << "it measured before refusing";
}

#ifdef VOL_TEST_HAVE_VIEWER
// The viewer's output folder is checked before any window opens, not when the key is pressed.
TEST(RefusedFlags, TheViewersScreenshotFolderIsCheckedAtTheStart) {
    TempDir dir("flags");
    const std::string file = dir.file("plain", "x");
    for (const auto& [folder, says] : std::vector<std::pair<std::string, std::string>>{
             {dir / "missing", "No such file or directory"}, {file, "not a folder"}}) {
        const CliResult r = runCli({"view", "--headless", "--frames", "1", "-n", "10", "--screenshot-dir", folder});
        expectRefused(r, "--screenshot-dir " + folder + ": " + says);
    }
    // and a script's outputs before its first command: a device, a missing folder, the script itself
    for (const auto& [line, says] : std::vector<std::pair<std::string, std::string>>{
             {"screenshot /dev/null", "s.script:2: screenshot /dev/null: is a character device"},
             {"screenshot-view " + dir / "no/x.png", "does not exist"},
             {"save-mapping " + dir / "s.script", "is the viewer script"}}) {
        const std::string script = dir.file("s.script", "wait 1\n" + line + "\n");
        const CliResult r = runCli({"view", "--headless", "-n", "10", "--script", script});
        expectRefused(r, says);
        EXPECT_EQ(r.err.find("wait"), std::string::npos) << "the script ran first\n" << r.describe();
    }
}

// The panels' layout file is kept where --layout says: a folder or a device is refused at the start.
TEST(RefusedFlags, TheViewersLayoutFileIsCheckedAtTheStart) {
    TempDir dir("flags");
    for (const auto& [path, says] : std::vector<std::pair<std::string, std::string>>{
             {dir.path().string(), "is a directory"}, {"/dev/null", "is a character device"}}) {
        const CliResult r = runCli({"view", "--headless", "--frames", "1", "-n", "10", "--layout", path});
        expectRefused(r, "--layout " + path + ": " + says);
    }
}
#endif

}  // namespace
}  // namespace vol
