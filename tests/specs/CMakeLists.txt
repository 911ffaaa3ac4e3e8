trady_add_test(specs_test SOURCES spec_test.cpp spec_property_test.cpp LIBS trady::specs trady::examples)
