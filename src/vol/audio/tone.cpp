#include "vol/audio/tone.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace vol::audio {

namespace {
constexpr std::array<std::string_view, 4> kNames = {"sine", "organ", "clarinet", "pluck"};

struct Partial {
    int harmonic;
    float amplitude;
    float decay;  // 1/s; 0 = steady
};

std::vector<Partial> partials(Timbre t) {
    switch (t) {
    case Timbre::Sine: return {{1, 1.0f, 0.0f}};
    case Timbre::Organ: return {{1, 1.0f, 0.0f}, {2, 0.5f, 0.0f}, {3, 1.0f / 3.0f, 0.0f}, {4, 0.25f, 0.0f}};
    case Timbre::Clarinet: return {{1, 1.0f, 0.0f}, {3, 1.0f / 3.0f, 0.0f}, {5, 0.2f, 0.0f}, {7, 1.0f / 7.0f, 0.0f}};
    case Timbre::Pluck:
        return {{1, 1.0f, 5.0f}, {2, 0.6f, 8.0f}, {3, 0.4f, 11.0f}, {4, 0.25f, 14.0f}, {5, 0.15f, 17.0f}, {6, 0.1f, 20.0f}};
    }
    return {{1, 1.0f, 0.0f}};
}
}  // namespace

std::string_view timbreName(Timbre t) { return kNames[static_cast<std::size_t>(t)]; }

std::optional<Timbre> parseTimbre(std::string_view name) {
    for (std::size_t i = 0; i < kNames.size(); ++i)
        if (kNames[i] == name) return static_cast<Timbre>(i);
    return std::nullopt;
}

std::string timbreNames() {
    std::string s;
    for (std::string_view n : kNames) s += (s.empty() ? "" : ", ") + std::string(n);
    return s;
}

float toneFrequency(float value, const SoundSettings& settings) {
    const float v = std::isnan(value) ? 0.0f : std::clamp(value, 0.0f, 1.0f);
    float steps = settings.octaves * v;  // in octaves above lowHz
    if (settings.semitones) steps = std::round(steps * 12.0f) / 12.0f;
    return settings.lowHz * std::exp2(steps);
}

std::vector<std::int16_t> synthesizeTone(float hz, const SoundSettings& settings, int sampleRate) {
    const int n = std::max(1, static_cast<int>(std::lround(settings.seconds * static_cast<float>(sampleRate))));
    std::vector<float> wave(static_cast<std::size_t>(n), 0.0f);
    const double rate = sampleRate, twoPi = 2.0 * std::numbers::pi;
    float norm = 0.0f;
    for (const Partial& p : partials(settings.timbre)) {
        const double f = hz * p.harmonic;
        if (f >= 0.5 * rate) continue;  // no aliasing
        norm += p.amplitude;
        for (int i = 0; i < n; ++i) {
            const double t = i / rate;
            wave[static_cast<std::size_t>(i)] +=
                static_cast<float>(p.amplitude * std::exp(-p.decay * t) * std::sin(twoPi * f * t));
        }
    }
    const int attack = std::max(1, sampleRate / 100), release = std::min(n / 2, sampleRate * 8 / 100);
    std::vector<std::int16_t> out(static_cast<std::size_t>(n));
    const float scale = norm > 0.0f ? 32767.0f * std::clamp(settings.volume, 0.0f, 1.0f) / norm : 0.0f;
    for (int i = 0; i < n; ++i) {
        float env = 1.0f;
        if (i < attack) env = static_cast<float>(i) / static_cast<float>(attack);
        if (n - 1 - i < release) env = std::min(env, static_cast<float>(n - 1 - i) / static_cast<float>(release));
        const float s = std::clamp(wave[static_cast<std::size_t>(i)] * env * scale, -32767.0f, 32767.0f);
        out[static_cast<std::size_t>(i)] = static_cast<std::int16_t>(std::lround(s));
    }
    return out;
}

}  // namespace vol::audio
