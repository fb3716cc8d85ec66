# Benchmarks: programs that print timings, not tests.
#
# The top-level CMakeLists adds this folder before render/, and render/CMakeLists.txt adds it
# again (for frame_bench, whose renderer target exists only then). Every target is guarded, so
# each is defined once, by whichever pass first can.

if(TARGET collbing_render AND NOT TARGET frame_bench)
  # Frame cost of the OSMesa renderer: draw, PNG write, first frame, context creation.
  add_executable(frame_bench ${CMAKE_CURRENT_LIST_DIR}/frame_bench.cpp)
  # The legend is the construction application's (apps/src/scene_description.h). collbing::app
  # is defined after this folder; link names resolve at generation time.
  target_link_libraries(frame_bench PRIVATE collbing::render collbing::app)
  target_include_directories(frame_bench PRIVATE ${PROJECT_SOURCE_DIR}/apps/src)
  collbing_target_defaults(frame_bench)
endif()

# The wander benchmark against ARGoS (issue 9): a library (for a later `collbing bench wander`)
# and a program that prints the table.
if(TARGET collbing::physics AND NOT TARGET wander_bench)
  find_package(nlohmann_json 3.10 REQUIRED CONFIG)
  add_library(collbing_bench_wander STATIC ${CMAKE_CURRENT_LIST_DIR}/wander.cpp)
  add_library(collbing::bench_wander ALIAS collbing_bench_wander)
  target_include_directories(collbing_bench_wander PUBLIC ${CMAKE_CURRENT_LIST_DIR})
  target_link_libraries(collbing_bench_wander
    PUBLIC collbing::physics
    PRIVATE nlohmann_json::nlohmann_json)
  collbing_target_defaults(collbing_bench_wander)

  add_executable(wander_bench ${CMAKE_CURRENT_LIST_DIR}/wander_main.cpp)
  target_link_libraries(wander_bench PRIVATE collbing_bench_wander nlohmann_json::nlohmann_json)
  collbing_target_defaults(wander_bench)

  # The benchmark's determinism as a test (the only bench entry ctest runs; about 80 ms): two
  # fresh worlds of 40 robots give the same hash after 400 ticks, and it is the hash the code
  # gave with the foot-bot's proximity reading (issue 18). 400 ticks, because over the first 200
  # the generic sensor's exp(-d) made the same turns (hash 1140c27a4d6d3551 either way); after
  # 400 the generic sensor gives e12ab0071b3d797c. A deliberate change of simulation results
  # must update it. The top-level include(CTest) comes after this folder, hence enable_testing()
  # here.
  if(COLLBING_BUILD_TESTS)
    enable_testing()
    add_test(NAME "wander_bench: the same seed gives the same world hash"
             COMMAND wander_bench --robots 40 --ticks 400 --runs 2 --expect-hash 1a38949474ce326b)
  endif()
endif()

# Google Benchmark micro-benchmarks of DEMiR-CF, the radio and GMoDS (issue 8). Built, not run
# by ctest: build-*/bench/micro_bench [--benchmark_filter=...].
if(TARGET collbing::capabilities AND TARGET collbing::organization AND NOT TARGET micro_bench)
  find_package(benchmark REQUIRED)
  add_executable(micro_bench
    ${CMAKE_CURRENT_LIST_DIR}/micro_core.cpp
    ${CMAKE_CURRENT_LIST_DIR}/micro_radio.cpp
    ${CMAKE_CURRENT_LIST_DIR}/micro_goals.cpp)
  target_link_libraries(micro_bench PRIVATE
    collbing::core collbing::capabilities collbing::organization
    benchmark::benchmark benchmark::benchmark_main)
  # DPTSS, auctions and consistency are private modules of core: reach their headers as
  # tests/core does.
  target_include_directories(micro_bench PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
  collbing_target_defaults(micro_bench)
endif()

# Scale benchmark of the full mission (issue 8): 6/60/600 robots, per-phase split, bare-World
# replay of the same motions, JSON and a table. collbing::app is defined after this folder
# (apps/ comes later in the top-level CMakeLists); link names resolve at generation time.
if(TARGET collbing::plans AND NOT TARGET mission_bench)
  find_package(nlohmann_json 3.10 REQUIRED CONFIG)
  add_executable(mission_bench ${CMAKE_CURRENT_LIST_DIR}/mission_bench.cpp)
  target_link_libraries(mission_bench PRIVATE collbing::app nlohmann_json::nlohmann_json)
  collbing_target_defaults(mission_bench)
  # The benchmark as CI runs it (about 0.5 s): two sizes in children of their own, two runs
  # each, the table and the targets printed; exit 1 when the runs of a size end in different
  # trace or world hashes. The full table is docs/performance.md's command. No memory limit
  # here: sanitizer builds reserve terabytes of address space for their shadow memory.
  if(COLLBING_BUILD_TESTS)
    enable_testing()
    add_test(NAME "mission_bench: two runs of a size end in the same hashes"
             COMMAND mission_bench --robots 6 --robots 12 --range 5 --turns 100 --runs 2
                     --mem-limit-gib 0)
  endif()
endif()
