#include "vol/base/output_path.h"

#include <fmt/format.h>

#include <cctype>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "vol/base/error.h"
#include "vol/base/input_file.h"
#include "vol/base/text.h"

namespace vol {

void checkOutputPath(const std::filesystem::path& path, std::string_view flag) {
    const std::string shown = shownText(path.string(), 256);
    const std::string where = flag.empty() ? shown : fmt::format("{} {}", flag, shown);
    if (path.empty()) throw InputError(fmt::format("{}: an empty output path", flag.empty() ? "output" : flag));
    const std::string text = path.string();
    if (text.back() == '/' || path.filename() == "." || path.filename() == "..")
        throw InputError(fmt::format("{}: names a directory, expected a file name", where));
    struct stat st {};
    if (::stat(text.c_str(), &st) == 0) {
        if (S_ISDIR(st.st_mode)) throw InputError(fmt::format("{}: is a directory, expected a file name", where));
        if (!S_ISREG(st.st_mode)) {
            const std::string_view kind = S_ISFIFO(st.st_mode)  ? "a FIFO"
                                          : S_ISCHR(st.st_mode) ? "a character device"
                                          : S_ISBLK(st.st_mode) ? "a block device"
                                          : S_ISSOCK(st.st_mode) ? "a socket"
                                                                 : "not a regular file";
            throw InputError(fmt::format("{}: is {}; an output must be a regular file, which this would replace", where, kind));
        }
        if (const std::string input = findInput(st.st_dev, st.st_ino); !input.empty())
            throw InputError(fmt::format("{}: is {}, an input of this command; refusing to overwrite it", where, input));
        if (const std::string companion = findInputCompanion(absoluteName(resolvedOutputPath(path).string())); !companion.empty())
            throw InputError(fmt::format("{}: is {}, an input of this command; refusing to overwrite it", where, companion));
    } else if (errno != ENOENT) {
        throw InputError(fmt::format("{}: cannot write: {}", where, std::strerror(errno)));
    } else {
        struct stat link {};
        if (::lstat(text.c_str(), &link) == 0)  // a dangling symbolic link: rename would replace the link
            throw InputError(fmt::format("{}: is a symbolic link to a file that does not exist", where));
        const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
        struct stat d {};
        if (::stat(dir.c_str(), &d) != 0 || !S_ISDIR(d.st_mode))
            throw InputError(fmt::format("{}: cannot write: the directory {} does not exist", where, shownText(dir.string(), 256)));
        // A name SQLite would read with an input database (its -wal, -shm or -journal file).
        if (const std::string companion = findInputCompanion(absoluteName(text)); !companion.empty())
            throw InputError(fmt::format("{}: is {}, an input of this command; refusing to write it", where, companion));
    }
}

void checkOutputDirectory(const std::filesystem::path& dir, std::string_view flag) {
    if (dir.empty()) throw InputError(fmt::format("{}: an empty folder name", flag));
    const std::string where = fmt::format("{} {}", flag, shownText(dir.string(), 256));
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0) throw InputError(fmt::format("{}: {}", where, std::strerror(errno)));
    if (!S_ISDIR(st.st_mode)) throw InputError(fmt::format("{}: not a folder", where));
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
        throw InputError(fmt::format("{}: cannot make files there: {}", where, std::strerror(errno)));
}

std::filesystem::path resolvedOutputPath(const std::filesystem::path& path) {
    struct stat link {};
    if (::lstat(path.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) return path;
    std::error_code ec;
    const std::filesystem::path target = std::filesystem::canonical(path, ec);
    return ec ? path : target;
}

void checkOutputFormat(const std::filesystem::path& path, std::string_view flag, std::string_view ext, std::string_view what) {
    checkOutputFormat(path, flag, std::span<const std::string_view>(&ext, 1), what, true);
}

std::size_t checkOutputFormat(const std::filesystem::path& path, std::string_view flag, std::span<const std::string_view> extensions,
                              std::string_view what, bool bareName) {
    std::string have = path.extension().string();
    for (char& c : have) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (have.empty() && bareName) return 0;
    for (std::size_t i = 0; i < extensions.size(); ++i)
        if (have == extensions[i]) return i;
    std::string expected;
    for (std::size_t i = 0; i < extensions.size(); ++i)
        expected += fmt::format("{}{}", i == 0 ? "" : i + 1 == extensions.size() ? " or " : ", ", extensions[i]);
    const std::string where = fmt::format("{}{}{}", flag, flag.empty() ? "" : " ", shownText(path.string(), 256));
    if (have.empty()) throw InputError(fmt::format("{}: the name has no extension, and {}; expected a name ending in {}", where, what, expected));
    std::string named = have.substr(1);
    for (char& c : named) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    throw InputError(fmt::format("{}: the name says {}, and {}; expected a name ending in {}", where, shownText(named, 32), what, expected));
}

std::filesystem::path framePath(const std::filesystem::path& out, int frame, int frames, std::string_view ext) {
    if (frames <= 1) return out;
    int digits = 3;
    for (int last = frames - 1; last >= 1000; last /= 10) ++digits;
    std::filesystem::path stem = out;
    std::string have = out.extension().string();
    for (char& c : have) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (have == ext) stem.replace_extension();
    std::filesystem::path p = stem;
    p += fmt::format("_{:0{}d}{}", frame, digits, ext);
    return p;
}

}  // namespace vol
