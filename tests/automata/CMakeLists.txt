trady_add_test(automata_builder_test SOURCES atomic_file_test.cpp builder_test.cpp state_layout_test.cpp validation_property_test.cpp LIBS trady::automata)
trady_add_test(automata_graph_test SOURCES graph_analysis_test.cpp LIBS trady::automata nlohmann_json::nlohmann_json)
trady_add_test(automata_simulator_test SOURCES simulator_test.cpp trace_io_test.cpp LIBS trady::automata)
