trady_add_library(guards
  SOURCES src/predicate.cpp src/relative_pose.cpp src/docking_guards.cpp
  PUBLIC_DEPS Eigen3::Eigen)
