# One static library per layer; a layer links only the layers below it (see docs/architecture.md).
# No library here may include OpenGL, EGL, GLFW or ImGui.
set(VOL_SRC ${CMAKE_CURRENT_SOURCE_DIR}/..)

add_library(vol_base STATIC base/error.cpp base/atomic_file.cpp base/text.cpp base/validate.cpp base/limits.cpp
                            base/input_file.cpp base/output_path.cpp base/interrupt.cpp base/progress.cpp
                            base/standard_streams.cpp base/json_document.cpp)
target_include_directories(vol_base PUBLIC $<BUILD_INTERFACE:${VOL_SRC}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vol_base PUBLIC fmt::fmt Threads::Threads nlohmann_json::nlohmann_json PRIVATE vol_warnings)
# operator new for the executables: large blocks on transparent huge pages (base/large_allocations.cpp).
add_library(vol_large_allocations OBJECT base/large_allocations.cpp)
target_link_libraries(vol_large_allocations PRIVATE vol_warnings)

add_library(vol_data STATIC data/table.cpp data/column_builder.cpp data/csv_reader.cpp data/sqlite_source.cpp
                            data/normalize.cpp data/two_sphere.cpp data/source.cpp data/csv_writer.cpp
                            data/time.cpp data/scale.cpp data/filter.cpp data/animation.cpp data/kmeans.cpp data/memory_columns.cpp)
target_sources(vol_data PRIVATE data/postgres_source.cpp)
target_link_libraries(vol_data PUBLIC vol_base PRIVATE SQLite::SQLite3 TBB::tbb vol_warnings)
target_link_libraries(vol_data PRIVATE PostgreSQL::PostgreSQL)

add_library(vol_volume STATIC volume/label_volume.cpp volume/reduced_form.cpp volume/codecs.cpp)
target_link_libraries(vol_volume PUBLIC vol_base PRIVATE vol_warnings)

add_library(vol_glyphs STATIC glyphs/feature.cpp glyphs/palette.cpp glyphs/glyph_type.cpp glyphs/cross.cpp
                              glyphs/diamond.cpp glyphs/hourglass.cpp glyphs/registry.cpp glyphs/template_cache.cpp
                              glyphs/implicit_shape.cpp glyphs/file_glyph.cpp glyphs/glyph_file.cpp)
target_link_libraries(vol_glyphs PUBLIC vol_volume TBB::tbb PRIVATE nlohmann_json::nlohmann_json vol_warnings)

add_library(vol_mapping STATIC mapping/mapping.cpp mapping/suggest.cpp mapping/glyph_instance.cpp mapping/instances.cpp)
target_link_libraries(vol_mapping PUBLIC vol_data vol_glyphs PRIVATE nlohmann_json::nlohmann_json vol_warnings)

add_library(vol_io STATIC io/png.cpp io/head_tracking.cpp io/line_link.cpp)
target_link_libraries(vol_io PUBLIC vol_base PRIVATE PNG::PNG vol_warnings)

foreach(lib base data volume glyphs mapping io)
  add_library(vol::${lib} ALIAS vol_${lib})
endforeach()

find_package(glm REQUIRED)
# The texel pipeline under the slicer and every renderer (slicing/shading/): the shared C++/GLSL
# formulas, the slab sampler, the byte layouts of palettes and impostor texels, the ray/cube test.
add_library(vol_shading STATIC slicing/shading/shading_tables.cpp)
target_link_libraries(vol_shading PUBLIC vol_base glm::glm PRIVATE vol_warnings)
add_library(vol::shading ALIAS vol_shading)

add_library(vol_slicing STATIC slicing/slice_plane.cpp slicing/shading_volume.cpp slicing/slicer.cpp)
target_link_libraries(vol_slicing PUBLIC vol_volume vol_shading glm::glm TBB::tbb PRIVATE vol_warnings)
add_library(vol::slicing ALIAS vol_slicing)

add_library(vol_scene STATIC scene/camera/camera.cpp scene/camera/stereo.cpp scene/scene.cpp scene/frame/glyph_resources.cpp scene/overlay/overlay.cpp scene/picking.cpp
                              scene/frame/impostor.cpp scene/frame/impostor_compositor.cpp scene/frame/depth_sort.cpp scene/frame/frame_list.cpp scene/frame/frame_items.cpp scene/frame/frame_interleave.cpp scene/overlay/text.cpp scene/overlay/ticks.cpp
                              scene/overlay/sprites.cpp scene/overlay/backdrop.cpp scene/overlay/guides.cpp scene/overlay/plot_overlay.cpp scene/overlay/legend_samples.cpp scene/overlay/plot_axes.cpp scene/plot_scene.cpp scene/motion.cpp
                              scene/cluster/clusters.cpp scene/camera/walls.cpp scene/camera/navigation.cpp scene/frame/kd_split.cpp)
# Text for axes and legends: FreeType (Debian libfreetype-dev) and DejaVu Sans (fonts-dejavu-core).
find_package(Freetype REQUIRED)
target_link_libraries(vol_scene PUBLIC vol_mapping vol_slicing PRIVATE Freetype::Freetype nlohmann_json::nlohmann_json vol_warnings)
add_library(vol::scene ALIAS vol_scene)

add_library(vol_render_cpu STATIC render_cpu/software_renderer.cpp render_cpu/cpu_renderer.cpp render_cpu/cpu_slices.cpp render_cpu/cpu_volumes.cpp
                                  render_cpu/cpu_impostors.cpp render_cpu/cpu_overlay.cpp render_cpu/cpu_backdrop.cpp render_cpu/sort_last.cpp)
target_link_libraries(vol_render_cpu PUBLIC vol_scene PRIVATE vol_warnings)
add_library(vol::render_cpu ALIAS vol_render_cpu)

if(VOL_BUILD_GL)
  add_subdirectory(render_gl)
endif()

# Backends by name (backend/backend.h): the CPU renderer, and OpenGL where it is built.
add_library(vol_backend STATIC backend/registry.cpp backend/cpu_backend.cpp)
target_link_libraries(vol_backend PUBLIC vol_render_cpu PRIVATE vol_warnings)
if(TARGET vol_render_gl)
  target_link_libraries(vol_backend PUBLIC vol_render_gl)
  target_compile_definitions(vol_backend PRIVATE VOL_HAVE_GL)
endif()
add_library(vol::backend ALIAS vol_backend)

# Pictures in the format the output's extension chooses (export/, DESIGN 14): SVG and PDF through Cairo,
# MP4 films through libavcodec; each where its libraries are found (export/picture_format.cpp says which).
find_package(PkgConfig REQUIRED)
add_library(vol_export STATIC export/picture_format.cpp export/vector_overlay.cpp export/picture_output.cpp)
target_link_libraries(vol_export PUBLIC vol_scene vol_io PRIVATE vol_warnings)
if(VOL_WITH_CAIRO)
  pkg_check_modules(CAIRO IMPORTED_TARGET cairo cairo-ft cairo-svg cairo-pdf)
endif()
if(CAIRO_FOUND)
  target_sources(vol_export PRIVATE export/vector_picture.cpp)
  target_link_libraries(vol_export PRIVATE PkgConfig::CAIRO Freetype::Freetype)
  target_compile_definitions(vol_export PRIVATE VOL_HAVE_CAIRO)
  message(STATUS "SVG and PDF pictures: on (Cairo ${CAIRO_cairo_VERSION})")
else()
  message(STATUS "SVG and PDF pictures: off (needs Cairo: scripts/bootstrap.sh installs libcairo2-dev)")
endif()
if(VOL_WITH_LIBAV)
  pkg_check_modules(LIBAV IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
endif()
if(LIBAV_FOUND)
  target_sources(vol_export PRIVATE export/film.cpp)
  target_link_libraries(vol_export PRIVATE PkgConfig::LIBAV)
  target_compile_definitions(vol_export PRIVATE VOL_HAVE_LIBAV)
  message(STATUS "MP4 films: on (libavcodec ${LIBAV_libavcodec_VERSION})")
else()
  message(STATUS "MP4 films: off (needs libavcodec: scripts/bootstrap.sh installs libavcodec-dev, libavformat-dev, libswscale-dev)")
endif()
add_library(vol::export ALIAS vol_export)

# 3D sound (DESIGN 2, the sound feature): tones through OpenAL Soft (Debian libopenal-dev).
find_package(OpenAL REQUIRED)
add_library(vol_audio STATIC audio/tone.cpp audio/spatial.cpp audio/openal_output.cpp audio/wav.cpp)
target_link_libraries(vol_audio PUBLIC vol_scene PRIVATE OpenAL::OpenAL vol_warnings)
add_library(vol::audio ALIAS vol_audio)

# Distributed rendering (DESIGN 12): MPI (OpenMPI) and IceT, the compositing engine ParaView uses, which
# Debian ships inside its paraview packages (libvtkIceT*-pv5.11). On when both are found.
if(VOL_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  find_path(ICET_INCLUDE_DIR IceT.h PATH_SUFFIXES paraview-5.11/vtkicet/src/include)
  find_library(ICET_CORE_LIBRARY NAMES IceTCore vtkIceTCore-pv5.11)
  find_library(ICET_MPI_LIBRARY NAMES IceTMPI vtkIceTMPI-pv5.11)
  if(MPI_CXX_FOUND AND ICET_INCLUDE_DIR AND ICET_CORE_LIBRARY AND ICET_MPI_LIBRARY)
    add_library(vol_dist STATIC dist/session.cpp dist/icet_compositor.cpp)
    target_include_directories(vol_dist SYSTEM PRIVATE ${ICET_INCLUDE_DIR})
    target_compile_definitions(vol_dist PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
    target_link_libraries(vol_dist PUBLIC vol_render_cpu PRIVATE MPI::MPI_CXX ${ICET_MPI_LIBRARY} ${ICET_CORE_LIBRARY} fmt::fmt TBB::tbb vol_warnings)
    message(STATUS "Distributed rendering: on (MPI ${MPI_CXX_VERSION}, IceT in ${ICET_INCLUDE_DIR})")
  else()
    message(STATUS "Distributed rendering: off (needs OpenMPI and IceT: scripts/bootstrap.sh installs libopenmpi-dev, openmpi-bin, paraview-dev)")
  endif()
endif()
