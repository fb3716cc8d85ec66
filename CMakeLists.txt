cmake_minimum_required(VERSION 3.20)
project(collbing VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "DEMiR-CF multi-robot cooperation on a Box2D simulator")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CollbingTarget)

option(COLLBING_BUILD_TESTS "Build the doctest suites" ${PROJECT_IS_TOP_LEVEL})
option(COLLBING_BUILD_ORGANIZATION "Build the GMoDS/OMACS organization layer" ON)
option(COLLBING_BUILD_SIMULATOR "Build physics, capabilities, plans and apps (needs Box2D)" ON)
if(COLLBING_BUILD_SIMULATOR AND NOT COLLBING_BUILD_ORGANIZATION)
  message(FATAL_ERROR "COLLBING_BUILD_SIMULATOR needs COLLBING_BUILD_ORGANIZATION")
endif()

# core needs only the standard library and spdlog.
find_package(spdlog 1.10 REQUIRED CONFIG)
find_package(pugixml 1.11 REQUIRED CONFIG)

add_subdirectory(core)
if(COLLBING_BUILD_ORGANIZATION)
  add_subdirectory(organization)
endif()
if(COLLBING_BUILD_SIMULATOR)
  find_package(box2d 2.4 REQUIRED CONFIG)
  find_package(CLI11 2.1 REQUIRED CONFIG)
  find_package(nlohmann_json 3.10 REQUIRED CONFIG)
  add_subdirectory(physics)
  add_subdirectory(capabilities)
  add_subdirectory(plans)
  add_subdirectory(apps)
endif()

if(COLLBING_BUILD_TESTS)
  find_package(doctest 2.4 REQUIRED CONFIG)
  include(CTest)
  include(doctest)
  add_subdirectory(tests)
endif()
