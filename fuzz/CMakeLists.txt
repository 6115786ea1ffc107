# libFuzzer targets (preset "fuzz": clang++-14; not part of CI). Run them with scripts/fuzz.sh TARGET SECONDS.
# The preset compiles every library with -fsanitize=fuzzer-no-link,address,undefined; the targets
# below link the libFuzzer driver as well.
foreach(target csv mapping)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE vol_mapping vol_warnings)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
