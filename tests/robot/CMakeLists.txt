trady_add_test(robot_flight_test SOURCES flight_test.cpp LIBS trady::robot)
