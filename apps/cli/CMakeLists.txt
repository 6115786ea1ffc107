add_executable(volumetrics main.cpp options.cpp cmd_info.cpp cmd_generate.cpp cmd_volume.cpp)
target_link_libraries(volumetrics PRIVATE vol_mapping vol_io CLI11::CLI11 vol_warnings)
