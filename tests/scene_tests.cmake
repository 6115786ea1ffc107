# The scene layer on its own: camera, frame list, levels of detail, depth sort, impostors, picking.
vol_add_test(vol_scene_tests SOURCES scene/camera_test.cpp scene/frame_list_test.cpp scene/impostor_test.cpp scene/picking_test.cpp scene/stereo_test.cpp
             LIBS vol_scene)
