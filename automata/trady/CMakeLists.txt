# The flagship TRADY robot, built from dynamics/, controllers/ and the automata core.
trady_add_library(robot
  SOURCES
    src/flight_loop.cpp
    src/flight_laws.cpp
    src/flight_experiments.cpp
    src/mission.cpp
    src/mission_config.cpp
    src/mission_report.cpp
    src/mission_model.cpp
  PUBLIC_DEPS trady::automata trady::dynamics trady::controllers)
