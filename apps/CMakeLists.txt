# trady CLI
add_executable(trady
  main.cpp
  deploy_command.cpp
  example_command.cpp
  experiment_command.cpp
  reproduce_command.cpp
  graph_command.cpp
  mission_outputs.cpp
  gnuplot_text.cpp
  mission_plots.cpp
  rotors_command.cpp
  scenario_command.cpp
  simulate_command.cpp
  run_warnings.cpp
  text_table.cpp
  verify_command.cpp
  campaign_plots.cpp
  falsify_command.cpp
  campaign_mpi.cpp
  model_commands.cpp
  interrupts.cpp
  model_files.cpp)
trady_warnings(trady)
target_compile_definitions(trady PRIVATE TRADY_VERSION="${PROJECT_VERSION}")
target_link_libraries(trady PRIVATE trady::hal_hil trady::hal trady::mission_verification trady::verification trady::scenarios trady::robot trady::examples trady::automata trady::controllers nlohmann_json::nlohmann_json CLI11::CLI11 rapidcheck yaml-cpp)
if(MPI_CXX_FOUND)
  # `mpirun -np K trady verify --runs N --mpi` (OpenMPI from Debian); without it --mpi reports an error.
  target_compile_definitions(trady PRIVATE TRADY_HAVE_MPI)
  target_link_libraries(trady PRIVATE MPI::MPI_CXX)
endif()
install(TARGETS trady RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
