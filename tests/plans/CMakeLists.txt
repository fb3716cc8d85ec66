# Unit tests of the construction plans (collbing_construction, apps/src/construction/plans.cpp),
# the idle plan and the navigator against fake capabilities (fake_world.h: a kinematic 2-D world,
# no Box2D).
collbing_add_test_suite(plans_tests
  fake_world_test.cpp
  load_scenario_test.cpp
  parameters_test.cpp
  find_object_test.cpp
  deliver_test.cpp
  recovery_test.cpp
  replace_test.cpp
  idle_test.cpp
  navigator_test.cpp
  plan_capabilities_test.cpp)
target_link_libraries(plans_tests PRIVATE collbing_construction)
target_include_directories(plans_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/src
                                               ${CMAKE_CURRENT_SOURCE_DIR})
