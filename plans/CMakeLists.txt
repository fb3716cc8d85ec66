# collbing_plans: the object construction application's plans. They use the capability
# interfaces only; nothing here includes Box2D.
add_library(collbing_plans STATIC
  src/navigator.cpp
  src/parameters.cpp
  src/plans.cpp
  src/registry.cpp
)
add_library(collbing::plans ALIAS collbing_plans)
target_include_directories(collbing_plans
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(collbing_plans PUBLIC collbing::capabilities collbing::core)
collbing_target_defaults(collbing_plans)
