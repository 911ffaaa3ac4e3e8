trady_add_test(dynamics_test
  SOURCES rotor_configuration_test.cpp static_thrust_test.cpp body_properties_test.cpp newton_euler_test.cpp
          motor_model_test.cpp disturbances_test.cpp
  LIBS trady::dynamics)
trady_add_test(dynamics_rigid_coupling_test SOURCES rigid_coupling_test.cpp LIBS trady::dynamics)
trady_add_test(dynamics_docking_mechanism_test SOURCES docking_mechanism_test.cpp LIBS trady::dynamics)
