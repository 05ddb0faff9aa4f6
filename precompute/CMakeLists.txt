# SPDX-License-Identifier: BSD-3-Clause
# The offline DEM stage: voro++ and Eigen live here only.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_path(VORO_INCLUDE_DIR voro++/voro++.hh REQUIRED)
find_library(VORO_LIBRARY voro++ REQUIRED)
add_library(VORO::voro++ UNKNOWN IMPORTED)
set_target_properties(VORO::voro++ PROPERTIES IMPORTED_LOCATION ${VORO_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${VORO_INCLUDE_DIR})

add_library(grainpack_dem STATIC dem/grain.cpp dem/case_file.cpp dem/system.cpp dem/measure.cpp dem/run.cpp
  dem/placement.cpp dem/neighbours.cpp dem/contact.cpp dem/integrate.cpp dem/free_flight.cpp dem/checkpoint.cpp
  dem/liquid.cpp dem/drag.cpp dem/collective.cpp dem/lubrication.cpp dem/threads.cpp dem/boundary.cpp dem/springs.cpp dem/poses.cpp
  dem/resolve.cpp dem/run_rules.cpp)
target_include_directories(grainpack_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/dem)
target_link_libraries(grainpack_dem PUBLIC grainpack::internal grainpack_inputs Eigen3::Eigen OpenMP::OpenMP_CXX VORO::voro++)
target_compile_options(grainpack_dem PRIVATE -Wall -Wextra)

# The code version every result records: git describe at build time (not configure time).
add_custom_target(grainpack_git_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/git_version.h
          -P ${PROJECT_SOURCE_DIR}/cmake/git_version.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/git_version.h
  COMMENT "Recording the git version")
add_dependencies(grainpack_dem grainpack_git_version)
target_include_directories(grainpack_dem PRIVATE ${CMAKE_CURRENT_BINARY_DIR})

add_executable(gp_dem gp_dem.cpp)
target_link_libraries(gp_dem PRIVATE grainpack_dem)

# The table builder's plan and node rules (tested alone in dem_tests).
add_library(grainpack_sweep STATIC sweep/plan.cpp sweep/rules.cpp)
target_include_directories(grainpack_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(grainpack_sweep PRIVATE -Wall -Wextra)

# The sweep driver: MPI when available (one job per rank in turn), serial otherwise.
add_executable(gp_sweep sweep.cpp)
target_link_libraries(gp_sweep PRIVATE grainpack_dem grainpack_sweep)
target_include_directories(gp_sweep PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(gp_sweep grainpack_git_version)
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(gp_sweep PRIVATE MPI::MPI_CXX)
  target_compile_definitions(gp_sweep PRIVATE GRAINPACK_HAVE_MPI)
endif()
# The DEM stage's programs install beside the library's tools (the grainpack-tools package).
install(TARGETS gp_dem gp_sweep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
