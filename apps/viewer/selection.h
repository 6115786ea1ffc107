#pragma once
// The glyph picked in the 3D view (seed 13.3.1): which, its detail text (record, raw values, mapping,
// or a cluster glyph's account) and the box drawn around it.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "vol/data/table.h"
#include "vol/mapping/mapping.h"
#include "vol/scene/overlay/overlay.h"
#include "vol/scene/scene.h"

namespace vol::viewer {

class Selection {
public:
    std::optional<std::size_t> glyph() const { return glyph_; }
    void select(std::optional<std::size_t> glyph) { glyph_ = glyph; }
    /// Drops a selection the scene no longer has.
    void keepWithin(std::size_t glyphs) {
        if (glyph_ && *glyph_ >= glyphs) glyph_.reset();
    }
    /// The detail text again, of the scene drawn from `table` by `mapping` ("" when nothing is selected).
    void describe(const Scene& scene, const Table& table, const Mapping& mapping);
    const std::string& detail() const { return detail_; }
    /// The 12 edges of the selected glyph's cube, lines of the frame list over the glyphs (none when
    /// nothing is selected).
    std::vector<LineSegment> box(const Scene& scene) const;

private:
    std::optional<std::size_t> glyph_;
    std::string detail_;
};

}  // namespace vol::viewer
