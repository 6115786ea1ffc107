#include "vol/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vol {

float defaultGlyphSize(std::size_t glyphs) {
    if (glyphs <= 1000) return 0.04f;
    return 0.04f * static_cast<float>(std::cbrt(1000.0 / static_cast<double>(glyphs)));
}

std::string_view texturePatternName(TexturePattern p) {
    switch (p) {
        case TexturePattern::Noise: return "noise";
        case TexturePattern::Stripes: return "stripes";
        case TexturePattern::Dots: return "dots";
    }
    return "noise";
}

std::optional<TexturePattern> parseTexturePattern(std::string_view name) {
    for (TexturePattern p : {TexturePattern::Noise, TexturePattern::Stripes, TexturePattern::Dots})
        if (texturePatternName(p) == name) return p;
    return std::nullopt;
}

std::string_view backgroundName(Background b) {
    switch (b) {
        case Background::Black: return "black";
        case Background::White: return "white";
        case Background::Grey: return "grey";
    }
    return "black";
}

std::optional<Background> parseBackground(std::string_view name) {
    if (name == "gray") return Background::Grey;
    for (Background b : {Background::Black, Background::White, Background::Grey})
        if (backgroundName(b) == name) return b;
    return std::nullopt;
}

std::string_view rimName(Rim r) {
    switch (r) {
        case Rim::Auto: return "auto";
        case Rim::On: return "on";
        case Rim::Off: return "off";
    }
    return "auto";
}

std::optional<Rim> parseRim(std::string_view name) {
    for (Rim r : {Rim::Auto, Rim::On, Rim::Off})
        if (rimName(r) == name) return r;
    return std::nullopt;
}

int poseLevel(float pose, int levels) {
    if (!(pose >= 0.0f)) pose = 0.0f;
    return static_cast<int>(std::lround(std::min(pose, 1.0f) * static_cast<float>(std::max(levels, 2) - 1)));
}

float poseAngle(int level, int levels) {
    return 0.5f * std::numbers::pi_v<float> * static_cast<float>(level) / static_cast<float>(std::max(levels, 2) - 1);
}

float headingAngle(int level, int levels) {
    return 2.0f * std::numbers::pi_v<float> * static_cast<float>(level) / static_cast<float>(std::max(levels, 2));
}

float spinAngle(int level, int levels) {
    return 0.5f * std::numbers::pi_v<float> * static_cast<float>(level) / static_cast<float>(std::max(levels, 2));
}

glm::mat3 poseRotation(int tilt, int heading, int spin, int levels) {
    // glm is column-major: each glm::vec3 below is a column.
    auto aboutY = [](float a) {
        const float c = std::cos(a), s = std::sin(a);
        return glm::mat3(glm::vec3(c, 0, -s), glm::vec3(0, 1, 0), glm::vec3(s, 0, c));
    };
    const float t = poseAngle(tilt, levels);
    const float c = std::cos(t), s = std::sin(t);
    const glm::mat3 tiltAboutA(glm::vec3(1, 0, 0), glm::vec3(0, c, s), glm::vec3(0, -s, c));  // b leans towards +z
    if (heading == 0 && spin == 0) return tiltAboutA;  // exactly the plain tilt
    return aboutY(headingAngle(heading, levels)) * tiltAboutA * aboutY(spinAngle(spin, levels));
}

Placement placeGlyph(const GlyphInstance& g, const ScenePreferences& prefs) {
    Placement p;
    p.centre = glm::vec3(g[Feature::X], g[Feature::Y], g[Feature::Z]);
    p.halfSize = prefs.glyphSize * (0.5f + g[Feature::Size]) * g.extent;  // 0.5x .. 1.5x (DESIGN 2)
    p.poseLevel = poseLevel(g[Feature::Pose], prefs.poseLevels);
    p.headingLevel = poseLevel(g[Feature::Heading], prefs.poseLevels);
    p.spinLevel = poseLevel(g[Feature::Spin], prefs.poseLevels);
    p.rotation = poseRotation(p.poseLevel, p.headingLevel, p.spinLevel, prefs.poseLevels);
    return p;
}

}  // namespace vol
