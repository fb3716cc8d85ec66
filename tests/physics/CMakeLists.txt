collbing_add_test_suite(physics_tests
  test_geometry.cpp
  test_environment.cpp
  test_world.cpp
  test_cast_rays.cpp)
target_link_libraries(physics_tests PRIVATE collbing::physics)
