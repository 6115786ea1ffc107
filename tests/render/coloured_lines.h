#pragma once
// A frame list's coloured lines, as every backend must draw them: a red line under everything (the
// sprites cover it), a green one over everything (it crosses an opaque blue sprite), and where to look.
#include <gtest/gtest.h>

#include <algorithm>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "vol/base/image.h"
#include "vol/scene/frame/frame_list.h"

namespace vol::test {

struct LineProbes {
    glm::vec2 red;        // on the red line, clear of the sprites
    glm::vec2 redHidden;  // on the red line, under a blue sprite
    glm::vec2 green;      // on the green line, over a blue sprite
};

/// Adds the two lines (y = 0.1 and y = 0.9 across the plot, z = 0.5) and a blue square at each line's
/// middle to a frame list whose camera and size are set; finishes its sprites.
inline LineProbes addColouredLines(FrameList& frame) {
    const glm::vec3 r0(0.0f, 0.1f, 0.5f), r1(1.0f, 0.1f, 0.5f), g0(0.0f, 0.9f, 0.5f), g1(1.0f, 0.9f, 0.5f);
    frame.lines.push_back({.a = r0, .b = r1, .intensity = 1.0f, .alpha = 1.0f, .colour = {1.0f, 0.0f, 0.0f}});
    frame.lines.push_back({.a = g0, .b = g1, .intensity = 1.0f, .alpha = 1.0f, .colour = {0.0f, 1.0f, 0.0f}, .over = true});
    auto at = [&](const glm::vec3& p) {
        const glm::vec3 s = frame.camera.project(p, frame.width, frame.height);
        return glm::vec2(s.x, s.y);
    };
    const LineProbes probes{.red = at(0.8f * r0 + 0.2f * r1), .redHidden = at(0.5f * (r0 + r1)), .green = at(0.5f * (g0 + g1))};
    for (const glm::vec2& p : {probes.redHidden, probes.green})
        frame.sprites.addRect(static_cast<int>(p.x) - 8, static_cast<int>(p.y) - 8, 17, 17, {0.0f, 0.0f, 1.0f, 1.0f});
    frame.sprites.finish();
    return probes;
}

/// Whether a pixel of the 3x3 around `p` is mostly `channel` (0 red, 1 green, 2 blue); rasterizers
/// may put a line a pixel apart.
inline bool colourNear(const RgbaImage& image, glm::vec2 p, int channel) {
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int x = static_cast<int>(p.x) + dx, y = static_cast<int>(p.y) + dy;
            if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
            const std::uint8_t* c = image.at(x, y);
            if (c[channel] > 200 && c[(channel + 1) % 3] < 60 && c[(channel + 2) % 3] < 60) return true;
        }
    return false;
}

inline void expectColouredLines(const RgbaImage& image, const LineProbes& probes) {
    for (const glm::vec2& p : {probes.red, probes.redHidden, probes.green}) {
        ASSERT_GE(p.x, 10.0f);
        ASSERT_GE(p.y, 10.0f);
        ASSERT_LT(p.x, static_cast<float>(image.width - 10));
        ASSERT_LT(p.y, static_cast<float>(image.height - 10));
    }
    EXPECT_TRUE(colourNear(image, probes.red, 0)) << "the red line, under the glyphs";
    EXPECT_FALSE(colourNear(image, probes.redHidden, 0)) << "the red line drawn over a sprite";
    EXPECT_TRUE(colourNear(image, probes.redHidden, 2)) << "the sprite over the red line";
    EXPECT_TRUE(colourNear(image, probes.green, 1)) << "the green line, over the sprite";
}

}  // namespace vol::test
