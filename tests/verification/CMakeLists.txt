trady_add_test(verification_statistics_test SOURCES statistics_test.cpp LIBS trady::verification)
trady_add_test(verification_campaign_test SOURCES campaign_test.cpp LIBS trady::mission_verification)
trady_add_test(verification_graph_checks_test SOURCES graph_checks_test.cpp LIBS trady::mission_verification)
trady_add_test(verification_guard_properties_test SOURCES guard_properties_test.cpp LIBS trady::mission_verification)
trady_add_test(verification_determinism_property_test SOURCES determinism_property_test.cpp LIBS trady::mission_verification)
# Stateful property tests of the mission (rc::state); case counts from RC_PARAMS.
trady_add_test(verification_mission_stateful_test SOURCES mission_stateful_test.cpp LIBS trady::mission_verification trady::scenarios)
trady_add_test(verification_switching_contract_property_test SOURCES switching_contract_property_test.cpp LIBS trady::mission_verification)
trady_add_test(verification_falsification_test SOURCES falsification_test.cpp LIBS trady::mission_verification trady::scenarios)
trady_add_test(verification_run_record_codec_test SOURCES run_record_codec_test.cpp LIBS trady::mission_verification)
trady_add_test(verification_property_check_test SOURCES property_check_test.cpp LIBS trady::verification)
# Verification of any model (the generic library, without the mission).
trady_add_test(verification_model_campaign_test SOURCES model_campaign_test.cpp LIBS trady::verification trady::examples)
trady_add_test(verification_mission_model_test SOURCES mission_model_test.cpp LIBS trady::verification trady::robot trady::scenarios)
