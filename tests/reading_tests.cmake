# Reading the picture (DESIGN 11): ticks, dates, scales, missing values, the overlay, text.
vol_add_test(vol_reading_tests
  SOURCES reading/ticks_test.cpp reading/scale_test.cpp reading/missing_test.cpp reading/overlay_test.cpp
  LIBS vol_render_cpu vol_io GTest::gmock)
