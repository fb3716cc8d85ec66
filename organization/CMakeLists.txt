# organization: GMoDS goal models, OMACS roles, their XML loaders and the bridge to DEMiR-CF
# (docs/organization.md).
add_library(collbing_organization
  src/goal_model.cpp
  src/goal_tree.cpp
  src/role_model.cpp
  src/model_io.cpp
  src/render.cpp
  src/task_identity.cpp
  src/control_component.cpp
  src/validate.cpp
)
add_library(collbing::organization ALIAS collbing_organization)
target_include_directories(collbing_organization PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(collbing_organization
  PUBLIC collbing::core
  PRIVATE collbing::configio pugixml::pugixml)
collbing_target_defaults(collbing_organization)

# collbing-org: validate models and print goal trees (the application's `collbing validate`
# calls the same library functions).
add_executable(collbing_org tools/collbing_org.cpp)
set_target_properties(collbing_org PROPERTIES OUTPUT_NAME collbing-org)
target_link_libraries(collbing_org PRIVATE collbing::organization)
collbing_target_defaults(collbing_org)
