# A robot's own program using the installed collbing package (not this source tree):
#   cmake -S examples/demircf-bus -B build-example -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.20)
project(demircf_bus LANGUAGES CXX)

find_package(collbing 0.1 REQUIRED CONFIG)

add_executable(demircf_bus main.cpp)
# collbing::demircf brings its headers, C++20 and spdlog.
target_link_libraries(demircf_bus PRIVATE collbing::demircf)
