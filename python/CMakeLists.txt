# The Python module `kouxing` (pybind11, Debian's pybind11-dev; NumPy arrays through pybind11's
# numpy.h) over the public API, libkouxing.so. Installed beside Python's other packages under
# the prefix (lib/python3/dist-packages), finding the library through its RPATH.
pybind11_add_module(kouxing_python NO_EXTRAS kouxing_module.cpp)  # no LTO or strip: a plain build
set_target_properties(kouxing_python PROPERTIES OUTPUT_NAME kouxing LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
  INSTALL_RPATH "$ORIGIN/../..")
target_link_libraries(kouxing_python PRIVATE kouxing_shared kouxing_warnings)
set(KOUXING_PYTHON_DIR lib/python3/dist-packages CACHE STRING "Where the Python module is installed, under the prefix")
install(TARGETS kouxing_python LIBRARY DESTINATION ${KOUXING_PYTHON_DIR})
