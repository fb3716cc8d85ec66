# collbing_configio: the config toolkit every loader uses (goal and role models, the
# environment, agents, cost functions, experiments, results): file reading, list splitting,
# locale-independent number parsing and formatting, and an XML reader over pugixml that reports
# every problem as "file:line: what is wrong". It needs pugixml, so it is not part of DEMiR-CF
# (which needs only the standard library and spdlog) and is built only when a loader needs it.
add_library(collbing_configio STATIC
  src/files.cpp
  src/text.cpp
  src/xml_reader.cpp)
add_library(collbing::configio ALIAS collbing_configio)
set_target_properties(collbing_configio PROPERTIES EXPORT_NAME configio)
target_include_directories(collbing_configio PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# pugixml is public: XmlReader's interface takes pugi::xml_node.
target_link_libraries(collbing_configio PUBLIC collbing::base pugixml::pugixml)
collbing_target_defaults(collbing_configio)
