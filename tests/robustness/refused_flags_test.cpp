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

#include "robustness/cli_runner.h"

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
            // "FLAG: an empty string", or a number flag's own "FLAG: expected a whole number ..., got """
            expectRefused(runCli(args, 20.0), flag + ": ");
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
}
#endif

}  // namespace
}  // namespace vol
