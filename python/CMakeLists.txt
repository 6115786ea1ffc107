# The Python module volumetrics: a package (volumetrics/*.py) over the extension volumetrics._core
# (pybind11), laid out in the build as it is installed, so that PYTHONPATH=<build>/python imports it.
set(VOL_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "Where the Python package is installed, under the prefix")
set(VOL_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/volumetrics)

pybind11_add_module(vol_python_core MODULE NO_EXTRAS src/module.cpp src/table_py.cpp src/picture_py.cpp src/commands_py.cpp)
set_target_properties(vol_python_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${VOL_PYTHON_PACKAGE_DIR})
target_link_libraries(vol_python_core PRIVATE vol_cli vol_io vol_warnings)

set(VOL_PYTHON_FILES __init__.py _arguments.py _frames.py)
foreach(f ${VOL_PYTHON_FILES})
  configure_file(volumetrics/${f} ${VOL_PYTHON_PACKAGE_DIR}/${f} COPYONLY)
endforeach()

install(TARGETS vol_python_core LIBRARY DESTINATION ${VOL_PYTHON_INSTALL_DIR}/volumetrics)
list(TRANSFORM VOL_PYTHON_FILES PREPEND ${VOL_PYTHON_PACKAGE_DIR}/)
install(FILES ${VOL_PYTHON_FILES} DESTINATION ${VOL_PYTHON_INSTALL_DIR}/volumetrics)
