trady_add_test(guards_test SOURCES predicate_test.cpp LIBS trady::guards)
