trady_add_test(examples_test
  SOURCES bouncing_ball_test.cpp thermostat_test.cpp merging_bodies_test.cpp cart_pole_test.cpp
          closed_form_property_test.cpp models_test.cpp
  LIBS trady::examples)
