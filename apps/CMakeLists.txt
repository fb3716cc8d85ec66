# apps: the simulation, its applications (library collbing_app; the object construction
# application in src/construction/) and the collbing program.

# The built-in scenario is compiled in from configs/ at configure time: one source of truth.
set(collbing_costs_xml ${PROJECT_SOURCE_DIR}/configs/CollBing-CostFunctions.xml)
set(collbing_goals_xml ${PROJECT_SOURCE_DIR}/configs/CollBingGoals.xml)
set(collbing_roles_xml ${PROJECT_SOURCE_DIR}/configs/CollBingRoles.xml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${collbing_costs_xml} ${collbing_goals_xml} ${collbing_roles_xml})
file(READ ${collbing_costs_xml} COLLBING_DEFAULT_COSTS_XML)
file(READ ${collbing_goals_xml} COLLBING_DEFAULT_GOALS_XML)
file(READ ${collbing_roles_xml} COLLBING_DEFAULT_ROLES_XML)
configure_file(src/construction/default_configs.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/construction_default_configs.cpp @ONLY)

# The object construction application's plans (src/construction/plans.cpp) and vocabulary
# (include/collbing/app/construction/vocabulary.h): a library of their own, so that the plan
# tests (tests/plans) link them without the simulator.
add_library(collbing_construction STATIC src/construction/plans.cpp)
target_include_directories(collbing_construction PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(collbing_construction PUBLIC collbing::plans collbing::physics)
collbing_target_defaults(collbing_construction)

add_library(collbing_app STATIC
  src/allocators/cbba.cpp
  src/allocators/central.cpp
  src/allocators/demircf.cpp
  src/allocators/registry.cpp
  src/applications.cpp
  src/construction/construction.cpp
  src/construction/mission_end.cpp
  src/construction/oracle.cpp
  src/foraging/configs.cpp
  src/foraging/foraging.cpp
  src/foraging/plans.cpp
  src/cost_functions.cpp
  src/failure_schedule.cpp
  src/option_values.cpp
  src/construction/generator.cpp
  src/plan_binding.cpp
  src/robot.cpp
  src/robot_stepper.cpp
  src/run_limits.cpp
  src/run_metrics.cpp
  src/scenario.cpp
  src/simulation.cpp
  src/trace.cpp
  src/trace_recorder.cpp
  src/view_record.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/construction_default_configs.cpp
)
add_library(collbing::app ALIAS collbing_app)
find_package(Threads REQUIRED)
target_include_directories(collbing_app
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(collbing_app
  PUBLIC collbing_construction collbing::plans collbing::organization collbing::capabilities collbing::physics
         collbing::core nlohmann_json::nlohmann_json
  PRIVATE collbing::configio pugixml::pugixml Threads::Threads)
collbing_target_defaults(collbing_app)

# Batch experiments (sweeps, CSV, statistics, plots): linked by collbing and tests/apps.
add_library(collbing_batch STATIC
  src/batch_csv.cpp src/batch_run.cpp src/batch_stats.cpp src/batch_sweep.cpp src/summary_columns.cpp)
target_include_directories(collbing_batch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(collbing_batch PUBLIC collbing_app
                      PRIVATE collbing::configio pugixml::pugixml Threads::Threads)
collbing_target_defaults(collbing_batch)

# The viewer's page (apps/web/) compiled into the program: regenerated when a web file changes.
file(GLOB collbing_web_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*.html
     ${CMAKE_CURRENT_SOURCE_DIR}/web/*.js ${CMAKE_CURRENT_SOURCE_DIR}/web/*.css)
string(REPLACE ";" "|" collbing_web_list "${collbing_web_files}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
          "-DFILES=${collbing_web_list}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${collbing_web_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the viewer's web page" VERBATIM)

# CLI11 is heavy to compile: it is included by main.cpp, commands.cpp, frames.cpp, batch.cpp,
# watch.cpp and scenario_command.cpp only. cpp-httplib: Debian's libcpp-httplib-dev is a shared
# library whose header must be read with the library's own definitions (TLS, zlib, brotli), so it
# comes from pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
# The viewer's server and its page (linked by collbing and tests/apps).
add_library(collbing_view STATIC src/view_server.cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
target_include_directories(collbing_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(collbing_view PUBLIC Threads::Threads
                                    PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
collbing_target_defaults(collbing_view)
add_executable(collbing src/main.cpp src/batch.cpp src/commands.cpp src/frames.cpp src/watch.cpp
  src/construction/scenario_command.cpp)
target_include_directories(collbing PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(collbing PRIVATE collbing_app collbing_batch collbing_view CLI11::CLI11)
if(TARGET collbing_render)
  target_link_libraries(collbing PRIVATE collbing::render)
  target_compile_definitions(collbing PRIVATE COLLBING_HAVE_RENDER=1)
else()
  target_compile_definitions(collbing PRIVATE COLLBING_HAVE_RENDER=0)
endif()
collbing_target_defaults(collbing)
