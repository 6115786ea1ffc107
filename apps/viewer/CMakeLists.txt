# vol_viewer: the interactive viewer (DESIGN 7), a library linked into the volumetrics executable
# (`volumetrics view`). GLFW and Dear ImGui 1.86 from Debian: libimgui-dev ships the core as a static
# library (pkg-config imgui) and the backends as sources under its documentation.
find_package(glfw3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set(VOL_IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends CACHE PATH "Dear ImGui backend sources")
find_path(VOL_IMGUI_BACKENDS_INCLUDE imgui_impl_glfw.h PATHS /usr/include/imgui/backends REQUIRED)

# The two backends, compiled here; the OpenGL 3 backend loads GL through libepoxy like the rest.
add_library(vol_imgui_backends STATIC ${VOL_IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp ${VOL_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
target_include_directories(vol_imgui_backends PUBLIC ${VOL_IMGUI_BACKENDS_INCLUDE})
target_compile_definitions(vol_imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(vol_imgui_backends PRIVATE -include epoxy/gl.h -w)
target_link_libraries(vol_imgui_backends PUBLIC PkgConfig::IMGUI glfw vol_render_gl)  # vol_render_gl brings libepoxy

# The panels' layout on its own (no ImGui): arranged, written and read in unit tests.
add_library(vol_viewer_layout STATIC panel_layout.cpp)
target_include_directories(vol_viewer_layout PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vol_viewer_layout PUBLIC vol_base PRIVATE vol_warnings)

# The script parser on its own (no OpenGL, no ImGui), so that it can be fuzzed (fuzz/fuzz_view_script.cpp).
add_library(vol_viewer_script STATIC script_parse.cpp)
target_include_directories(vol_viewer_script PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vol_viewer_script PUBLIC vol_base vol_viewer_layout PRIVATE vol_warnings)

# The remote protocol on its own (no OpenGL, no ImGui): tested over loopback without a display.
add_library(vol_viewer_remote STATIC remote_protocol.cpp)
target_include_directories(vol_viewer_remote PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vol_viewer_remote PUBLIC vol_mapping vol_scene vol_io PRIVATE nlohmann_json::nlohmann_json vol_warnings)

add_library(vol_viewer STATIC
    app.cpp app_frame.cpp settings.cpp widgets.cpp view_state.cpp view_renderer.cpp preview.cpp selection.cpp sound.cpp
    panels.cpp column_text.cpp frame_pacer.cpp preferences_panel.cpp time_panel.cpp recorder.cpp data_panel.cpp find_panel.cpp linked_views.cpp panel_windows.cpp script.cpp headless.cpp run_glfw.cpp remote_link.cpp)
target_include_directories(vol_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vol_viewer PUBLIC vol_render_gl vol_render_cpu vol_backend vol_audio vol_io vol_export vol_imgui_backends vol_viewer_script vol_viewer_remote vol_viewer_layout PRIVATE nlohmann_json::nlohmann_json vol_warnings)
