#include "vol/io/png.h"

#include <fmt/format.h>
#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "vol/base/atomic_file.h"
#include "vol/base/error.h"

namespace vol {

void writePng(const std::filesystem::path& path, const RgbaImage& image) {
    writeFileAtomically(path, [&](const std::filesystem::path& tmp) {
        png_image img{};
        img.version = PNG_IMAGE_VERSION;
        img.width = static_cast<png_uint_32>(image.width);
        img.height = static_cast<png_uint_32>(image.height);
        img.format = PNG_FORMAT_RGBA;
        std::FILE* f = std::fopen(tmp.c_str(), "wb");
        if (!f) throw InputError(fmt::format("{}: cannot write: {}", path.string(), std::strerror(errno)));
        errno = 0;
        const bool encoded = png_image_write_to_stdio(&img, f, 0, image.pixels.data(), image.width * 4, nullptr) != 0;
        const bool flushed = encoded && std::fflush(f) == 0 && !std::ferror(f);
        const int writeErr = errno;
        const bool closed = std::fclose(f) == 0;
        if (encoded && flushed && closed) return;
        // A full disk or a file past ulimit -f is the environment's failure (exit 4), as is an image
        // libpng refuses without an errno (the tool's).
        const int err = !flushed ? writeErr : errno;
        if (err) throw WriteError(fmt::format("{}: write failed: {}", path.string(), std::strerror(err)));
        throw std::runtime_error(fmt::format("{}: cannot write PNG: {}", path.string(), img.message));
    });
}

RgbaImage readPng(const std::filesystem::path& path) {
    png_image img{};
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, path.c_str()))
        throw InputError(fmt::format("{}: cannot read PNG: {}", path.string(), img.message));
    img.format = PNG_FORMAT_RGBA;
    RgbaImage out(static_cast<int>(img.width), static_cast<int>(img.height));
    if (!png_image_finish_read(&img, nullptr, out.pixels.data(), out.width * 4, nullptr))
        throw InputError(fmt::format("{}: cannot read PNG: {}", path.string(), img.message));
    return out;
}

}  // namespace vol
