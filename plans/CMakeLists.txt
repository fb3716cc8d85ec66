# collbing_plans: what every application's plans share: the Plan interface, PlanStatus,
# MissionKnowledge and GoalEvents, the plan registry and parameters, the navigator and the idle
# plan. The applications' own plans live in their folders (apps/src/construction/plans.cpp,
# apps/src/foraging/plans.cpp). They use the capability interfaces only; nothing here includes
# Box2D.
add_library(collbing_plans STATIC
  src/idle.cpp
  src/navigator.cpp
  src/parameters.cpp
  src/registry.cpp
)
add_library(collbing::plans ALIAS collbing_plans)
target_include_directories(collbing_plans
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(collbing_plans PUBLIC collbing::capabilities collbing::core)
collbing_target_defaults(collbing_plans)
