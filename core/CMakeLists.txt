# The vocabulary library (Vec2, Turn, Rng, Diagnostics, FNV-1a) that DEMiR-CF, physics and
# render share.
add_subdirectory(base)

# core: DEMiR-CF. Needs only the standard library and spdlog: no physics, no simulator.
add_library(demircf
  src/allocation.cpp
  src/cbba.cpp
  src/consistency.cpp
  src/demircf.cpp
  src/dptss.cpp
  src/event_manager.cpp
  src/model.cpp
  src/model_update.cpp
  src/types.cpp
)
add_library(collbing::core ALIAS demircf)
target_include_directories(demircf
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(demircf PUBLIC collbing::base spdlog::spdlog)
collbing_target_defaults(demircf)
