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
# A name reaches gnuplot scripts, CSV and JSON: control characters and invalid UTF-8 are refused
# at the name's line, before anything runs.
trady_add_cli_test(scenario_check_name_with_newline ARGS scenario|check|${bad_scenarios}/name_with_newline.yaml EXIT 2
                   REGEX "trady: error: [^\n]*name_with_newline\\.yaml:2:[0-9]+: name: holds the control character U\\+000A")
trady_add_cli_test(scenario_check_name_not_utf8 ARGS scenario|check|${bad_scenarios}/name_not_utf8.yaml EXIT 2
                   REGEX "trady: error: [^\n]*name_not_utf8\\.yaml:2:[0-9]+: name: is not valid UTF-8")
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
                   REGEX "trady: error: cannot write /dev/null/trady_out: cannot create /dev/null: ")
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

# --- trady verify --properties by group, campaign plots and progress, falsify methods and plots ---
trady_add_cli_test(verify_properties_guard_group ARGS verify|--properties|--property|guard|--cases|50|--seed|4
                   REGEX "mission 'default': 8 properties \\(guard\\), 50 cases each, seed 4.*- guard: #2 => #1 for every relative pose.OK, passed 50 tests.*8 of 8 properties passed")
# A scenario without the integral carry-over breaks the switching contracts: exit 1, the shrunk
# counterexample and the command that reproduces it.
set(no_carry_over ${CMAKE_CURRENT_BINARY_DIR}/no_carry_over.yaml)
file(WRITE ${no_carry_over} "name: no_carry_over\ncontrollers:\n  carry_over: {position: false, attitude: false}\n")
trady_add_cli_test(verify_properties_contract_fails_shrunk
                   ARGS verify|--properties|--property|contract|--cases|2|--seed|3|${no_carry_over} EXIT 1
                   REGEX "- contract: switching contracts hold at every switch.Falsifiable after [0-9]+ tests and [0-9]+ shrinks..shrunk counterexample:. +mission seed [0-9]+; .*total_before_n.*reproduce: trady verify --properties --property contract --cases 2 --seed 3 '[^']*no_carry_over\\.yaml'..0 of 1 property passed, 1 failed")
trady_add_cli_test(verify_properties_unknown_group ARGS verify|--properties|--property|nope EXIT 2
                   REGEX "trady: error: --property: unknown property group 'nope'; known: guard .*all")
trady_add_cli_test(verify_properties_zero_cases ARGS verify|--properties|--cases|0 EXIT 2
                   REGEX "trady: error: --cases must be between 1 and")
trady_add_cli_test(verify_bad_progress ARGS verify|--runs|2|--progress|fancy EXIT 2 REGEX "--progress")
# Two runs with --out: the tables always, the figures where gnuplot is installed, the progress bar on
# request (the regex reads stdout, then stderr).
set(verify_plots ${CMAKE_CURRENT_BINARY_DIR}/verify_plots)
set(verify_tables ${verify_plots}/success_by_gust.csv|${verify_plots}/success_by_noise.csv|${verify_plots}/success_by_downwash.csv|${verify_plots}/docking_times.csv|${verify_plots}/report.md)
if(TRADY_GNUPLOT)
  set(verify_figures ${verify_plots}/campaign_plots.gp)
  foreach(figure success_vs_noise success_vs_downwash docking_times)
    string(APPEND verify_figures "|${verify_plots}/${figure}.png|${verify_plots}/${figure}.svg")
  endforeach()
  trady_add_cli_test(verify_campaign_plots_and_progress_bar
                     ARGS verify|--runs|2|--seed|1|--jobs|2|--out|${verify_plots}|--progress|bar
                     REGEX "report\\.md links them.*\\[#+\\.*\\] 1/2 runs  50 %  [0-9.]+ runs/s.*\\[####################\\] 2/2 runs  100 %  [0-9.]+ runs/s  in [0-9]+s"
                     CLEAN_DIR ${verify_plots} FILES ${verify_tables}|${verify_figures} TIMEOUT 120)
endif()
set(verify_no_plots ${CMAKE_CURRENT_BINARY_DIR}/verify_no_plots)
trady_add_cli_test(verify_campaign_tables_without_plots
                   ARGS verify|--runs|1|--seed|1|--out|${verify_no_plots}|--no-plots|--progress|lines
                   REGEX "wrote report\\.md, .*success_by_downwash\\.csv.*verify: 1/1 runs \\(100 %\\)"
                   CLEAN_DIR ${verify_no_plots}
                   FILES ${verify_no_plots}/success_by_gust.csv|${verify_no_plots}/docking_times.csv
                   ABSENT ${verify_no_plots}/campaign_plots.gp|${verify_no_plots}/success_vs_noise.png)
# falsify: the global method on a mission cut after the approach; the worst case, its trace and plot.
set(short_mission ${CMAKE_CURRENT_BINARY_DIR}/short_mission.yaml)
file(WRITE ${short_mission} "name: short\nend_time_s: 16\n")
set(falsify_global ${CMAKE_CURRENT_BINARY_DIR}/falsify_global)
set(falsify_files ${falsify_global}/worst_case.yaml|${falsify_global}/worst_case_trace.csv|${falsify_global}/evaluations.csv)
if(TRADY_GNUPLOT)
  string(APPEND falsify_files "|${falsify_global}/worst_case.gp|${falsify_global}/worst_case_trace.png|${falsify_global}/worst_case_trace.svg")
endif()
trady_add_cli_test(falsify_global_writes_worst_case
                   ARGS falsify|${short_mission}|--spec|no_snag|--method|global|--evaluations|3|--gust-scale|0.5|2|--out|${falsify_global}
                   EXIT 0 REGEX "3 evaluations \\(global: 3 global, 0 polishing\\).*gust σ scale \\(searched \\[0\\.50, 2\\.00\\]\\).*replayed robustness"
                   CLEAN_DIR ${falsify_global} FILES ${falsify_files})
trady_add_cli_test(falsify_worst_case_is_a_scenario ARGS scenario|check|${falsify_global}/worst_case.yaml REGEX "^ok: ")
set_tests_properties(cli_falsify_global_writes_worst_case PROPERTIES FIXTURES_SETUP falsify_global)
set_tests_properties(cli_falsify_worst_case_is_a_scenario PROPERTIES FIXTURES_REQUIRED falsify_global)
trady_add_cli_test(falsify_unknown_method ARGS falsify|--method|random EXIT 2 REGEX "unknown search method 'random'")
trady_add_cli_test(falsify_bad_gust_range ARGS falsify|--gust-scale|1.5|0.5 EXIT 2
                   REGEX "--gust-scale takes two factors LO HI with 0 ≤ LO ≤ HI \\(got 1\\.5 0\\.5\\)")

# --- trady deploy: the executor through the HAL ---
set(deploy_dir ${CMAKE_CURRENT_BINARY_DIR}/deploy_sim)
trady_add_cli_test(deploy_sim_completes ARGS deploy|--hal|sim|--quiet|--out|${deploy_dir}
                   REGEX "outcome: complete.*final location: complete, disarmed.*separation +complete +separated"
                   CLEAN_DIR ${deploy_dir}
                   FILES ${deploy_dir}/events.csv|${deploy_dir}/cycles.csv|${deploy_dir}/safety.log|${deploy_dir}/deploy.yaml
                   JSON_FILES ${deploy_dir}/report.json)
trady_add_cli_test(deploy_print_config ARGS deploy|--print-config|--hal|emulated
                   REGEX "hal:\n  backend: emulated.*watchdog_timeout_s: 0.1.*magnet_lock_raw: 5600")
set(bad_deploy ${CMAKE_CURRENT_BINARY_DIR}/bad_deploy.yaml)
file(WRITE ${bad_deploy} "hal:\n  executor:\n    watchdog_timeout: 0.2\n")
trady_add_cli_test(deploy_bad_config_names_the_key ARGS deploy|--config|${bad_deploy} EXIT 2
                   REGEX "bad_deploy.yaml:3:5: hal.executor.watchdog_timeout: unknown key.*did you mean 'watchdog_timeout_s'")
trady_add_cli_test(deploy_serial_needs_ports ARGS deploy|--hal|serial|--realtime EXIT 2
                   REGEX "hal.servos.port: give the docking servos' serial device")
add_test(NAME cli_deploy_emulated_matches_simulate
         COMMAND ${CMAKE_COMMAND} -DTRADY=$<TARGET_FILE:trady> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/deploy_conformance
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/deploy_conformance.cmake)
set_tests_properties(cli_deploy_emulated_matches_simulate PROPERTIES LABELS "cli;hal" TIMEOUT 120)
add_test(NAME cli_deploy_sigterm_disarms
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deploy_sigterm.sh $<TARGET_FILE:trady>
                 ${CMAKE_CURRENT_BINARY_DIR}/deploy_sigterm)
set_tests_properties(cli_deploy_sigterm_disarms PROPERTIES LABELS "cli;hal" TIMEOUT 60)

# --- any model with STL specs (model_commands) ------------------------------------------------------
trady_add_cli_test(verify_model_bouncing_ball_ground ARGS "verify|bouncing_ball|--spec|G(h >= -1e-9)|--runs|100"
                   REGEX "G\\(h >= -1e-9\\) +100/100")
trady_add_cli_test(verify_model_thermostat_band
                   ARGS "verify|thermostat|--spec|G(x >= low_threshold - 1e-6 & x <= high_threshold + 1e-6)|--runs|100|--jobs|2"
                   REGEX "100/100")
trady_add_cli_test(verify_model_properties_pass ARGS "verify|thermostat|--spec|G(x <= high_threshold + 1e-6)|--properties|--cases|20"
                   REGEX "passed after 20 cases")
trady_add_cli_test(verify_model_unknown_signal ARGS "verify|bouncing_ball|--spec|G(q > 0)|--runs|3" EXIT 2
                   REGEX "--spec 1: spec at column 3: unknown signal 'q' \\(did you mean 'h'\\?\\); the signals of bouncing_ball are: h, v")
trady_add_cli_test(verify_model_malformed_spec ARGS "verify|bouncing_ball|--spec|G(h >= )|--runs|3" EXIT 2
                   REGEX "column 8: expected an expression")
trady_add_cli_test(verify_model_unbounded_nested ARGS "verify|bouncing_ball|--spec|G(F(h > 0))|--runs|3" EXIT 2
                   REGEX "an unbounded F inside G")
trady_add_cli_test(verify_model_needs_a_spec ARGS "verify|bouncing_ball|--runs|3" EXIT 2 REGEX "give the specs to check")
trady_add_cli_test(verify_model_bad_spec_writes_nothing
                   ARGS "verify|bouncing_ball|--spec|G(h >= )|--runs|3|--out|${CMAKE_CURRENT_BINARY_DIR}/bad_spec_out"
                   EXIT 2 CLEAN_DIR ${CMAKE_CURRENT_BINARY_DIR}/bad_spec_out ABSENT ${CMAKE_CURRENT_BINARY_DIR}/bad_spec_out)
trady_add_cli_test(simulate_model_with_params ARGS "simulate|thermostat|--param|low_threshold=17|--spec|G(x >= 17 - 1e-6)"
                   REGEX "low_threshold = 17 degC.*G\\(x >= 17 - 1e-6\\) +yes")
trady_add_cli_test(simulate_model_bad_param ARGS "simulate|thermostat|--param|low_threshold=40" EXIT 2
                   REGEX "'low_threshold' = 40 degC lies outside its range \\[15, 19\\]")
trady_add_cli_test(falsify_model_thermostat ARGS "falsify|thermostat|--spec|G(x >= 17.5)|--evaluations|40|--out|${CMAKE_CURRENT_BINARY_DIR}/falsify_model_out" EXIT 1
                   REGEX "counterexample written to")
foreach(mode properties runs)
  if(mode STREQUAL "properties")
    set(file counterexample.yaml)
    set(spec "G(!event(fall))")
  else()
    set(file worst_1.yaml)
    set(spec "G(in(balance) -> abs(theta) < 0.3)")
  endif()
  add_test(NAME cli_replay_model_counterexample_${mode}
           COMMAND ${CMAKE_COMMAND} -DTRADY=$<TARGET_FILE:trady> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/replay_${mode}
                   -DMODEL=cart_pole "-DSPEC=${spec}" -DMODE=${mode} -DFILE=${file}
                   "-DEXTRA=--end-time|12|--plan|${CMAKE_CURRENT_SOURCE_DIR}/plans/cart_pole_pushes.yaml"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/replay_counterexample.cmake)
  set_tests_properties(cli_replay_model_counterexample_${mode} PROPERTIES LABELS "cli" TIMEOUT 120)
endforeach()

# The HAL monitors safety specs online: the emulated flight breaks "never in docking" on purpose,
# logs it and descends; a spec with a future operator is refused before anything is written.
set(deploy_spec_dir ${CMAKE_CURRENT_BINARY_DIR}/deploy_spec)
trady_add_cli_test(deploy_emulated_spec_violation_descends
                   ARGS "deploy|--hal|emulated|--quiet|--spec|!in(docking)|--out|${deploy_spec_dir}" EXIT 4
                   REGEX "outcome: spec_violation — safety spec '!in\\(docking\\)' violated in docking \\(robustness -inf\\)\nfinal location: docking, disarmed"
                   CLEAN_DIR ${deploy_spec_dir} JSON_FILES ${deploy_spec_dir}/report.json TIMEOUT 120)
set(deploy_bad_spec_dir ${CMAKE_CURRENT_BINARY_DIR}/deploy_bad_spec)
trady_add_cli_test(deploy_future_spec_refused
                   ARGS "deploy|--hal|emulated|--quiet|--spec|G[0, 1](pair.position_m.z > 0)|--out|${deploy_bad_spec_dir}"
                   EXIT 2 REGEX "safety spec 1: spec at column 1: an online monitor sees only the past"
                   CLEAN_DIR ${deploy_bad_spec_dir} ABSENT ${deploy_bad_spec_dir})

# The mission as a model: specs on a scenario (the embedded default here) and on `mission`.
trady_add_cli_test(verify_scenario_with_specs
                   ARGS "verify|--spec|F[0, 40] in(complete)|--spec|G(in(docking) -> abs(male.velocity_mps.z) <= 0.3)|--runs|2|--jobs|2"
                   REGEX "F\\[0, 40\\] in\\(complete\\) +[0-2]/2.*G\\(in\\(docking\\) -> abs\\(male.velocity_mps.z\\) <= 0.3\\) +2/2")
trady_add_cli_test(simulate_mission_model_with_a_spec ARGS "simulate|mission|--spec|F[0, 40] in(complete)|--end-time|30"
                   REGEX "F\\[0, 40\\] in\\(complete\\) +yes")
add_test(NAME cli_verify_model_interrupt_reports_finished_runs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verify_interrupt.sh $<TARGET_FILE:trady>
                 ${CMAKE_CURRENT_BINARY_DIR}/verify_interrupt)
set_tests_properties(cli_verify_model_interrupt_reports_finished_runs PROPERTIES LABELS "cli" TIMEOUT 60)
add_test(NAME cli_verify_mission_interrupt_reports_finished_runs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verify_mission_interrupt.sh $<TARGET_FILE:trady>
                 ${CMAKE_CURRENT_BINARY_DIR}/verify_mission_interrupt)
set_tests_properties(cli_verify_mission_interrupt_reports_finished_runs PROPERTIES LABELS "cli" TIMEOUT 60)
add_test(NAME cli_simulate_replaces_out_as_a_whole
         COMMAND ${CMAKE_COMMAND} -DTRADY=$<TARGET_FILE:trady> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/replace_out
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/simulate_replaces_out.cmake)
set_tests_properties(cli_simulate_replaces_out_as_a_whole PROPERTIES LABELS "cli" TIMEOUT 60)
add_test(NAME cli_verify_campaign_replaces_out_as_a_whole
         COMMAND ${CMAKE_COMMAND} -DTRADY=$<TARGET_FILE:trady> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/campaign_replace_out
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/campaign_replaces_out.cmake)
set_tests_properties(cli_verify_campaign_replaces_out_as_a_whole PROPERTIES LABELS "cli" TIMEOUT 120)
add_test(NAME cli_simulate_interrupt_writes_what_it_has
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simulate_interrupt.sh $<TARGET_FILE:trady>
                 ${CMAKE_CURRENT_BINARY_DIR}/simulate_interrupt)
set_tests_properties(cli_simulate_interrupt_writes_what_it_has PROPERTIES LABELS "cli" TIMEOUT 60)

# trady reproduce --quick: every experiment of the paper ran and the report is complete (row groups,
# files); no paper figure is asserted. About 15 s, so labelled long.
set(reproduce_out ${CMAKE_CURRENT_BINARY_DIR}/reproduce_out)
trady_add_cli_test(reproduce_quick_report_is_complete
                   ARGS reproduce|--quick|--quiet|--no-plots|--jobs|2|--out|${reproduce_out} CLEAN_DIR ${reproduce_out}
                   REGEX "f_min,unit.*τ_min,assem.*score S.*circle RMSE, assembled.*yaw torque, assembled / unit.*as flown, without W.*assembly success \\(15 trials\\).*assembly success \\(100 runs\\).*docking time.*failures and their cause.*total [0-9.]+ s"
                   FILES ${reproduce_out}/reproduce.md|${reproduce_out}/campaign_15/runs.csv|${reproduce_out}/campaign_100/report.json|${reproduce_out}/transition/as_flown_without_transition/summary.json
                   JSON_FILES ${reproduce_out}/reproduce.json TIMEOUT 300)
set_tests_properties(cli_reproduce_quick_report_is_complete PROPERTIES LABELS "cli;long")
trady_add_cli_test(reproduce_help ARGS reproduce|--help REGEX "table:op_result.*Exit codes")
