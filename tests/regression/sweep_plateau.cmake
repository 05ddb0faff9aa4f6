# Runs `gp_sweep list` (EXE) on a copy of sweep/st_nodes.sweep in WORK with two time-limited
# results of 20 grains, half of them awake: the one whose trace ends on a plateau counts, the one
# whose g_omega still rose by 3 standard errors over the last fifth does not, and list says why.
include(${CMAKE_CURRENT_LIST_DIR}/run_ok.cmake)
file(REMOVE_RECURSE ${WORK})
file(COPY ${SRC}/base.case ${SRC}/st_nodes.sweep DESTINATION ${WORK})
file(MAKE_DIRECTORY ${WORK}/out_st_nodes)
foreach(job IN ITEMS ball_slow_s1 ball_slow_s2)
  file(WRITE ${WORK}/out_st_nodes/${job}.result.json
    "{\"status\": \"time_limit\", \"g_omega\": 0.56, \"g_omega_bootstrap_se\": 0.005, \"chi\": 1, \"n_cells_omega\": 10, \"run\": {\"awake_at_stop\": 10}, \"resolved_inputs\": {\"n_grains\": \"20\"}}\n")
endforeach()
set(head "# t_s step awake kinetic_energy_J g_omega g_omega_se n_cells z_top_m\n")
# Flat over the last fifth (t >= 8): counts.
file(WRITE ${WORK}/out_st_nodes/ball_slow_s1.trace.tsv "${head}0 0 20 1 0.1 0 1 1\n4 1 20 1 0.50 0 1 1\n7 2 20 1 0.555 0 1 1\n8 3 10 1 0.558 0 1 1\n9 4 10 1 0.559 0 1 1\n10 5 10 1 0.56 0 1 1\n")
# Still rising: 0.545 at t = 8, 0.56 at the stop.
file(WRITE ${WORK}/out_st_nodes/ball_slow_s2.trace.tsv "${head}0 0 20 1 0.1 0 1 1\n4 1 20 1 0.50 0 1 1\n7 2 20 1 0.54 0 1 1\n8 3 10 1 0.545 0 1 1\n9 4 10 1 0.552 0 1 1\n10 5 10 1 0.56 0 1 1\n")
run_ok(out ${EXE} list ${WORK}/st_nodes.sweep)
if(NOT out MATCHES "ball_slow_s1 +done  g = 0.5600  time_limit\n")
  message(FATAL_ERROR "the plateau run is not counted:\n${out}")
endif()
if(NOT out MATCHES "ball_slow_s2 +done  g = 0.5600  time_limit  NOT COUNTED: time_limit with 50.0 % of the grains awake and g_omega \\+0.0150 over the last fifth \\(se 0.0050\\)")
  message(FATAL_ERROR "the rising run is counted, or not explained:\n${out}")
endif()
