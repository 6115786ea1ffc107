// libFuzzer target: parseDateTime (every date and time form a time column is recognised from,
// src/vol/data/time.h) over arbitrary bytes (fuzz_spec_checks.h): never a crash or an exception; a date
// lies within the calendar's years and is written back as text that parses to the same second.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_spec_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    vol::fuzz::dateOne(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
