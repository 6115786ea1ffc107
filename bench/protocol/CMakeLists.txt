# vol_bench_protocol: the seed's performance protocol (DESIGN 8): its scene, its measurements and the
# machine facts, for `volumetrics bench` (always built: the CLI's bench command links it).
add_library(vol_bench_protocol STATIC protocol.cpp closeup.cpp)
target_include_directories(vol_bench_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vol_bench_protocol PUBLIC vol_scene vol_backend PRIVATE vol_io nlohmann_json::nlohmann_json vol_warnings)
