# SPDX-License-Identifier: BSD-3-Clause
find_package(GTest REQUIRED)
include(GoogleTest)

# Tests run two at a time (ctest -j2 on 2 cores): each gets one OpenMP thread, except the DEM
# tests, which claim both cores so that their threaded paths run without oversubscription.
function(grainpack_test name label threads)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE grainpack grainpack::internal GTest::gtest_main Threads::Threads)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} TIMEOUT 300 PROCESSORS ${threads}
                       ENVIRONMENT OMP_NUM_THREADS=${threads} DISCOVERY_TIMEOUT 60)
endfunction()
find_package(Threads REQUIRED)

grainpack_test(unit_tests unit 1 unit/c_api_test.cpp unit/table_format_test.cpp unit/fastmath_test.cpp unit/lookup_v2_test.cpp)
# the files the built-in family tables were compiled from (lookup_v2_test reads their nodes)
target_compile_definitions(unit_tests PRIVATE GRAINPACK_BUILTIN_DENDRITIC="${embed_dendritic}" GRAINPACK_BUILTIN_GLOBULAR="${embed_globular}")
target_compile_options(unit_tests PRIVATE -Wno-psabi)  # 4-lane vectors by value: inline-only code
grainpack_test(physics_tests physics 1 physics/geometry_test.cpp physics/hydro_test.cpp)
target_link_libraries(physics_tests PRIVATE grainpack_approach)
add_subdirectory(regression)
add_subdirectory(reliability)
add_subdirectory(consumer)
if(GRAINPACK_BUILD_PRECOMPUTE)
  grainpack_test(dem_tests dem 2 dem/dem_test.cpp dem/friction_test.cpp dem/liquid_test.cpp dem/periodic_test.cpp dem/free_flight_test.cpp
                 dem/threads_test.cpp dem/implicit_dashpot_test.cpp dem/contact_laws_test.cpp
                 dem/boundary_test.cpp dem/springs_test.cpp dem/parts_test.cpp dem/sweep_plan_test.cpp)
  target_link_libraries(dem_tests PRIVATE grainpack_dem grainpack_sweep)
endif()
if(GRAINPACK_BUILD_DEMO)
  grainpack_test(demo_tests demo 1 demo/demo_test.cpp)
  target_link_libraries(demo_tests PRIVATE mushy1d_lib)
endif()
if(TARGET grainpack_python)
  add_test(NAME python.api COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.api PROPERTIES LABELS python ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MPLBACKEND=Agg"
                       TIMEOUT 300)
endif()
if(TARGET grainpack_fortran)
  # Every binding of the Fortran module (optional outputs left out where C takes NULL).
  add_executable(fortran_api_test fortran/api_test.f90)
  target_link_libraries(fortran_api_test PRIVATE grainpack::grainpack_fortran)
  target_compile_options(fortran_api_test PRIVATE -Wall -Werror -fcheck=all -ffpe-trap=invalid,zero,overflow)
  add_test(NAME fortran.api COMMAND fortran_api_test)
  set_tests_properties(fortran.api PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "every binding checked")
endif()
