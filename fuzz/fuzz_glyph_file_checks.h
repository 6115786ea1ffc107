#pragma once
// What the glyph_file fuzz target does with one input (fuzz_glyph_file.cpp), shared with the unit test
// that replays the kept crashers (tests/robustness/fuzz_regressions_test.cpp).
#include <string>
#include <string_view>

#include "fuzz_checks.h"
#include "vol/glyphs/file_glyph.h"
#include "vol/glyphs/glyph_file.h"

namespace vol::fuzz {

/// parseGlyphFile over arbitrary bytes: only InputError escapes, naming the file, a line and a column,
/// under 1 KiB. A file that parses voxelizes at small resolutions with labels within its materials,
/// its reduced form decodes to the same volume, and its palette's opacities lie in [0,1].
inline void glyphFileOne(std::string_view text) {
    FileGlyphSpec spec;
    try {
        spec = parseGlyphFile(text, "fuzz.json");
    } catch (const InputError& e) {
        const std::string_view m = e.what();
        require(m.substr(0, 10) == "fuzz.json:", "a glyph file error that does not start with the file's name");
        require(m.find(": column ") != std::string_view::npos, "a glyph file error without its line and column");
        require(m.size() < 1024, "a glyph file error longer than 1 KiB");
        return;
    }
    const FileGlyph glyph(std::move(spec));
    require(glyph.maxLabel() >= 1 && glyph.maxLabel() <= kMaxMaterials, "a glyph file type with no materials or too many");
    require(glyph.accepts(Feature::X) && glyph.accepts(Feature::Transparency), "a glyph file type without the features every type has");
    for (const ShapeParams p : {ShapeParams{.shape = 0.0f, .sand = 1.0f}, ShapeParams{.shape = 0.5f, .sand = 0.5f}, ShapeParams{.shape = 1.0f, .sand = 0.0f}}) {
        for (int d : {1, 5, 8}) {
            const LabelVolume v = glyph.voxelize(p, d);
            require(v.dim() == d, "voxelize() returned the wrong resolution");
            for (std::uint8_t label : v.data()) require(label <= glyph.maxLabel(), "a label beyond the materials");
            require(decode(glyph.reduce(p, d)) == v, "the reduced form does not decode to the voxelized volume");
        }
    }
    FeatureValues values{};
    values.fill(0.5f);
    const Palette palette = glyph.palette(values, ColourSettings{});
    for (const Rgba& c : palette) require(c.a >= 0.0f && c.a <= 1.0f && c.r >= 0.0f && c.r <= 1.0f, "a palette entry outside [0,1]");
}

}  // namespace vol::fuzz
