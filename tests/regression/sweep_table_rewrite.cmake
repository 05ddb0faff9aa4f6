# Runs `gp_sweep table` (EXE) on a finished two-shape, two-node sweep of fake results in WORK,
# three times: the first writes the table; the second finds its data unchanged and leaves the file
# alone (a rerun must not turn a shipped table's checksum over its date); the third, after one
# result changed, writes it again.
include(${CMAKE_CURRENT_LIST_DIR}/run_ok.cmake)
file(REMOVE_RECURSE ${WORK})
file(COPY ${SRC}/base.case DESTINATION ${WORK})
file(WRITE ${WORK}/t.sweep "base = base.case\nout_dir = out\ntable = t.v2.csv\nfamily = globular\nreplicas = 2\n"
  "vary = name=ball shape=sphere n_grains=20\nvary = name=glob shape=globular xi=0.6 n_grains=20\n"
  "st_node = name=slow fluid=groups stokes_number=0.01 density_ratio=0.85 drag_time_s=0\n"
  "st_node = name=fast fluid=groups stokes_number=100 density_ratio=0.85 drag_time_s=0\n")
file(MAKE_DIRECTORY ${WORK}/out)
function(fake_result job g chi)
  file(WRITE ${WORK}/out/${job}.result.json
    "{\"status\": \"equilibrium\", \"g_omega\": ${g}, \"g_omega_bootstrap_se\": 0.005, \"chi\": ${chi}, \"n_cells_omega\": 10}\n")
endfunction()
foreach(node IN ITEMS slow fast)
  foreach(s IN ITEMS 1 2)
    fake_result(ball_${node}_s${s} 0.5${s} 1)
    fake_result(glob_${node}_s${s} 0.4${s} 0.867)
  endforeach()
endforeach()
function(run_table expect)
  run_ok(out ${EXE} table ${WORK}/t.sweep)
  if(NOT out MATCHES "${expect}")
    message(FATAL_ERROR "gp_sweep table said '${out}', want '${expect}'")
  endif()
endfunction()
run_table("wrote .*t.v2.csv: 2 chi x 2 St nodes")
# Mark the written file by its date line: a rewrite would replace it.
file(READ ${WORK}/t.v2.csv text)
string(REGEX REPLACE "# date: [^\n]*" "# date: 2000-01-01T00:00:00Z" text "${text}")
file(WRITE ${WORK}/t.v2.csv "${text}")
run_table("up to date \\(2 chi x 2 St nodes\\), left as it is")
file(READ ${WORK}/t.v2.csv again)
if(NOT again STREQUAL text)
  message(FATAL_ERROR "the unchanged table was rewritten")
endif()
fake_result(glob_fast_s2 0.45 0.867)
run_table("wrote .*t.v2.csv")
file(READ ${WORK}/t.v2.csv changed)
if(changed MATCHES "2000-01-01" OR changed STREQUAL text)
  message(FATAL_ERROR "the table was not rewritten with the changed result:\n${changed}")
endif()
