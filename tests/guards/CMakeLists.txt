trady_add_test(guards_test SOURCES predicate_test.cpp LIBS trady::guards)
trady_add_test(docking_guards_test SOURCES docking_guards_test.cpp LIBS trady::guards)
