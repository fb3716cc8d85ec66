collbing_add_test_suite(capabilities_tests
  test_movement.cpp
  test_location.cpp
  test_sonar.cpp
  test_blob_finder.cpp
  test_prod.cpp
  test_structure_status.cpp
  test_radio.cpp
  test_radio_grid.cpp
  test_agents_config.cpp
  test_capability_registry.cpp
  test_default_configs.cpp)
target_link_libraries(capabilities_tests PRIVATE collbing::capabilities collbing::configio)
target_include_directories(capabilities_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/include)
