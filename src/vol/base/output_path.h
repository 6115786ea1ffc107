#pragma once
// The one policy for every file the tool writes (PNG images, CSV, mapping files, screenshots):
//   - an output never replaces one of this process's inputs (the same file, found by device and
//     inode, whatever path or link names it: the data file, the SQLite database, the mapping file,
//     the viewer script);
//   - an output never replaces something that is not a regular file (a directory, a FIFO, a device
//     such as /dev/null, a socket): those are refused, not turned into regular files;
//   - an output never writes a file SQLite reads with an input database (its -wal, -shm, -journal);
//   - it is written under a fresh temporary name in the same directory and renamed over the target
//     only when complete (atomic_file.h), so a failure leaves no partial file; a file it replaces
//     keeps its permissions, and a symbolic link to a regular file is written through (the link
//     stays, its target gets the new contents).
// Commands check their outputs before the work starts (so a refusal costs nothing), and the atomic
// writer checks again just before the rename.
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace vol {

/// @throws InputError "FLAG PATH: ..." (FLAG may be empty) when `path` may not be written: empty, a
/// directory name (ends in /), an existing non-regular file, one of this process's inputs, or in a
/// directory that does not exist.
void checkOutputPath(const std::filesystem::path& path, std::string_view flag = {});

/// @throws InputError "FLAG PATH: ..." when the name's extension says another format than the one
/// written (`ext`, lower case with its dot: ".png"): a picture named .svg would hold PNG bytes. A name
/// without an extension is taken (frames get the extension added, framePath).
/// `what` says what is written ("render writes PNG pictures").
void checkOutputFormat(const std::filesystem::path& path, std::string_view flag, std::string_view ext, std::string_view what);

/// The same for an output that the extension chooses among several formats: the index in `extensions`
/// (lower case, with their dots: {".png", ".svg"}) of the name's extension, whatever its case.
/// @throws InputError "FLAG PATH: the name says JPG, and WHAT; expected a name ending in .png or .svg"
/// for another extension; a name without one is taken as the first format when `bareName`, else
/// refused ("the name has no extension, and WHAT; ...").
std::size_t checkOutputFormat(const std::filesystem::path& path, std::string_view flag, std::span<const std::string_view> extensions,
                              std::string_view what, bool bareName);

/// Where a write to `path` lands: the file a symbolic link names (so the link stays a link and its
/// target gets the new contents), else the path itself.
std::filesystem::path resolvedOutputPath(const std::filesystem::path& path);

/// @throws InputError "FLAG DIR: ..." when files cannot be made in `dir`: empty, missing, not a
/// directory, or not writable by this process. For output folders checked at start (the viewer's
/// --screenshot-dir), so that a key pressed later does not find out.
void checkOutputDirectory(const std::filesystem::path& dir, std::string_view flag);

/// The path of frame `frame` of `frames` derived from an output name: "orbit.png" gives
/// "orbit_000.png" ... with as many digits as the last frame needs (at least 3), so the names sort in
/// frame order; a name without the extension `ext` (lower case, with its dot) gets it. One frame: the
/// name itself.
std::filesystem::path framePath(const std::filesystem::path& out, int frame, int frames, std::string_view ext = ".png");

}  // namespace vol
