add_executable(volumetrics main.cpp options.cpp scene_options.cpp cmd_info.cpp cmd_generate.cpp cmd_volume.cpp cmd_render.cpp)
target_link_libraries(volumetrics PRIVATE vol_render_cpu vol_io CLI11::CLI11 nlohmann_json::nlohmann_json vol_warnings)
