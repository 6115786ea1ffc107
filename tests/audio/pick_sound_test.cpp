// `volumetrics pick --sound FILE.wav`, run as a child process: the WAV it writes holds the picked glyph's
// tone, whose pitch rises with the value the sound feature is mapped to, and which is louder in the left
// channel for a glyph on the left of the picture (and in the right for one on the right).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "audio/signal.h"
#include "support/process.h"
#include "vol/audio/tone.h"
#include "vol/audio/wav.h"
#include "vol/base/error.h"
#include "vol/scene/camera/camera.h"
#include "support/paths.h"

namespace vol {
namespace {

std::filesystem::path outputDir() {
    const auto d = std::filesystem::path(vol::test::binaryDir()) / "test-output" / "audio";
    std::filesystem::create_directories(d);
    return d;
}

// Four glyphs: A on the left (S = 0.25), B on the right (S = 0.75), C at the bottom (S = 0), D at the top (S = 1).
struct Glyph {
    const char* name;
    glm::vec3 at;
    float sound;
};
constexpr Glyph kGlyphs[] = {{"A", {0.0f, 0.5f, 0.5f}, 0.25f},
                             {"B", {1.0f, 0.5f, 0.5f}, 0.75f},
                             {"C", {0.5f, 0.0f, 0.0f}, 0.0f},
                             {"D", {0.5f, 1.0f, 1.0f}, 1.0f}};

class PickSound : public ::testing::Test {
protected:
    void SetUp() override {
        data_ = outputDir() / "four.csv";
        std::ofstream f(data_);
        f << "X,Y,Z,S\n";
        for (const Glyph& g : kGlyphs) f << g.at.x << "," << g.at.y << "," << g.at.z << "," << g.sound << "\n";
        camera_.azimuth = 0, camera_.elevation = 0;  // looking along -z: x to the right (and --target: not framed)
    }
    std::vector<std::string> args(const Glyph& g, const std::filesystem::path& wav, const std::string& timbre = "organ") const {
        const glm::vec3 p = camera_.project(g.at, 640, 480);
        return {"pick", "--data", data_.string(), "--glyph", "diamond", "--map", "shape=0", "--map", "sound=S", "--azimuth", "0",
                "--elevation", "0", "--target", "0.5,0.5,0.5", "--at", fmt::format("{},{}", static_cast<int>(p.x), static_cast<int>(p.y)), "--sound",
                wav.string(), "--timbre", timbre};
    }
    std::filesystem::path data_;
    Camera camera_;
};

struct Heard {
    double pitch = 0, zeroCrossings = 0, leftRms = 0, rightRms = 0;
    double balanceDb() const { return 20.0 * std::log10(leftRms / rightRms); }
};

Heard listen(const std::filesystem::path& wav) {
    const audio::WavData w = audio::readWav(wav);
    EXPECT_EQ(w.channels, 2);
    EXPECT_EQ(w.sampleRate, 44100);
    EXPECT_GE(w.frames(), static_cast<std::size_t>(0.3 * 44100));
    const std::size_t from = 2205, to = 11025;  // 50..250 ms: past the attack, before the release
    const auto mono = test::channel(w.samples, -1, from, to);
    return {test::autocorrelationPitch(mono, 44100), test::zeroCrossingPitch(mono, 44100),
            test::rms(test::channel(w.samples, 0, from, to)), test::rms(test::channel(w.samples, 1, from, to))};
}

TEST_F(PickSound, PitchRisesWithTheMappedValueAndLeftIsLouderOnTheLeft) {
    const audio::SoundSettings settings;  // the defaults pick uses: two octaves from A3, semitones
    std::vector<Heard> heard;
    for (const Glyph& g : kGlyphs) {
        SCOPED_TRACE(g.name);
        const auto wav = outputDir() / fmt::format("pick_{}.wav", g.name);
        std::filesystem::remove(wav);
        const test::CliResult r = test::runCli(args(g, wav));
        ASSERT_EQ(r.exitCode, 0) << r.describe();
        EXPECT_NE(r.out.find("record"), std::string::npos) << r.describe();
        heard.push_back(listen(wav));
        const double expected = audio::toneFrequency(g.sound, settings);
        EXPECT_NEAR(heard.back().pitch, expected, 0.01 * expected);
        std::fprintf(stderr, "%s: value %.2f, expected %.1f Hz, autocorrelation %.1f Hz, L %.0f R %.0f (%.1f dB)\n", g.name,
                     g.sound, expected, heard.back().pitch, heard.back().leftRms, heard.back().rightRms, heard.back().balanceDb());
    }
    // Pitch rises with the value: C (0) < A (0.25) < B (0.75) < D (1).
    EXPECT_LT(heard[2].pitch, heard[0].pitch);
    EXPECT_LT(heard[0].pitch, heard[1].pitch);
    EXPECT_LT(heard[1].pitch, heard[3].pitch);
    // A on the left is louder on the left, B on the right louder on the right, C and D (centred) balanced.
    EXPECT_GT(heard[0].balanceDb(), 6.0);
    EXPECT_LT(heard[1].balanceDb(), -6.0);
    EXPECT_NEAR(heard[2].balanceDb(), 0.0, 1.0);
    EXPECT_NEAR(heard[3].balanceDb(), 0.0, 1.0);
}

TEST_F(PickSound, SineTimbreByZeroCrossings) {
    // With the pure tone both estimators agree, so the pitch is not an artefact of one method.
    for (const Glyph& g : {kGlyphs[0], kGlyphs[1]}) {
        const auto wav = outputDir() / fmt::format("pick_sine_{}.wav", g.name);
        const test::CliResult r = test::runCli(args(g, wav, "sine"));
        ASSERT_EQ(r.exitCode, 0) << r.describe();
        const Heard h = listen(wav);
        const double expected = audio::toneFrequency(g.sound, {});
        EXPECT_NEAR(h.zeroCrossings, expected, 0.01 * expected) << g.name;
        EXPECT_NEAR(h.pitch, expected, 0.01 * expected) << g.name;
    }
}

TEST_F(PickSound, JsonNamesTheTone) {
    const auto wav = outputDir() / "pick_json.wav";
    auto a = args(kGlyphs[1], wav);
    a.push_back("--json");
    const test::CliResult r = test::runCli(a);
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_NE(r.out.find("\"sound\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(fmt::format("\"hz\": {}.", static_cast<int>(audio::toneFrequency(0.75f, {})))), std::string::npos) << r.out;
    EXPECT_TRUE(std::filesystem::exists(wav));
}

TEST_F(PickSound, BadFlagsAndNothingPicked) {
    // A name without .wav, an unknown timbre, a directory that does not exist: exit 2, the flag named, no file.
    auto a = args(kGlyphs[0], outputDir() / "tone.mp3");
    test::CliResult r = test::runCli(a);
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("--sound"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(outputDir() / "tone.mp3"));
    r = test::runCli(args(kGlyphs[0], outputDir() / "t.wav", "kazoo"));
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("--timbre kazoo"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("sine, organ, clarinet, pluck"), std::string::npos) << r.err;
    r = test::runCli(args(kGlyphs[0], outputDir() / "missing_dir" / "t.wav"));
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("missing_dir"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(outputDir() / "missing_dir"));
    // The background: nothing picked, nothing written, said on stderr.
    const auto none = outputDir() / "nothing.wav";
    std::filesystem::remove(none);
    a = args(kGlyphs[0], none);
    a[a.size() - 5] = "2,2";  // --at
    r = test::runCli(a);
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_NE(r.out.find("nothing at pixel"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("no sound written"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(none));
}

// A cluster glyph's tone (pick --sound on it): the pitch of its records' mean sound value, the gain of
// its size against the largest group's, in the JSON and the WAV.
TEST(PickClusterSound, TheRecordsMeanPitchAndALoudnessForTheirCount) {
    const auto data = outputDir() / "groups.csv";
    {
        std::ofstream f(data);
        f << "X,Y,Z,S,G\n0.45,0.5,0.5,0.2,a\n0.5,0.5,0.5,0.4,a\n0.55,0.5,0.5,0.6,a\n0.1,0.1,0.5,0.9,b\n0.2,0.1,0.5,1.0,b\n";
    }
    Camera cam;
    cam.azimuth = 0, cam.elevation = 0;
    auto pickAt = [&](glm::vec3 at, const std::filesystem::path& wav) {
        const glm::vec3 p = cam.project(at, 640, 480);
        return test::runCli({"pick", "--data", data.string(), "--glyph", "diamond", "--map", "x=X", "--map", "y=Y", "--map", "z=Z", "--map",
                             "sound=S", "--range", "X=0,1", "--range", "Y=0,1", "--range", "Z=0,1", "--range", "S=0,1", "--cluster", "G",
                             "--azimuth", "0", "--elevation", "0", "--target", "0.5,0.5,0.5", "--at",
                             fmt::format("{},{}", static_cast<int>(p.x), static_cast<int>(p.y)), "--sound", wav.string(), "--json"});
    };
    const auto wavA = outputDir() / "cluster_a.wav", wavB = outputDir() / "cluster_b.wav";
    const test::CliResult a = pickAt({0.5f, 0.5f, 0.5f}, wavA);
    ASSERT_EQ(a.exitCode, 0) << a.describe();
    const nlohmann::json ja = nlohmann::json::parse(a.out);
    EXPECT_EQ(ja["cluster"], "G = a") << a.out;
    EXPECT_NEAR(ja["sound"]["hz"].get<double>(), audio::toneFrequency(0.4f, {}), 1e-3) << a.out;
    EXPECT_NEAR(ja["sound"]["gain"].get<double>(), 1.0, 1e-6);
    const Heard heard = listen(wavA);
    EXPECT_NEAR(heard.pitch, audio::toneFrequency(0.4f, {}), 0.02 * audio::toneFrequency(0.4f, {}));
    const test::CliResult b = pickAt({0.15f, 0.1f, 0.5f}, wavB);
    ASSERT_EQ(b.exitCode, 0) << b.describe();
    const nlohmann::json jb = nlohmann::json::parse(b.out);
    EXPECT_EQ(jb["cluster"], "G = b") << b.out;
    EXPECT_NEAR(jb["sound"]["hz"].get<double>(), audio::toneFrequency(0.95f, {}), 1e-3);
    EXPECT_NEAR(jb["sound"]["gain"].get<double>(), 0.3 + 0.7 * std::log(3.0) / std::log(4.0), 1e-5);
    EXPECT_TRUE(std::filesystem::exists(wavB));
}

}  // namespace
}  // namespace vol
