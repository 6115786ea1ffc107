#pragma once
// SIGINT and SIGTERM. Once installInterruptHandlers() has run (the executables do it first thing):
//   - outside a cancellable section, a signal removes the temporary files being written (so an
//     interrupted write leaves nothing behind) and ends the process as the signal would;
//   - inside one (a database query), it calls the section's cancel function, which must be
//     async-signal-safe (PQcancel is; SQLite's progress handler polls interruptSignal()), and the
//     code running the section throws Interrupted once the query has stopped; main exits 128 + signal;
//   - SIGXFSZ is ignored: a write past the file size limit fails with EFBIG like any failed write.
#include <stdexcept>
#include <string>

namespace vol {

/// The signal ended the work (after cancelling what it had started). Not an InputError.
class Interrupted : public std::runtime_error {
public:
    explicit Interrupted(int signal);
    int signal() const { return signal_; }

private:
    int signal_;
};

void installInterruptHandlers();

/// The SIGINT or SIGTERM received during the current cancellable section, or 0.
int interruptSignal();

/// While alive, SIGINT and SIGTERM call cancel(arg) instead of ending the process. Not nested.
class CancellableSection {
public:
    using CancelFunction = void (*)(void* arg);
    CancellableSection(CancelFunction cancel, void* arg);
    ~CancellableSection();
    CancellableSection(const CancellableSection&) = delete;
    CancellableSection& operator=(const CancellableSection&) = delete;
    /// @throws Interrupted when a signal came during the section.
    void throwIfInterrupted() const;
};

/// Registers a temporary file to be removed if a signal ends the process while it exists.
/// Returns a slot for forgetTemporaryFile (-1 when every slot is taken: it is then not removed).
int rememberTemporaryFile(const std::string& path);
void forgetTemporaryFile(int slot);

}  // namespace vol
