# SPDX-License-Identifier: BSD-3-Clause
find_package(benchmark REQUIRED)
find_package(GSL REQUIRED)
add_executable(lookup_bench lookup_bench.cpp)
target_link_libraries(lookup_bench PRIVATE grainpack grainpack::internal benchmark::benchmark GSL::gsl)
add_executable(interp_error interp_error.cpp)
target_link_libraries(interp_error PRIVATE grainpack grainpack::internal GSL::gsl)
