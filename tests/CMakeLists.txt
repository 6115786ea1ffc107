include(GoogleTest)

# The checkout's and the build's paths, in one generated source (support/paths.h says why).
configure_file(support/paths.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/support/paths.cpp @ONLY)
add_library(vol_test_paths STATIC ${CMAKE_CURRENT_BINARY_DIR}/support/paths.cpp)
target_include_directories(vol_test_paths PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# vol_add_test(NAME SOURCES... LIBS lib... [LABELS label...]): one GoogleTest executable per module,
# each case listed in ctest.
function(vol_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${T_LIBS} vol_test_paths GTest::gtest_main vol_warnings)
  if(T_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS "${T_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endif()
endfunction()

# Each group of tests lives in its own file (so that groups can be worked on independently).
foreach(group core_tests robustness_tests scene_tests render_tests gl_tests audio_tests reading_tests find_tests cluster_tests glyph_file_tests
              display_tests bench_tests export_tests install_tests python_tests motion_tests)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${group}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${group}.cmake)
  endif()
endforeach()

# STYLE 3.1: the core layers include no OpenGL, EGL, GLFW or ImGui (only render_gl and the viewer do).
add_test(NAME CoreHasNoOpenGL
         COMMAND sh -c "! grep -rlE '#include <(epoxy/|GL/|GLFW/|EGL/|imgui)' --include=*.h --include=*.cpp --exclude-dir=render_gl ${CMAKE_SOURCE_DIR}/src/vol")
