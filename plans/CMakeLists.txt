# collbing_plans: the object construction application's plans. They use the capability
# interfaces only; nothing here includes Box2D.
# (Moving: the construction plans and vocabulary now live in apps/src/construction/ and
# apps/include/collbing/app/construction/; until the split that follows, collbing_plans still
# compiles them from there.)
add_library(collbing_plans STATIC
  src/navigator.cpp
  src/parameters.cpp
  ${PROJECT_SOURCE_DIR}/apps/src/construction/plans.cpp
  src/registry.cpp
)
add_library(collbing::plans ALIAS collbing_plans)
target_include_directories(collbing_plans
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/apps/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/apps/src)
target_link_libraries(collbing_plans PUBLIC collbing::capabilities collbing::core)
collbing_target_defaults(collbing_plans)
