# The core test suite (the "foundation" issue): one GoogleTest executable per module of src/vol plus the CLI.
# Included by tests/CMakeLists.txt, which defines vol_add_test(). Test data lives in tests/data/files/.

vol_add_test(vol_large_allocation_tests
  SOURCES base/large_allocations_test.cpp
  LIBS vol_large_allocations)

vol_add_test(vol_data_tests
  SOURCES data/csv_reader_test.cpp data/csv_errors_test.cpp data/csv_blocks_test.cpp data/csv_writer_test.cpp
          data/sqlite_source_test.cpp
          data/normalize_test.cpp data/two_sphere_test.cpp data/types_test.cpp data/memory_columns_test.cpp
  LIBS vol_data SQLite::SQLite3 GTest::gmock)

vol_add_test(vol_volume_tests
  SOURCES volume/codecs_test.cpp volume/label_volume_test.cpp
  LIBS vol_volume GTest::gmock)

vol_add_test(vol_glyphs_tests
  SOURCES glyphs/cross_test.cpp glyphs/diamond_test.cpp glyphs/hourglass_test.cpp glyphs/reduced_form_exact_test.cpp
          glyphs/template_cache_test.cpp glyphs/formula_test.cpp
  LIBS vol_glyphs GTest::gmock)

vol_add_test(vol_mapping_tests
  SOURCES mapping/mapping_test.cpp mapping/mapping_json_test.cpp mapping/glyph_instance_test.cpp mapping/suggest_test.cpp
  LIBS vol_mapping GTest::gmock)

vol_add_test(vol_io_tests
  SOURCES io/png_test.cpp io/line_link_test.cpp
  LIBS vol_io GTest::gmock)

# Runs the volumetrics executable as a child process, so it must be built first.
vol_add_test(vol_cli_tests
  SOURCES cli/cli_test.cpp cli/types_cli_test.cpp
  LIBS GTest::gmock nlohmann_json::nlohmann_json vol_io)
add_dependencies(vol_cli_tests volumetrics)

vol_add_test(vol_base_tests
  SOURCES base/base_test.cpp
  LIBS vol_base GTest::gmock)
