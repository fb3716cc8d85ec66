# collbing_render: draws plain Scene snapshots into RGBA images off-screen (OSMesa), writes PNG
# frames and joins them into a video with ffmpeg. It sees no simulation state, so drawing a
# frame cannot change a run.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(Threads REQUIRED)

add_library(collbing_render STATIC
  src/frame_recorder.cpp
  src/frames.cpp
  src/osmesa_renderer.cpp
  src/png_writer.cpp
  src/scene_painter.cpp
  src/text.cpp
  src/world_to_pixel.cpp)
add_library(collbing::render ALIAS collbing_render)
target_include_directories(collbing_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Never link OpenGL::GL next to OSMesa: libOSMesa exports the gl* entry points itself, and a
# libGL ahead of it leaves the context without a renderer.
target_link_libraries(collbing_render
  PUBLIC collbing::physics
  PRIVATE PkgConfig::OSMESA PNG::PNG Freetype::Freetype Threads::Threads)
collbing_target_defaults(collbing_render)

# Until the top-level CMakeLists adds bench/, build frame_bench from here (its targets are
# guarded, so a later add_subdirectory(bench) from the top does no harm).
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/bench ${CMAKE_CURRENT_BINARY_DIR}/bench)
endif()
