collbing_add_test_suite(physics_tests
  test_geometry.cpp
  test_environment.cpp
  test_world.cpp
  test_cast_rays.cpp)
target_link_libraries(physics_tests PRIVATE collbing::physics)
# construction_env.h: the construction vocabulary (apps/include/collbing/app/construction/) to
# load its files with.
target_include_directories(physics_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/include)
