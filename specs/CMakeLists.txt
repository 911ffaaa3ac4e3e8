# Signal Temporal Logic specifications: the parser, robustness on run records, online monitors.
trady_add_library(specs
  SOURCES
    src/formula.cpp
    src/parser.cpp
    src/spec.cpp
    src/past_operator.cpp
    src/online_monitor.cpp
  PUBLIC_DEPS trady::automata)
