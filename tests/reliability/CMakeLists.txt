# SPDX-License-Identifier: BSD-3-Clause
# Checks that the checks can fail (docs/reliability.md): the fuzz stage and the sanitizer stage
# of .ci/run, each on faults planted for these tests only; and the writers under file-system faults.
if(GRAINPACK_PLANTED_FAULT)
  add_executable(planted_fault_test planted_fault_test.cpp)
  target_compile_definitions(planted_fault_test PRIVATE GRAINPACK_PLANTED_FAULT="${GRAINPACK_PLANTED_FAULT}")
  target_compile_options(planted_fault_test PRIVATE -O0)
  # beside the other test programs, where scripts/sanitizers.sh runs them
  set_target_properties(planted_fault_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  target_link_libraries(planted_fault_test PRIVATE GTest::gtest_main Threads::Threads)
endif()
find_program(GRAINPACK_CLANGXX clang++)
if(GRAINPACK_CLANGXX AND GRAINPACK_BUILD_DEMO)
  add_test(NAME reliability.fuzz_fails_on_planted_faults
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_fails.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/fuzz_fails)
  set_tests_properties(reliability.fuzz_fails_on_planted_faults PROPERTIES LABELS reliability TIMEOUT 600 PROCESSORS 1)
endif()
add_test(NAME reliability.sanitizers_fail_on_planted_faults
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sanitizers_fail.sh ${CMAKE_CURRENT_BINARY_DIR}/sanitizers_fail)
set_tests_properties(reliability.sanitizers_fail_on_planted_faults PROPERTIES LABELS reliability TIMEOUT 900 PROCESSORS 1)
# Every writer under file-system faults: the shim fails the Nth write, fsync, rename or open; a
# full 64 KiB tmpfs, a read-only one and a removed folder (tmpfs mounts need root; without them
# those cases say SKIPPED). --quick: a few N per call kind (the full sweep: docs/reliability.md).
add_library(fault_shim MODULE fault_shim.c)
target_link_libraries(fault_shim PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(fault_shim PRIVATE -Wall -Wextra)
if(GRAINPACK_BUILD_PRECOMPUTE AND GRAINPACK_BUILD_DEMO AND GRAINPACK_BUILD_TOOLS)
  add_test(NAME reliability.file_system_faults
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fs_faults.py $<TARGET_FILE:fault_shim> $<TARGET_FILE:gp_dem>
            $<TARGET_FILE:gp_sweep> $<TARGET_FILE:grainpack_cli> $<TARGET_FILE:mushy1d> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/fs_faults --quick)
  set_tests_properties(reliability.file_system_faults PROPERTIES LABELS reliability TIMEOUT 600 PROCESSORS 1)
endif()
