# SPDX-License-Identifier: BSD-3-Clause
add_library(grainpack_approach STATIC approach.cpp)
target_include_directories(grainpack_approach PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grainpack_approach PUBLIC SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared)

add_executable(grainpack_cli main.cpp)
set_target_properties(grainpack_cli PROPERTIES OUTPUT_NAME grainpack)
target_link_libraries(grainpack_cli PRIVATE grainpack grainpack::internal grainpack_approach)
target_compile_options(grainpack_cli PRIVATE -Wall -Wextra)
install(TARGETS grainpack_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
