trady_add_test(controllers_test
  SOURCES
    seeded_rapidcheck.cpp
    pid_test.cpp
    riccati_test.cpp
    lqi_attitude_test.cpp
    under_actuated_controller_test.cpp
    fully_actuated_controller_test.cpp
    pseudo_inverse_test.cpp
    thrust_transition_test.cpp
    integral_carry_over_test.cpp
  LIBS trady::controllers)
trady_add_test(feasible_wrench_test SOURCES feasible_wrench_test.cpp LIBS trady::controllers)
trady_add_test(rotor_optimizer_test SOURCES rotor_optimizer_test.cpp LIBS trady::controllers)
