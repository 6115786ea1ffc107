#include <fmt/format.h>

#include "commands.h"
#include "vol/base/error.h"

namespace vol::cli {

void addSourceOptions(CLI::App& cmd, SourceSpec& spec) {
    cmd.add_option("--data", spec.data, "Data source: a CSV file, an SQLite file, postgresql://USER@HOST:PORT/DB, or 2sphere (the default)");
    cmd.add_option("--table", spec.table, "SQLite or PostgreSQL: the table to read");
    cmd.add_option("--query", spec.query, "SQLite or PostgreSQL: a SELECT query to read (run read-only)");
    cmd.add_option("-n,--records", spec.records, "2sphere: number of records")->capture_default_str();
    cmd.add_option("--seed", spec.seed, "2sphere: random seed")->capture_default_str();
}

void addMappingOptions(CLI::App& cmd, MappingOptions& options) {
    cmd.add_option("--glyph", options.glyph, "Glyph type: " + glyphTypeNames())->capture_default_str();
    cmd.add_option("--map", options.assignments,
                   "FEATURE=DIMENSION, FEATURE=CONSTANT or FEATURE=none; repeatable; applied on top of the "
                   "default mapping (seed table H.1) or of --mapping");
    cmd.add_option("--mapping", options.file, "A mapping JSON file, {\"glyph\": ..., \"features\": {...}}");
}

Mapping resolveMapping(const MappingOptions& options, const Table& table) {
    if (!options.file.empty()) {
        Mapping m = readMappingFile(options.file, table);
        return applyAssignments(m, table, options.assignments);
    }
    const GlyphType* type = findGlyphType(options.glyph);
    if (!type) throw InputError(fmt::format("--glyph {}: unknown glyph type; glyph types: {}", options.glyph, glyphTypeNames()));
    return applyAssignments(defaultMapping(*type, table), table, options.assignments);
}

}  // namespace vol::cli
