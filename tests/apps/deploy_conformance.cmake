# `trady deploy --hal emulated` (MSP and ICS over pseudo-terminals in front of the simulated plant)
# takes the jumps of `trady simulate --semantics sampled` on the default scenario: the same sequence,
# every time within four periods of the 40 Hz guard loop (0.1 s). The emulated flight controllers take
# whole-microsecond motor values, so the emulated plant flies thrusts that differ from the simulation's
# by the curve's quantisation (about 0.1 %), and its servos answer with their own latency; a guard
# crossed slowly (the docking box on the approach, the separation distance) moves by more than one
# sample. Measured on the default scenario: 0.025 s up to the second `aligned`, 0.05 s from
# `dockable` to `released`, 0.075 s at `separated` (docs/architecture.md).
# -DTRADY=<binary> -DDIR=<scratch directory>
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${DIR})
execute_process(COMMAND ${TRADY} simulate --semantics sampled --quiet --no-plots --out ${DIR}/simulated
                RESULT_VARIABLE sim_rc OUTPUT_QUIET)
# Generous reply timeouts: on a loaded machine a pseudo-terminal's round trip can take longer than a
# real line's, and a retried servo command would shift a capture by a guard sample.
file(WRITE ${DIR}/deploy.yaml "hal:\n  servos: {reply_timeout_s: 0.25}\n  escs: {reply_timeout_s: 0.25}\n")
execute_process(COMMAND ${TRADY} deploy --hal emulated --config ${DIR}/deploy.yaml --quiet --out ${DIR}/deployed
                RESULT_VARIABLE dep_rc OUTPUT_VARIABLE dep_out)
if(NOT sim_rc EQUAL 0 OR NOT dep_rc EQUAL 0)
  message(FATAL_ERROR "simulate exited ${sim_rc}, deploy exited ${dep_rc}:\n${dep_out}")
endif()

function(read_events file out_var)
  file(READ ${file} content)
  string(REPLACE ";" " " content "${content}")  # actions and states are ';'-separated
  string(REPLACE "\n" ";" lines "${content}")
  list(REMOVE_AT lines 0)  # the header
  list(REMOVE_ITEM lines "")
  set(${out_var} "${lines}" PARENT_SCOPE)
endfunction()
read_events(${DIR}/simulated/events.csv simulated)
read_events(${DIR}/deployed/events.csv deployed)
list(LENGTH simulated n_sim)
list(LENGTH deployed n_dep)
if(NOT n_sim EQUAL n_dep)
  message(FATAL_ERROR "simulate took ${n_sim} jumps, deploy ${n_dep}:\nsimulated: ${simulated}\ndeployed: ${deployed}")
endif()
math(EXPR last "${n_sim} - 1")
foreach(i RANGE ${last})
  list(GET simulated ${i} s)
  list(GET deployed ${i} d)
  string(REPLACE "," ";" s "${s}")
  string(REPLACE "," ";" d "${d}")
  list(GET s 0 s_time)
  list(GET d 0 d_time)
  list(SUBLIST s 2 3 s_jump)  # from, to, label (after time_s, iteration)
  list(SUBLIST d 2 3 d_jump)
  if(NOT "${s_jump}" STREQUAL "${d_jump}")
    message(FATAL_ERROR "jump ${i}: simulate ${s_jump} at ${s_time} s, deploy ${d_jump} at ${d_time} s")
  endif()
  # |Δt| ≤ 0.1 s, in microseconds (CMake's math is integer).
  string(REGEX REPLACE "^([0-9]+)$" "\\1.0" s_time "${s_time}")
  string(REGEX REPLACE "^([0-9]+)$" "\\1.0" d_time "${d_time}")
  foreach(v s_time d_time)
    string(REGEX MATCH "^([0-9]+)\\.([0-9]*)$" _ "${${v}}")
    set(whole "${CMAKE_MATCH_1}")
    set(frac "${CMAKE_MATCH_2}000000")
    string(SUBSTRING "${frac}" 0 6 frac)
    string(REGEX REPLACE "^0+([0-9])" "\\1" frac "${frac}")
    math(EXPR ${v}_us "${whole} * 1000000 + ${frac}")
  endforeach()
  math(EXPR delta "${d_time_us} - ${s_time_us}")
  if(delta LESS 0)
    math(EXPR delta "-${delta}")
  endif()
  if(delta GREATER 100000)
    message(FATAL_ERROR "jump ${i} (${d_jump}): simulate at ${s_time} s, deploy at ${d_time} s: more than four "
                        "guard periods (0.1 s) apart")
  endif()
endforeach()
message(STATUS "deploy --hal emulated: the same ${n_sim} jumps as simulate --semantics sampled, each within 0.1 s")
