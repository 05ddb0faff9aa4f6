# SPDX-License-Identifier: BSD-3-Clause
# Consumers built against the installed tree (find_package and pkg-config).
if(TARGET grainpack_fortran)
  set(with_fortran ON)
else()
  set(with_fortran OFF)
endif()
add_test(NAME consumer.installed_tree
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work -DWITH_FORTRAN=${with_fortran}
          -DC_COMPILER=${CMAKE_C_COMPILER} "-DFortran_COMPILER=${CMAKE_Fortran_COMPILER}" -DDEMO_DIR=${PROJECT_SOURCE_DIR}/demo_solver
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(consumer.installed_tree PROPERTIES LABELS consumer TIMEOUT 300)
# README's five lines, in C and in Fortran, as written.
add_test(NAME consumer.readme_snippets
  COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md -DCC=${CMAKE_C_COMPILER}
          "-DFC=$<$<BOOL:${with_fortran}>:${CMAKE_Fortran_COMPILER}>"
          "-DINCLUDES=${PROJECT_SOURCE_DIR}/include|${PROJECT_BINARY_DIR}/include"
          -DMODDIR=${PROJECT_BINARY_DIR}/fortran/mod -DLIBDIR=$<TARGET_FILE_DIR:grainpack>
          "-DFLIBDIR=$<$<BOOL:${with_fortran}>:$<TARGET_FILE_DIR:grainpack_fortran>>"
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/readme -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_snippets.cmake)
set_tests_properties(consumer.readme_snippets PROPERTIES LABELS consumer)
# The public header's documentation comments are what clang's -Wdocumentation reads.
find_program(GRAINPACK_CLANG_C clang)
if(GRAINPACK_CLANG_C)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/header_doc.c "#include <grainpack/grainpack.h>\n")
  add_test(NAME consumer.header_documentation
    COMMAND ${GRAINPACK_CLANG_C} -std=c99 -Wdocumentation -Werror -fsyntax-only -I${PROJECT_SOURCE_DIR}/include
            -I${PROJECT_BINARY_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/header_doc.c)
  set_tests_properties(consumer.header_documentation PROPERTIES LABELS consumer)
endif()
