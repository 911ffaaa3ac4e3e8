# CLI tests: run the built `trady` binary end to end (label "cli").
if(NOT TARGET trady)
  return()
endif()

set(run_cli ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)

# trady_add_cli_test(<name> ARGS <a|b|…> [EXIT <code>] [REGEX <regex>] [JSON]
#                    [CLEAN_DIR <dir>] [FILES <file|file|…>]): see run_cli.cmake.
function(trady_add_cli_test name)
  cmake_parse_arguments(ARG "JSON" "ARGS;EXIT;REGEX;CLEAN_DIR;FILES" "" ${ARGN})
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
  add_test(NAME cli_${name} COMMAND ${CMAKE_COMMAND} ${defines} -P ${run_cli})
  set_tests_properties(cli_${name} PROPERTIES LABELS "cli" TIMEOUT 60)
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
