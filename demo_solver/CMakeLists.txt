# SPDX-License-Identifier: BSD-3-Clause
# The demo consumer: links libgrainpack through its public target only. Built in-tree, or on its
# own against an installed libgrainpack (cmake -S demo_solver -DCMAKE_PREFIX_PATH=<prefix>),
# exactly as a casting code would; tests/consumer does the latter. SUNDIALS lives here.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.22)
  project(mushy1d LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  include(GNUInstallDirs)
  find_package(grainpack 0.1 REQUIRED)
  find_package(SUNDIALS 6.4 REQUIRED COMPONENTS arkode nvecserial)
  # The project's key = value reader (header-only, beside this folder in the source tree).
  add_library(grainpack_inputs INTERFACE)
  target_include_directories(grainpack_inputs INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
endif()
add_library(mushy1d_lib STATIC mushy1d.cpp kynch.cpp startup.cpp)
target_include_directories(mushy1d_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mushy1d_lib PUBLIC grainpack::grainpack grainpack_inputs SUNDIALS::arkode_shared
                      SUNDIALS::nvecserial_shared)
target_compile_options(mushy1d_lib PRIVATE -Wall -Wextra)
add_executable(mushy1d main.cpp)
target_link_libraries(mushy1d PRIVATE mushy1d_lib)
install(TARGETS mushy1d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
