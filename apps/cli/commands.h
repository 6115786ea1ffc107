#pragma once
// Subcommands of the volumetrics executable. Each registers itself on the CLI11 app; the work is
// done by the core libraries, these files only turn flags into settings structs and print results.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "vol/base/validate.h"
#include "vol/data/source.h"
#include "vol/mapping/mapping.h"

namespace vol::cli {

/// CLI11 checks on the validation layer (vol/base/validate.h). CLI11 reports a failed check as
/// "FLAG: what was expected, got VALUE"; main turns every such error into exit status 2.
/// A finite number within the rule (CLI::Range alone lets NaN through).
CLI::Validator numberIn(const NumberRule& rule);
/// A whole number, no sign: "-1" is refused rather than wrapped around to 2^64 - 1.
CLI::Validator wholeNumber(unsigned long long max = ~0ull);
/// One of the choices, named in the message: "expected one of hd, nav, got \"x\"" (CLI::IsMember says
/// "x not in {hd,nav}", and nothing of an empty value).
CLI::Validator oneOf(std::vector<std::string> choices);
/// A path or a source name that is not the empty string.
CLI::Validator nonEmpty(const std::string& expected);

/// Whether the command line gave this flag (false for a flag the command does not have).
bool flagGiven(const CLI::App& cmd, const char* flag);

/// Every option of the app and its subcommands that takes a value refuses an empty one (added last,
/// once the subcommands have their options).
void refuseEmptyValues(CLI::App& app);

/// --memory-budget, --timeout, --max-rows: set the process's resource limits (vol/base/limits.h)
/// as soon as they are parsed.
void addLimitOptions(CLI::App& cmd);

/// --data, --table, --query, -n/--records, --seed, and the limit options
void addSourceOptions(CLI::App& cmd, SourceSpec& spec);

/// openSource, with a progress line on a terminal while it runs (vol/base/progress.h).
Table loadSource(const SourceSpec& spec);

/// The glyph type render, pick and view draw without --glyph.
inline constexpr const char* kDefaultGlyphType = "hourglass";

/// --glyph, --map (repeatable), --mapping FILE
struct MappingOptions {
    std::string glyph = kDefaultGlyphType;
    std::vector<std::string> assignments;
    std::string file;
    std::vector<std::string> glyphFiles;  // --glyph-file: glyph types loaded once the command line is parsed
};
/// --glyph, --map, --mapping and --glyph-file. The glyph files are loaded (and registered) when the
/// command's flags are parsed, before its callback, so --glyph and a mapping file can name their types.
void addMappingOptions(CLI::App& cmd, MappingOptions& options);
/// The mapping the options describe, over this table: the file or the glyph's default mapping,
/// then the --map assignments on top.
Mapping resolveMapping(const MappingOptions& options, const Table& table);

void addInfoCommand(CLI::App& app);
void addGenerateCommand(CLI::App& app);
void addVolumeCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addPickCommand(CLI::App& app);
void addViewCommand(CLI::App& app);  // only when built with the viewer (VOL_HAVE_VIEWER)
void addBenchCommand(CLI::App& app);
void addWallCommand(CLI::App& app);

}  // namespace vol::cli
