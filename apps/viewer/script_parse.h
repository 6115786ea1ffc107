#pragma once
// The viewer script language (script.h lists its commands), parsed and checked before any frame
// runs: an unknown command, a wrong argument count, an unknown key or mode, and every number that
// is not finite or not in its range (the same rules as the command-line flags, vol/base/validate.h)
// are refused with the script's name, the line, the command and the argument. No OpenGL or ImGui
// here, so the parser is fuzzed on its own (fuzz/fuzz_view_script.cpp).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace vol::viewer {

/// The most points a drag-path command takes.
inline constexpr std::size_t kMaxPathPoints = 256;

struct ScriptCommand {
    int line = 0;                     // 1-based line in the script
    std::vector<std::string> words;   // words[0] is the command
    std::vector<double> numbers;      // numbers[i]: words[i] as a checked number (NaN for words that are not numeric arguments)
};

/// @throws InputError "NAME:LINE: COMMAND: ARGUMENT: what was expected, got ..." for the first bad line.
std::vector<ScriptCommand> parseScript(std::string_view text, const std::string& name);

/// The files a script writes (screenshot, screenshot-view, save-mapping), checked against the output
/// policy (base/output_path.h) before any window opens, as a command checks its outputs before any
/// work. @throws InputError "NAME:LINE: COMMAND PATH: why".
void checkScriptOutputs(const std::vector<ScriptCommand>& commands, const std::string& name);

/// The key names `key` accepts.
const std::vector<std::string>& scriptKeyNames();

}  // namespace vol::viewer
