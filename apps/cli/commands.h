#pragma once
// Subcommands of the volumetrics executable. Each registers itself on the CLI11 app; the work is
// done by the core libraries, these files only turn flags into settings structs and print results.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "vol/data/source.h"
#include "vol/mapping/mapping.h"

namespace vol::cli {

/// --data, --table, --query, -n/--records, --seed
void addSourceOptions(CLI::App& cmd, SourceSpec& spec);

/// --glyph, --map (repeatable), --mapping FILE
struct MappingOptions {
    std::string glyph = "hourglass";
    std::vector<std::string> assignments;
    std::string file;
};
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

}  // namespace vol::cli
