# SPDX-License-Identifier: BSD-3-Clause
# The grainpack Python package: pybind11 over the C API (docs/python.md). Built into
# build/python/grainpack (PYTHONPATH=build/python), installed into
# <prefix>/${GRAINPACK_PYTHON_INSTALL_DIR}, which Debian's python3 reads for /usr/local.
set(GRAINPACK_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "Where the Python package is installed, under the prefix")
# NO_EXTRAS: no link-time optimisation (its lto-wrapper notes would fail a -Werror build).
pybind11_add_module(grainpack_python MODULE NO_EXTRAS grainpack_module.cpp)
set_target_properties(grainpack_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/grainpack
  INSTALL_RPATH "$ORIGIN/../../../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../../../../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(grainpack_python PRIVATE grainpack)
target_compile_options(grainpack_python PRIVATE -Wall -Wextra)
configure_file(grainpack/__init__.py ${PROJECT_BINARY_DIR}/python/grainpack/__init__.py COPYONLY)
install(TARGETS grainpack_python LIBRARY DESTINATION ${GRAINPACK_PYTHON_INSTALL_DIR}/grainpack)
install(FILES grainpack/__init__.py DESTINATION ${GRAINPACK_PYTHON_INSTALL_DIR}/grainpack)
