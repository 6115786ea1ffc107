# The scene layer on its own, folder by folder as src/vol/scene: camera/ (camera, stereo), frame/ (frame list, levels of detail, depth sort, impostors), picking.
vol_add_test(vol_scene_tests SOURCES scene/camera/camera_test.cpp scene/frame/frame_list_test.cpp scene/frame/impostor_test.cpp scene/picking_test.cpp scene/camera/stereo_test.cpp scene/camera/navigation_test.cpp
             LIBS vol_scene)
