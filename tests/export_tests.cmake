# Pictures in the formats the extension chooses (export/, DESIGN 14): SVG and PDF (their text found by
# rsvg-convert's and pdftotext's readers, their glyph layer against the PNG), MP4 films (ffprobe's
# frame count, the first frame against the PNG), and -o's refusals.
vol_add_test(vol_export_tests
  SOURCES export/vector_picture_test.cpp export/film_test.cpp export/format_test.cpp export/recording_test.cpp
  LIBS vol_export vol_backend vol_render_cpu vol_mapping vol_io)
add_dependencies(vol_export_tests volumetrics)
if(TARGET vol_viewer)
  # The viewer's recording, through `volumetrics view --headless --script`.
  target_compile_definitions(vol_export_tests PRIVATE VOL_TEST_HAVE_VIEWER)
endif()
