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
        writeStream(tmp, path, [&](std::FILE* f) {
            if (png_image_write_to_stdio(&img, f, 0, image.pixels.data(), image.width * 4, nullptr) != 0) return true;
            // libpng's own refusal sets no errno: its message, as the tool's failure (exit 4)
            if (errno == 0)
                throw std::runtime_error(fmt::format("{}: cannot write PNG: {}", path.string(), img.message[0] ? img.message : "libpng refused the image"));
            return false;  // a failed write: writeStream says why
        });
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
