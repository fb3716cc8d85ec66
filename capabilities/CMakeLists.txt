# collbing_capabilities: capability interfaces (Box2D-free headers), their implementations on
# the physics World, the agents loader and the compiled-in default configuration.

# The default configs are compiled in from configs/*.xml: one source of truth. Editing either
# file re-runs CMake, which regenerates default_configs.cpp.
set(collbing_env_xml ${PROJECT_SOURCE_DIR}/configs/CollBingEnvironment.xml)
set(collbing_agents_xml ${PROJECT_SOURCE_DIR}/configs/CollBing-Agents.xml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${collbing_env_xml} ${collbing_agents_xml})
file(READ ${collbing_env_xml} COLLBING_DEFAULT_ENVIRONMENT_XML)
file(READ ${collbing_agents_xml} COLLBING_DEFAULT_AGENTS_XML)
configure_file(src/default_configs.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_configs.cpp @ONLY)

add_library(collbing_capabilities STATIC
  src/agents_config.cpp
  src/registry.cpp
  src/simulated.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_configs.cpp)
add_library(collbing::capabilities ALIAS collbing_capabilities)
target_include_directories(collbing_capabilities PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(collbing_capabilities PUBLIC collbing::physics collbing::core
                      PRIVATE collbing::configio)
collbing_target_defaults(collbing_capabilities)
