trady_add_test(robot_flight_test SOURCES flight_test.cpp LIBS trady::robot)
trady_add_test(robot_mission_test SOURCES mission_test.cpp LIBS trady::robot)
