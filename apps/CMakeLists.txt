# apps: the object construction application (library collbing_app) and the collbing program.

# The built-in scenario is compiled in from configs/ at configure time: one source of truth.
set(collbing_costs_xml ${PROJECT_SOURCE_DIR}/configs/CollBing-CostFunctions.xml)
set(collbing_goals_xml ${PROJECT_SOURCE_DIR}/configs/CollBingGoals.xml)
set(collbing_roles_xml ${PROJECT_SOURCE_DIR}/configs/CollBingRoles.xml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${collbing_costs_xml} ${collbing_goals_xml} ${collbing_roles_xml})
file(READ ${collbing_costs_xml} COLLBING_DEFAULT_COSTS_XML)
file(READ ${collbing_goals_xml} COLLBING_DEFAULT_GOALS_XML)
file(READ ${collbing_roles_xml} COLLBING_DEFAULT_ROLES_XML)
configure_file(src/app_default_configs.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/app_default_configs.cpp
               @ONLY)

add_library(collbing_app STATIC
  src/allocators/cbba.cpp
  src/allocators/central.cpp
  src/allocators/demircf.cpp
  src/allocators/registry.cpp
  src/cost_functions.cpp
  src/oracle.cpp
  src/robot.cpp
  src/scenario.cpp
  src/simulation.cpp
  src/trace.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/app_default_configs.cpp
)
add_library(collbing::app ALIAS collbing_app)
target_include_directories(collbing_app
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(collbing_app
  PUBLIC collbing::plans collbing::organization collbing::capabilities collbing::physics
         collbing::core nlohmann_json::nlohmann_json
  PRIVATE pugixml::pugixml)
collbing_target_defaults(collbing_app)

# Batch experiments (sweeps, CSV, statistics, plots): linked by collbing and tests/apps.
find_package(Threads REQUIRED)
add_library(collbing_batch STATIC
  src/batch_csv.cpp src/batch_run.cpp src/batch_stats.cpp src/batch_sweep.cpp)
target_include_directories(collbing_batch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(collbing_batch PUBLIC collbing_app PRIVATE pugixml::pugixml Threads::Threads)
collbing_target_defaults(collbing_batch)

# CLI11 is heavy to compile: it is included by main.cpp, commands.cpp and frames.cpp only.
add_executable(collbing src/main.cpp src/batch.cpp src/commands.cpp src/frames.cpp)
target_include_directories(collbing PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(collbing PRIVATE collbing_app collbing_batch CLI11::CLI11)
if(TARGET collbing_render)
  target_link_libraries(collbing PRIVATE collbing::render)
  target_compile_definitions(collbing PRIVATE COLLBING_HAVE_RENDER=1)
else()
  target_compile_definitions(collbing PRIVATE COLLBING_HAVE_RENDER=0)
endif()
collbing_target_defaults(collbing)
