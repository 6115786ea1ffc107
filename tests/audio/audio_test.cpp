// The sound feature's tones (vol/audio): pitch within the musical range, the timbres, where a glyph is
// heard from, the OpenAL Soft loopback mix (left/right balance) and WAV files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <glm/geometric.hpp>

#include "audio/signal.h"
#include "vol/audio/openal_output.h"
#include "vol/audio/spatial.h"
#include "vol/audio/tone.h"
#include "vol/audio/wav.h"
#include "vol/base/error.h"
#include "vol/glyphs/glyph_type.h"
#include "support/paths.h"

namespace vol::audio {
namespace {

std::filesystem::path outputDir() {
    const auto d = std::filesystem::path(vol::test::binaryDir()) / "test-output" / "audio";
    std::filesystem::create_directories(d);
    return d;
}

std::vector<double> asDouble(const std::vector<std::int16_t>& v, std::size_t from, std::size_t to) {
    std::vector<double> x;
    for (std::size_t i = from; i < std::min(to, v.size()); ++i) x.push_back(v[i]);
    return x;
}

TEST(Tone, FrequencyCoversTwoOctavesFromA3) {
    const SoundSettings s;
    EXPECT_FLOAT_EQ(toneFrequency(0.0f, s), 220.0f);
    EXPECT_NEAR(toneFrequency(0.5f, s), 440.0f, 1e-3);
    EXPECT_NEAR(toneFrequency(1.0f, s), 880.0f, 1e-3);
    EXPECT_FLOAT_EQ(toneFrequency(-3.0f, s), 220.0f);  // clamped
    EXPECT_NEAR(toneFrequency(7.0f, s), 880.0f, 1e-3);
    EXPECT_FLOAT_EQ(toneFrequency(std::nanf(""), s), 220.0f);
}

TEST(Tone, SemitonesSnapAndNeverFall) {
    const SoundSettings s;
    float previous = 0.0f;
    std::set<long> notes;
    for (int i = 0; i <= 1000; ++i) {
        const float f = toneFrequency(static_cast<float>(i) / 1000.0f, s);
        EXPECT_GE(f, previous);
        previous = f;
        const double semis = 12.0 * std::log2(f / 220.0);
        EXPECT_NEAR(semis, std::round(semis), 1e-3) << i;
        notes.insert(std::lround(semis));
    }
    EXPECT_EQ(notes.size(), 25u);  // A3 .. A5
    SoundSettings smooth = s;
    smooth.semitones = false;
    EXPECT_LT(toneFrequency(0.50f, smooth), toneFrequency(0.51f, smooth));
    EXPECT_NEAR(toneFrequency(0.25f, smooth), 220.0 * std::sqrt(2.0), 1e-2);
}

TEST(Tone, EveryTimbreSoundsAtItsPitch) {
    for (Timbre t : kTimbres) {
        SCOPED_TRACE(std::string(timbreName(t)));
        for (float hz : {220.0f, 311.13f, 880.0f}) {
            const SoundSettings s{.timbre = t};
            const auto tone = synthesizeTone(hz, s, 44100);
            EXPECT_EQ(tone.size(), static_cast<std::size_t>(std::lround(s.seconds * 44100)));
            const auto x = asDouble(tone, 2205, 2205 + 8820);  // 50..250 ms
            EXPECT_NEAR(test::autocorrelationPitch(x, 44100), hz, 0.005 * hz) << hz;
            // Starts and ends silent (attack and release), peaks near the volume.
            EXPECT_EQ(tone.front(), 0);
            EXPECT_LE(std::abs(tone.back()), 200);
            int peak = 0;
            for (auto v : tone) peak = std::max(peak, std::abs(static_cast<int>(v)));
            EXPECT_LE(peak, static_cast<int>(32767 * s.volume) + 1);
            EXPECT_GT(peak, static_cast<int>(32767 * s.volume * (t == Timbre::Pluck ? 0.3 : 0.5)));
        }
    }
    // The timbres differ in their waveform, not only in name.
    const auto sine = synthesizeTone(440.0f, {.timbre = Timbre::Sine}, 44100);
    const auto organ = synthesizeTone(440.0f, {.timbre = Timbre::Organ}, 44100);
    EXPECT_NEAR(test::zeroCrossingPitch(asDouble(sine, 2205, 11025), 44100), 440.0, 2.0);
    double diff = 0;
    for (std::size_t i = 0; i < sine.size(); ++i) diff += std::abs(sine[i] - organ[i]);
    EXPECT_GT(diff / static_cast<double>(sine.size()), 1000.0);
    EXPECT_EQ(parseTimbre("clarinet"), Timbre::Clarinet);
    EXPECT_FALSE(parseTimbre("kazoo"));
    EXPECT_EQ(timbreNames(), "sine, organ, clarinet, pluck");
}

TEST(Spatial, HeardWhereItIsSeen) {
    Camera cam;
    cam.azimuth = 0, cam.elevation = 0;  // looking along -z: world x is to the right
    const glm::vec3 left = listenerDirection(cam, {0.0f, 0.5f, 0.5f}, 640, 480);
    const glm::vec3 right = listenerDirection(cam, {1.0f, 0.5f, 0.5f}, 640, 480);
    const glm::vec3 centre = listenerDirection(cam, {0.5f, 0.5f, 0.5f}, 640, 480);
    const glm::vec3 above = listenerDirection(cam, {0.5f, 1.0f, 0.5f}, 640, 480);
    EXPECT_LT(left.x, -0.3f);
    EXPECT_GT(right.x, 0.3f);
    EXPECT_NEAR(left.x, -right.x, 1e-5);
    EXPECT_NEAR(centre.x, 0.0f, 1e-5);
    EXPECT_NEAR(centre.z, -1.0f, 1e-5);
    EXPECT_GT(above.y, 0.3f);
    for (const glm::vec3& d : {left, right, centre, above}) {
        EXPECT_NEAR(glm::length(d), 1.0f, 1e-5);
        EXPECT_LT(d.z, 0.0f);  // ahead
    }
    // The image's half height is 45 degrees: a point at the top edge of the image is heard 45 degrees up.
    const glm::vec3 top = listenerDirection(cam, cam.target + cam.up() * cam.halfHeight(), 640, 480);
    EXPECT_NEAR(top.y, std::sqrt(0.5f), 1e-4);
    // Turned half round, the same point is heard on the other side.
    cam.azimuth = 180;
    EXPECT_GT(listenerDirection(cam, {0.0f, 0.5f, 0.5f}, 640, 480).x, 0.3f);
    // Behind a perspective camera: heard from behind.
    cam.projection = Projection::Perspective;
    const glm::vec3 behind = listenerDirection(cam, cam.eye() - cam.forward(), 640, 480);
    EXPECT_GT(behind.z, 0.99f);
}

Scene soundScene() {
    Scene s;
    s.type = findGlyphType("diamond");
    for (int i = 0; i < 5; ++i) {
        GlyphInstance g;
        g.record = static_cast<std::uint32_t>(i);
        g.values[index(Feature::X)] = 0.5f + 0.1f * static_cast<float>(i);
        g.values[index(Feature::Y)] = g.values[index(Feature::Z)] = 0.5f;
        g.values[index(Feature::Sound)] = 0.25f * static_cast<float>(i);
        s.glyphs.push_back(g);
    }
    return s;
}

TEST(Spatial, GlyphVoiceAndSonar) {
    const Scene s = soundScene();
    Camera cam;
    cam.azimuth = 0, cam.elevation = 0;
    const SoundSettings settings;
    const Voice v = glyphVoice(s, 2, cam, 640, 480, settings);
    EXPECT_NEAR(v.hz, 440.0f, 1e-3);
    EXPECT_GT(v.direction.x, 0.0f);
    EXPECT_EQ(v.gain, 1.0f);
    // Orthographic: the sonar listens at the target (0.5, 0.5, 0.5); glyph 0 sits there.
    EXPECT_EQ(nearestGlyphs(s, cam, 3, 1.0f), (std::vector<std::size_t>{0, 1, 2}));
    EXPECT_EQ(nearestGlyphs(s, cam, 10, 0.15f), (std::vector<std::size_t>{0, 1}));
    // Within 0.4: gains min(1, 0.1 / d), one after another 0.2 s apart.
    const auto voices = sonarVoices(s, cam, 640, 480, settings, 3, 0.4f, 0.2f);
    ASSERT_EQ(voices.size(), 3u);
    EXPECT_FLOAT_EQ(voices[0].delaySeconds, 0.0f);
    EXPECT_FLOAT_EQ(voices[2].delaySeconds, 0.4f);
    EXPECT_EQ(voices[0].gain, 1.0f);  // at the listening point
    EXPECT_NEAR(voices[1].gain, 1.0f, 1e-4);
    EXPECT_NEAR(voices[2].gain, 0.5f, 1e-4);
    EXPECT_LT(voices[0].hz, voices[2].hz);
}

TEST(Spatial, AClusterSoundsAtItsRecordsMeanAsLoudAsItIsLarge) {
    Scene s = soundScene();  // five glyphs, sound 0, 0.25, ..., 1
    const std::size_t n = s.glyphs.size();
    GlyphInstance shell = s.glyphs[0];
    shell.record = kNoRecord;
    shell.values[index(Feature::Sound)] = 0.9f;  // not what the tone is made from
    s.glyphs.push_back(shell);
    s.glyphs.push_back(shell);
    auto set = std::make_shared<ClusterSet>();
    set->groups = {{.shell = static_cast<std::uint32_t>(n), .members = {0, 1, 2, 3}, .label = "big"},
                   {.shell = static_cast<std::uint32_t>(n + 1), .members = {4}, .label = "one"}};
    s.clusters = set;
    Camera cam;
    cam.azimuth = 0, cam.elevation = 0;
    const SoundSettings settings;
    const Voice big = clusterVoice(s, set->groups[0], cam, 640, 480, settings);
    EXPECT_FLOAT_EQ(big.hz, toneFrequency(0.375f, settings));  // (0 + 0.25 + 0.5 + 0.75) / 4
    EXPECT_FLOAT_EQ(big.gain, 1.0f);                          // the largest group
    const Voice one = clusterVoice(s, set->groups[1], cam, 640, 480, settings);
    EXPECT_FLOAT_EQ(one.hz, toneFrequency(1.0f, settings));
    EXPECT_NEAR(one.gain, 0.3 + 0.7 * std::log(2.0) / std::log(5.0), 1e-6);
    // the formula: louder with more records, full at the largest
    EXPECT_LT(clusterGain(1, 100), clusterGain(10, 100));
    EXPECT_LT(clusterGain(10, 100), clusterGain(100, 100));
    EXPECT_FLOAT_EQ(clusterGain(100, 100), 1.0f);
    EXPECT_FLOAT_EQ(clusterGain(1, 1), 1.0f);
}

TEST(Spatial, DensityAheadCountsTheRecordsInTheCone) {
    Scene s;
    s.type = findGlyphType("cross");
    auto at = [&](float x, float y, float z, std::uint32_t record) {
        GlyphInstance g;
        g.record = record;
        g.values[index(Feature::X)] = x, g.values[index(Feature::Y)] = y, g.values[index(Feature::Z)] = z;
        s.glyphs.push_back(g);
    };
    Camera cam;  // looking along -z at (0.5, 0.5, 0.5) from 3 away
    cam.azimuth = 0, cam.elevation = 0;
    ASSERT_NEAR(cam.forward().z, -1.0f, 1e-5);
    const glm::vec3 eye = cam.eye();
    at(0.5f, 0.5f, 0.5f, 0);                                                   // on the axis
    at(0.5f + 0.2f * std::tan(0.2f), 0.5f, eye.z - 0.2f, 1);                   // 0.2 ahead, 11.5 degrees off: inside
    at(0.5f + 0.2f * std::tan(0.35f), 0.5f, eye.z - 0.2f, 2);                  // 20 degrees off: outside
    at(0.5f, 0.5f, eye.z + 1.0f, 3);                                           // behind the eye
    at(0.5f, 0.5f, 0.2f, kNoRecord);                                           // a cluster glyph: not a record
    EXPECT_EQ(recordsAhead(s, cam), 2u);
    EXPECT_EQ(recordsAhead(s, cam, 25.0f), 3u);
    const SoundSettings settings;
    EXPECT_FLOAT_EQ(densityVoice(0, 4, settings).hz, settings.lowHz);
    EXPECT_FLOAT_EQ(densityVoice(4, 4, settings).hz, toneFrequency(1.0f, settings));
    EXPECT_LT(densityVoice(1, 4, settings).hz, densityVoice(2, 4, settings).hz);
    EXPECT_FLOAT_EQ(densityVoice(0, 0, settings).hz, settings.lowHz);
}

TEST(Spatial, TheDensitySonarsRateModeClicksFasterWithMoreRecordsAhead) {
    EXPECT_EQ(densityClickRate(0, 100), 0.0f);  // none ahead: silence
    EXPECT_EQ(densityClickRate(5, 0), 0.0f);
    EXPECT_FLOAT_EQ(densityClickRate(100, 100), kMaxClickRate);
    EXPECT_FLOAT_EQ(densityClickRate(1000, 100), kMaxClickRate);
    float last = 0.0f;
    for (std::size_t ahead : {1u, 2u, 5u, 20u, 60u, 99u}) {
        const float r = densityClickRate(ahead, 100);
        EXPECT_GT(r, last) << ahead;
        EXPECT_GE(r, kMinClickRate);
        last = r;
    }
    EXPECT_FLOAT_EQ(densityClickRate(9, 99), kMinClickRate + (kMaxClickRate - kMinClickRate) * 0.5f);  // ln 10 / ln 100
    const SoundSettings settings;
    const Voice click = densityClick(settings);
    EXPECT_FLOAT_EQ(click.hz, toneFrequency(1.0f, settings));
    EXPECT_FLOAT_EQ(clickSettings(settings).seconds, kClickSeconds);
    EXPECT_EQ(synthesizeTone(click.hz, clickSettings(settings), 48000).size(), static_cast<std::size_t>(kClickSeconds * 48000 + 0.5f));
}

TEST(Loopback, LeftVoiceIsLouderOnTheLeft) {
    const SoundSettings s{.timbre = Timbre::Sine};
    const glm::vec3 dirs[] = {glm::normalize(glm::vec3(-1, 0, -1)), {0, 0, -1}, glm::normalize(glm::vec3(1, 0, -1))};
    double balance[3];
    for (int i = 0; i < 3; ++i) {
        const Voice v{.hz = 440.0f, .direction = dirs[i]};
        const auto out = renderVoices(std::span(&v, 1), s, 44100);
        ASSERT_GE(out.size() / 2, static_cast<std::size_t>(s.seconds * 44100));
        const double l = test::rms(test::channel(out, 0, 2205, 11025)), r = test::rms(test::channel(out, 1, 2205, 11025));
        balance[i] = 20.0 * std::log10(l / r);
        EXPECT_GT(l + r, 1000.0);
        EXPECT_NEAR(test::autocorrelationPitch(test::channel(out, -1, 2205, 11025), 44100), 440.0, 2.0);
    }
    EXPECT_GT(balance[0], 6.0);  // dB
    EXPECT_NEAR(balance[1], 0.0, 0.5);
    EXPECT_LT(balance[2], -6.0);
}

TEST(Loopback, DelayedVoicesStartAtTheirSample) {
    const SoundSettings s{.timbre = Timbre::Sine, .seconds = 0.1f};
    const Voice voices[] = {{.hz = 440.0f}, {.hz = 660.0f, .delaySeconds = 0.3f}};
    const auto out = renderVoices(voices, s, 44100);
    // 0.3 + 0.1 s (+ 20 ms): the second tone is there, after silence.
    ASSERT_GE(out.size() / 2, static_cast<std::size_t>(0.4 * 44100));
    EXPECT_LT(test::rms(test::channel(out, -1, 6615, 13000)), 5.0);   // 150..295 ms: silent
    EXPECT_GT(test::rms(test::channel(out, -1, 13450, 16700)), 500.0);  // 305..380 ms: the second tone
    EXPECT_NEAR(test::autocorrelationPitch(test::channel(out, -1, 13450, 16700), 44100), 660.0, 4.0);
}

TEST(Wav, RoundTripAndErrors) {
    const auto path = outputDir() / "round_trip.wav";
    WavData w{.channels = 2, .sampleRate = 44100, .samples = {0, 1, -1, 32767, -32768, 1234}};
    writeWav(path, w);
    EXPECT_EQ(std::filesystem::file_size(path), 44u + 12u);
    const WavData r = readWav(path);
    EXPECT_EQ(r.channels, 2);
    EXPECT_EQ(r.sampleRate, 44100);
    EXPECT_EQ(r.samples, w.samples);
    EXPECT_EQ(r.frames(), 3u);
    // Not a WAV; a directory that does not exist (no file left behind).
    const auto junk = outputDir() / "junk.wav";
    std::ofstream(junk) << "hello";
    EXPECT_THROW(readWav(junk), InputError);
    EXPECT_THROW(readWav(outputDir() / "none.wav"), InputError);
    EXPECT_THROW(writeWav(outputDir() / "no" / "such" / "dir.wav", w), InputError);
    EXPECT_FALSE(std::filesystem::exists(outputDir() / "no"));
}

}  // namespace
}  // namespace vol::audio
