#pragma once
// The tests' one process runner: runs a program (the built volumetrics executable, or sh for a command
// line) as a child process, captures stdout and stderr, enforces a wall-clock limit (a hang is a
// failure, not a stuck test) and reports the child's peak memory. It can also feed the child's stdin,
// add to its environment, run it as an unprivileged user, give it a terminal for stderr, merge stderr
// into stdout, and signal it after a delay.
#include <fcntl.h>
#include <grp.h>
#include <pty.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include "support/paths.h"
#include "support/temp_dir.h"

namespace vol::test {

struct CliResult {
    int exitCode = -1;       // the exit status, or -1 when killed by a signal
    int signal = 0;          // the signal that ended it (a crash: SIGSEGV, SIGABRT, ...), 0 when it exited
    bool timedOut = false;   // killed because it ran past the limit
    std::string out, err;
    long maxRssKb = 0;       // peak resident memory of the child
    double seconds = 0;
    std::string describe() const {
        return "exit " + std::to_string(exitCode) + (signal ? ", signal " + std::to_string(signal) : std::string()) +
               (timedOut ? ", TIMED OUT" : "") + ", " + std::to_string(maxRssKb / 1024) + " MiB\nstdout: " +
               out.substr(0, 4000) + "\nstderr: " + err.substr(0, 4000);
    }
};

/// The executable under test: the build's, or VOL_TEST_CLI (to run these tests against another build).
inline std::string volumetricsBinary() {
    if (const char* other = std::getenv("VOL_TEST_CLI"); other && *other) return other;
    return std::string(vol::test::binaryDir()) + "/apps/cli/volumetrics";
}

struct CliOptions {
    double timeoutSeconds = 60.0;
    bool feedStdin = false;          // the child's stdin is a pipe fed with stdinData, then closed
    std::string stdinData;
    std::vector<std::string> env;    // NAME=VALUE, added to the environment
    bool asNobody = false;           // run as the unprivileged user nobody (65534)
    bool stderrOnTerminal = false;   // stderr is a pseudo terminal (stdout stays a pipe)
    double signalAfterSeconds = 0;   // with `signal`: sent once the child has run this long
    int signal = 0;
    std::string stdoutFile;          // standard output is this file (e.g. /dev/full) instead of a pipe
    bool closeStdout = false;        // the child starts with standard output closed
    bool closeStderr = false;        // ... standard error closed (nothing of it is captured)
    long long fileSizeLimit = -1;    // RLIMIT_FSIZE in bytes (ulimit -f), -1: unchanged
    bool mergeStderr = false;        // stderr goes to the stdout pipe (out holds both, in order; err stays empty)
    std::string program;             // the executable, "" for volumetricsBinary()
};

inline CliResult runCli(const std::vector<std::string>& args, const CliOptions& o) {
    ::signal(SIGPIPE, SIG_IGN);  // a child that exits without reading its stdin must not kill the test
    CliResult res;
    int outPipe[2], errPipe[2], inPipe[2] = {-1, -1};
    int ptyMaster = -1, ptySlave = -1;
    if (pipe(outPipe) != 0 || pipe(errPipe) != 0 || (o.feedStdin && pipe(inPipe) != 0)) {
        res.err = "pipe() failed";
        return res;
    }
    if (o.stderrOnTerminal && openpty(&ptyMaster, &ptySlave, nullptr, nullptr, nullptr) != 0) {
        res.err = "openpty() failed";
        return res;
    }
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
        if (o.feedStdin) dup2(inPipe[0], 0);
        dup2(outPipe[1], 1);
        dup2(o.stderrOnTerminal ? ptySlave : o.mergeStderr ? outPipe[1] : errPipe[1], 2);
        for (int fd : {outPipe[0], outPipe[1], errPipe[0], errPipe[1], inPipe[0], inPipe[1], ptyMaster, ptySlave})
            if (fd > 2) close(fd);
        if (!o.stdoutFile.empty()) {
            const int fd = ::open(o.stdoutFile.c_str(), O_WRONLY);
            if (fd < 0 || dup2(fd, 1) < 0) _exit(125);
            if (fd > 2) close(fd);
        }
        if (o.closeStdout) close(1);
        if (o.closeStderr) close(2);
        if (o.fileSizeLimit >= 0) {
            const rlimit limit{static_cast<rlim_t>(o.fileSizeLimit), static_cast<rlim_t>(o.fileSizeLimit)};
            setrlimit(RLIMIT_FSIZE, &limit);
        }
        for (const std::string& e : o.env) putenv(const_cast<char*>(e.c_str()));
        if (o.asNobody && (setgroups(0, nullptr) != 0 || setgid(65534) != 0 || setuid(65534) != 0)) {
            std::perror("setuid nobody");
            _exit(126);
        }
        const std::string bin = o.program.empty() ? volumetricsBinary() : o.program;
        std::vector<char*> argv;
        argv.push_back(const_cast<char*>(bin.c_str()));
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(bin.c_str(), argv.data());
        std::perror("execv");
        _exit(127);
    }
    close(outPipe[1]);
    close(errPipe[1]);
    if (o.stderrOnTerminal) close(ptySlave), close(errPipe[0]), errPipe[0] = ptyMaster;
    std::size_t fed = 0;
    if (o.feedStdin) {
        close(inPipe[0]);
        fcntl(inPipe[1], F_SETFL, O_NONBLOCK);
        if (o.stdinData.empty()) close(inPipe[1]), inPipe[1] = -1;
    }
    pollfd fds[3] = {{outPipe[0], POLLIN, 0}, {errPipe[0], POLLIN, 0}, {o.feedStdin ? inPipe[1] : -1, POLLOUT, 0}};
    int open = 2;
    bool signalled = false;
    char buf[65536];
    while (open > 0) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (elapsed > o.timeoutSeconds) {
            res.timedOut = true;
            kill(pid, SIGKILL);
            break;
        }
        if (o.signal && !signalled && elapsed >= o.signalAfterSeconds) {
            kill(pid, o.signal);
            signalled = true;
        }
        if (poll(fds, 3, 50) < 0 && errno != EINTR) break;
        if (fds[2].fd >= 0 && (fds[2].revents & (POLLOUT | POLLERR | POLLHUP))) {
            const ssize_t n = write(fds[2].fd, o.stdinData.data() + fed, o.stdinData.size() - fed);
            if (n > 0) fed += static_cast<std::size_t>(n);
            if (n < 0 && errno != EAGAIN) fed = o.stdinData.size();  // the child closed its stdin
            if (fed >= o.stdinData.size()) close(fds[2].fd), fds[2].fd = -1;
        }
        for (int k = 0; k < 2; ++k) {
            pollfd& p = fds[k];
            if (p.fd < 0 || !(p.revents & (POLLIN | POLLHUP | POLLERR))) continue;
            const ssize_t n = read(p.fd, buf, sizeof buf);
            if (n <= 0) {  // a pseudo terminal reads EIO once the child has gone
                close(p.fd);
                p.fd = -1;
                --open;
            } else {
                std::string& dst = k == 0 ? res.out : res.err;
                if (dst.size() < (64u << 20)) dst.append(buf, static_cast<std::size_t>(n));
            }
        }
    }
    for (pollfd& p : fds)
        if (p.fd >= 0) close(p.fd);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    res.maxRssKb = usage.ru_maxrss;
    if (WIFEXITED(status)) res.exitCode = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) res.signal = WTERMSIG(status);
    return res;
}

inline CliResult runCli(const std::vector<std::string>& args, double timeoutSeconds = 60.0) {
    CliOptions o;
    o.timeoutSeconds = timeoutSeconds;
    return runCli(args, o);
}

/// A refused input: exit status 2 with one "volumetrics: error:" message holding `expected`, short, no
/// signal, within the time limit.
inline void expectInputRefused(const CliResult& r, const std::string& expected, std::size_t longestMessage = 4096) {
    EXPECT_EQ(r.signal, 0) << "crashed\n" << r.describe();
    EXPECT_FALSE(r.timedOut) << r.describe();
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("volumetrics: error: "), std::string::npos) << r.describe();
    EXPECT_NE(r.err.find(expected), std::string::npos) << "expected \"" << expected << "\" in\n" << r.describe();
    EXPECT_LT(r.err.size(), longestMessage) << "an error message should be a line, not a dump";
}

/// Writes `data` to a FIFO from another thread once a reader has opened it, after `delay` seconds;
/// gives up (writes nothing) when no reader comes within `patience` seconds, so a test whose reader
/// never opens the FIFO fails instead of hanging. Join the thread.
inline std::thread writeFifoWhenRead(const std::string& fifo, std::string data, double delay = 0.0, double patience = 30.0) {
    return std::thread([fifo, data = std::move(data), delay, patience] {
        const auto start = std::chrono::steady_clock::now();
        int fd = -1;
        while ((fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK)) < 0) {  // ENXIO until a reader has it open
            if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > patience) return;
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        fcntl(fd, F_SETFL, 0);
        std::this_thread::sleep_for(std::chrono::duration<double>(delay));
        for (std::size_t done = 0; done < data.size();) {
            const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
            if (n <= 0) break;
            done += static_cast<std::size_t>(n);
        }
        ::close(fd);
    });
}

}  // namespace vol::test
