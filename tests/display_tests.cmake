# Displays: walls of a CAVE through off-axis frusta (scene/camera/walls.h) and the wall command.
vol_add_test(vol_display_tests SOURCES display/walls_test.cpp display/walls_orientation_test.cpp display/wall_cli_test.cpp display/sort_last_test.cpp display/head_tracking_test.cpp LIBS vol_render_cpu vol_io GTest::gmock)
add_dependencies(vol_display_tests volumetrics)
# Under mpirun: sort-last render on 1, 2 and 4 ranks, walls on several, the viewer driving walls (only when built with MPI and IceT).
if(TARGET vol_dist)
  vol_add_test(vol_mpi_tests SOURCES display/distributed_test.cpp LIBS vol_io fmt::fmt GTest::gmock LABELS mpi)
  target_compile_definitions(vol_mpi_tests PRIVATE VOL_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(vol_mpi_tests volumetrics)
  # The viewer as the walls' master (view --walls): built with the viewer only.
  if(TARGET vol_viewer)
    target_sources(vol_mpi_tests PRIVATE display/view_walls_test.cpp)
    target_link_libraries(vol_mpi_tests PRIVATE nlohmann_json::nlohmann_json)
  endif()
endif()
