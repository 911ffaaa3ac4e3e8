# Verification of any automaton: statistics, graph checks, property checks, and campaigns,
# falsification and stateful property tests of a model against STL specs. It knows nothing of the
# TRADY mission; the mission's adapters are in mission/ (trady::mission_verification).
find_package(Threads REQUIRED)
trady_add_library(verification
  SOURCES
    src/statistics.cpp
    src/graph_checks.cpp
    src/property_check.cpp
    src/random_keys.cpp
    src/model_campaign.cpp
    src/model_falsification.cpp
    src/model_properties.cpp
  PUBLIC_DEPS trady::automata trady::specs
  # Boost.Math (header-only: the inverse incomplete beta and the normal quantile) comes with the
  # Boost headers already required for Boost.Graph; Threads for the campaign's worker threads.
  PRIVATE_DEPS Boost::headers Threads::Threads NLopt::nlopt rapidcheck)

add_subdirectory(mission)
