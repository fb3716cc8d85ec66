collbing_add_test_suite(organization_tests
  test_goal_model.cpp
  test_goal_tree.cpp
  test_object_construction.cpp
  test_role_model.cpp
  test_model_io.cpp
  test_render.cpp
  test_control_component.cpp
)
target_link_libraries(organization_tests PRIVATE collbing::organization)
