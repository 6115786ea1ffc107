#pragma once
// Comparing a rendered image with a reference under a stated tolerance (STYLE 3.10). On failure the
// caller writes <name>.actual.png, <name>.expected.png and <name>.diff.png (writeComparison).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "vol/base/image.h"
#include "vol/io/png.h"

namespace vol::test {

struct ImageTolerance {
    int pixelDelta = 16;             // a pixel "differs" when a colour channel differs by more than this (0..255)
    double maxDifferingPercent = 1;  // at most this share of the pixels may differ
    double maxMeanDelta = 0.5;       // mean over all pixels of the largest channel difference
};

struct ImageDifference {
    bool sameSize = true;
    int maxDelta = 0;               // largest channel difference anywhere
    double meanDelta = 0;           // mean of the per-pixel largest channel difference
    double differingPercent = 0;    // share of pixels with a difference above the tolerance's pixelDelta
    double nonBlackPercent = 0;     // share of the expected image's pixels that are not black (sanity)

    bool within(const ImageTolerance& t) const {
        return sameSize && differingPercent <= t.maxDifferingPercent && meanDelta <= t.maxMeanDelta;
    }
};

inline ImageDifference compareImages(const RgbaImage& actual, const RgbaImage& expected, const ImageTolerance& t) {
    ImageDifference d;
    if (actual.width != expected.width || actual.height != expected.height) {
        d.sameSize = false;
        return d;
    }
    const std::size_t n = static_cast<std::size_t>(actual.width) * actual.height;
    std::size_t differing = 0, lit = 0;
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
        int delta = 0;
        for (int c = 0; c < 3; ++c) delta = std::max(delta, std::abs(actual.pixels[i * 4 + c] - expected.pixels[i * 4 + c]));
        d.maxDelta = std::max(d.maxDelta, delta);
        sum += delta;
        if (delta > t.pixelDelta) ++differing;
        if (expected.pixels[i * 4] + expected.pixels[i * 4 + 1] + expected.pixels[i * 4 + 2] > 0) ++lit;
    }
    d.meanDelta = sum / static_cast<double>(n);
    d.differingPercent = 100.0 * static_cast<double>(differing) / static_cast<double>(n);
    d.nonBlackPercent = 100.0 * static_cast<double>(lit) / static_cast<double>(n);
    return d;
}

/// The difference over the pixels lit (not black) in either image: the mean of the per-pixel largest
/// channel difference, and the share of them that differ by more than `pixelDelta`.
struct LitDifference {
    std::size_t lit = 0;
    double mean = 0, overPercent = 0;
};
inline LitDifference compareLit(const RgbaImage& a, const RgbaImage& b, int pixelDelta = 24) {
    LitDifference d;
    if (a.width != b.width || a.height != b.height) return {0, 1e9, 100};
    std::size_t over = 0;
    double sum = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
        const bool lit = a.pixels[i] + a.pixels[i + 1] + a.pixels[i + 2] > 0 || b.pixels[i] + b.pixels[i + 1] + b.pixels[i + 2] > 0;
        if (!lit) continue;
        int delta = 0;
        for (int c = 0; c < 3; ++c) delta = std::max(delta, std::abs(a.pixels[i + c] - b.pixels[i + c]));
        ++d.lit;
        sum += delta;
        over += delta > pixelDelta;
    }
    if (d.lit) d.mean = sum / static_cast<double>(d.lit), d.overPercent = 100.0 * static_cast<double>(over) / static_cast<double>(d.lit);
    return d;
}

/// The image seen through a (2r+1) x (2r+1) box filter: what a pop between levels of detail changes (the
/// colour of a region), not where single texels fall.
inline RgbaImage boxBlurred(const RgbaImage& in, int r) {
    RgbaImage tmp(in.width, in.height), out(in.width, in.height);
    auto pass = [r](const RgbaImage& src, RgbaImage& dst, bool horizontal) {
        for (int y = 0; y < src.height; ++y)
            for (int x = 0; x < src.width; ++x)
                for (int c = 0; c < 4; ++c) {
                    int sum = 0, n = 0;
                    for (int k = -r; k <= r; ++k) {
                        const int xx = horizontal ? x + k : x, yy = horizontal ? y : y + k;
                        if (xx < 0 || yy < 0 || xx >= src.width || yy >= src.height) continue;
                        sum += src.at(xx, yy)[c], ++n;
                    }
                    dst.at(x, y)[c] = static_cast<std::uint8_t>((sum + n / 2) / n);
                }
    };
    pass(in, tmp, true);
    pass(tmp, out, false);
    return out;
}

/// |actual - expected| per channel, amplified 4x, opaque; the size of `expected`.
inline RgbaImage diffImage(const RgbaImage& actual, const RgbaImage& expected) {
    RgbaImage out(expected.width, expected.height);
    if (actual.width != expected.width || actual.height != expected.height) return out;
    for (std::size_t i = 0; i < out.pixels.size(); i += 4) {
        for (int c = 0; c < 3; ++c)
            out.pixels[i + c] = static_cast<std::uint8_t>(std::min(255, 4 * std::abs(actual.pixels[i + c] - expected.pixels[i + c])));
        out.pixels[i + 3] = 255;
    }
    return out;
}

/// Writes name.actual.png, name.expected.png and name.diff.png into dir; returns the diff's path.
inline std::filesystem::path writeComparison(const std::filesystem::path& dir, const std::string& name, const RgbaImage& actual,
                                             const RgbaImage& expected) {
    std::filesystem::create_directories(dir);
    writePng(dir / (name + ".actual.png"), actual);
    writePng(dir / (name + ".expected.png"), expected);
    const auto diff = dir / (name + ".diff.png");
    writePng(diff, diffImage(actual, expected));
    return diff;
}

}  // namespace vol::test
