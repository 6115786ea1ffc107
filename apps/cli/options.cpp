#include <fmt/format.h>

#include "commands.h"
#include "vol/base/error.h"
#include "vol/base/limits.h"
#include "vol/base/progress.h"
#include "vol/base/text.h"
#include "vol/glyphs/glyph_file.h"

namespace vol::cli {

CLI::Validator numberIn(const NumberRule& rule) {
    return CLI::Validator(
        [rule](std::string& value) {
            std::string why;
            return parseNumber(value, rule, &why) ? std::string() : why;
        },
        rule.integer ? fmt::format("INT in {}..{}", rule.lo, rule.hi) : fmt::format("FLOAT in [{}, {}]", rule.lo, rule.hi));
}

CLI::Validator wholeNumber(unsigned long long max) {
    return CLI::Validator(
        [max](std::string& value) {
            std::string why;
            return parseCount(value, max, &why) ? std::string() : why;
        },
        "");
}

CLI::Validator oneOf(std::vector<std::string> choices) {
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
    return CLI::Validator(
        [choices, list](std::string& value) {
            for (const std::string& c : choices)
                if (value == c) return std::string();
            return fmt::format("expected one of {}, got {}", list, quotedText(value));
        },
        "{" + list + "}");
}

CLI::Validator nonEmpty(const std::string& expected) {
    return CLI::Validator(
        [expected](std::string& value) { return value.empty() ? fmt::format("an empty string; expected {}", expected) : std::string(); },
        "");
}

bool flagGiven(const CLI::App& cmd, const char* flag) {
    const CLI::Option* opt = cmd.get_option_no_throw(flag);
    return opt && opt->count() > 0;
}

void refuseEmptyValues(CLI::App& app) {
    // A flag given an empty value ("--describe ''", "-o ''") never means "the default": it is refused
    // naming the flag, before any work starts. Flags without a value (--json) take none.
    for (CLI::Option* opt : app.get_options([](CLI::Option* o) { return o->get_type_size_max() > 0 && o->get_items_expected_max() > 0; }))
        opt->check(nonEmpty("a value"));
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) refuseEmptyValues(*sub);
}

void addLimitOptions(CLI::App& cmd) {
    const auto* g = "Limits";
    cmd.add_option_function<std::string>(
           "--memory-budget",
           [](const std::string& v) {
               ResourceLimits l = resourceLimits();
               l.memoryBudget = *parseByteSize(v);  // the check below has accepted it
               setResourceLimits(l);
           },
           fmt::format("Refuse work whose estimated memory passes this size: 8G, 512M, bytes, or 25% of the memory "
                       "(default {:.0f}% of the memory: {})",
                       kDefaultMemoryFraction * 100.0, formatBytes(static_cast<double>(defaultMemoryBudget()))))
        ->group(g)
        ->check(CLI::Validator(
            [](std::string& v) {
                std::string why;
                return parseByteSize(v, &why) ? std::string() : why;
            },
            "SIZE"));
    cmd.add_option_function<double>(
           "--timeout",
           [](double v) {
               ResourceLimits l = resourceLimits();
               l.timeoutSeconds = v;
               setResourceLimits(l);
           },
           fmt::format("Seconds a database query may run (PostgreSQL statement_timeout; SQLite) and a pipe or FIFO may stay "
                       "silent; 0 = no limit (default {:g})",
                       kDefaultTimeoutSeconds))
        ->group(g)
        ->check(numberIn({0.0, 1e7}));
    cmd.add_option_function<std::size_t>(
           "--max-rows",
           [](std::size_t v) {
               ResourceLimits l = resourceLimits();
               l.maxRows = v;
               setResourceLimits(l);
           },
           fmt::format("Refuse a source (file, table or query) with more rows than this (default {})", kDefaultMaxRows))
        ->group(g)
        ->check(wholeNumber(1ull << 40))
        ->check(CLI::Validator(
            [](std::string& v) {
                return v == "0" ? fmt::format("expected at least 1 (there is no unlimited setting; the default is {})", kDefaultMaxRows) : std::string();
            },
            ""));
}

void addSourceOptions(CLI::App& cmd, SourceSpec& spec) {
    cmd.add_option("--data", spec.data, "Data source: a CSV file, an SQLite file, postgresql://USER@HOST:PORT/DB, or 2sphere (the default)")
        ->check(nonEmpty("a CSV or SQLite file, a postgresql:// URI or 2sphere"));
    cmd.add_option("--table", spec.table, "SQLite or PostgreSQL: the table to read")->check(nonEmpty("a table name"));
    cmd.add_option("--query", spec.query, "SQLite or PostgreSQL: one SELECT query to read (run read-only)")->check(nonEmpty("a SELECT query"));
    cmd.add_option("-n,--records", spec.records, "2sphere: number of records")->capture_default_str()->check(wholeNumber());
    cmd.add_option("--seed", spec.seed, "2sphere: random seed")->capture_default_str()->check(wholeNumber());
    cmd.add_option("--kind", spec.kinds,
                   "COLUMN=KIND: read a column as quantitative, ordinal, nominal or time instead of the kind inferred "
                   "(repeatable; names may hold spaces; a value the kind cannot take is an error)")
        ->type_name("COLUMN=KIND");  // checked by openSource, before any data is read
    addLimitOptions(cmd);
}

void addMappingOptions(CLI::App& cmd, MappingOptions& options) {
    cmd.add_option("--glyph", options.glyph, "Glyph type: " + glyphTypeNames())->capture_default_str();
    cmd.add_option("--map", options.assignments,
                   "FEATURE=DIMENSION, FEATURE=CONSTANT or FEATURE=none; repeatable; applied on top of the "
                   "default mapping (seed table H.1) or of --mapping");
    cmd.add_option("--mapping", options.file, "A mapping JSON file, {\"glyph\": ..., \"features\": {...}}")
        ->check(nonEmpty("a mapping file"));
    cmd.add_option("--glyph-file", options.glyphFiles,
                   "A glyph type described in a JSON file (README, \"Glyphs of your own\"); repeatable; --glyph and --mapping may name it")
        ->check(nonEmpty("a glyph file"))->type_name("FILE.json");
    cmd.parse_complete_callback([&options] {
        for (const std::string& path : options.glyphFiles) loadGlyphFile(path);
    });
}

Table loadSource(const SourceSpec& spec) {
    PhaseProgress progress(fmt::format("reading {}", spec.data.empty() ? std::string("2sphere") : shownText(spec.data)));
    return openSource(spec);
}

Mapping resolveMapping(const MappingOptions& options, const Table& table) {
    if (!options.file.empty()) {
        Mapping m = readMappingFile(options.file, table);
        return applyAssignments(m, table, options.assignments);
    }
    const GlyphType* type = findGlyphType(options.glyph);
    if (!type) throw InputError(fmt::format("--glyph {}: unknown glyph type; glyph types: {}", shownText(options.glyph), glyphTypeNames()));
    return applyAssignments(defaultMapping(*type, table), table, options.assignments);
}

}  // namespace vol::cli
