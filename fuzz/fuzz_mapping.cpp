// libFuzzer target: parseMappingJson over arbitrary bytes against a fixed small 2sphere table
// (fuzz_checks.h). Bad input must end in vol::InputError, never a crash or another exception; a
// mapping that parses must round-trip through mappingToJson.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    vol::fuzz::mappingOne(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
