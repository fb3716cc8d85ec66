# doctest's main is compiled once, here; every suite links it.
add_library(collbing_test_main STATIC test_main.cpp)
target_link_libraries(collbing_test_main PUBLIC doctest::doctest)
collbing_target_defaults(collbing_test_main)

# collbing_add_test_suite(<name> <sources...>): one executable per module; every TEST_CASE
# becomes its own ctest entry, named "<name>: <test case>".
function(collbing_add_test_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE collbing_test_main)
  collbing_target_defaults(${name})
  # A test case whose filter matches nothing (a ';' in its name splits it in two) would run
  # zero cases and pass: such a run fails instead.
  doctest_discover_tests(${name} TEST_PREFIX "${name}: "
                         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                         PROPERTIES FAIL_REGULAR_EXPRESSION "test cases: 0 ")
endfunction()

foreach(module core organization physics capabilities plans render apps browser)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    if(module STREQUAL "render" AND NOT TARGET collbing_render)
      continue()
    endif()
    if(module STREQUAL "core" OR (module STREQUAL "organization" AND COLLBING_BUILD_ORGANIZATION)
       OR COLLBING_BUILD_SIMULATOR)
      add_subdirectory(${module})
    endif()
  endif()
endforeach()
