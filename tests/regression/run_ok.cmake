# run_ok(OUT_VAR COMMAND...): runs COMMAND, fails the test on a non-zero exit status (with the
# command's stderr), and leaves its stdout in OUT_VAR. include()d by the regression scripts.
function(run_ok out_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "${cmd}: exit status ${rc}: ${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()
