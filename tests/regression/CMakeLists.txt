# SPDX-License-Identifier: BSD-3-Clause
# Shipped tables against tables/SHA256SUMS, and the command-line tool's error contract.
add_test(NAME regression.table_checksums
  COMMAND sha256sum --check --strict SHA256SUMS
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tables)
add_test(NAME regression.tables_validate
  COMMAND grainpack_cli table validate ${PROJECT_SOURCE_DIR}/tables/eq11_correlation.v1.csv)
# Each entry "program|name|arguments|text stderr must hold": the program must fail saying so.
function(program_error_tests)
  foreach(entry IN LISTS ARGN)
    string(REPLACE "|" ";" parts "${entry}")
    list(GET parts 0 prog)
    list(GET parts 1 name)
    list(GET parts 2 args)
    list(GET parts 3 expect)
    add_test(NAME regression.cli_error.${name}
      COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:${prog}>" "-DARGS=${args}" "-DEXPECT=${expect}"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.cmake)
    set_tests_properties(regression.cli_error.${name} PROPERTIES LABELS regression)
  endforeach()
endfunction()
program_error_tests(
  "grainpack_cli|lookup_nan|lookup --chi nan --st 0.1|not a finite number"
  "grainpack_cli|lookup_range|lookup --chi 0.2 --st 0.1|table covers chi"
  "grainpack_cli|unknown_option|shape dendrite --theta 45|were not expected: 45 --theta"
  "grainpack_cli|missing_option|shape dendrite|missing required option --theta-deg"
  "grainpack_cli|table_subcommand|table convert x.csv|A subcommand is required"
  "grainpack_cli|bad_family|shape cube|unknown shape family"
  "grainpack_cli|missing_file|lookup --chi 0.7 --st 0.1 --table /nonexistent.csv|/nonexistent.csv: cannot open"
  "grainpack_cli|lookup_bad_family|lookup --chi 0.9 --st 0.1 --family hexapod|--family: hexapod not in"
  "grainpack_cli|lookup_wrong_family|lookup --chi 0.9 --st 0.1 --family dendritic --table ${CMAKE_CURRENT_SOURCE_DIR}/loo_noise.v2.csv|family globular, not dendritic"
  "grainpack_cli|inverse_impossible|inverse globular --chi 0.5|no globular envelope has chi"
  "grainpack_cli|settle_upward|stokes --rho-s 900 --rho-f 1000 --mu 1e-3 --d 1e-3|must exceed fluid density")
# --help works on every subcommand (CLI11), the table's own subcommands too
foreach(sub shape inverse stokes table-ii approach lookup table version "table info" "table validate" "table loo" "table correlation")
  string(REPLACE " " "_" name "${sub}")
  separate_arguments(args UNIX_COMMAND "${sub}")
  add_test(NAME regression.cli_help.${name} COMMAND grainpack_cli ${args} --help)
  set_tests_properties(regression.cli_help.${name} PROPERTIES LABELS regression
    PASS_REGULAR_EXPRESSION "Usage: .*grainpack ${sub}")
endforeach()
set_tests_properties(regression.table_checksums regression.tables_validate PROPERTIES LABELS regression)
# Leave-one-out finds the one node that sits 0.05 off a smooth surface, from both axes.
add_test(NAME regression.table_loo_finds_an_outlier
  COMMAND grainpack_cli table loo ${CMAKE_CURRENT_SOURCE_DIR}/loo_outlier.v2.csv)
set_tests_properties(regression.table_loo_finds_an_outlier PROPERTIES LABELS regression
  PASS_REGULAR_EXPRESSION "\\| 0\\.7500 \\| 1 \\| 0\\.4350 \\| 0\\.0050 \\| 3 \\| -0\\.0500 \\(> sd\\) \\| -0\\.0500 \\(> sd\\) \\|")
# The noise in a leave-one-out error, propagated exactly for the bilinear scheme: at chi = 0.9 the
# chi row between 0.75 and 1.0 weighs 0.4, 0.6 (sd sqrt(1 + 0.52) 0.005/sqrt(3) = 0.0036), the St
# column its two neighbours 0.5 each (sqrt(1.5) 0.005/sqrt(3) = 0.0035).
add_test(NAME regression.table_loo_noise_propagated
  COMMAND grainpack_cli table loo --scheme bilinear ${CMAKE_CURRENT_SOURCE_DIR}/loo_outlier.v2.csv)
set_tests_properties(regression.table_loo_noise_propagated PROPERTIES LABELS regression
  PASS_REGULAR_EXPRESSION "\\| 0\\.9000 \\| 1 \\| 0\\.4300 \\| 0\\.0050 \\| 3 \\| [^|]+ \\| [^|]+ \\| 0\\.0036, 0\\.0035 \\|")
# The outlier is more than noise along both axes; a plane plus replica noise is noise only.
add_test(NAME regression.table_loo_outlier_is_not_noise
  COMMAND grainpack_cli table loo ${CMAKE_CURRENT_SOURCE_DIR}/loo_outlier.v2.csv)
set_tests_properties(regression.table_loo_outlier_is_not_noise PROPERTIES LABELS regression
  PASS_REGULAR_EXPRESSION "chi row: [^\n]*, NOT under the rms[^\n]*\nwithout the St column: [^\n]*, NOT under the rms")
add_test(NAME regression.table_loo_noise_only
  COMMAND grainpack_cli table loo ${CMAKE_CURRENT_SOURCE_DIR}/loo_noise.v2.csv)
set_tests_properties(regression.table_loo_noise_only PROPERTIES LABELS regression
  PASS_REGULAR_EXPRESSION "chi row: [^\n]*, under the rms[^\n]*\nwithout the St column: [^\n]*, under the rms")
if(GRAINPACK_BUILD_PRECOMPUTE)
  add_test(NAME regression.sweep_skips_a_failed_job
    COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:gp_sweep>" "-DSRC=${CMAKE_CURRENT_SOURCE_DIR}/sweep"
            "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/sweep_failing_job" -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_failing_job.cmake)
  set_tests_properties(regression.sweep_skips_a_failed_job PROPERTIES LABELS regression ENVIRONMENT OMP_NUM_THREADS=1)
  add_test(NAME regression.dem_trace_lines
    COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:gp_dem>" "-DSRC=${CMAKE_CURRENT_SOURCE_DIR}/sweep"
            "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/dem_trace" -P ${CMAKE_CURRENT_SOURCE_DIR}/dem_trace.cmake)
  set_tests_properties(regression.dem_trace_lines PROPERTIES LABELS regression ENVIRONMENT OMP_NUM_THREADS=1)
  # An St axis by named st_node lines: the jobs are named by shape, node and seed, replica by
  # replica, and each job's case carries its node's keys.
  add_test(NAME regression.sweep_st_nodes_list
    COMMAND gp_sweep list ${CMAKE_CURRENT_SOURCE_DIR}/sweep/st_nodes.sweep)
  set_tests_properties(regression.sweep_st_nodes_list PROPERTIES LABELS regression
    PASS_REGULAR_EXPRESSION "ball_slow_s1 +to do\nball_air_s1 +to do\nball_slow_s2 +to do\nball_air_s2 +to do\n0 of 4 jobs done")
  # A time-limited run counts on a plateau of g_omega, not by the awake count at its stop.
  add_test(NAME regression.sweep_plateau_rule
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gp_sweep> -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/sweep
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sweep_plateau -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_plateau.cmake)
  set_tests_properties(regression.sweep_plateau_rule PROPERTIES LABELS regression)
  add_test(NAME regression.sweep_table_rewrite
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gp_sweep> -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/sweep
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sweep_table_rewrite -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_table_rewrite.cmake)
  set_tests_properties(regression.sweep_table_rewrite PROPERTIES LABELS regression)
  add_test(NAME regression.sweep_st_nodes_case
    COMMAND gp_sweep case ${CMAKE_CURRENT_SOURCE_DIR}/sweep/st_nodes.sweep ball_air_s2)
  set_tests_properties(regression.sweep_st_nodes_case PROPERTIES LABELS regression
    PASS_REGULAR_EXPRESSION "omega_d = 0.5 3.5 0.5 3.5 0.5 2\n.*release = free_fall\n.*seed = 2\nstokes_number = 1e5")
endif()
# gp_dem and mushy1d (CLI11): --help on every subcommand, unknown options and bad values refused.
# --help of each subcommand of a CLI11 program prints its usage.
function(subcommand_help_tests prog)
  foreach(sub IN LISTS ARGN)
    add_test(NAME regression.${prog}_help.${sub} COMMAND ${prog} ${sub} --help)
    set_tests_properties(regression.${prog}_help.${sub} PROPERTIES LABELS regression PASS_REGULAR_EXPRESSION "Usage: .*${prog} ${sub}")
  endforeach()
endfunction()
set(program_errors)
if(GRAINPACK_BUILD_PRECOMPUTE)
  subcommand_help_tests(gp_dem run shape groups lammps-data measure)
  subcommand_help_tests(gp_sweep run table list case)
  list(APPEND program_errors
    "gp_dem|dem_unknown_option|run ${PROJECT_SOURCE_DIR}/tests/regression/sweep/base.case --bogus|The following argument was not expected: --bogus"
    "gp_dem|dem_missing_case|run /nonexistent.case|File does not exist: /nonexistent.case"
    "gp_sweep|sweep_bad_replicas|list ${PROJECT_SOURCE_DIR}/tests/regression/sweep/bad_replicas.sweep|bad_replicas.sweep:4: replicas = 'abc': not an integer"
    "gp_dem|dem_omega_count|measure ${PROJECT_SOURCE_DIR}/tests/regression/sweep/base.case ${PROJECT_SOURCE_DIR}/tests/regression/sweep/base.case --omega-d 1 2 3|omega-d")
endif()
if(GRAINPACK_BUILD_DEMO)
  subcommand_help_tests(mushy1d run ingot verify)
  list(APPEND program_errors
    "mushy1d|demo_cells_zero|verify ${PROJECT_SOURCE_DIR}/demo_solver/cases/verify_kynch.case --cells 0|--cells 0: '0' is not an integer from 4 to 10000000"
    "mushy1d|demo_cells_text|verify ${PROJECT_SOURCE_DIR}/demo_solver/cases/verify_kynch.case --cells abc|--cells abc: 'abc' is not an integer from 4 to 10000000"
    "mushy1d|demo_cells_empty_item|verify ${PROJECT_SOURCE_DIR}/demo_solver/cases/verify_kynch.case --cells 100,,200|--cells 100,,200: item 2 is empty"
    "mushy1d|demo_out_is_a_file|run ${PROJECT_SOURCE_DIR}/demo_solver/cases/verify_kynch.case --out ${PROJECT_SOURCE_DIR}/README.md|README.md: the output folder is a file"
    "mushy1d|demo_unknown_option|run ${PROJECT_SOURCE_DIR}/demo_solver/cases/ingot.case --cfl 2|were not expected: 2 --cfl"
    "mushy1d|demo_bad_family|run ${CMAKE_CURRENT_SOURCE_DIR}/ingot_bad_family.case|table_family = 'hexapod': must be any, dendritic or globular")
endif()
program_error_tests(${program_errors})
# The demo's ingot cases on the built-in DEM tables, where this build has them: the globular case
# on the globular table, the main case on the default when that is the dendritic table.
function(ingot_family_test name case family low high)
  add_test(NAME regression.${name}
    COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:mushy1d>" "-DCASE=${PROJECT_SOURCE_DIR}/demo_solver/cases/${case}"
            "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name}" -DFAMILY=${family} -DLOW=${low} -DHIGH=${high}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/ingot_family_table.cmake)
  set_tests_properties(regression.${name} PROPERTIES LABELS regression)
endfunction()
if(GRAINPACK_BUILD_DEMO AND embed_globular)
  ingot_family_test(ingot_globular_table ingot_globular.case globular 0.45 0.637)
endif()
if(GRAINPACK_BUILD_DEMO AND embed_dendritic AND embed_default STREQUAL embed_dendritic)
  ingot_family_test(ingot_dendritic_default ingot.case dendritic 0.20 0.45)
endif()
if(GRAINPACK_BUILD_PRECOMPUTE)
  # SIGKILL of the real binaries at several moments, resumed: results equal an uninterrupted run's.
  add_test(NAME regression.kill9_resume
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/kill9.sh $<TARGET_FILE:gp_dem> $<TARGET_FILE:gp_sweep> ${CMAKE_CURRENT_BINARY_DIR}/kill9)
  set_tests_properties(regression.kill9_resume PROPERTIES LABELS regression TIMEOUT 300 PROCESSORS 1)
  # Two processes on one sweep share its jobs through the per-job locks, each job computed once.
  add_test(NAME regression.sweep_shared
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sweep_shared.sh $<TARGET_FILE:gp_sweep> ${CMAKE_CURRENT_BINARY_DIR}/sweep_shared)
  set_tests_properties(regression.sweep_shared PROPERTIES LABELS regression TIMEOUT 300 PROCESSORS 2)
endif()
if(GRAINPACK_BUILD_DEMO)
  add_test(NAME regression.demo_output_folder
    COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:mushy1d>" "-DCASE=${PROJECT_SOURCE_DIR}/demo_solver/cases/verify_kynch.case"
            "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/demo_output_folder" -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_outputs.cmake)
  set_tests_properties(regression.demo_output_folder PROPERTIES LABELS regression)
endif()
# The CLI prints every node of the built-in dendritic table to every bit with --digits 17.
add_test(NAME regression.cli_lookup_full_precision
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_full_precision.py $<TARGET_FILE:grainpack_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(regression.cli_lookup_full_precision PROPERTIES LABELS regression)
# The DEM's reference trajectories: short cases (spheres, dendrites, globular grains; walled and
# periodic; glycerol, water, air and the paper's dry model; sleeping on and off; multirate flight;
# inertia_scale 10; one and two threads) must end in the recorded state bit for bit.
if(GRAINPACK_BUILD_PRECOMPUTE)
  add_test(NAME regression.dem_reference_trajectories
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dem_reference/check.py $<TARGET_FILE:gp_dem>
            ${CMAKE_CURRENT_BINARY_DIR}/dem_reference)
  # passive OpenMP waits: its two-thread cases do not spin against a busy machine
  set_tests_properties(regression.dem_reference_trajectories PROPERTIES LABELS "regression;dem" TIMEOUT 300 PROCESSORS 2
                       ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endif()
# The DEM's shape (docs/dem_design.md): no include cycle in precompute/dem, only the reader includes
# the case parser, system.hpp at most 150 lines, no function in precompute/ over 80 lines.
add_test(NAME regression.dem_structure COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dem_structure.py ${PROJECT_SOURCE_DIR})
set_tests_properties(regression.dem_structure PROPERTIES LABELS "regression;dem")
if(GRAINPACK_BUILD_PRECOMPUTE)
  # The table maker on a fixture sweep of fake results: each node's mean, sd and count of the runs
  # that count, the nodes in chi and St order, a run that does not count left out.
  add_test(NAME regression.table_maker_on_fixtures
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/table_maker.py $<TARGET_FILE:gp_sweep> $<TARGET_FILE:grainpack_cli>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/table_maker)
  set_tests_properties(regression.table_maker_on_fixtures PROPERTIES LABELS regression)
  # The table builder on real runs: plan, budget stop, two processes to the target, resume.
  add_test(NAME regression.table_builder_to_target
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/table_builder.py $<TARGET_FILE:gp_sweep> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/table_builder)
  set_tests_properties(regression.table_builder_to_target PROPERTIES LABELS regression PROCESSORS 2)
  # --refine end to end: a node far off its neighbours' line gets a node beside it, built to the target.
  add_test(NAME regression.table_builder_refines
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/table_refine.py $<TARGET_FILE:gp_sweep> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/table_refine)
  set_tests_properties(regression.table_builder_refines PROPERTIES LABELS regression)
  # One committed node job of each regime of the shipped tables, rerun from its sweep: bit for bit.
  add_test(NAME regression.table_nodes_rerun_bit_for_bit
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/table_nodes_rerun.py $<TARGET_FILE:gp_sweep> $<TARGET_FILE:gp_dem>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/table_nodes_rerun)
  set_tests_properties(regression.table_nodes_rerun_bit_for_bit PROPERTIES LABELS regression)
  # scaling = grain: two realisations of one set of groups are one dimensionless run.
  add_test(NAME regression.similarity_two_realisations
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/similarity.py $<TARGET_FILE:gp_dem> ${CMAKE_CURRENT_BINARY_DIR}/similarity)
  set_tests_properties(regression.similarity_two_realisations PROPERTIES LABELS regression)
endif()
if(GRAINPACK_BUILD_PRECOMPUTE AND GRAINPACK_BUILD_TOOLS)
  # The shipped reports (experiment rows, table against experiments, leave-one-out) are what
  # their scripts make from the committed data, byte for byte.
  add_test(NAME regression.shipped_reports_regenerate
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/shipped_reports.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:gp_dem> $<TARGET_FILE:grainpack_cli>
            ${CMAKE_CURRENT_BINARY_DIR}/shipped_reports)
  set_tests_properties(regression.shipped_reports_regenerate PROPERTIES LABELS regression)
endif()
if(GRAINPACK_BUILD_DEMO)
  # Every picture in docs/img is listed with its data and command (docs/img/pictures.tsv),
  # stamped with the hash of the data committed now, and the demo's pictures' data are what the
  # demo makes now (scripts/pictures.py).
  add_test(NAME regression.pictures_match_data
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/pictures.py check --build ${CMAKE_BINARY_DIR})
  set_tests_properties(regression.pictures_match_data PROPERTIES LABELS regression)
endif()
