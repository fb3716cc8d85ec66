collbing_add_test_suite(core_tests
  allocation_test.cpp
  cbba_test.cpp
  config_test.cpp
  consistency_test.cpp
  dptss_test.cpp
  event_manager_test.cpp
  model_test.cpp
  model_update_test.cpp
  multi_agent_test.cpp
)
target_link_libraries(core_tests PRIVATE collbing::core)
# Module tests reach the private headers of core on purpose.
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
