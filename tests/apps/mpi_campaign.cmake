# A campaign on two MPI ranks writes the same report.md as one process.
#   -DTRADY=… -DMPIEXEC=… -DDIR=…
file(REMOVE_RECURSE ${DIR})
execute_process(COMMAND ${MPIEXEC} --allow-run-as-root --oversubscribe -np 2 ${TRADY} verify --runs 6 --seed 3 --jobs 1
                        --mpi --quiet --no-plots --out ${DIR}/mpi
                RESULT_VARIABLE mpi_result OUTPUT_VARIABLE mpi_out ERROR_VARIABLE mpi_err)
if(NOT mpi_result EQUAL 0)
  message(FATAL_ERROR "mpirun failed (${mpi_result}):\n${mpi_out}\n${mpi_err}")
endif()
execute_process(COMMAND ${TRADY} verify --runs 6 --seed 3 --jobs 1 --quiet --no-plots --out ${DIR}/one
                RESULT_VARIABLE one_result OUTPUT_VARIABLE one_out ERROR_VARIABLE one_err)
if(NOT one_result EQUAL 0)
  message(FATAL_ERROR "the one-process campaign failed (${one_result}):\n${one_out}\n${one_err}")
endif()
file(READ ${DIR}/mpi/report.md mpi_report)
file(READ ${DIR}/one/report.md one_report)
if(NOT mpi_report STREQUAL one_report)
  message(FATAL_ERROR "report.md differs between 2 MPI ranks and one process:\n--- mpi\n${mpi_report}\n--- one\n${one_report}")
endif()
message(STATUS "2 ranks and one process wrote the same report.md")
