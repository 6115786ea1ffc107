// volumetrics: 3D visual data mining with volume-rendered glyphs.
//
// Exit status (README, "Errors and exit status"):
//   0  success
//   1  volumetrics view --script: a check of the script failed
//   2  bad input: a flag, a file, the data, a mapping, a query; or a request refused by a limit
//      (--memory-budget, --max-rows, --timeout)
//   3  out of memory
//   4  a failure of the environment or of the tool itself (no OpenGL context or window, any other
//      unexpected error)
//   128 + N  ended by signal N (130 for SIGINT, 143 for SIGTERM) after cancelling a running query
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <new>

#include "commands.h"
#include "vol/base/error.h"
#include "vol/base/interrupt.h"
#include "vol/base/text.h"

namespace {

constexpr int kExitInput = 2, kExitMemory = 3, kExitFailure = 4;

// One line, whatever the message holds: control characters escaped, at most a few KiB.
void printError(std::string_view message) {
    std::fprintf(stderr, "volumetrics: error: %s\n", vol::shownText(message, 2000).c_str());
}

}  // namespace

int main(int argc, char** argv) {
    vol::installInterruptHandlers();
    CLI::App app{"Volumetrics: maps the dimensions of a table to volume-rendered glyphs in a 3D scatter plot"};
    // Set before the subcommands are added: they copy it.
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
        return fmt::format("volumetrics: error: {}\nRun with --help for more information.\n", vol::shownText(e.what(), 2000));
    });
    app.require_subcommand(1);
    app.set_version_flag("--version", "volumetrics 0.1.0");
    vol::cli::addInfoCommand(app);
    vol::cli::addGenerateCommand(app);
    vol::cli::addVolumeCommand(app);
    vol::cli::addRenderCommand(app);
    vol::cli::addPickCommand(app);
#ifdef VOL_HAVE_VIEWER
    vol::cli::addViewCommand(app);
#endif
    vol::cli::addBenchCommand(app);
    vol::cli::addWallCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::RuntimeError& e) {
        return e.get_exit_code();  // a command's own status (view: failed script checks)
    } catch (const CLI::ParseError& e) {
        // --help and --version exit 0; every flag error (unknown flag, bad value, out of range) is bad input
        const int code = app.exit(e);
        return code == 0 ? 0 : kExitInput;
    } catch (const vol::Interrupted& e) {
        std::fprintf(stderr, "volumetrics: %s\n", e.what());
        return 128 + e.signal();
    } catch (const vol::InputError& e) {
        printError(e.what());
        return kExitInput;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "volumetrics: error: out of memory\n");
        return kExitMemory;
    } catch (const std::exception& e) {
        printError(e.what());
        return kExitFailure;
    } catch (...) {
        printError("an unexpected failure (not a standard exception)");
        return kExitFailure;
    }
    return 0;
}
