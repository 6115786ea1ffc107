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

Palette dimmed(const Palette& p) {
    Palette out = p;
    for (Rgba& c : out) {
        const float grey = 0.3f * (c.r + c.g + c.b) / 3.0f + 0.1f;
        c.r = 0.3f * c.r + 0.7f * grey, c.g = 0.3f * c.g + 0.7f * grey, c.b = 0.3f * c.b + 0.7f * grey;
        c.a *= 0.25f;
    }
    return out;
}

Rgb liftedViridis(float t) { return viridis(kViridisFloor + (1.0f - kViridisFloor) * std::clamp(t, 0.0f, 1.0f)); }

Rgb categoricalColour(int code) {
    static constexpr Rgb kTableau[kCategoricalColours] = {{0.122f, 0.467f, 0.706f}, {1.000f, 0.498f, 0.055f}, {0.173f, 0.627f, 0.173f},
                                                          {0.839f, 0.153f, 0.157f}, {0.580f, 0.404f, 0.741f}, {0.549f, 0.337f, 0.294f},
                                                          {0.890f, 0.467f, 0.761f}, {0.498f, 0.498f, 0.498f}, {0.737f, 0.741f, 0.133f},
                                                          {0.090f, 0.745f, 0.812f}};
    code = std::max(code, 0);
    const Rgb& c = kTableau[code % kCategoricalColours];
    const float w = std::min(0.75f, 0.35f * static_cast<float>(code / kCategoricalColours));  // lighter each round
    return {c.r + w * (1 - c.r), c.g + w * (1 - c.g), c.b + w * (1 - c.b)};
}

Rgb partColour(Feature first, Feature second, const FeatureValues& values, const ColourSettings& s) {
    auto category = [&](Feature f) {
        const int n = s.categories[index(f)];
        return static_cast<int>(std::lround(std::clamp(values[index(f)], 0.0f, 1.0f) * static_cast<float>(std::max(n - 1, 0))));
    };
    auto lighten = [](Rgb c, float w) { return Rgb{c.r + w * (1 - c.r), c.g + w * (1 - c.g), c.b + w * (1 - c.b)}; };
    if (s.categories[index(first)] > 0) return lighten(categoricalColour(category(first)), 0.5f * quantize(values[index(second)], s.quantizeSteps));
    if (s.categories[index(second)] > 0) return lighten(categoricalColour(category(second)), 0.5f * quantize(values[index(first)], s.quantizeSteps));
    const float v1 = quantize(values[index(first)], s.quantizeSteps);
    const float v2 = quantize(values[index(second)], s.quantizeSteps);
    if (s.mode == ColourMode::Viridis) return lighten(liftedViridis(v1), 0.5f * v2);
    const Rgb& h1 = s.hues[index(first)];
    const Rgb& h2 = s.hues[index(second)];
    auto mix = [&](float a, float b) { return std::min(1.0f, kBaseGrey + v1 * a + v2 * b); };
    return {mix(h1.r, h2.r), mix(h1.g, h2.g), mix(h1.b, h2.b)};
}

}  // namespace vol
