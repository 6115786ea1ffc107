vol_add_test(vol_slicing_tests SOURCES slicing/slice_plane_test.cpp slicing/slicer_test.cpp LIBS vol_slicing vol_glyphs)
# Pictures against references and against each other: the release build only (VOL_IMAGE_TESTS).
if(VOL_IMAGE_TESTS)
  vol_add_test(vol_render_tests SOURCES render/render_test.cpp render/seed_mapping_test.cpp render/reference_image_test.cpp render/lod_test.cpp
                                 render/overlap_test.cpp render/pose_test.cpp render/top_right_test.cpp render/backend_test.cpp render/backdrop_test.cpp
               LIBS vol_render_cpu vol_backend vol_io LABELS image)
endif()
