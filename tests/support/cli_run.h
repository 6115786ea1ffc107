#pragma once
// Runs the volumetrics command line as a separate process: its exit status and what it printed.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include "support/paths.h"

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

/// A command line for sh, stderr with stdout.
inline CliRun runShell(const std::string& command) {
    CliRun r;
    const std::string cmd = command + " 2>&1";
    std::FILE* p = ::popen(cmd.c_str(), "r");
    if (!p) return r;
    char buf[4096];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
    const int st = ::pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}

/// `volumetrics ARGS` (ARGS as sh reads them), stderr with stdout.
inline CliRun runCli(const std::string& args) { return runShell(shellQuote(kCli) + " " + args); }

}  // namespace vol::test
