// `volumetrics wall`: one PNG per wall of a configuration, of the wall's pixel size; bad
// configurations exit 2 naming the file and the field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "support/cli_run.h"
#include "vol/io/head_tracking.h"
#include "vol/io/png.h"
#include "support/paths.h"

using ::testing::HasSubstr;
using vol::test::runCli;
using vol::test::shellQuote;

namespace {

std::filesystem::path outDir() { return vol::test::testOutputDir("walls"); }

const std::string kCave = std::string(vol::test::sourceDir()) + "/docs/displays/cave3.json";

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

// A frame per line of a head file, named PREFIX-NAME_000.png ...; a stereo configuration doubles the width.
TEST(WallCli, AHeadFileDrawsAFramePerLineAndStereoDrawsPairs) {
    const auto dir = outDir();
    const std::string heads = (dir / "heads.txt").string();
    std::ofstream(heads) << "# two frames\n0 0 0.6\n0.4,0.1,0.2\n";
    const std::string prefix = (dir / "tracked").string();
    const auto r = runCli("wall --config " + shellQuote(kCave) + " -n 60 --head-file " + shellQuote(heads) + " -o " + shellQuote(prefix));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("head 0.4,0.1,0.2"));
    EXPECT_NE(vol::readPng(prefix + "-front_000.png").pixels, vol::readPng(prefix + "-front_001.png").pixels);
    EXPECT_EQ(vol::readPng(prefix + "-left_001.png").width, 480);
    std::ofstream(heads) << "0 0 0.6\n0 nope 0\n";
    const auto bad = runCli("wall --config " + shellQuote(kCave) + " -n 20 --head-file " + shellQuote(heads) + " -o " + shellQuote(prefix));
    EXPECT_EQ(bad.status, 2) << bad.output;
    EXPECT_THAT(bad.output, HasSubstr("heads.txt: line 2"));
    EXPECT_EQ(runCli("wall --config " + shellQuote(kCave) + " -n 20 --frames 3 -o " + shellQuote(prefix)).status, 2);  // --frames needs --head-udp
    // stereo from the configuration
    const std::string stereo = (dir / "stereo.json").string();
    std::ofstream(stereo) << R"({"walls": [{"name": "front", "lower_left": [-1, -1, -1], "lower_right": [1, -1, -1], "upper_left": [-1, 1, -1],
                                 "pixels": [200, 200]}], "head": [0, 0, 0.5], "stereo": {"mode": "side-by-side", "eye_separation": 0.1}})";
    const auto pair = runCli("wall --config " + shellQuote(stereo) + " -n 60 -o " + shellQuote((dir / "pair").string()));
    ASSERT_EQ(pair.status, 0) << pair.output;
    EXPECT_THAT(pair.output, HasSubstr("stereo side-by-side"));
    const vol::RgbaImage img = vol::readPng((dir / "pair-front.png").string());
    EXPECT_EQ(img.width, 400);
    EXPECT_EQ(img.height, 200);
}

// A tracker sending datagrams: the frames take its positions.
TEST(WallCli, HeadPositionsFromUdp) {
    int port = 0;
    {
        vol::UdpHeadReceiver probe(0);  // a free port, let go again
        port = probe.port();
    }
    std::atomic<bool> done{false};
    std::thread tracker([&] {
        const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        a.sin_port = htons(static_cast<std::uint16_t>(port));
        const std::string sample = "0.3 0 0.2";
        while (!done) {
            ::sendto(fd, sample.data(), sample.size(), 0, reinterpret_cast<const sockaddr*>(&a), sizeof a);
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        ::close(fd);
    });
    const std::string prefix = (outDir() / "udp").string();
    const auto r = runCli("wall --config " + shellQuote(kCave) + " -n 100 --head-udp " + std::to_string(port) +
                          " --frames 2 --head-wait 20 -o " + shellQuote(prefix));
    done = true;
    tracker.join();
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("front_001.png (wall front, 480x480, 100 glyphs, head 0.3,0,0.2"));
}

}  // namespace
