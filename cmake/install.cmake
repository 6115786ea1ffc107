# `cmake --install`: the CLI, the static libraries of the layers with their headers, an exported CMake
# package (find_package(Volumetrics) gives Volumetrics::base, Volumetrics::render_cpu, ...) and,
# where it is built, the Python module (python/). `cpack -G DEB` makes a Debian package of the same.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(VOL_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Volumetrics CACHE STRING "Where the CMake package is installed, under the prefix")

# The layers a program can link, each exported under its layer's name.
set(VOL_EXPORTED base data volume glyphs mapping io shading slicing scene render_cpu backend audio)
if(TARGET vol_render_gl)
  list(APPEND VOL_EXPORTED render_gl)
endif()
set(VOL_EXPORTED_TARGETS vol_warnings)
set_target_properties(vol_warnings PROPERTIES EXPORT_NAME warnings)
foreach(layer ${VOL_EXPORTED})
  set_target_properties(vol_${layer} PROPERTIES EXPORT_NAME ${layer})
  list(APPEND VOL_EXPORTED_TARGETS vol_${layer})
endforeach()

install(TARGETS volumetrics RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${VOL_EXPORTED_TARGETS} EXPORT VolumetricsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The public headers, and the .inc texts they include (the shared C++/GLSL formulas).
install(DIRECTORY ${CMAKE_SOURCE_DIR}/src/vol DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h" PATTERN "*.inc")
install(EXPORT VolumetricsTargets NAMESPACE Volumetrics:: DESTINATION ${VOL_INSTALL_CMAKEDIR})

set(VOL_PACKAGE_HAS_GL OFF)
if(TARGET vol_render_gl)
  set(VOL_PACKAGE_HAS_GL ON)
endif()
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/VolumetricsConfig.cmake.in ${CMAKE_BINARY_DIR}/VolumetricsConfig.cmake
                              INSTALL_DESTINATION ${VOL_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/VolumetricsConfigVersion.cmake VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/VolumetricsConfig.cmake ${CMAKE_BINARY_DIR}/VolumetricsConfigVersion.cmake DESTINATION ${VOL_INSTALL_CMAKEDIR})

# A Debian package (cpack -G DEB in the build directory): the same files under /usr.
set(CPACK_PACKAGE_NAME volumetrics)
set(CPACK_PACKAGE_VENDOR "Volumetrics")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "3D visual data mining with volume-rendered glyphs: the volumetrics command, its libraries and Python module")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "Volumetrics")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # the run-time libraries' packages, from dpkg-shlibdeps
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core")
if(VOL_BUILD_PYTHON)
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", python3-numpy, python3-pandas")
endif()
set(CPACK_GENERATOR DEB)
include(CPack)
