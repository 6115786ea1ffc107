#include "vol/glyphs/palette.h"

#include <algorithm>
#include <cmath>

namespace vol {

std::array<Rgb, kFeatureCount> ColourSettings::defaultHues() {
    std::array<Rgb, kFeatureCount> h{};
    h[index(Feature::Colour1)] = {1.0f, 0.55f, 0.0f};      // orange
    h[index(Feature::Colour2)] = {0.0f, 0.45f, 1.0f};      // blue
    h[index(Feature::SandColour1)] = {0.0f, 1.0f, 0.0f};   // green (seed table H.1)
    h[index(Feature::SandColour2)] = {1.0f, 0.0f, 0.0f};   // red
    h[index(Feature::HeadColour1)] = {0.0f, 1.0f, 1.0f};   // cyan
    h[index(Feature::HeadColour2)] = {1.0f, 1.0f, 0.0f};   // yellow
    h[index(Feature::FootColour1)] = {1.0f, 0.0f, 1.0f};   // magenta
    h[index(Feature::FootColour2)] = {0.0f, 0.0f, 1.0f};   // blue
    return h;
}

namespace {
float quantize(float v, int steps) {
    v = std::clamp(v, 0.0f, 1.0f);
    if (steps < 2) return v;
    return std::round(v * static_cast<float>(steps - 1)) / static_cast<float>(steps - 1);
}
}  // namespace

Rgb viridis(float t) {
    // Samples of matplotlib's viridis at t = 0, 1/8, ..., 1, linearly interpolated.
    static constexpr Rgb kStops[9] = {{0.267f, 0.005f, 0.329f}, {0.283f, 0.141f, 0.458f}, {0.254f, 0.265f, 0.530f},
                                      {0.207f, 0.372f, 0.553f}, {0.164f, 0.471f, 0.558f}, {0.128f, 0.567f, 0.551f},
                                      {0.135f, 0.659f, 0.518f}, {0.478f, 0.821f, 0.318f}, {0.993f, 0.906f, 0.144f}};
    t = std::clamp(t, 0.0f, 1.0f) * 8.0f;
    const int i = std::min(7, static_cast<int>(t));
    const float f = t - static_cast<float>(i);
    const Rgb& a = kStops[i];
    const Rgb& b = kStops[i + 1];
    return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

Rgb partColour(Feature first, Feature second, const FeatureValues& values, const ColourSettings& s) {
    const float v1 = quantize(values[index(first)], s.quantizeSteps);
    const float v2 = quantize(values[index(second)], s.quantizeSteps);
    if (s.mode == ColourMode::Viridis) {
        Rgb c = viridis(v1);
        const float w = 0.5f * v2;
        return {c.r + w * (1 - c.r), c.g + w * (1 - c.g), c.b + w * (1 - c.b)};
    }
    const Rgb& h1 = s.hues[index(first)];
    const Rgb& h2 = s.hues[index(second)];
    auto mix = [&](float a, float b) { return std::min(1.0f, kBaseGrey + v1 * a + v2 * b); };
    return {mix(h1.r, h2.r), mix(h1.g, h2.g), mix(h1.b, h2.b)};
}

}  // namespace vol
