#include "vol/scene/camera/stereo.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vol {

std::string_view stereoModeName(StereoMode mode) {
    switch (mode) {
        case StereoMode::Off: return "off";
        case StereoMode::Anaglyph: return "anaglyph";
        case StereoMode::SideBySide: return "side-by-side";
        case StereoMode::TopBottom: return "top-bottom";
    }
    return "off";
}

std::optional<StereoMode> parseStereoMode(std::string_view name) {
    for (StereoMode m : {StereoMode::Off, StereoMode::Anaglyph, StereoMode::SideBySide, StereoMode::TopBottom})
        if (stereoModeName(m) == name) return m;
    return std::nullopt;
}

float stereoFocalDistance(const Camera& centre, const StereoSettings& s) { return s.focalDistance > 0.0f ? s.focalDistance : centre.distance; }

float stereoSeparation(const Camera& centre, const StereoSettings& s) {
    return s.separation > 0.0f ? s.separation : stereoFocalDistance(centre, s) / 30.0f;
}

Camera stereoEye(const Camera& centre, int eye, const StereoSettings& s) {
    Camera c = centre;
    const float offset = 0.5f * static_cast<float>(eye < 0 ? -1 : 1) * stereoSeparation(centre, s);
    c.eyeOffset = centre.eyeOffset + offset;
    // A point on the centre line at the focal distance lies -offset along right() from the moved eye:
    // it projects at x = -offset / (focal * perspectiveScale) before the shift, so the shift cancels that.
    c.screenShift = centre.screenShift + offset / (stereoFocalDistance(centre, s) * centre.perspectiveScale());
    return c;
}

void stereoEyeSize(StereoMode mode, int width, int height, int& eyeWidth, int& eyeHeight) {
    eyeWidth = mode == StereoMode::SideBySide ? std::max(1, width / 2) : width;
    eyeHeight = mode == StereoMode::TopBottom ? std::max(1, height / 2) : height;
}

RgbaImage composeStereo(const RgbaImage& left, const RgbaImage& right, StereoMode mode) {
    const int w = left.width, h = left.height;
    if (mode == StereoMode::SideBySide || mode == StereoMode::TopBottom) {
        const bool wide = mode == StereoMode::SideBySide;
        RgbaImage out(wide ? 2 * w : w, wide ? h : 2 * h);
        for (int y = 0; y < h; ++y) {
            std::memcpy(out.at(0, y), left.at(0, y), static_cast<std::size_t>(w) * 4);
            std::memcpy(wide ? out.at(w, y) : out.at(0, h + y), right.at(0, y), static_cast<std::size_t>(w) * 4);
        }
        return out;
    }
    if (mode == StereoMode::Off) return left;
    // Half-colour anaglyph: the left eye's luminance (Rec. 601) through the red filter, the right eye's
    // green and blue through the cyan one (less rivalry between the eyes than full colour).
    RgbaImage out(w, h);
    for (std::size_t i = 0; i < out.pixels.size(); i += 4) {
        const float luma = 0.299f * left.pixels[i] + 0.587f * left.pixels[i + 1] + 0.114f * left.pixels[i + 2];
        out.pixels[i] = static_cast<std::uint8_t>(std::min(255.0f, luma + 0.5f));
        out.pixels[i + 1] = right.pixels[i + 1];
        out.pixels[i + 2] = right.pixels[i + 2];
        out.pixels[i + 3] = std::max(left.pixels[i + 3], right.pixels[i + 3]);
    }
    return out;
}

}  // namespace vol
