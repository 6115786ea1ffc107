// libFuzzer target: parseCsv over arbitrary bytes (fuzz_checks.h). Bad input must end in
// vol::InputError (ParseError), never a crash, a sanitizer report, another exception or a
// runaway allocation; a table that parses must be well formed and round-trip through formatCsv.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    vol::fuzz::csvOne(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
