#pragma once
// Glyph instances that do not lie about missing values (DESIGN 11). A record missing a value of a
// mapped dimension is, by the chosen mode, not drawn (skip, the default), drawn at the feature's
// default and marked (default), or drawn on a shelf just outside the axis when the value is a
// position (shelf); every record not drawn is counted by why.
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "vol/data/normalize.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/mapping/mapping.h"

namespace vol {

enum class MissingMode : std::uint8_t {
    Skip,     // not drawn; counted per dimension
    Default,  // drawn at the feature's default value, marked
    Shelf,    // a missing position on a shelf outside its axis (kShelfPosition); other features as Default
};
std::string_view missingModeName(MissingMode mode);
std::optional<MissingMode> parseMissingMode(std::string_view name);

/// Where a missing position is drawn in shelf mode: just below 0 on its axis, outside the plot's cube.
inline constexpr float kShelfPosition = -0.08f;

struct InstanceOptions {
    MissingMode missing = MissingMode::Skip;
    std::size_t limit = 0;               // the first N records (0 = all)
    std::span<const std::uint8_t> keep;  // per record, 0 = filtered out (--where); empty = keep all
};

/// What happened to the records: how many were drawn and why the others were not.
struct InstanceReport {
    std::size_t total = 0;       // records considered (up to the limit)
    std::size_t filtered = 0;    // filtered out (InstanceOptions::keep)
    std::size_t skipped = 0;     // not drawn for a missing or out-of-range value (skip mode), each record once
    std::vector<std::size_t> missing;  // per column: kept records whose mapped value there is missing
    std::vector<std::size_t> outside;  // per column: kept records whose value lies outside the column's --range
    std::vector<std::uint32_t> marked; // glyph indices drawn at a default for a missing value (default, shelf)
    std::size_t shelved = 0;     // glyphs with a position on a shelf
    std::size_t drawn() const { return total - filtered - skipped; }
};

struct Instances {
    std::vector<GlyphInstance> glyphs;
    InstanceReport report;
};

/// The instances of the records under a missing-value mode. `table` is the source of `normalized`
/// (it tells a missing value from one outside a user's range, which is never drawn in any mode).
Instances makeInstances(const Mapping& mapping, const Table& table, const NormalizedTable& normalized, const InstanceOptions& options);
/// The same into `out`, whose glyph vector keeps its memory (made again for 10^6 records, most of the time
/// went to the fresh memory's page faults).
void makeInstances(Instances& out, const Mapping& mapping, const Table& table, const NormalizedTable& normalized,
                   const InstanceOptions& options);

}  // namespace vol
