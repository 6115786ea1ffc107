# libFuzzer targets (preset "fuzz": clang++-14; not part of CI). Run them with scripts/fuzz.sh TARGET SECONDS.
# The preset compiles every library with -fsanitize=fuzzer-no-link,address,undefined; the targets
# below link the libFuzzer driver as well.
function(vol_add_fuzzer target)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ${ARGN} vol_warnings)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()
vol_add_fuzzer(csv vol_mapping)
vol_add_fuzzer(mapping vol_mapping)
vol_add_fuzzer(filter vol_mapping)
vol_add_fuzzer(glyph_file vol_mapping)
if(TARGET vol_viewer_script)
  vol_add_fuzzer(view_script vol_viewer_script vol_mapping)
endif()
