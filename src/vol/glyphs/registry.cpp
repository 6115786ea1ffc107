// The registered glyph types. A new type needs one line here.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <string>
#include <vector>

#include "vol/glyphs/cross.h"
#include "vol/glyphs/diamond.h"
#include "vol/glyphs/glyph_type.h"
#include "vol/glyphs/hourglass.h"

namespace vol {

namespace {
const CrossGlyph kCross;
const DiamondGlyph kDiamond;
const HourglassGlyph kHourglass;
const std::array<const GlyphType*, 3> kTypes = {&kCross, &kDiamond, &kHourglass};
}  // namespace

std::span<const GlyphType* const> glyphTypes() { return kTypes; }

const GlyphType* findGlyphType(std::string_view name) {
    for (const GlyphType* t : kTypes)
        if (t->name() == name) return t;
    return nullptr;
}

std::string glyphTypeNames() {
    std::vector<std::string_view> names;
    for (const GlyphType* t : kTypes) names.push_back(t->name());
    return fmt::format("{}", fmt::join(names, ", "));
}

}  // namespace vol
