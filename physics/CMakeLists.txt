# collbing_physics: the Box2D world, structure geometry and the environment loader.
# Box2D is a private dependency: no public header includes it.

add_library(collbing_physics STATIC
  src/environment.cpp
  src/geometry.cpp
  src/world.cpp)
add_library(collbing::physics ALIAS collbing_physics)
target_include_directories(collbing_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Its headers need only the vocabulary library (collbing::base), not DEMiR-CF; the environment
# loader reads its file with the config toolkit (collbing::configio).
target_link_libraries(collbing_physics
  PUBLIC collbing::base
  PRIVATE collbing::configio box2d::box2d)
collbing_target_defaults(collbing_physics)

# World replaces Box2D's b2Timer (its per-island profiler) with a no-op; see src/world.cpp.
option(COLLBING_BOX2D_PROFILE "Keep Box2D's own step timers (b2World::GetProfile)" OFF)
if(COLLBING_BOX2D_PROFILE)
  target_compile_definitions(collbing_physics PRIVATE COLLBING_BOX2D_PROFILE)
endif()
