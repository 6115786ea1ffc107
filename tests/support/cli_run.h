#pragma once
// Runs a volumetrics command line through sh: its exit status and what it printed (stderr with
// stdout). The process runner is support/process.h's.
#include <filesystem>
#include <string>
#include "support/paths.h"
#include "support/process.h"

namespace vol::test {

inline const std::string kCli = vol::test::binaryDir() + "/apps/cli/volumetrics";

struct CliRun {
    int status = -1;     // exit status, or -1 when it did not exit normally
    std::string output;  // stdout and stderr together
};

/// build/<preset>/test-output/NAME, made if missing: where a test's pictures stay to be looked at.
inline std::filesystem::path testOutputDir(const std::string& name) {
    const auto d = std::filesystem::path(vol::test::binaryDir()) / "test-output" / name;
    std::filesystem::create_directories(d);
    return d;
}

/// One argument in single quotes for sh.
inline std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

/// A command line for sh, stderr with stdout (a run past 15 minutes is killed and reads as status -1).
inline CliRun runShell(const std::string& command) {
    CliOptions o;
    o.program = "/bin/sh";
    o.mergeStderr = true;
    o.timeoutSeconds = 900;
    const CliResult r = runCli({"-c", command}, o);
    return {r.signal || r.timedOut ? -1 : r.exitCode, r.out};
}

/// `volumetrics ARGS` (ARGS as sh reads them), stderr with stdout.
inline CliRun runCli(const std::string& args) { return runShell(shellQuote(kCli) + " " + args); }

}  // namespace vol::test
