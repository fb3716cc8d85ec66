collbing_add_test_suite(organization_tests
  test_goal_model.cpp
  test_goal_tree.cpp
  test_object_construction.cpp
  test_role_model.cpp
  test_model_io.cpp
  test_render.cpp
  test_control_component.cpp
  test_shared_snapshot.cpp
)
target_link_libraries(organization_tests PRIVATE collbing::organization)

# The collbing-org tool: valid models pass, an invalid one exits 2 naming file and line.
add_test(NAME "organization_tool: validate accepts the application models"
         COMMAND collbing_org validate configs/CollBingGoals.xml configs/CollBingRoles.xml
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties("organization_tool: validate accepts the application models" PROPERTIES
  PASS_REGULAR_EXPRESSION "16 goals \\(12 leaves\\), 11 triggers.*5 roles, 12 capabilities")
add_test(NAME "organization_tool: validate rejects a bad model with its line"
         COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:collbing_org>
                 -DARGS=validate\;tests/organization/data/bad-goals.xml
                 -DEXPECT_RC=2 -DEXPECT=bad-goals.xml:7:
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME "organization_tool: tree prints the specification tree"
         COMMAND collbing_org tree configs/CollBingGoals.xml
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties("organization_tool: tree prints the specification tree" PROPERTIES
  PASS_REGULAR_EXPRESSION "  Construct-objects \\[AND\\]")
