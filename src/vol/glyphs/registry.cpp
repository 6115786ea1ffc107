// The registered glyph types: the built-in ones (a new built-in type needs one line here), then the
// types registered at run time (glyph files, glyph_file.h), which the registry owns until the
// process ends (a TemplateKey holds a GlyphType*).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "vol/base/error.h"
#include "vol/glyphs/cross.h"
#include "vol/glyphs/diamond.h"
#include "vol/glyphs/glyph_type.h"
#include "vol/glyphs/hourglass.h"

namespace vol {

namespace {
const CrossGlyph kCross;
const DiamondGlyph kDiamond;
const HourglassGlyph kHourglass;

struct Registry {
    std::mutex mutex;                                // serializes registration with lookups by name
    std::deque<std::unique_ptr<const GlyphType>> owned;  // run-time types; never freed before exit
    std::vector<const GlyphType*> types{&kCross, &kDiamond, &kHourglass};
};

Registry& registry() {
    static Registry r;
    return r;
}

const GlyphType* findLocked(Registry& r, std::string_view name) {
    for (const GlyphType* t : r.types)
        if (t->name() == name) return t;
    return nullptr;
}
}  // namespace

std::span<const GlyphType* const> glyphTypes() { return registry().types; }

const GlyphType* findGlyphType(std::string_view name) {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    return findLocked(r, name);
}

std::string glyphTypeNames() {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    std::vector<std::string_view> names;
    for (const GlyphType* t : r.types) names.push_back(t->name());
    return fmt::format("{}", fmt::join(names, ", "));
}

const GlyphType& registerGlyphType(std::unique_ptr<const GlyphType> type) {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    if (findLocked(r, type->name()))
        throw InputError(fmt::format("glyph type \"{}\" is already defined; glyph types: {}", type->name(), [&] {
            std::vector<std::string_view> names;
            for (const GlyphType* t : r.types) names.push_back(t->name());
            return fmt::format("{}", fmt::join(names, ", "));
        }()));
    r.owned.push_back(std::move(type));
    r.types.push_back(r.owned.back().get());
    return *r.owned.back();
}

}  // namespace vol
