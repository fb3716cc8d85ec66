# Render tests live in their own executable: a process that loads libOSMesa (and LLVM) takes
# about 95 ms to start, which every ctest entry pays.
find_package(PNG REQUIRED)  # the tests read PNGs back
collbing_add_test_suite(render_tests
  test_frame_recorder.cpp
  test_frames.cpp
  test_png.cpp
  test_renderer.cpp
  test_world_to_pixel.cpp)
# The scenes' legend is the construction application's (apps/src/scene_description.h).
target_link_libraries(render_tests PRIVATE collbing::render collbing::app PNG::PNG)
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/src)
