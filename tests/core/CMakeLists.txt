collbing_add_test_suite(core_tests
  achieved_relay_test.cpp
  allocation_test.cpp
  base_test.cpp
  cbba_test.cpp
  config_test.cpp
  consistency_test.cpp
  dptss_test.cpp
  event_manager_test.cpp
  id_index_test.cpp
  model_test.cpp
  model_update_test.cpp
  multi_agent_test.cpp
  relayed_claim_test.cpp
)
target_link_libraries(core_tests PRIVATE collbing::core)
# Module tests reach the private headers of core on purpose.
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)

# The protocol checker: property-based tests with RapidCheck (Debian librapidcheck-dev).
find_package(rapidcheck CONFIG REQUIRED)
# Its own executable, so that RC_PARAMS sets the number of generated cases (default in the
# test: 2000 from seed 2; RC_PARAMS="max_success=5000 seed=7" build/tests/core/core_protocol_check).
add_executable(core_protocol_check protocol_check_test.cpp)
target_link_libraries(core_protocol_check PRIVATE collbing_test_main collbing::core rapidcheck)
collbing_target_defaults(core_protocol_check)
doctest_discover_tests(core_protocol_check TEST_PREFIX "core_protocol_check: "
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The config toolkit (built with the organization layer).
if(TARGET collbing_configio)
  collbing_add_test_suite(configio_tests configio_test.cpp)
  target_link_libraries(configio_tests PRIVATE collbing::configio)
endif()
