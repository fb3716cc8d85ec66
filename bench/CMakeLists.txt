# Benchmarks: programs that print timings, not tests.
#
# The top-level CMakeLists does not add this folder yet; render/CMakeLists.txt includes it so
# frame_bench builds. Each target is guarded so adding the folder twice is harmless.

if(TARGET collbing_render AND NOT TARGET frame_bench)
  # Frame cost of the OSMesa renderer: draw, PNG write, first frame, context creation.
  add_executable(frame_bench ${CMAKE_CURRENT_LIST_DIR}/frame_bench.cpp)
  target_link_libraries(frame_bench PRIVATE collbing::render)
  collbing_target_defaults(frame_bench)
endif()
