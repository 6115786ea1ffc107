# vol_cli: the flags of the commands that draw (scene, render, pick, info) and what they do with them,
# shared by the volumetrics executable and the Python module (python/), so that both have one table
# of option names, defaults, checks and messages: CLI11's definitions here.
add_library(vol_cli STATIC options.cpp scene_options.cpp describe.cpp render_options.cpp pick.cpp info_table.cpp)
target_include_directories(vol_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vol_cli PUBLIC vol_render_cpu vol_backend vol_audio vol_export CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE vol_warnings)

add_executable(volumetrics main.cpp cmd_info.cpp cmd_generate.cpp cmd_volume.cpp cmd_render.cpp cmd_pick.cpp cmd_bench.cpp cmd_wall.cpp wall_draw.cpp distributed.cpp)
target_link_libraries(volumetrics PRIVATE vol_large_allocations vol_cli vol_render_cpu vol_backend vol_bench_protocol vol_audio vol_io vol_export CLI11::CLI11 nlohmann_json::nlohmann_json
                                          vol_warnings)
if(TARGET vol_render_gl)
  target_link_libraries(volumetrics PRIVATE vol_render_gl)
  target_compile_definitions(volumetrics PRIVATE VOL_HAVE_GL)
endif()
if(TARGET vol_viewer)
  target_sources(volumetrics PRIVATE cmd_view.cpp view_walls.cpp wall_state.cpp)
  target_link_libraries(volumetrics PRIVATE vol_viewer)
  target_compile_definitions(volumetrics PRIVATE VOL_HAVE_VIEWER)
endif()
if(TARGET vol_dist)
  target_link_libraries(volumetrics PRIVATE vol_dist)
  target_compile_definitions(volumetrics PRIVATE VOL_HAVE_MPI)
endif()
