# vol_bench_gl: the seed's performance protocol (DESIGN 8) on the OpenGL renderer (headless EGL).
# Included by bench/CMakeLists.txt. Run: build/.../bench/vol_bench_gl [--frames F] [--counts 50,250]
if(TARGET vol_render_gl)
  add_executable(vol_bench_gl ${CMAKE_CURRENT_SOURCE_DIR}/gl_bench.cpp)
  target_link_libraries(vol_bench_gl PRIVATE vol_render_gl vol_render_cpu vol_warnings)
endif()
