# libFuzzer targets, one per loader (docs/fuzzing.md). Built only with
# -DCOLLBING_BUILD_FUZZERS=ON and clang; tools/run-fuzzers.sh builds and runs them.
set(collbing_fuzzers
  environment    # physics::parseEnvironment
  agents         # caps::parseAgents, then checkAgainstEnvironment
  cost_functions # app::parseCostMapping
  goal_model     # org::parseGoalModel (<goalModel> and agentTool <GoalDiagram>), then a GoalTree
  role_model     # org::parseRoleModel (<roleModel> and agentTool <RoleDiagram>)
  experiment     # app::parseExperiment
  batch_csv      # app::parseCsv
  command_line   # app::parseFailure and the numeric option checks
)
foreach(name ${collbing_fuzzers})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE collbing_batch collbing_app)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/apps/src)
  collbing_target_defaults(fuzz_${name})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzzers)
foreach(name ${collbing_fuzzers})
  add_dependencies(fuzzers fuzz_${name})
endforeach()
