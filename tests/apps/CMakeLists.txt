# Batch experiments (issue 7): sweep expansion and sharding, the CSV, resume, statistics and
# plots as library functions (collbing_batch), and the batch/merge/summarize commands through
# the collbing binary.
collbing_add_test_suite(batch_tests
  batch_sweep_test.cpp
  batch_csv_test.cpp
  batch_stats_test.cpp
  batch_run_test.cpp
)
target_link_libraries(batch_tests PRIVATE collbing_batch)

# Through the program: the smoke sweep whole, as two shards merged, resumed, summarized; bad
# input exits 2 with file:line.
foreach(step whole-equals-merged-shards resume-adds-missing-rows summarize-prints-cells
             bad-experiment-file bad-csv)
  add_test(NAME "batch_cli: ${step}"
           COMMAND ${CMAKE_COMMAND} -DCOLLBING=$<TARGET_FILE:collbing> -DSTEP=${step}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/batch_cli/${step}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/batch_cli_test.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
