#pragma once
// The standard streams of a command-line process: closed descriptors guarded at start, standard
// output's writes checked at the end (a full disk or a closed pipe is an error, not a silent loss).
#include <fmt/format.h>

#include <string>
#include <string_view>

namespace vol {

/// Call first thing in main(). Each of the descriptors 0, 1 and 2 that is closed is taken by /dev/null
/// opened the wrong way round (standard input write-only, standard output and error read-only): no
/// file the process opens later can take its number (and get the process's messages written into
/// it), while reading or writing there still fails as on a closed descriptor. Standard output gets a
/// buffer of 64 KiB (it carries results; progress and messages go to standard error).
void guardStandardDescriptors();

/// Call last: flushes and closes standard output. Returns "" when everything written reached it, else
/// what went wrong ("No space left on device"). Standard error is never checked: a message that
/// cannot be shown does not change the outcome of the work.
std::string finishStandardOutput();

/// Writes a message to standard error. A failed write (stderr closed, a full disk) is ignored: what
/// the tool says about its work never changes the work's outcome or exit status.
void writeToStderr(std::string_view text) noexcept;

/// fmt::print(stderr, ...) that never throws (writeToStderr).
template <class... Args>
void note(fmt::format_string<Args...> format, Args&&... args) noexcept {
    try {
        writeToStderr(fmt::format(format, std::forward<Args>(args)...));
    } catch (...) {  // formatting ran out of memory: the message is dropped
    }
}

}  // namespace vol
