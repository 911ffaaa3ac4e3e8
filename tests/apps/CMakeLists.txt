# CLI tests: run the built `trady` binary end to end (label "cli").
if(NOT TARGET trady)
  return()
endif()

set(run_cli ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)

# trady_add_cli_test(<name> ARGS <a|b|…> [EXIT <code>] [REGEX <regex>] [JSON]
#                    [CLEAN_DIR <dir>] [FILES <file|file|…>] [JSON_FILES <file|…>]
#                    [ABSENT <path|…>] [TIMEOUT <s>]): see run_cli.cmake.
function(trady_add_cli_test name)
  cmake_parse_arguments(ARG "JSON" "ARGS;EXIT;REGEX;CLEAN_DIR;FILES;JSON_FILES;ABSENT;TIMEOUT" "" ${ARGN})
  set(defines -DTRADY=$<TARGET_FILE:trady> "-DARGS=${ARG_ARGS}")
  if(DEFINED ARG_EXIT)
    list(APPEND defines -DEXPECT_EXIT=${ARG_EXIT})
  endif()
  if(DEFINED ARG_REGEX)
    list(APPEND defines "-DEXPECT_REGEX=${ARG_REGEX}")
  endif()
  if(ARG_JSON)
    list(APPEND defines -DEXPECT_JSON=ON)
  endif()
  if(DEFINED ARG_CLEAN_DIR)
    list(APPEND defines -DCLEAN_DIR=${ARG_CLEAN_DIR})
  endif()
  if(DEFINED ARG_FILES)
    list(APPEND defines "-DEXPECT_FILES=${ARG_FILES}")
  endif()
  if(DEFINED ARG_JSON_FILES)
    list(APPEND defines "-DEXPECT_JSON_FILES=${ARG_JSON_FILES}")
  endif()
  if(DEFINED ARG_ABSENT)
    list(APPEND defines "-DEXPECT_ABSENT=${ARG_ABSENT}")
  endif()
  if(NOT DEFINED ARG_TIMEOUT)
    set(ARG_TIMEOUT 60)
  endif()
  add_test(NAME cli_${name} COMMAND ${CMAKE_COMMAND} ${defines} -P ${run_cli})
  set_tests_properties(cli_${name} PROPERTIES LABELS "cli" TIMEOUT ${ARG_TIMEOUT})
endfunction()

trady_add_cli_test(version ARGS --version REGEX "^trady ${PROJECT_VERSION}")
trady_add_cli_test(example_bouncing_ball_reaches_zeno ARGS example|bouncing_ball REGEX "zeno")
trady_add_cli_test(example_thermostat_json ARGS example|thermostat|--json JSON)
trady_add_cli_test(example_merging_bodies ARGS example|merging_bodies REGEX "merge")
trady_add_cli_test(example_unknown_lists_known_names ARGS example|nosuch EXIT 2
                   REGEX "trady: error: unknown example 'nosuch'.*bouncing_ball")
trady_add_cli_test(example_bad_end_time ARGS example|thermostat|--end-time|-1 EXIT 2 REGEX "trady: error: ")
trady_add_cli_test(graph_thermostat_dot ARGS graph|thermostat|--format|dot REGEX "digraph")
trady_add_cli_test(graph_thermostat_json ARGS graph|thermostat|--format|json JSON)
trady_add_cli_test(graph_bouncing_ball_text ARGS graph|bouncing_ball REGEX "locations.*edges.*analysis")
trady_add_cli_test(graph_unknown_model ARGS graph|nosuch EXIT 2 REGEX "known models: ")
trady_add_cli_test(no_command ARGS --bogus EXIT 2)

# The plain form: any failing exit code counts as the expected failure.
add_test(NAME cli_example_nosuch_fails COMMAND $<TARGET_FILE:trady> example nosuch)
set_tests_properties(cli_example_nosuch_fails PROPERTIES LABELS "cli" WILL_FAIL TRUE)

# --out writes the three result files.
set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/example_out)
trady_add_cli_test(example_out_writes_files ARGS example|thermostat|--out|${out_dir}
                   CLEAN_DIR ${out_dir} FILES ${out_dir}/trace.csv|${out_dir}/events.csv|${out_dir}/result.json)

# trady rotors: the rotor-configuration problem (equation:prob_state).
trady_add_cli_test(rotors_evaluate_text ARGS rotors|evaluate
                   REGEX "f_min,unit \\[N\\] +3\\.10 .*tau_min,assem \\[N m\\] +2\\.80 .*\\*5 angle")
trady_add_cli_test(rotors_evaluate_json ARGS rotors|evaluate|--json JSON)
trady_add_cli_test(rotors_optimize_json ARGS rotors|optimize|--seed|1|--evaluations|50000|--json JSON)
trady_add_cli_test(rotors_optimize_text ARGS rotors|optimize|--seed|3|--evaluations|50000
                   REGEX "best feasible design.*all constraints met: yes")
trady_add_cli_test(rotors_optimize_small_budget_fails ARGS rotors|optimize|--evaluations|500 EXIT 1
                   REGEX "no feasible design found.*raise --evaluations")
trady_add_cli_test(rotors_needs_an_action ARGS rotors EXIT 2)
trady_add_cli_test(rotors_negative_weight ARGS rotors|evaluate|--torque-weight|-1 EXIT 2)

# trady experiment: the paper's closed-loop flights.
trady_add_cli_test(experiment_yaw_text ARGS experiment|yaw|--calm REGEX "assembled / unit: [0-9.]+×")
trady_add_cli_test(experiment_circle_json ARGS experiment|circle|--duration|10|--json JSON)
trady_add_cli_test(experiment_circle_text ARGS experiment|circle|--duration|10
                   REGEX "female +completed.*male +completed.*assembled +completed")
trady_add_cli_test(experiment_circle_bad_duration ARGS experiment|circle|--duration|1 EXIT 2)
trady_add_cli_test(experiment_needs_a_kind ARGS experiment EXIT 2)

# trady scenario: the embedded default and checking files (tests/apps/scenarios/ holds bad ones).
set(bad_scenarios ${CMAKE_CURRENT_SOURCE_DIR}/scenarios)
trady_add_cli_test(scenario_show_prints_yaml ARGS scenario|show REGEX "tolerances:.*docking:")
trady_add_cli_test(scenario_check_default ARGS scenario|check|${PROJECT_SOURCE_DIR}/scenarios/default.yaml
                   REGEX "^ok: ")
trady_add_cli_test(scenario_check_unknown_key ARGS scenario|check|${bad_scenarios}/unknown_key.yaml EXIT 2
                   REGEX "trady: error: [^\n]*unknown_key\\.yaml:5:[0-9]+: safety\\.celing_m: ")
trady_add_cli_test(scenario_check_wrong_type ARGS scenario|check|${bad_scenarios}/wrong_type.yaml EXIT 2
                   REGEX "trady: error: [^\n]*wrong_type\\.yaml:4:[0-9]+: timeline\\.assemble_at_s: ")
trady_add_cli_test(scenario_check_negative_mass ARGS scenario|check|${bad_scenarios}/negative_mass.yaml EXIT 2
                   REGEX "trady: error: [^\n]*negative_mass\\.yaml:5:[0-9]+: units\\.male\\.mass_kg: ")
trady_add_cli_test(scenario_check_wide_tolerance ARGS scenario|check|${bad_scenarios}/wide_tolerance.yaml EXIT 2
                   REGEX "trady: error: [^\n]*wide_tolerance\\.yaml:[45]:[0-9]+: tolerances\\.[a-z_.]+: ")
set(missing_scenario ${CMAKE_CURRENT_BINARY_DIR}/no_such_dir/missing.yaml)
trady_add_cli_test(scenario_check_missing_file ARGS scenario|check|${missing_scenario} EXIT 2
                   REGEX "trady: error: [^\n]*no_such_dir/missing\\.yaml")
trady_add_cli_test(scenario_needs_an_action ARGS scenario EXIT 2)

# trady simulate: a bad scenario or option fails before anything is written.
set(bad_out ${CMAKE_CURRENT_BINARY_DIR}/simulate_bad_out)
trady_add_cli_test(simulate_bad_scenario_writes_nothing
                   ARGS simulate|${bad_scenarios}/negative_mass.yaml|--out|${bad_out}|--quiet EXIT 2
                   REGEX "trady: error: [^\n]*negative_mass\\.yaml:5:[0-9]+: units\\.male\\.mass_kg"
                   CLEAN_DIR ${bad_out} ABSENT ${bad_out})
trady_add_cli_test(simulate_missing_scenario ARGS simulate|${missing_scenario}|--out|${bad_out} EXIT 2
                   REGEX "no_such_dir/missing\\.yaml" CLEAN_DIR ${bad_out} ABSENT ${bad_out})
trady_add_cli_test(simulate_bad_end_time ARGS simulate|--end-time|-5|--out|${bad_out} EXIT 2
                   REGEX "trady: error: .*end_time_s" CLEAN_DIR ${bad_out} ABSENT ${bad_out})
trady_add_cli_test(simulate_bad_semantics ARGS simulate|--semantics|polling EXIT 2)
trady_add_cli_test(simulate_unwritable_out ARGS simulate|--out|/dev/null/trady_out|--quiet EXIT 2
                   REGEX "trady: error: cannot create the output directory /dev/null/trady_out: ")
trady_add_cli_test(simulate_help_documents_exit_codes ARGS simulate|--help REGEX "3 it ended in Abort")

# One short end-to-end run (the full default mission is tested in tests/robot).
set(sim_out ${CMAKE_CURRENT_BINARY_DIR}/simulate_out)
trady_add_cli_test(simulate_short_run_writes_outputs
                   ARGS simulate|--out|${sim_out}|--end-time|20|--no-plots|--quiet EXIT 4
                   REGEX "mission 'default'.*location sequence:.*outcome: incomplete.*solver: "
                   CLEAN_DIR ${sim_out}
                   FILES ${sim_out}/events.csv|${sim_out}/trace.csv|${sim_out}/summary.json|${sim_out}/scenario.yaml
                   JSON_FILES ${sim_out}/summary.json
                   ABSENT ${sim_out}/.summary.json.tmp|${sim_out}/plots.gp)
# The written scenario.yaml replays the run: it must be a valid scenario.
trady_add_cli_test(simulate_written_scenario_is_valid ARGS scenario|check|${sim_out}/scenario.yaml REGEX "^ok: ")
set_tests_properties(cli_simulate_short_run_writes_outputs PROPERTIES FIXTURES_SETUP simulate_out)
set_tests_properties(cli_simulate_written_scenario_is_valid PROPERTIES FIXTURES_REQUIRED simulate_out)
trady_add_cli_test(simulate_sampled_semantics ARGS simulate|--semantics|sampled|--end-time|5|--seed|7 EXIT 4
                   REGEX "seed 7, sampled guards.*outcome: incomplete")

# trady experiment transition: a bad scenario fails before anything is run or written.
set(transition_out ${CMAKE_CURRENT_BINARY_DIR}/transition_bad_out)
trady_add_cli_test(experiment_transition_bad_scenario
                   ARGS experiment|transition|${bad_scenarios}/wrong_type.yaml|--out|${transition_out} EXIT 2
                   REGEX "wrong_type\\.yaml:4:[0-9]+: timeline\\.assemble_at_s" CLEAN_DIR ${transition_out}
                   ABSENT ${transition_out})
trady_add_cli_test(experiment_transition_help ARGS experiment|transition|--help REGEX "with_transition/.*Exit codes")
trady_add_cli_test(experiment_transition_json ARGS experiment|transition|--json|--end-time|4|--quiet EXIT 4 JSON)

# The plots (only where gnuplot is installed; without it simulate warns and skips them).
find_program(TRADY_GNUPLOT gnuplot)
if(TRADY_GNUPLOT)
  set(plot_out ${CMAKE_CURRENT_BINARY_DIR}/simulate_plots)
  set(plot_files ${plot_out}/plots.gp)
  foreach(figure thrusts altitude paths_top paths_side robustness)
    string(APPEND plot_files "|${plot_out}/${figure}.png|${plot_out}/${figure}.svg")
  endforeach()
  trady_add_cli_test(simulate_writes_plots ARGS simulate|--out|${plot_out}|--end-time|6|--quiet EXIT 4
                     REGEX "wrote plots" CLEAN_DIR ${plot_out} FILES ${plot_files})
endif()

# trady verify: a short Monte Carlo campaign writes its three files; a mode is required.
set(verify_out ${CMAKE_CURRENT_BINARY_DIR}/verify_out)
trady_add_cli_test(verify_campaign_writes_reports
                   ARGS verify|--runs|4|--seed|1|--jobs|2|--out|${verify_out}|--no-plots
                   REGEX "campaign: 4 runs of 'default'.*assembly \\(captured\\).*is P\\(assembly\\) ≥ 0\\.85\\?.*throughput: "
                   CLEAN_DIR ${verify_out}
                   FILES ${verify_out}/report.md|${verify_out}/report.json|${verify_out}/runs.csv
                   JSON_FILES ${verify_out}/report.json
                   ABSENT ${verify_out}/.report.json.tmp|${verify_out}/docking_times.gp
                   TIMEOUT 120)
trady_add_cli_test(verify_zero_runs ARGS verify|--runs|0 EXIT 2 REGEX "trady: error: --runs must be at least 1")
trady_add_cli_test(verify_needs_a_mode ARGS verify EXIT 2 REGEX "trady: error: verify needs a mode: --graph .*--runs N")
trady_add_cli_test(verify_bad_theta ARGS verify|--runs|2|--theta|0.99 EXIT 2 REGEX "trady: error: --theta must be in")
trady_add_cli_test(verify_bad_scenario ARGS verify|--runs|2|${bad_scenarios}/negative_mass.yaml EXIT 2
                   REGEX "negative_mass\\.yaml:5:[0-9]+: units\\.male\\.mass_kg")
trady_add_cli_test(verify_graph_checks_pass ARGS verify|--graph REGEX "every location reachable.*pass|0 failed")
trady_add_cli_test(falsify_unknown_spec ARGS falsify|--spec|fast EXIT 2 REGEX "unknown specification 'fast'")
trady_add_cli_test(falsify_altitude_short ARGS falsify|--evaluations|4|--restarts|1|--limit|0.5|--out|${CMAKE_CURRENT_BINARY_DIR}/falsify_out
                   EXIT 0 REGEX "not violated" FILES ${CMAKE_CURRENT_BINARY_DIR}/falsify_out/worst_case.yaml)
# Two MPI ranks give the same campaign report as one process (needs OpenMPI; run as root in CI).
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME cli_verify_mpi_two_ranks
           COMMAND ${CMAKE_COMMAND} -DTRADY=$<TARGET_FILE:trady> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -DDIR=${CMAKE_CURRENT_BINARY_DIR}/mpi_campaign -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_campaign.cmake)
  set_tests_properties(cli_verify_mpi_two_ranks PROPERTIES LABELS "cli" TIMEOUT 120)
endif()
trady_add_cli_test(verify_properties_pass ARGS verify|--properties|--cases|2|--seed|3 EXIT 0 REGEX "passed")
