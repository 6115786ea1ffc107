// libFuzzer target: parseGlyphFile over arbitrary bytes (fuzz_glyph_file_checks.h). Bad input must end
// in vol::InputError naming its line and column, never a crash, a hang or another exception; a file
// that parses voxelizes at d = 1, 5 and 8 and its reduced form decodes to the same volume.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_glyph_file_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    vol::fuzz::glyphFileOne(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
