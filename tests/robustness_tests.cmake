# Robustness: bad input through the core and the built CLI, fuzz regressions, and the PostgreSQL
# source against a real server (scripts/test.sh starts one and exports VOL_TEST_PG_URL; without it
# the postgres_tests fail).
find_package(PostgreSQL REQUIRED)

vol_add_test(robustness_tests
  SOURCES robustness/bad_input_test.cpp robustness/fuzz_regressions_test.cpp robustness/hostile_flags_test.cpp
          robustness/file_policy_test.cpp robustness/limits_test.cpp robustness/data_edges_test.cpp
          robustness/writes_test.cpp robustness/linear_work_test.cpp robustness/refused_flags_test.cpp
  LIBS vol_mapping vol_scene vol_io SQLite::SQLite3)
target_include_directories(robustness_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
add_dependencies(robustness_tests volumetrics)
if(TARGET vol_viewer_script)
  # The viewer script parser on its own, and the CLI cases that run `volumetrics view`.
  target_sources(robustness_tests PRIVATE robustness/script_parse_test.cpp robustness/panel_layout_test.cpp)
  target_link_libraries(robustness_tests PRIVATE vol_viewer_script)
  target_compile_definitions(robustness_tests PRIVATE VOL_TEST_HAVE_VIEWER)
endif()

vol_add_test(postgres_tests
  SOURCES robustness/postgres_test.cpp
  LIBS vol_data)
add_dependencies(postgres_tests volumetrics)
