# Runs the trady binary and checks its exit code, its output and (optionally) that stdout is JSON.
#
#   cmake -DTRADY=<binary> -DARGS=<arg|arg|…> [-DEXPECT_EXIT=0] [-DEXPECT_REGEX=<regex>]
#         [-DEXPECT_JSON=ON] [-DCLEAN_DIR=<dir>] [-DEXPECT_FILES=<file|file|…>]
#         [-DEXPECT_JSON_FILES=<file|…>] [-DEXPECT_ABSENT=<path|…>] -P run_cli.cmake
#
# ARGS separates arguments with "|" (CTest would split a ";" list). EXPECT_REGEX is matched against
# stdout and stderr together. CLEAN_DIR is removed before the run; EXPECT_FILES must exist and be
# non-empty after it; EXPECT_JSON_FILES must hold a JSON object; EXPECT_ABSENT must not exist
# (files or directories the run must not have created).

if(NOT DEFINED TRADY OR NOT DEFINED ARGS)
  message(FATAL_ERROR "run_cli.cmake needs -DTRADY=<binary> and -DARGS=<arg|arg|…>")
endif()
if(NOT DEFINED EXPECT_EXIT)
  set(EXPECT_EXIT 0)
endif()
string(REPLACE "|" ";" arguments "${ARGS}")

if(DEFINED CLEAN_DIR)
  file(REMOVE_RECURSE "${CLEAN_DIR}")
endif()

execute_process(COMMAND "${TRADY}" ${arguments}
                RESULT_VARIABLE exit_code
                OUTPUT_VARIABLE stdout
                ERROR_VARIABLE stderr)
set(command_line "trady ${arguments}")
string(REPLACE ";" " " command_line "${command_line}")

if(NOT exit_code STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "`${command_line}` exited with ${exit_code}, expected ${EXPECT_EXIT}\n"
                      "stdout:\n${stdout}\nstderr:\n${stderr}")
endif()
if(DEFINED EXPECT_REGEX AND NOT "${stdout}${stderr}" MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "output of `${command_line}` does not match '${EXPECT_REGEX}'\n"
                      "stdout:\n${stdout}\nstderr:\n${stderr}")
endif()
if(EXPECT_JSON)
  # string(JSON) raises an error for malformed JSON.
  string(JSON kind ERROR_VARIABLE json_error TYPE "${stdout}")
  if(json_error)
    message(FATAL_ERROR "stdout of `${command_line}` is not JSON: ${json_error}\nstdout:\n${stdout}")
  endif()
  if(NOT kind STREQUAL "OBJECT")
    message(FATAL_ERROR "stdout of `${command_line}` is JSON of type ${kind}, expected an object")
  endif()
endif()
if(DEFINED EXPECT_FILES)
  string(REPLACE "|" ";" files "${EXPECT_FILES}")
  foreach(f IN LISTS files)
    file(SIZE "${f}" size)  # fails when the file is missing
    if(size EQUAL 0)
      message(FATAL_ERROR "`${command_line}` left ${f} empty")
    endif()
  endforeach()
endif()
if(DEFINED EXPECT_JSON_FILES)
  string(REPLACE "|" ";" files "${EXPECT_JSON_FILES}")
  foreach(f IN LISTS files)
    file(READ "${f}" content)  # fails when the file is missing
    string(JSON kind ERROR_VARIABLE json_error TYPE "${content}")
    if(json_error OR NOT kind STREQUAL "OBJECT")
      message(FATAL_ERROR "`${command_line}` wrote ${f}, which is not a JSON object: ${json_error}")
    endif()
  endforeach()
endif()
if(DEFINED EXPECT_ABSENT)
  string(REPLACE "|" ";" paths "${EXPECT_ABSENT}")
  foreach(p IN LISTS paths)
    if(EXISTS "${p}")
      message(FATAL_ERROR "`${command_line}` created ${p}, which it must not")
    endif()
  endforeach()
endif()
message(STATUS "`${command_line}` ok (exit ${exit_code})")
