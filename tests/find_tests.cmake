# Finding records (DESIGN 11): the --where/--highlight language, and pick --record, --where and
# --highlight through the built executable.
vol_add_test(vol_find_tests
  SOURCES find/filter_test.cpp find/find_cli_test.cpp
  LIBS vol_data vol_io nlohmann_json::nlohmann_json)
add_dependencies(vol_find_tests volumetrics)
