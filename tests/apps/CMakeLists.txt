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
