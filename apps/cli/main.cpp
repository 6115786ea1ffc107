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
#include <system_error>

#include <tbb/global_control.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <thread>

#include "commands.h"
#include "distributed.h"
#include "vol/base/error.h"
#include "vol/base/interrupt.h"
#include "vol/base/standard_streams.h"
#include "vol/base/text.h"
#ifdef VOL_HAVE_MPI
#include "vol/dist/session.h"
#endif

namespace {

constexpr int kExitInput = 2, kExitMemory = 3, kExitFailure = 4;

// One line, whatever the message holds: control characters escaped, at most a few KiB.
// Under mpirun with several ranks the message waits (pendingError) until the ranks know whether they
// all failed (then rank 0 alone says it: they met the same input) or this one alone (then it says it).
std::string pendingError;

void printError(std::string_view message) {
    const std::string line = vol::shownText(message, 2000);
    if (vol::cli::mpiSize() > 1) {
        pendingError = line;
        return;
    }
    std::fprintf(stderr, "volumetrics: error: %s\n", line.c_str());
}

}  // namespace

// The commands, their errors mapped to exit statuses.
int run(int argc, char** argv);

#ifdef VOL_HAVE_MPI
// Under mpirun: one MPI session for the process; ranks sharing a machine share its cores.
int runDistributed(int argc, char** argv) {
    std::unique_ptr<vol::dist::Session> session;
    try {
        session = std::make_unique<vol::dist::Session>(&argc, &argv);
    } catch (const std::exception& e) {
        printError(e.what());
        return kExitFailure;
    }
    std::unique_ptr<tbb::global_control> threads;
    if (const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE")) {
        const int ranks = std::max(1, std::atoi(local));
        const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(std::max(1, cores / ranks)));
    }
    const int code = run(argc, argv);
    // A rank that failed alone must not leave the others waiting in a collective: unless every rank
    // ends here soon (a failure they all met: bad input), a failure ends them all (MPI_Abort).
    if (code != 0 && session->size() > 1) {
        const bool all = session->allArrive(10.0);
        if (!pendingError.empty() && (!all || session->rank() == 0)) {
            const std::string who = session->rank() > 0 ? fmt::format(" (rank {})", session->rank()) : std::string();
            std::fprintf(stderr, "volumetrics%s: error: %s\n", who.c_str(), pendingError.c_str());
        }
        if (!all) {
            std::fflush(stderr);
            session->abort(code);
        }
    }
    threads.reset();
    session.reset();
    return code;
}
#endif

// The command's status, or 4 when what it wrote to standard output did not all arrive (a full disk,
// a closed descriptor): the work is lost to whoever reads it.
int finish(int code) {
    if (const std::string failed = vol::finishStandardOutput(); !failed.empty() && code == 0) {
        std::fprintf(stderr, "volumetrics: error: standard output: %s; what the command wrote there is lost\n", failed.c_str());
        return kExitFailure;
    }
    return code;
}

int main(int argc, char** argv) {
    vol::guardStandardDescriptors();
#ifdef VOL_HAVE_MPI
    if (vol::dist::launchedByMpi()) return finish(runDistributed(argc, argv));
#endif
    return finish(run(argc, argv));
}

int run(int argc, char** argv) {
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
    vol::cli::refuseEmptyValues(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::RuntimeError& e) {
        return e.get_exit_code();  // a command's own status (view: failed script checks)
    } catch (const CLI::ParseError& e) {
        // --help and --version exit 0; every flag error (unknown flag, bad value, out of range) is bad input.
        // Every rank has the same command line: rank 0 says what is wrong.
        if (vol::cli::mpiRank() != 0) return e.get_exit_code() == 0 ? 0 : kExitInput;
        const int code = app.exit(e);
        return code == 0 ? 0 : kExitInput;
    } catch (const vol::Interrupted& e) {
        std::fprintf(stderr, "volumetrics: %s\n", e.what());
        return 128 + e.signal();
    } catch (const vol::cli::PeerFailed& e) {
        return e.code;  // the rank that failed said why
    } catch (const vol::InputError& e) {
        printError(e.what());
        return kExitInput;
    } catch (const std::system_error& e) {
        // fmt::print throws when standard output refuses more than its buffer (a full disk, a closed pipe)
        if (std::ferror(stdout)) printError(fmt::format("standard output: {}; what the command wrote there is lost", e.code().message()));
        else printError(e.what());
        return kExitFailure;
    } catch (const std::bad_alloc&) {
        printError("out of memory");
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
