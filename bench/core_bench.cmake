# vol_bench_core: CSV load throughput and peak memory, voxelization per glyph type, template preparation.
# Included by bench/CMakeLists.txt.
add_executable(vol_bench_core ${CMAKE_CURRENT_SOURCE_DIR}/core_bench.cpp)
target_link_libraries(vol_bench_core PRIVATE vol_mapping benchmark::benchmark vol_warnings)
