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
