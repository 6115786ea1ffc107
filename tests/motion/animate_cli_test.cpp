// `render --animate` through the built executable: the frames of a small table with dates (each step's
// records counted in its --describe), --track moving an identity's glyph between steps, a film, the
// vibration feature moving a glyph between a film's frames, and the bad inputs refused with exit 2.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/process.h"
#include "vol/base/image.h"
#include "vol/io/png.h"
#include "motion/trips.h"

namespace vol {
namespace {

using test::CliResult;
using test::runCli;
using test::TempDir;
using test::kTrips;


std::vector<std::string> scene(const std::string& data, std::vector<std::string> more) {
    std::vector<std::string> a = {"render", "--data", data, "--glyph", "cross", "--map", "x=X", "--map", "y=Y", "--map", "z=0.5",
                                  "--map", "colour1=Speed", "--width", "160", "--height", "120"};
    a.insert(a.end(), more.begin(), more.end());
    return a;
}

nlohmann::json describeOf(const std::filesystem::path& p) { return nlohmann::json::parse(test::readFile(p)); }

TEST(Animate, EachStepDrawsTheRecordsUpToItsDate) {
    TempDir dir("animate-steps");
    const std::string data = dir.file("trips.csv", kTrips);
    const CliResult r = runCli(scene(data, {"--animate", "Day", "-o", dir / "f.png", "--describe", dir / "f.json"}));
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const std::vector<int> drawn = {2, 3, 6};
    for (int k = 0; k < 3; ++k) {
        const auto png = dir / fmt::format("f_{:03}.png", k);
        ASSERT_TRUE(std::filesystem::exists(png)) << png;
        const nlohmann::json d = describeOf(dir / fmt::format("f_{:03}.json", k));
        EXPECT_EQ(d["animation"]["step"], k);
        EXPECT_EQ(d["animation"]["steps"], 3);
        EXPECT_EQ(d["animation"]["records"], drawn[k]);
        EXPECT_EQ(d["records"]["drawn"], drawn[k]) << d.dump(2);
        EXPECT_EQ(d["records"]["total"], 6);
    }
    EXPECT_EQ(describeOf(dir / "f_000.json")["animation"]["value_text"], "2024-01-01");
    EXPECT_EQ(describeOf(dir / "f_002.json")["animation"]["value_text"], "2024-01-03");
    EXPECT_FALSE(std::filesystem::exists(dir / "f_003.png"));
    // the camera stays put: every frame is framed on the whole animation
    EXPECT_EQ(describeOf(dir / "f_000.json")["camera"], describeOf(dir / "f_002.json")["camera"]);
    // and the pictures differ as records appear
    EXPECT_NE(readPng((dir / "f_000.png")).pixels, readPng((dir / "f_002.png")).pixels);
}

TEST(Animate, TrackMovesAnIdentity) {
    TempDir dir("animate-track");
    const std::string data = dir.file("trips.csv", kTrips);
    const CliResult r = runCli(scene(data, {"--animate", "Day", "--track", "Id", "-o", dir / "t.png", "--describe", dir / "t.json"}));
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    auto trackOf = [&](int k, const std::string& id) {
        const nlohmann::json d = describeOf(dir / fmt::format("t_{:03}.json", k));
        for (const auto& t : d["animation"]["tracks"])
            if (t["id"] == id) return t;
        return nlohmann::json();
    };
    const std::vector<int> drawn = {2, 2, 3};
    for (int k = 0; k < 3; ++k) EXPECT_EQ(describeOf(dir / fmt::format("t_{:03}.json", k))["records"]["drawn"], drawn[k]);
    ASSERT_FALSE(trackOf(0, "a").is_null());
    EXPECT_EQ(trackOf(0, "a")["record"], 0);
    EXPECT_EQ(trackOf(1, "a")["record"], 2);
    EXPECT_EQ(trackOf(2, "a")["record"], 3);
    EXPECT_NE(trackOf(0, "a")["px"], trackOf(1, "a")["px"]);  // it moved
    EXPECT_NE(trackOf(1, "a")["px"], trackOf(2, "a")["px"]);
    EXPECT_EQ(trackOf(0, "b")["px"], trackOf(1, "b")["px"]);  // b has no day-2 record: it stays
    EXPECT_TRUE(trackOf(1, "c").is_null());                   // c comes on day 3
    EXPECT_FALSE(trackOf(2, "c").is_null());
}

TEST(Animate, AFilmOfTheStepsAndAVibratingGlyph) {
    TempDir dir("animate-film");
    const std::string data = dir.file("trips.csv", kTrips);
    const CliResult r = runCli(scene(data, {"--animate", "Day", "--step-frames", "4", "--map", "vibration=Weight", "-o", dir / "f.mp4"}));
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_TRUE(std::filesystem::exists(dir / "f.mp4"));
    EXPECT_NE(r.err.find("3 steps of Day"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("12 frames"), std::string::npos) << r.err;
    // the glyphs vibrate between the frames of one step: frame 1 (1/30 s in) differs from frame 0
    const CliResult p = runCli(scene(data, {"--animate", "Day", "--step-frames", "4", "--map", "vibration=Weight", "-o", dir / "v.png",
                                            "--describe", dir / "v.json"}));
    ASSERT_EQ(p.exitCode, 0) << p.describe();
    EXPECT_NE(readPng((dir / "v_000.png")).pixels, readPng((dir / "v_001.png")).pixels);
    EXPECT_EQ(describeOf(dir / "v_001.json")["animation"]["step"], 0);
    EXPECT_EQ(describeOf(dir / "v_004.json")["animation"]["step"], 1);
    // without the vibration the frames of one step are the same picture
    const CliResult s = runCli(scene(data, {"--animate", "Day", "--step-frames", "2", "-o", dir / "s.png"}));
    ASSERT_EQ(s.exitCode, 0) << s.describe();
    EXPECT_EQ(readPng((dir / "s_000.png")).pixels, readPng((dir / "s_001.png")).pixels);
}

TEST(Animate, BadInputIsRefused) {
    TempDir dir("animate-errors");
    const std::string data = dir.file("trips.csv", kTrips);
    const std::string twice = dir.file("twice.csv", std::string(kTrips) + "2024-01-02,a,0.4,0.4,2,2\n");
    const auto out = dir / "e.png";
    test::expectInputRefused(runCli(scene(data, {"--animate", "X", "-o", out})), "--animate X: expected a time or ordinal column");
    test::expectInputRefused(runCli(scene(data, {"--track", "Id", "-o", out})), "--track Id: moves the records of an animation; give --animate");
    test::expectInputRefused(runCli(scene(twice, {"--animate", "Day", "--track", "Id", "-o", out})),
                             "--track Id: records 2 and 6 are both identity a at Day 2024-01-02");
    test::expectInputRefused(runCli(scene(data, {"--animate", "Day", "--orbit", "3", "-o", out})), "--orbit: --animate gives the frames");
    test::expectInputRefused(runCli(scene(data, {"--step-frames", "2", "-o", out})), "--step-frames");
    test::expectInputRefused(runCli(scene(data, {"--animate", "Nope", "-o", out})), "--animate Nope: no column");
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_FALSE(std::filesystem::exists(dir / "e_000.png"));
}

}  // namespace
}  // namespace vol
