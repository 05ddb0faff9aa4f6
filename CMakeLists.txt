# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.22)
project(grainpack VERSION 0.1.0 DESCRIPTION "Packing fraction of sedimented equiaxed grains"
        LANGUAGES C CXX)

include(GNUInstallDirs)
# Installed programs find the installed library from any prefix.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
include(CMakePackageConfigHelpers)
include(CheckLanguage)

option(BUILD_SHARED_LIBS "Build libgrainpack as a shared library" ON)
option(GRAINPACK_BUILD_TOOLS "Build the grainpack command-line tool" ON)
option(GRAINPACK_BUILD_PRECOMPUTE "Build the DEM precompute stage (needs voro++, Eigen)" ON)
option(GRAINPACK_BUILD_DEMO "Build the 1D mushy-zone demo solver (needs SUNDIALS)" ON)
# A casting code that add_subdirectory()s this project gets the library without GoogleTest or
# Google Benchmark: tests and benchmarks default to on only when this is the top-level project.
option(GRAINPACK_BUILD_TESTS "Build the tests (needs GoogleTest)" ${PROJECT_IS_TOP_LEVEL})
option(GRAINPACK_BUILD_BENCH "Build the benchmarks (needs Google Benchmark, GSL)" ${PROJECT_IS_TOP_LEVEL})
option(GRAINPACK_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(GRAINPACK_BUILD_FORTRAN "Build the Fortran module" ON)
option(GRAINPACK_BUILD_PYTHON "Build the grainpack Python package (needs pybind11 and python3-dev; on if found)" ON)
# Only scripts/sanitizers.sh sets it, for tests/reliability/sanitizers_fail.sh: the kind of fault
# built into tests/reliability/planted_fault_test.cpp.
set(GRAINPACK_PLANTED_FAULT "" CACHE STRING "A sanitizer fault planted for the fault tests (empty: none)")
option(GRAINPACK_CPU_DISPATCH "Clone the lookup loop for AVX2 and pick one at load (off for ThreadSanitizer, whose runtime is not up when the clone resolver runs)" ON)
# The family DEM tables (tables/README.md) are compiled in where they exist; the default table
# is the dendritic one then, and Eq. (11) sampled (a correlation) until it does.
# "auto" (the default) looks for tables/dem_<family>.v2.csv at every configure; "none" compiles
# none in; a path compiles that file in.
foreach(family dendritic globular)
  string(TOUPPER ${family} F)
  set(GRAINPACK_${F}_TABLE "auto" CACHE STRING "The ${family} DEM table compiled into the library: auto, none or a path")
  set(embed_${family} "${GRAINPACK_${F}_TABLE}")
  if(embed_${family} STREQUAL "auto")
    set(embed_${family} "${PROJECT_SOURCE_DIR}/tables/dem_${family}.v2.csv")
    if(NOT EXISTS "${embed_${family}}")
      set(embed_${family} "")
    endif()
  elseif(embed_${family} STREQUAL "none")
    set(embed_${family} "")
  endif()
endforeach()
set(GRAINPACK_DEFAULT_TABLE "auto" CACHE STRING "Table compiled into the library as the default: auto (the dendritic DEM table if there is one, else Eq. 11) or a path")
set(embed_default "${GRAINPACK_DEFAULT_TABLE}")
if(embed_default STREQUAL "auto")
  if(embed_dendritic)
    set(embed_default "${embed_dendritic}")
  else()
    set(embed_default "${PROJECT_SOURCE_DIR}/tables/eq11_correlation.v1.csv")
  endif()
endif()
message(STATUS "Built-in tables: default ${embed_default}; dendritic '${embed_dendritic}'; globular '${embed_globular}'")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
if(GRAINPACK_WERROR)
  add_compile_options($<$<COMPILE_LANGUAGE:C,CXX>:-Werror>)
endif()

if(GRAINPACK_BUILD_FORTRAN)
  check_language(Fortran)
  if(CMAKE_Fortran_COMPILER)
    enable_language(Fortran)
  else()
    message(STATUS "No Fortran compiler: the Fortran module is not built")
    set(GRAINPACK_BUILD_FORTRAN OFF)
  endif()
endif()

add_subdirectory(src)
# The programs' one reader of key = value input files (DEM cases, sweeps, demo cases): internal,
# header-only, not installed.
add_library(grainpack_inputs INTERFACE)
target_include_directories(grainpack_inputs INTERFACE ${PROJECT_SOURCE_DIR}/common)
if(GRAINPACK_BUILD_FORTRAN)
  add_subdirectory(fortran)
endif()
if(GRAINPACK_BUILD_TOOLS OR GRAINPACK_BUILD_DEMO)
  find_package(SUNDIALS 6.4 REQUIRED COMPONENTS arkode cvode nvecserial)
endif()
if(GRAINPACK_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(GRAINPACK_BUILD_PRECOMPUTE)
  add_subdirectory(precompute)
endif()
if(GRAINPACK_BUILD_DEMO)
  add_subdirectory(demo_solver)
endif()
# Before the subdirectories that add tests (bench/ adds smoke runs of its programs): a test added
# in a directory before enable_testing() is silently dropped.
if(GRAINPACK_BUILD_TESTS)
  enable_testing()
endif()
if(GRAINPACK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GRAINPACK_BUILD_PYTHON)
  # Debian's interpreter, which sees python3-numpy and python3-pytest (another python3 may come
  # first on PATH).
  if(EXISTS /usr/bin/python3 AND NOT DEFINED PYTHON_EXECUTABLE)
    set(PYTHON_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "pybind11 not found: the Python package is not built (apt install python3-pybind11 python3-dev)")
  endif()
endif()
if(GRAINPACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# Package export: find_package(grainpack) and pkg-config.
install(EXPORT grainpackTargets NAMESPACE grainpack::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grainpack)
configure_package_config_file(cmake/grainpackConfig.cmake.in
  ${PROJECT_BINARY_DIR}/grainpackConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grainpack)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/grainpackConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/grainpackConfig.cmake
              ${PROJECT_BINARY_DIR}/grainpackConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grainpack)
# The .pc files find the prefix from their own place: one level up per component of the libdir
# (lib/pkgconfig, or Debian's multiarch lib/x86_64-linux-gnu/pkgconfig).
file(RELATIVE_PATH GRAINPACK_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" GRAINPACK_PC_TO_PREFIX "${GRAINPACK_PC_TO_PREFIX}")
configure_file(cmake/grainpack.pc.in ${PROJECT_BINARY_DIR}/grainpack.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/grainpack.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(TARGET grainpack_fortran)  # pkg-config grainpack-fortran: the module's directory and library
  configure_file(cmake/grainpack-fortran.pc.in ${PROJECT_BINARY_DIR}/grainpack-fortran.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/grainpack-fortran.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
