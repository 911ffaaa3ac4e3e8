trady_add_library(guards
  SOURCES src/predicate.cpp
  PUBLIC_DEPS Eigen3::Eigen)
