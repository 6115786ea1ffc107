#pragma once
// `mpirun -np K volumetrics ARGS` for the MPI tests (VOL_MPIEXEC: the launcher CMake found).
#include <fmt/format.h>

#include <string>

#include "support/cli_run.h"

namespace vol::test {

// On this machine, as root too (the test machines run as root). Under AddressSanitizer the ranks keep
// every check but the leak check: OpenMPI leaves its plugins' allocations at MPI_Finalize (unloaded, so
// no suppression can name them).
inline CliRun runMpi(int ranks, const std::string& args) {
    return runShell(fmt::format("env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ASAN_OPTIONS=\"${{ASAN_OPTIONS:-}}:detect_leaks=0\" "
                                "{} --oversubscribe -np {} {} {}",
                                shellQuote(VOL_MPIEXEC), ranks, shellQuote(kCli), args));
}

}  // namespace vol::test
