trady_add_library(examples
  SOURCES
    src/bouncing_ball.cpp
    src/thermostat.cpp
    src/merging_bodies.cpp
    src/cart_pole.cpp
    src/registry.cpp
  PUBLIC_DEPS trady::automata
  PRIVATE_DEPS trady::controllers)
