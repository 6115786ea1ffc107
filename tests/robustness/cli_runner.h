#pragma once
// Runs the built volumetrics executable as a child process for CLI-level robustness tests:
// captures stdout and stderr, enforces a wall-clock limit (a hang is a failure, not a stuck test)
// and reports the child's peak memory.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <filesystem>
#include <string>
#include <vector>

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

inline std::string volumetricsBinary() { return std::string(VOL_BINARY_DIR) + "/apps/cli/volumetrics"; }

inline CliResult runCli(const std::vector<std::string>& args, double timeoutSeconds = 60.0) {
    CliResult res;
    int outPipe[2], errPipe[2];
    if (pipe(outPipe) != 0 || pipe(errPipe) != 0) {
        res.err = "pipe() failed";
        return res;
    }
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
        dup2(outPipe[1], 1);
        dup2(errPipe[1], 2);
        close(outPipe[0]), close(outPipe[1]), close(errPipe[0]), close(errPipe[1]);
        const std::string bin = volumetricsBinary();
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
    pollfd fds[2] = {{outPipe[0], POLLIN, 0}, {errPipe[0], POLLIN, 0}};
    int open = 2;
    char buf[65536];
    while (open > 0) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (elapsed > timeoutSeconds) {
            res.timedOut = true;
            kill(pid, SIGKILL);
            break;
        }
        if (poll(fds, 2, 100) < 0) break;
        for (pollfd& p : fds) {
            if (p.fd < 0 || !(p.revents & (POLLIN | POLLHUP | POLLERR))) continue;
            const ssize_t n = read(p.fd, buf, sizeof buf);
            if (n <= 0) {
                close(p.fd);
                p.fd = -1;
                --open;
            } else {
                std::string& dst = (&p == &fds[0]) ? res.out : res.err;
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

/// A fresh, empty directory for one test's files (removed by the destructor).
class TempDir {
public:
    explicit TempDir(const std::string& tag) {
        std::string tmpl = (std::filesystem::temp_directory_path() / ("vol-" + tag + "-XXXXXX")).string();
        path_ = mkdtemp(tmpl.data());
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }
    std::string file(const std::string& name, const std::string& content) const {
        const std::filesystem::path p = path_ / name;
        std::ofstream(p, std::ios::binary) << content;
        return p.string();
    }
    std::string operator/(const std::string& name) const { return (path_ / name).string(); }

private:
    std::filesystem::path path_;
};

inline std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// No temporary or partial output left beside an output file that must not exist.
inline std::vector<std::string> filesIn(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
    return names;
}

}  // namespace vol::test
