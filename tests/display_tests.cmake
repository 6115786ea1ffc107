# Displays: walls of a CAVE through off-axis frusta (scene/walls.h) and the wall command.
vol_add_test(vol_display_tests SOURCES display/walls_test.cpp display/wall_cli_test.cpp display/sort_last_test.cpp LIBS vol_render_cpu vol_io GTest::gmock)
target_compile_definitions(vol_display_tests PRIVATE VOL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(vol_display_tests volumetrics)
