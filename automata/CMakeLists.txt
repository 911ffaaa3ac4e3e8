trady_add_library(automata
  SOURCES
    src/atomic_file.cpp
    src/builder.cpp
    src/validation.cpp
    src/hybrid_automaton.cpp
    src/execution_context.cpp
    src/graph_analysis.cpp
    src/cvode_integrator.cpp
    src/erk_integrator.cpp
    src/ode_integrator.cpp
    src/declarations.cpp
    src/discrete_semantics.cpp
    src/model.cpp
    src/names.cpp
    src/simulator.cpp
    src/state_layout.cpp
    src/sundials_callbacks.cpp
    src/text_format.cpp
    src/trace.cpp
    src/trace_io.cpp
  PUBLIC_DEPS trady::guards Eigen3::Eigen Boost::graph
  PRIVATE_DEPS SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
               SUNDIALS::sunlinsoldense_shared nlohmann_json::nlohmann_json)
