# SPDX-License-Identifier: BSD-3-Clause
include(GenerateExportHeader)

configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in
               ${PROJECT_BINARY_DIR}/include/grainpack/version.h @ONLY)

# The built-in table, regenerated whenever the table file changes.
set(builtin_cpp ${PROJECT_BINARY_DIR}/src/builtin_table.cpp)
add_custom_command(OUTPUT ${builtin_cpp}
  COMMAND ${CMAKE_COMMAND} -DDEFAULT=${embed_default} -DDENDRITIC=${embed_dendritic}
          -DGLOBULAR=${embed_globular} -DOUTPUT=${builtin_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_table.cmake
  DEPENDS ${embed_default} ${embed_dendritic} ${embed_globular}
          ${PROJECT_SOURCE_DIR}/cmake/embed_table.cmake
  COMMENT "Embedding the built-in tables")

# Internal C++ core: linked statically by the tools, tests and the DEM (which use the C++
# internals); the installed library exports the C API only.
add_library(grainpack_objects OBJECT geometry.cpp hydro.cpp table.cpp interp.cpp)
set_target_properties(grainpack_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(grainpack_objects PRIVATE -Wall -Wextra)
target_include_directories(grainpack_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include)
target_include_directories(grainpack_objects PRIVATE ${PROJECT_SOURCE_DIR}/common)  # file_io.hpp
add_library(grainpack_core STATIC $<TARGET_OBJECTS:grainpack_objects>)
target_include_directories(grainpack_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include)
# The project's own programs (precompute/, tools/, bench/, tests/) reach the C++ internals
# (geometry, hydro, table reader and writer, interpolation) through this one name; it is neither
# installed nor exported, and a casting code links grainpack::grainpack (the C API) only.
add_library(grainpack::internal ALIAS grainpack_core)

add_library(grainpack c_api.cpp lookup.cpp ${builtin_cpp} $<TARGET_OBJECTS:grainpack_objects>)
add_library(grainpack::grainpack ALIAS grainpack)
# What a consumer's compiler must offer for the public headers: C99 for grainpack.h, C++17 for
# the header-only wrapper grainpack.hpp.
target_compile_features(grainpack PUBLIC c_std_99 cxx_std_17)
set_target_properties(grainpack PROPERTIES VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR} C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
generate_export_header(grainpack BASE_NAME GP
  EXPORT_FILE_NAME ${PROJECT_BINARY_DIR}/include/grainpack/export.h)
target_include_directories(grainpack PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(grainpack PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(grainpack PRIVATE -Wall -Wextra)
# Same rounding in every CPU clone of the lookup loop (see lookup.cpp).
set_source_files_properties(lookup.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-Wno-psabi")
if(NOT GRAINPACK_CPU_DISPATCH)
  target_compile_definitions(grainpack PRIVATE GRAINPACK_NO_CPU_DISPATCH)
endif()
if(NOT BUILD_SHARED_LIBS)
  target_compile_definitions(grainpack PUBLIC GP_STATIC_DEFINE)
endif()

install(TARGETS grainpack EXPORT grainpackTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/include/grainpack/grainpack.h
              ${PROJECT_SOURCE_DIR}/include/grainpack/grainpack.hpp
              ${PROJECT_BINARY_DIR}/include/grainpack/export.h
              ${PROJECT_BINARY_DIR}/include/grainpack/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/grainpack)
