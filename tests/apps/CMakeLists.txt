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

# The application: cost functions, the scenario loader, the mission oracle, failure specs and
# whole runs through the library.
collbing_add_test_suite(app_tests
  allocators_test.cpp
  cost_functions_test.cpp
  oracle_test.cpp
  scenario_test.cpp
  simulation_test.cpp
  trace_test.cpp
)
target_link_libraries(app_tests PRIVATE collbing::app)

# Golden completion times: tests/golden/completion_times.csv, checked exactly.
collbing_add_test_suite(golden_tests golden_test.cpp)
target_link_libraries(golden_tests PRIVATE collbing::app)

# Scenarios through the real program: exit codes, messages, determinism.
function(collbing_cli_test name expected_exit regex)
  add_test(NAME "collbing_cli: ${name}"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh ${expected_exit} "${regex}"
                   $<TARGET_FILE:collbing> ${ARGN}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()
collbing_cli_test("the default scenario completes" 0 "Tower complete" run)
collbing_cli_test("half the messages lost still completes" 0 "Tower complete" run --loss 0.5)
collbing_cli_test("an ACAgent failing at turn 300 still completes" 0 "robots failed:   1"
                  run --fail ac1@300)
collbing_cli_test("a robot failing and recovering still completes" 0 "Tower complete"
                  run --fail b1@400-900)
collbing_cli_test("failing every BAgent ends early saying B blocks cannot be pushed" 1
                  "B blocks cannot be pushed: no living robot has BProd"
                  run --fail b1@100 --fail b2@100)
collbing_cli_test("the summary prints as one JSON object" 0
                  "^\\{\"completed\":true,\"turns\":[0-9]+,\"sim_seconds\"" run --json)
collbing_cli_test("malformed environment XML exits 2 with file and line" 2
                  "tests/apps/data/malformed-environment.xml:4: malformed XML"
                  run --env tests/apps/data/malformed-environment.xml)
collbing_cli_test("an unknown cost function exits 2 with file and line" 2
                  "tests/apps/data/unknown-cost.xml:3: unknown cost function 'TeleportCost'"
                  run --costs tests/apps/data/unknown-cost.xml)
collbing_cli_test("an unknown agent in --fail exits 2 naming the agents file" 2
                  "--fail: no agent called 'ghost' in <built-in CollBing-Agents.xml>"
                  run --fail ghost@10)
collbing_cli_test("a malformed --fail exits 2" 2 "expected NAME@TURN" run --fail ac1)
collbing_cli_test("a missing file exits 2 naming it" 2 "nope.xml: cannot" run --env nope.xml)
collbing_cli_test("validate accepts the shipped configuration" 0 "scenario OK" validate)
collbing_cli_test("validate summarizes goal and role model files" 0 "goal model"
                  validate configs/CollBingGoals.xml configs/CollBingRoles.xml)
collbing_cli_test("a frame directory that cannot be created exits 2" 2 "cannot create the directory"
                  run --frames /proc/collbing-frames --max-turns 5)
add_test(NAME "collbing_cli: the same seed gives the same completion turn and trace hash"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/same_seed.sh $<TARGET_FILE:collbing>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME "collbing_cli: frames do not change the run"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/frames_same.sh $<TARGET_FILE:collbing>
                 ${CMAKE_CURRENT_BINARY_DIR}/frames_same
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
if(EXISTS ${PROJECT_SOURCE_DIR}/../shared/reference/agenttool-samples/TicTacToeGoalModel.goal)
  collbing_cli_test("validate reads agentTool III goal and role files" 0
                    "agentTool goal diagram .TicTacToe Goal Model.: 3 goals"
                    validate ../shared/reference/agenttool-samples/TicTacToeGoalModel.goal
                    ../shared/reference/agenttool-samples/TicTacToeRoleModel.role)
endif()
add_test(NAME "collbing_cli: the trace records every kind of event and each agent gets a log"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/trace_and_logs.sh $<TARGET_FILE:collbing>
                 ${CMAKE_CURRENT_BINARY_DIR}/trace_and_logs
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The allocators come from their registry: validate --list shows them, --allocator checks them.
collbing_cli_test("validate --list shows the central allocator as the baseline" 0
                  "^  central: .*\\(the baseline\\)$" validate --list)
collbing_cli_test("an unknown allocator exits with the registered names" 2
                  "--allocator: greedy not in \\{demircf,central" run --allocator greedy)
collbing_cli_test("CBBA completes the default scenario" 0 "Tower complete" run --allocator cbba)
collbing_cli_test("CBBA completes with half the messages lost and a robot failing" 0
                  "Tower complete" run --allocator cbba --loss 0.5 --fail ac1@300)
