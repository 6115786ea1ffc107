# Glyph types described in JSON files (src/vol/glyphs/glyph_file.h): parsing, voxels, error positions,
# and the --glyph-file flag through the volumetrics executable. Included by tests/CMakeLists.txt.

vol_add_test(vol_glyph_file_tests
  SOURCES glyphs/glyph_file_test.cpp
  LIBS vol_glyphs GTest::gmock)

vol_add_test(vol_glyph_file_cli_tests
  SOURCES cli/glyph_file_cli_test.cpp
  LIBS GTest::gmock vol_io)
add_dependencies(vol_glyph_file_cli_tests volumetrics)
