#pragma once
// How the tool opens the files it reads (data, SQLite databases, mapping files, viewer scripts),
// with one policy:
//   - a regular file is read as it is; it is remembered as an input of this process, so that no
//     output ever replaces it (output_path.h);
//   - a pipe or a FIFO (/dev/stdin from a pipe, <(...), mkfifo) is read once, front to back; opening
//     a FIFO never blocks, and a pipe that stays silent for the timeout (--timeout) is an error, so
//     a FIFO with no writer cannot hang the tool;
//   - a directory, a device, a socket, a missing or unreadable path is refused with a message that
//     says exactly which.
#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

namespace vol {

enum class FileKind { Missing, Regular, Directory, Pipe, CharDevice, BlockDevice, Socket, Other };

/// "a regular file", "a directory", "a pipe or FIFO", "a character device", ...
std::string_view describeFileKind(FileKind kind);
/// What the path names (following symbolic links); Missing when it does not exist.
FileKind fileKindOf(const std::string& path);

class InputFile {
public:
    /// Opens `path` for reading. `what` names the expected content in messages ("a data file", "a
    /// mapping file"). @throws InputError "PATH: no such file", "PATH: is a directory, expected a data
    /// file", "PATH: cannot open: Permission denied", "PATH: is a character device, expected ...".
    static InputFile open(const std::string& path, std::string_view what);

    InputFile(InputFile&& other) noexcept;
    InputFile& operator=(InputFile&& other) noexcept;
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;
    ~InputFile();

    const std::string& path() const { return path_; }
    FileKind kind() const { return kind_; }
    bool isRegular() const { return kind_ == FileKind::Regular; }
    /// Size in bytes of a regular file (0 for a pipe).
    std::uint64_t size() const { return size_; }

    /// Reads up to n bytes; 0 at the end. A pipe waits at most the timeout (resourceLimits()) for
    /// its next bytes. @throws InputError on a read error or a silent pipe.
    std::size_t read(char* buffer, std::size_t n);
    /// Reads up to n bytes, fewer only at the end.
    std::size_t readFully(char* buffer, std::size_t n);
    /// The rest of the file. @throws InputError "PATH: larger than LIMIT (LIMIT_NAME)" past maxBytes.
    std::string readAll(std::size_t maxBytes, std::string_view limitName);

private:
    InputFile(int fd, std::string path, FileKind kind, std::uint64_t size) : fd_(fd), path_(std::move(path)), kind_(kind), size_(size) {}
    int fd_ = -1;
    std::string path_;
    FileKind kind_ = FileKind::Missing;
    std::uint64_t size_ = 0;
};

/// The whole of a small input file (a mapping, a script), read once under the policy above.
/// @throws InputError as InputFile::open, and "PATH: larger than 1.0 MiB, the most a WHAT may be".
std::string readSmallInputFile(const std::string& path, std::string_view what, std::size_t maxBytes);

/// Remembers a regular file as an input of this process (InputFile::open does this; sources that
/// open files by other means, such as SQLite, call it), held open so that its inode stays its own.
/// Thread safe.
void registerInput(dev_t device, ino_t inode, const std::string& path, std::string_view what);
/// The same for a file this process has open as `fd` (a duplicate of it is held; -1: none).
void registerOpenInput(int fd, dev_t device, ino_t inode, const std::string& path, std::string_view what);
void registerInputPath(const std::string& path, std::string_view what);
/// The input with this device and inode, as "the data file d.csv", or "" when it is not one.
std::string findInput(dev_t device, ino_t inode);
/// The path made absolute with its folder's symbolic links resolved (the file itself need not exist):
/// two names of one place compare equal.
std::string absoluteName(const std::string& path);
/// Remembers files that belong to an input without being it, by name (they may not exist yet): an
/// SQLite database's -wal, -shm and -journal files, which SQLite reads with it, so that an output
/// named so would change the database. `what` as for registerInput.
void registerInputCompanions(const std::string& path, std::initializer_list<std::string_view> suffixes, std::string_view what);
/// The description of the input whose companion `absolutePath` is ("the journal of the SQLite
/// database x.db"), or "" when it is none.
std::string findInputCompanion(const std::string& absolutePath);
/// Forgets every registered input (tests).
void clearRegisteredInputs();

}  // namespace vol
