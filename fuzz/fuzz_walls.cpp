// libFuzzer target: parseDisplayConfig (display walls in JSON, src/vol/scene/camera/walls.h) over arbitrary
// bytes (fuzz_spec_checks.h). Bad input must end in vol::InputError naming the file, never a crash, a
// hang or another exception; a configuration that parses gives every wall a camera that sees its centre.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_spec_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    vol::fuzz::wallsOne(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
