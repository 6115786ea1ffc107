// libFuzzer target: parseHeadPosition (a head-tracking datagram or a line of a head file,
// src/vol/io/head_tracking.h) over arbitrary bytes (fuzz_spec_checks.h): never a crash or an
// exception; a position is finite, within range, and written back parses to itself.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_spec_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    vol::fuzz::headOne(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
