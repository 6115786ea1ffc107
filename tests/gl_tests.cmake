# OpenGL tests (STYLE 3.8): their own executables and ctest label "gl". They need an EGL display
# (Mesa llvmpipe through EGL_PLATFORM_SURFACELESS_MESA, no X server) and GTEST_SKIP without one.
# Run only these: ctest -L gl; leave them out: ctest -LE gl.
# The renderers' pictures against each other: the release build only (VOL_IMAGE_TESTS).
if(VOL_BUILD_GL_TESTS AND VOL_IMAGE_TESTS AND TARGET vol_render_gl)
  vol_add_test(vol_gl_tests SOURCES gl/gl_renderer_test.cpp LIBS vol_render_gl vol_render_cpu vol_io LABELS gl image)
  vol_add_test(vol_gl_overlay_tests SOURCES gl/overlay_gl_test.cpp LIBS vol_render_gl vol_render_cpu vol_io LABELS gl image)
endif()

# The viewer's GUI, headless: EGL plus synthesized Dear ImGui input (no X server needed).
if(VOL_BUILD_GL_TESTS AND TARGET vol_viewer)
  vol_add_test(vol_viewer_tests SOURCES gl/viewer_gui_test.cpp gl/viewer_remote_test.cpp gl/viewer_panels_test.cpp LIBS vol_viewer SQLite::SQLite3 LABELS gl)
  vol_add_test(vol_viewer_motion_tests SOURCES gl/viewer_motion_test.cpp gl/viewer_auto_cluster_test.cpp gl/viewer_near_formula_test.cpp LIBS vol_viewer LABELS gl)
  # Two viewers over loopback, one driving the other (docs/viewer.md, Remote control).
  add_test(NAME viewer_remote_two_viewers
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gl/remote/remote_two_viewers.sh $<TARGET_FILE:volumetrics>
                   ${CMAKE_CURRENT_SOURCE_DIR}/gl/remote ${CMAKE_BINARY_DIR}/test-output/remote)
  set_tests_properties(viewer_remote_two_viewers PROPERTIES LABELS gl TIMEOUT 180)
  # The windowed path (GLFW + GLX) under a virtual X server, when xvfb-run is installed (Debian: xvfb).
  find_program(VOL_XVFB_RUN xvfb-run)
  if(VOL_XVFB_RUN)
    add_test(NAME viewer_glfw_under_xvfb
             COMMAND ${VOL_XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:volumetrics> view -n 100
                     --script ${CMAKE_CURRENT_SOURCE_DIR}/gl/viewer_smoke.script
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    # Mesa's GLX driver, loaded and unloaded by GLFW, leaves 112 bytes behind in a module LeakSanitizer can
    # no longer name; leak checking is off for this test only (the headless viewer tests keep it on).
    set_tests_properties(viewer_glfw_under_xvfb PROPERTIES LABELS gl TIMEOUT 300
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:abort_on_error=1;XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/test-output/xvfb-config")
  endif()
endif()
