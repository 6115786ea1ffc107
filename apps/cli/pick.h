#pragma once
// `volumetrics pick`'s flags and what it finds, shared by the command (cmd_pick.cpp) and the Python
// module's pick (python/), which parses the same flags.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "scene_options.h"

namespace vol::cli {

struct PickOptions {
    SceneOptions scene;
    std::vector<float> at;
    std::size_t record = 0;
    bool json = false;
    std::string sound;
    std::string timbre = "organ";
    std::string exportPath;
};

/// The scene flags, --at, --record, --json, --sound, --timbre and --export-records.
void addPickOptions(CLI::App& cmd, PickOptions& o);
/// The scene flags a picture would ignore (refuseIgnoredSceneFlags). @throws InputError.
void checkPickFlags(const CLI::App& cmd, const PickOptions& o);
/// What pick prints for the flags `cmd` parsed into `o` (text, or JSON with --json): the record at
/// --at, or where --record is seen; writes --sound and --export-records. @throws InputError.
std::string runPick(const CLI::App& cmd, const PickOptions& o);

}  // namespace vol::cli
