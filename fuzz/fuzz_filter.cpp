// libFuzzer target: RecordFilter::parse (the --where and --highlight expressions) over arbitrary
// bytes against a fixed small table (fuzz_checks.h). Bad input must end in vol::InputError, never a
// crash, a hang or another exception; an expression that parses must evaluate consistently.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    vol::fuzz::filterOne(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
