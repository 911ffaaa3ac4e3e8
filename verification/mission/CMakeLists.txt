# The TRADY mission's verification: its harness, FSM properties, switching contracts, campaign and
# falsification, on top of the generic verification library.
trady_add_library(mission_verification
  SOURCES
    src/campaign.cpp
    src/campaign_report.cpp
    src/fsm_properties.cpp
    src/mission_harness.cpp
    src/falsification.cpp
    src/run_record_codec.cpp
    src/mission_properties.cpp
    src/guard_properties.cpp
    src/determinism_properties.cpp
    src/switching_contracts.cpp
    src/property_suite.cpp
  PUBLIC_DEPS trady::verification trady::robot
  PRIVATE_DEPS trady::scenarios nlohmann_json::nlohmann_json Boost::headers Threads::Threads NLopt::nlopt rapidcheck)
