// MP4 films (DESIGN 14): `render --orbit K -o film.mp4` is one film of K frames (ffprobe counts them),
// its first frame (decoded by ffmpeg) the PNG of frame 0 within the codec's tolerance below, odd sides
// padded, and a film that is not finished leaves nothing.
#include <gtest/gtest.h>

#include <sstream>

#include "export/export_test_util.h"
#include "support/temp_dir.h"
#include "vol/export/picture_format.h"
#include "vol/export/picture_output.h"
#include "vol/io/png.h"

namespace vol {
namespace {

using test::TempDir;

// H.264 at constant quality 10 with full chroma (4:4:4), or MPEG-4 part 2 at quantizer 2 where FFmpeg
// lacks libx264: the decoded frame's mean difference from the PNG, levels per channel.
constexpr double kFilmMeanTolerance = 3.0;

std::vector<std::string> renderArgs(const std::string& out, int orbit, int width = 160, int height = 120) {
    return {"render", "-n", "60", "--glyph", "cross", "--orbit", std::to_string(orbit), "--width", std::to_string(width), "--height",
            std::to_string(height), "-d", "16", "-o", out};
}

// ffprobe's account of the film's video stream: "codec,width,height,frames".
std::string probe(const std::string& film) {
    const test::CliResult r = test::runTool({"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                                             "stream=codec_name,width,height,nb_read_frames", "-of", "csv=p=0", film});
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    std::string s = r.out;
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    return s;
}

TEST(Film, AnOrbitIsOneFilmOfKFrames) {
    if (const std::string why = formatUnavailable(PictureFormat::Mp4); !why.empty()) GTEST_SKIP() << why;
    TempDir dir("film");
    const test::CliResult r = test::runCli(renderArgs(dir / "orbit.mp4", 7));
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_EQ(test::filesIn(dir.path()), std::vector<std::string>{"orbit.mp4"}) << "one film, no frames beside it, no temporary";
    const bool h264 = r.err.find("H.264 (libx264") != std::string::npos;
    EXPECT_TRUE(h264 || r.err.find("MPEG-4 part 2") != std::string::npos) << "the output names the codec\n" << r.describe();
    EXPECT_NE(r.err.find("7 frames at 30 per second"), std::string::npos) << r.describe();
    EXPECT_EQ(probe(dir / "orbit.mp4"), std::string(h264 ? "h264" : "mpeg4") + ",160,120,7");
    // --fps sets the rate the container says
    ASSERT_EQ(test::runCli([&] { auto a = renderArgs(dir / "slow.mp4", 3); a.insert(a.end(), {"--fps", "12"}); return a; }()).exitCode, 0);
    const test::CliResult rate = test::runTool({"ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries", "stream=r_frame_rate", "-of",
                                                "csv=p=0", dir / "slow.mp4"});
    EXPECT_EQ(rate.out.substr(0, 5), "12/1\n") << rate.describe();
}

TEST(Film, TheFirstFrameIsThePngOfFrameZeroWithinTheCodecsTolerance) {
    if (const std::string why = formatUnavailable(PictureFormat::Mp4); !why.empty()) GTEST_SKIP() << why;
    TempDir dir("film-frame");
    ASSERT_EQ(test::runCli(renderArgs(dir / "frames.png", 4)).exitCode, 0);
    ASSERT_EQ(test::runCli(renderArgs(dir / "film.mp4", 4)).exitCode, 0);
    for (int f : {0, 2}) {
        SCOPED_TRACE(f);
        const std::string png = dir / ("decoded_" + std::to_string(f) + ".png");
        const test::CliResult r = test::runTool({"ffmpeg", "-v", "error", "-i", dir / "film.mp4", "-vf", "select=eq(n\\," + std::to_string(f) + ")",
                                                 "-frames:v", "1", "-pix_fmt", "rgba", png});
        ASSERT_EQ(r.exitCode, 0) << r.describe();
        const RgbaImage decoded = readPng(png), expected = readPng(dir / ("frames_00" + std::to_string(f) + ".png"));
        ASSERT_EQ(decoded.width, expected.width);
        ASSERT_EQ(decoded.height, expected.height);
        double sum = 0;
        std::size_t lit = 0;
        for (std::size_t i = 0; i < decoded.pixels.size(); ++i)
            if (i % 4 != 3) sum += std::abs(decoded.pixels[i] - expected.pixels[i]), lit += expected.pixels[i] > 40;
        EXPECT_GT(lit, 500u) << "a picture with something in it";
        EXPECT_LE(sum / (3.0 * decoded.width * decoded.height), kFilmMeanTolerance) << "mean levels";
    }
    // the frames differ (the camera orbits): the comparison would see a wrong frame
    EXPECT_NE(test::readFile(dir / "frames_000.png"), test::readFile(dir / "frames_002.png"));
}

TEST(Film, OddSidesArePaddedToEvenOnes) {
    if (const std::string why = formatUnavailable(PictureFormat::Mp4); !why.empty()) GTEST_SKIP() << why;
    TempDir dir("film-odd");
    const test::CliResult r = test::runCli(renderArgs(dir / "odd.mp4", 2, 81, 61));
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_NE(r.err.find("padded to an even 82x62"), std::string::npos) << r.describe();
    const std::string p = probe(dir / "odd.mp4");
    EXPECT_NE(p.find(",82,62,2"), std::string::npos) << p;
}

TEST(Film, AFilmNotFinishedLeavesNothing) {
    if (const std::string why = formatUnavailable(PictureFormat::Mp4); !why.empty()) GTEST_SKIP() << why;
    TempDir dir("film-atomic");
    RgbaImage frame(64, 48);
    for (std::size_t i = 0; i < frame.pixels.size(); ++i) frame.pixels[i] = static_cast<std::uint8_t>(i % 4 == 3 ? 255 : i * 7);
    {
        PictureOutput out(dir / "dropped.mp4", PictureFormat::Mp4, 3);
        out.add(0, frame);
        out.add(1, frame);
        EXPECT_EQ(test::filesIn(dir.path()).size(), 1u) << "the temporary, while it is written";
    }
    EXPECT_TRUE(test::filesIn(dir.path()).empty()) << "an unfinished film leaves nothing";
    PictureOutput out(dir / "kept.mp4", PictureFormat::Mp4, 2);
    out.add(0, frame);
    out.add(1, frame);
    EXPECT_THROW(out.add(2, RgbaImage(32, 32)), std::invalid_argument);
    out.finish();
    EXPECT_EQ(test::filesIn(dir.path()), std::vector<std::string>{"kept.mp4"});
    EXPECT_NE(probe(dir / "kept.mp4").find(",64,48,2"), std::string::npos);
}

}  // namespace
}  // namespace vol
