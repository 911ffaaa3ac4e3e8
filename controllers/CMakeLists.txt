# trady::controllers — PID, CARE/LQI, under- and fully-actuated flight control, thrust transition,
# guaranteed wrench and the rotor-configuration optimiser (NLopt ISRES).
trady_add_library(controllers
  SOURCES
    src/attitude.cpp
    src/pid.cpp
    src/pseudo_inverse.cpp
    src/lyapunov.cpp
    src/ordered_schur.cpp
    src/riccati.cpp
    src/lqi_attitude.cpp
    src/under_actuated_controller.cpp
    src/fully_actuated_controller.cpp
    src/thrust_transition.cpp
    src/saturation.cpp
    src/integral_carry_over.cpp
    src/dynamics_models.cpp
    src/feasible_wrench.cpp
    src/rotor_optimizer.cpp
  PUBLIC_DEPS trady::dynamics Eigen3::Eigen
  PRIVATE_DEPS NLopt::nlopt)
