# Batch experiments (issue 7): sweep expansion and sharding, the CSV, resume, statistics and
# plots as library functions (collbing_batch), and the batch/merge/summarize commands through
# the collbing binary.
collbing_add_test_suite(batch_tests
  batch_sweep_test.cpp
  batch_csv_test.cpp
  batch_stats_test.cpp
  batch_run_test.cpp
  summary_columns_test.cpp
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
  achieved_relay_run_test.cpp
  allocators_test.cpp
  application_capabilities_test.cpp
  applications_test.cpp
  cost_functions_test.cpp
  generated_runs_test.cpp
  generator_test.cpp
  inbox_test.cpp
  option_values_test.cpp
  oracle_test.cpp
  foraging_test.cpp
  foraging_plans_test.cpp
  plan_binding_test.cpp
  recovery_test.cpp
  robot_stepper_test.cpp
  run_limits_test.cpp
  scenario_test.cpp
  simulation_test.cpp
  threads_test.cpp
  trace_test.cpp
)
target_link_libraries(app_tests PRIVATE collbing::app)
# option_values.h, application.h
target_include_directories(app_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/src
                                               ${PROJECT_SOURCE_DIR}/tests/plans)

# The viewer's server (issue 15): the live feed's controls and pacing, the page and trace
# served, paths outside them refused.
collbing_add_test_suite(view_tests view_server_test.cpp)
target_link_libraries(view_tests PRIVATE collbing_view PkgConfig::HTTPLIB)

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
collbing_cli_test("a run that cannot progress ends early naming the blocks and robots" 1
                  "no progress for 500 turns .*robots that can move them: ac1 idle, ac2 idle, b1 idle"
                  run --agents tests/apps/data/no-ac-prod-agents.xml --stall-turns 500)
collbing_cli_test("the summary prints as one JSON object" 0
                  "^\\{\"completed\":true,\"turns\":[0-9]+,\"sim_seconds\"" run --json)
collbing_cli_test("malformed environment XML exits 2 with file and line" 2
                  "tests/apps/data/malformed-environment.xml:4: malformed XML"
                  run --env tests/apps/data/malformed-environment.xml)
collbing_cli_test("an unknown cost function exits 2 with file and line" 2
                  "tests/apps/data/unknown-cost.xml:3: unknown cost function 'TeleportCost'"
                  run --costs tests/apps/data/unknown-cost.xml)
collbing_cli_test("an agents file naming another application's capability exits 2 with its line" 2
                  "tests/apps/data/unknown-capability-agents.xml:7: <capability>: unknown capability 'Gripper' \\(known: Sonar, "
                  run --agents tests/apps/data/unknown-capability-agents.xml)
collbing_cli_test("validate --list shows the application's capabilities with descriptions" 0
                  "^  HeavyGripper: a gripper holding ore$" validate --app foraging --list)
collbing_cli_test("validate --list shows the application's own cost functions" 0
                  "^  DistanceViaNestCost: " validate --app foraging --list)
collbing_cli_test("an unknown agent in --fail exits 2 naming the agents file" 2
                  "--fail: no agent called 'ghost' in <built-in CollBing-Agents.xml>"
                  run --fail ghost@10)
collbing_cli_test("a malformed --fail exits 2" 2 "expected NAME@TURN" run --fail ac1)
collbing_cli_test("an unsound scenario request exits 2 saying why" 2
                  "A and C blocks need at least one ACAgent"
                  scenario --team 2,0,2 --out ${CMAKE_CURRENT_BINARY_DIR}/unsound-scenario)
collbing_cli_test("a missing file exits 2 naming it" 2 "nope.xml: cannot" run --env nope.xml)
# Hostile numbers: refused with file:line (or the option's name) and exit 2, never a crash.
collbing_cli_test("an arena of 1e308 m exits 2 with file and line" 2
                  "tests/apps/data/huge-arena.xml:4: <arena>: attribute 'width' = 1e\\+308 must be in \\[1, 10000\\]"
                  run --env tests/apps/data/huge-arena.xml)
collbing_cli_test("a negative seed exits 2" 2 "--seed: '-1' is not a seed" run --seed -1)
collbing_cli_test("a seed above 2^64 - 1 exits 2" 2 "--seed: '18446744073709551616' is not a seed"
                  run --seed 18446744073709551616)
collbing_cli_test("a loss rate that is not a number exits 2" 2
                  "--loss: 'nan' is not a number in \\[0, 1\\]" run --loss nan)
collbing_cli_test("a radio range that is not a number exits 2" 2
                  "--range: 'nan' is not a number in \\[0, 1e\\+06\\]" run --range nan)
collbing_cli_test("a turn limit that is not a whole number exits 2" 2
                  "--max-turns: '1e3' is not a whole number in \\[1, 100000000\\]"
                  run --max-turns 1e3)
collbing_cli_test("batch refuses a radio range that is not a number" 2
                  "--range: 'nan' is not a number in \\[0, 1e\\+06\\]"
                  batch --range nan --seeds 1 --out batch-range-nan.csv)
collbing_cli_test("a failure turn beyond 12 digits exits 2" 2
                  "--fail 'ac1@1234567890123': the turn must be a whole number"
                  run --fail ac1@1234567890123)
collbing_cli_test("validate accepts the shipped configuration" 0 "scenario OK" validate)
# Goals that cannot feed their plans: refused at load with file:line.
collbing_cli_test("validate refuses a goal lacking a parameter its plan reads" 2
                  "tests/apps/data/goals-push-without-y.xml:23: goal 'Push-object-A' has no parameter 'y'"
                  validate --goals tests/apps/data/goals-push-without-y.xml)
collbing_cli_test("run refuses a goal parameter whose type cannot feed its plan" 2
                  "tests/apps/data/goals-text-coordinate.xml:40: parameter 'x' of goal 'Push-object-B' has type 'text', but its plan reads a number"
                  run --goals tests/apps/data/goals-text-coordinate.xml)
collbing_cli_test("run refuses a leaf goal no plan achieves" 2
                  "tests/apps/data/goals-leaf-without-plan.xml:55: no plan achieves leaf goal 'Spot-object-C' \\(plans: Load-scenario, Find-object-A, .*, Replace-object-C\\)"
                  run --goals tests/apps/data/goals-leaf-without-plan.xml)
collbing_cli_test("validate summarizes goal and role model files" 0 "goal model"
                  validate configs/CollBingGoals.xml configs/CollBingRoles.xml)
collbing_cli_test("a frame directory that cannot be created exits 2" 2 "cannot create the directory"
                  run --frames /proc/collbing-frames --max-turns 5)
add_test(NAME "collbing_cli: the same seed gives the same completion turn and trace hash"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/same_seed.sh $<TARGET_FILE:collbing>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME "collbing_cli: a generated scenario is written the same way twice, loads and completes"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenario_cli.sh $<TARGET_FILE:collbing>
                 ${CMAKE_CURRENT_BINARY_DIR}/scenario_cli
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
# Watching runs (issue 15): the trace's viewer records, --serve leaving the run unchanged, real
# videos checked with ffprobe.
add_test(NAME "collbing_cli: the trace holds the viewer's records (schema 2)"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/trace_schema.sh $<TARGET_FILE:collbing>
                 ${CMAKE_CURRENT_BINARY_DIR}/trace_schema
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
collbing_cli_test("view of a missing trace exits 2 naming it" 2
                  "nope.jsonl: cannot read the trace" view nope.jsonl --port 0)
collbing_cli_test("--progress prints the turn, blocks placed and rate" 0
                  "turn [0-9]+  blocks placed 7/7  [0-9]+ turns/s" run --progress)
collbing_cli_test("summarize reads a results file written with the former blocks_placed columns" 0
                  "^1080 runs in 36 cells" summarize docs/experiments/seed-design/results.csv)
collbing_cli_test("--progress of a foraging run counts the items delivered" 0
                  "turn [0-9]+  items delivered 7/7  [0-9]+ turns/s" run --app foraging --progress)
add_test(NAME "collbing_cli: serving a run to the browser does not change it"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/serve_same.sh $<TARGET_FILE:collbing>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
if(TARGET collbing_render)
  add_test(NAME "collbing_cli: --video makes an MP4 and a GIF that ffprobe reads back"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/video.sh $<TARGET_FILE:collbing>
                   ${CMAKE_CURRENT_BINARY_DIR}/video
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("collbing_cli: --video makes an MP4 and a GIF that ffprobe reads back"
                       PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The allocators come from their registry: validate --list shows them, --allocator checks them.
collbing_cli_test("validate --list shows the central allocator as the baseline" 0
                  "^  central: .*\\(the baseline\\)$" validate --list)
collbing_cli_test("an unknown allocator exits with the registered names" 2
                  "--allocator: greedy not in \\{demircf,central" run --allocator greedy)
# The applications come from their registry: validate --list shows them, --app checks them.
collbing_cli_test("validate --list shows the construction application as the default" 0
                  "^  construction \\(default\\): object construction" validate --list)
collbing_cli_test("an unknown application exits with the registered names" 2
                  "--app: swarm not in \\{construction,foraging\\}" run --app swarm)
collbing_cli_test("batch refuses an unknown application with the registered names" 2
                  "--app: swarm not in \\{construction,foraging\\}" batch --app swarm --dry-run)
collbing_cli_test("tree prints the named application's built-in goal model" 0
                  "Construct-objects" tree --app construction)
collbing_cli_test("validate checks the scenario of the named application" 0
                  "^scenario OK: 6 agents, 7 blocks" validate --app construction)
collbing_cli_test("CBBA completes the default scenario" 0 "Tower complete" run --allocator cbba)
collbing_cli_test("CBBA completes with half the messages lost and a robot failing" 0
                  "Tower complete" run --allocator cbba --loss 0.5 --fail ac1@300)
