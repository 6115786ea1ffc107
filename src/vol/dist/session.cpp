#include "vol/dist/session.h"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <thread>
#include <stdexcept>

namespace vol::dist {

namespace {
Session* g_current = nullptr;
}

bool launchedByMpi() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"})
        if (std::getenv(v)) return true;
    return false;
}

Session::Session(int* argc, char*** argv) {
    int provided = 0;
    if (MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) throw std::runtime_error("MPI_Init_thread failed");
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    // allArrive's barrier on a communicator of its own: it never matches a collective the others are in
    auto* failures = new MPI_Comm;
    MPI_Comm_dup(MPI_COMM_WORLD, failures);
    failures_ = failures;
    g_current = this;
}

Session::~Session() {
    g_current = nullptr;
    auto* failures = static_cast<MPI_Comm*>(failures_);
    MPI_Comm_free(failures);
    delete failures;
    MPI_Finalize();
}

Session* Session::current() { return g_current; }

void Session::barrier() const { MPI_Barrier(MPI_COMM_WORLD); }

void Session::broadcast(std::vector<char>& bytes) const {
    unsigned long long n = bytes.size();
    MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
    bytes.resize(static_cast<std::size_t>(n));
    // in pieces below 2^31 bytes (MPI counts are int)
    for (std::size_t at = 0; at < bytes.size(); at += std::size_t{1} << 30) {
        const std::size_t piece = std::min(bytes.size() - at, std::size_t{1} << 30);
        MPI_Bcast(bytes.data() + at, static_cast<int>(piece), MPI_CHAR, 0, MPI_COMM_WORLD);
    }
}

void Session::broadcast(std::string& text) const {
    std::vector<char> bytes(text.begin(), text.end());
    broadcast(bytes);
    text.assign(bytes.begin(), bytes.end());
}

bool Session::allOk(bool ok) const {
    int mine = ok ? 1 : 0, all = 0;
    MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
    return all != 0;
}

double Session::max(double value) const {
    double out = 0;
    MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    return out;
}

std::vector<double> Session::gather(double value) const {
    std::vector<double> out(static_cast<std::size_t>(size_));
    MPI_Allgather(&value, 1, MPI_DOUBLE, out.data(), 1, MPI_DOUBLE, MPI_COMM_WORLD);
    return out;
}

bool Session::allArrive(double seconds) const {
    MPI_Request request;
    MPI_Ibarrier(*static_cast<MPI_Comm*>(failures_), &request);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
        int done = 0;
        MPI_Test(&request, &done, MPI_STATUS_IGNORE);
        if (done) return true;
        if (std::chrono::steady_clock::now() > deadline) return false;  // the request is left: the process aborts
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
}

void Session::abort(int code) const {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);
}

}  // namespace vol::dist
