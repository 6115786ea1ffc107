#pragma once
// Writes a file atomically: the bytes go to a fresh temporary name beside the target, which is
// renamed over the target only when everything was written. A failed or interrupted write leaves no
// partial file, and the target must pass the output policy (output_path.h) before and after.
#include <cstdio>
#include <filesystem>
#include <functional>
#include <span>
#include <string>

namespace vol {

/// A file written under a fresh temporary name beside its target, for a writer that lives across
/// calls (a film recorded frame by frame): commit() renames it over the target once complete; unless
/// committed, the destructor removes it (a signal ending the process removes it too).
class AtomicFile {
public:
    /// @throws InputError when the output policy refuses the path or the directory is not writable.
    explicit AtomicFile(const std::filesystem::path& path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    /// Where to write.
    const std::filesystem::path& temporary() const { return tmp_; }
    /// Checks the target again (it may have changed meanwhile) and renames the temporary over it.
    /// @throws InputError, WriteError; the temporary is then removed.
    void commit();

private:
    std::filesystem::path path_, tmp_;
    int slot_ = -1;
    bool done_ = false;
};

/// Calls write(tmpPath) to produce the file under a temporary name, then renames it to path.
/// @throws InputError when the output policy refuses the path, the directory is not writable or the
///         rename fails; the temporary is removed.
void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path& tmpPath)>& write);

/// For the writer of writeFileAtomically: opens the temporary, lets `write` fill it (returning false
/// when a write failed; what it throws passes through, the file closed), then flushes and closes it,
/// checking each step. @throws WriteError naming `path` and why ("No space left on device", "File too large").
void writeStream(const std::filesystem::path& tmp, const std::filesystem::path& path, const std::function<bool(std::FILE*)>& write);

/// Writes bytes to path atomically.
void writeBytesAtomically(const std::filesystem::path& path, std::span<const char> bytes);

}  // namespace vol
