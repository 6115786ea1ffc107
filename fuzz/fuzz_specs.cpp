// libFuzzer target: the --range, --scale, --invert and --kind specs (src/vol/data/scale.h,
// column_builder.h) over arbitrary bytes, one flag value a line (fuzz_spec_checks.h). Bad specs must
// end in vol::InputError, never a crash or another exception; resolved ranges are finite with LO < HI.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_spec_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    vol::fuzz::specOne(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
