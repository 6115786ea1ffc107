#pragma once
// Scratch files for tests: a fresh directory per test object, and reading files back.
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace vol::test {

/// A fresh, empty directory under the system temporary directory (mkdtemp: unique across processes
/// and objects, so tests run in parallel never share one), removed with its contents on destruction.
class TempDir {
public:
    explicit TempDir(const std::string& tag = "tests") {
        std::string tmpl = (std::filesystem::temp_directory_path() / ("vol-" + tag + "-XXXXXX")).string();
        if (!::mkdtemp(tmpl.data())) throw std::runtime_error("TempDir: mkdtemp failed for " + tmpl);
        path_ = tmpl;
    }
    ~TempDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    /// The path of NAME in the directory (nothing is written).
    std::filesystem::path file(const std::string& name) const { return path_ / name; }
    std::string operator/(const std::string& name) const { return (path_ / name).string(); }

    /// Writes bytes (binary, exactly as given) to NAME in the directory and returns its path.
    std::filesystem::path write(const std::string& name, std::string_view bytes) const {
        const std::filesystem::path p = file(name);
        std::ofstream out(p, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (!out) throw std::runtime_error("TempDir::write: cannot write " + p.string());
        return p;
    }
    /// The same, the path as a string (for command lines).
    std::string file(const std::string& name, std::string_view bytes) const { return write(name, bytes).string(); }

private:
    std::filesystem::path path_;
};

inline std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The names in a directory (e.g. to find temporary or partial files left beside an output).
inline std::vector<std::string> filesIn(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
    return names;
}

}  // namespace vol::test
