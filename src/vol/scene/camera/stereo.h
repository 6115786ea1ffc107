#pragma once
// Stereo pairs (DESIGN 12): two eyes apart along the camera's right, each with an off-axis (asymmetric)
// frustum so that both see the focal plane alike (no toe-in: no vertical parallax), and the ways to put
// the two pictures into one image.
#include <optional>
#include <string_view>

#include "vol/base/image.h"
#include "vol/scene/camera/camera.h"

namespace vol {

enum class StereoMode : unsigned char {
    Off,
    Anaglyph,    // red-cyan: the left eye's luminance in red, the right eye's green and blue
    SideBySide,  // left | right (render: each eye at the full size, the image twice as wide; the viewer: half each)
    TopBottom,   // left over right (render: the image twice as high; the viewer: half each)
};
std::string_view stereoModeName(StereoMode mode);
/// "off", "anaglyph", "side-by-side" or "top-bottom"; nullopt otherwise.
std::optional<StereoMode> parseStereoMode(std::string_view name);

struct StereoSettings {
    StereoMode mode = StereoMode::Off;
    float focalDistance = 0.0f;  // world units from the eyes to the plane seen without parallax; 0: the camera's distance to its target
    float separation = 0.0f;     // world units between the eyes; 0: a thirtieth of the focal distance
    bool operator==(const StereoSettings&) const = default;
};

/// The size of each eye's picture in a view of this size: anaglyph the whole, side by side half as
/// wide, top and bottom half as high (at least 1 pixel).
void stereoEyeSize(StereoMode mode, int width, int height, int& eyeWidth, int& eyeHeight);

/// The focal distance and eye separation the settings stand for with this camera (their defaults filled in).
float stereoFocalDistance(const Camera& centre, const StereoSettings& s);
float stereoSeparation(const Camera& centre, const StereoSettings& s);

/// The camera of one eye (eye -1: left, +1: right) of a perspective camera: offset by half the separation
/// along right(), its image shifted so that a point on the focal plane projects where the centre camera
/// projects it. @pre centre.projection == Perspective (an orthographic view has no parallax)
Camera stereoEye(const Camera& centre, int eye, const StereoSettings& s);

/// The two eyes' pictures (of one size) in one image as the mode puts them.
RgbaImage composeStereo(const RgbaImage& left, const RgbaImage& right, StereoMode mode);

}  // namespace vol
