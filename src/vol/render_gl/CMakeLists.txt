# vol_render_gl: the only layer with OpenGL (libepoxy, through which EGL is reached too).
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

add_library(vol_render_gl STATIC egl_context.cpp render_target.cpp gl_renderer.cpp view_projection.cpp detail/programs.cpp detail/residency.cpp
                                 detail/streams.cpp detail/sprites.cpp detail/rim.cpp gl_backend.cpp)
target_link_libraries(vol_render_gl PUBLIC vol_scene PkgConfig::EPOXY PRIVATE ${CMAKE_DL_LIBS} vol_warnings)
add_library(vol::render_gl ALIAS vol_render_gl)
