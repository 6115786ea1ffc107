#include "vol/base/interrupt.h"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cerrno>
#include <cstring>
#include <exception>
#include <mutex>

namespace vol {

namespace {

constexpr int kSlots = 16;
constexpr std::size_t kPathBytes = 4096;
char tempPaths[kSlots][kPathBytes];
std::atomic<bool> tempUsed[kSlots];  // read by the handler
bool slotTaken[kSlots];              // guarded by slotMutex (never touched by the handler)
std::mutex slotMutex;

std::atomic<CancellableSection::CancelFunction> cancelFunction{nullptr};
std::atomic<void*> cancelArg{nullptr};
volatile std::sig_atomic_t received = 0;

// Only async-signal-safe calls here: unlink, signal, raise, and the section's cancel function.
extern "C" void onSignal(int sig) {
    const int savedErrno = errno;
    if (const auto cancel = cancelFunction.load()) {
        received = sig;
        cancel(cancelArg.load());
        errno = savedErrno;
        return;
    }
    for (int i = 0; i < kSlots; ++i)
        if (tempUsed[i].load()) ::unlink(tempPaths[i]);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

}  // namespace

Interrupted::Interrupted(int signal)
    : std::runtime_error(fmt::format("interrupted by {}", signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal")),
      signal_(signal) {}

void installInterruptHandlers() {
    struct sigaction sa {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;  // no SA_RESTART: a blocking wait returns EINTR and the caller looks at the flag
    for (int sig : {SIGINT, SIGTERM}) {
        struct sigaction old {};
        sigaction(sig, nullptr, &old);
        if (old.sa_handler == SIG_IGN) continue;  // started with the signal ignored (nohup, &): keep it so
        sigaction(sig, &sa, nullptr);
    }
    // A file past the size limit (ulimit -f): the write fails with EFBIG and is reported like a full
    // disk (the temporary removed), instead of SIGXFSZ ending the process with the temporary left.
    std::signal(SIGXFSZ, SIG_IGN);
}

int interruptSignal() { return received; }

CancellableSection::CancellableSection(CancelFunction cancel, void* arg) {
    received = 0;
    cancelArg.store(arg);
    cancelFunction.store(cancel);
}

CancellableSection::~CancellableSection() {
    cancelFunction.store(nullptr);
    cancelArg.store(nullptr);
    const int sig = received;
    received = 0;
    // A signal during the section: the caller threw Interrupted (or is about to); if it did not,
    // the signal still ends the process once the section is over.
    if (sig != 0 && std::uncaught_exceptions() == 0) std::raise(sig);
}

void CancellableSection::throwIfInterrupted() const {
    if (received != 0) {
        const int sig = received;
        received = 0;
        throw Interrupted(sig);
    }
}

int rememberTemporaryFile(const std::string& path) {
    if (path.size() >= kPathBytes) return -1;
    std::lock_guard lock(slotMutex);
    for (int i = 0; i < kSlots; ++i) {
        if (slotTaken[i]) continue;
        slotTaken[i] = true;
        std::memcpy(tempPaths[i], path.c_str(), path.size() + 1);
        tempUsed[i].store(true);  // published after the path is complete: the handler may read it now
        return i;
    }
    return -1;
}

void forgetTemporaryFile(int slot) {
    if (slot < 0 || slot >= kSlots) return;
    std::lock_guard lock(slotMutex);
    tempUsed[slot].store(false);
    slotTaken[slot] = false;
}

}  // namespace vol
