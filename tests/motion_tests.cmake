# Time in motion and self-moving glyphs (data/animation.h, scene/motion.h): the pure functions, and
# render --animate through the built executable.
vol_add_test(vol_motion_tests
  SOURCES motion/animation_test.cpp motion/animate_cli_test.cpp
  LIBS vol_scene vol_io nlohmann_json::nlohmann_json)
add_dependencies(vol_motion_tests volumetrics)
