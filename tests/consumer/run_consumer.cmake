# Installs the build tree to a fresh prefix, then builds and runs C, C++ and Fortran consumers
# through find_package, and a C consumer through pkg-config. Inputs: BUILD_DIR, SOURCE_DIR,
# WORK_DIR, WITH_FORTRAN, C_COMPILER.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}")
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}\n${err}")
  endif()
endfunction()
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
# The installed programs start from this prefix without LD_LIBRARY_PATH (RPATH $ORIGIN/../lib).
run(${prefix}/bin/grainpack version)
if(EXISTS ${prefix}/bin/mushy1d)
  run(${prefix}/bin/mushy1d --help)
endif()
# The installed Python package imports from the prefix and finds the library (RPATH).
if(EXISTS ${prefix}/lib/python3/dist-packages/grainpack AND EXISTS /usr/bin/python3)
  set(ENV{PYTHONPATH} ${prefix}/lib/python3/dist-packages)
  # The default is Eq. (11) (family "any") until the dendritic DEM table is built in, then that table.
  run(/usr/bin/python3 -c "import grainpack; t = grainpack.Table.builtin(); g = t.packing_fraction(1.0, 0.01); assert (t.family == 'any' and abs(g - 0.616) < 1e-12) or (t.family == 'dendritic' and 0.5 < g < 0.65), (t.family, g)")
  unset(ENV{PYTHONPATH})
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${prefix}
    -DWITH_FORTRAN=${WITH_FORTRAN})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
set(ENV{LD_LIBRARY_PATH} ${prefix}/lib:${prefix}/lib/x86_64-linux-gnu)
run(${WORK_DIR}/build/c_consumer)
run(${WORK_DIR}/build/cpp_consumer)
if(WITH_FORTRAN)
  run(${WORK_DIR}/build/f_consumer)
endif()
# The demo solver, built on its own against the installed tree, runs its verification case.
run(${CMAKE_COMMAND} -S ${DEMO_DIR} -B ${WORK_DIR}/demo -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/demo)
run(${WORK_DIR}/demo/mushy1d verify ${DEMO_DIR}/cases/verify_kynch.case --cells 50,100 --out ${WORK_DIR}/verify_out --replace)
# pkg-config route
file(GLOB pcdir ${prefix}/lib*/pkgconfig ${prefix}/lib/*/pkgconfig)
set(ENV{PKG_CONFIG_PATH} "${pcdir}")
execute_process(COMMAND pkg-config --cflags --libs grainpack OUTPUT_VARIABLE flags
                RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pkg-config does not find grainpack in ${pcdir}")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
run(${C_COMPILER} -std=c99 ${SOURCE_DIR}/consumer.c ${flags} -lm -o ${WORK_DIR}/pc_consumer)
run(${WORK_DIR}/pc_consumer)
if(WITH_FORTRAN)  # Fortran through pkg-config grainpack-fortran
  execute_process(COMMAND pkg-config --cflags --libs grainpack-fortran OUTPUT_VARIABLE fflags
                  RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pkg-config does not find grainpack-fortran in ${pcdir}")
  endif()
  separate_arguments(fflags UNIX_COMMAND "${fflags}")
  run(${Fortran_COMPILER} ${SOURCE_DIR}/consumer.f90 ${fflags} -o ${WORK_DIR}/pc_f_consumer)
  run(${WORK_DIR}/pc_f_consumer)
endif()
