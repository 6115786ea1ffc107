#pragma once
// MPI for Volumetrics (DESIGN 12): one session per process started by mpirun (OpenMPI), the ranks'
// rendezvous for sort-last rendering and display walls. Only this module and the compositor include
// mpi.h; everything else sees ranks, broadcasts and barriers.
#include <cstddef>
#include <string>
#include <vector>

namespace vol::dist {

/// Whether this process was started by an MPI launcher (mpirun, mpiexec, srun --mpi: their environment).
bool launchedByMpi();

class Session {
public:
    /// MPI_Init (threads: funneled, only the main thread calls MPI). @throws std::runtime_error
    Session(int* argc, char*** argv);
    ~Session();  // MPI_Finalize
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool root() const { return rank_ == 0; }

    void barrier() const;
    /// Rank 0's bytes to every rank (the size first).
    void broadcast(std::vector<char>& bytes) const;
    void broadcast(std::string& text) const;
    /// Whether every rank says ok (a collective: every rank must call it).
    bool allOk(bool ok) const;
    /// The largest value over the ranks, on every rank.
    double max(double value) const;
    /// Every rank's value, on every rank.
    std::vector<double> gather(double value) const;
    /// Ends every rank's process with this exit status (MPI_Abort).
    [[noreturn]] void abort(int code) const;
    /// Whether every rank reaches this call within `seconds` (a non-blocking barrier, polled): a rank
    /// that failed uses it to tell a failure all ranks met (they all end normally) from its own.
    bool allArrive(double seconds) const;

    /// The process's session, or nullptr when not started by an MPI launcher (or not built with MPI).
    static Session* current();

private:
    int rank_ = 0, size_ = 1;
    void* failures_ = nullptr;  // MPI_Comm: a duplicate of the world for allArrive alone (heap-held: mpi.h stays here)
};

}  // namespace vol::dist
