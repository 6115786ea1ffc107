#pragma once
#include <filesystem>

#include "vol/base/image.h"

namespace vol {

/// Writes an RGBA PNG atomically (temporary name, then rename). @throws InputError.
void writePng(const std::filesystem::path& path, const RgbaImage& image);
/// Reads a PNG as RGBA. @throws InputError.
RgbaImage readPng(const std::filesystem::path& path);

}  // namespace vol
