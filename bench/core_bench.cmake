# vol_bench_core: CSV load throughput and peak memory, voxelization per glyph type, template preparation,
# template memory (reduced forms, shared bricks) and slicing from shared bricks, k-means.
# Included by bench/CMakeLists.txt.
add_executable(vol_bench_core ${CMAKE_CURRENT_SOURCE_DIR}/core_bench.cpp)
target_link_libraries(vol_bench_core PRIVATE vol_mapping vol_slicing benchmark::benchmark vol_warnings)
