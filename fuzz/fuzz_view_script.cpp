// libFuzzer target: the viewer script parser (apps/viewer/script_parse.h) over arbitrary bytes
// (fuzz_script_checks.h). Bad input must end in vol::InputError with a short message, never a crash
// or another exception; a script that parses holds only finite, checked numbers and parses again
// unchanged from its commands written back out.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_script_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    vol::fuzz::viewScriptOne(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
