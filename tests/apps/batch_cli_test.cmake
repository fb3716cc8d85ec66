# The batch commands through the collbing binary. Run with -DCOLLBING=<program> -DSTEP=<step>
# -DWORK=<scratch folder>, from the repository root. Uses configs/experiments/smoke.xml (12 runs of
# 150 turns).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(smoke configs/experiments/smoke.xml)

# run(<expected exit code> <output variable> args...)
function(run expect_rc out_var)
  execute_process(COMMAND ${COLLBING} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL expect_rc)
    message(FATAL_ERROR "collbing ${ARGN}: exit code ${rc}, expected ${expect_rc}\n${out}${err}")
  endif()
  set(${out_var} "${out}${err}" PARENT_SCOPE)
endfunction()

function(expect_in text needle)
  string(FIND "${text}" "${needle}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "output lacks '${needle}':\n${text}")
  endif()
endfunction()

# The lines of a results CSV without the wall_seconds column (the 19th), which varies per run.
function(rows_without_wall path out_var)
  file(STRINGS ${path} lines)
  set(result "")
  string(REPEAT "[^,]*," 18 before_wall)
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^(${before_wall})[^,]*" "\\1" stripped "${line}")
    list(APPEND result "${stripped}")
  endforeach()
  set(${out_var} "${result}" PARENT_SCOPE)
endfunction()

function(expect_same_rows a b)
  rows_without_wall(${a} rows_a)
  rows_without_wall(${b} rows_b)
  list(LENGTH rows_a na)
  list(LENGTH rows_b nb)
  if(NOT na EQUAL nb)
    message(FATAL_ERROR "${a} has ${na} lines, ${b} has ${nb}")
  endif()
  if(NOT rows_a STREQUAL rows_b)
    message(FATAL_ERROR "${a} and ${b} differ (wall_seconds aside)")
  endif()
endfunction()

if(STEP STREQUAL "whole-equals-merged-shards")
  run(0 out batch ${smoke} --out ${WORK}/whole.csv --jobs 2 --progress none)
  expect_in("${out}" "12 rows in")
  run(0 out batch ${smoke} --shard 1/2 --out ${WORK}/s1.csv --jobs 1 --progress lines)
  expect_in("${out}" "shard 1/2: 6 runs")
  run(0 out batch ${smoke} --shard 2/2 --out ${WORK}/s2.csv --jobs 2 --progress lines)
  run(0 out merge ${WORK}/s2.csv ${WORK}/s1.csv -o ${WORK}/merged.csv)
  expect_in("${out}" "12 rows")
  expect_same_rows(${WORK}/whole.csv ${WORK}/merged.csv)
  file(STRINGS ${WORK}/whole.csv lines)
  list(LENGTH lines n)
  if(NOT n EQUAL 13)
    message(FATAL_ERROR "whole.csv has ${n} lines, expected a header and 12 rows")
  endif()
elseif(STEP STREQUAL "resume-adds-missing-rows")
  run(0 out batch ${smoke} --out ${WORK}/whole.csv --progress none)
  # Keep the header and five rows, plus half a line as if the sweep had been killed mid-write.
  file(STRINGS ${WORK}/whole.csv lines)
  list(SUBLIST lines 0 6 kept)
  list(JOIN kept "\n" text)
  file(WRITE ${WORK}/partial.csv "${text}\n0.5,1,3,demircf,defa")
  run(2 out batch ${smoke} --out ${WORK}/partial.csv --progress none)
  expect_in("${out}" "already exists")
  run(0 out batch ${smoke} --out ${WORK}/partial.csv --resume --progress lines)
  expect_in("${out}" "dropping an incomplete last line")
  expect_in("${out}" "12 runs, 5 already in")
  expect_in("${out}" "7 to run")
  expect_same_rows(${WORK}/whole.csv ${WORK}/partial.csv)
  run(0 out batch ${smoke} --out ${WORK}/partial.csv --resume --progress lines)
  expect_in("${out}" "12 already in")
elseif(STEP STREQUAL "summarize-prints-cells")
  run(0 out batch ${smoke} --out ${WORK}/whole.csv --progress none)
  run(0 out summarize ${WORK}/whole.csv --plots ${WORK}/plots)
  expect_in("${out}" "12 runs in 4 cells")
  expect_in("${out}" "allocator  failures  loss  runs  completed")
  if(EXISTS ${WORK}/plots/plots.gp AND EXISTS ${WORK}/plots/summary.dat)
  else()
    message(FATAL_ERROR "summarize --plots wrote no gnuplot script and data:\n${out}")
  endif()
  string(FIND "${out}" "plots skipped" skipped)
  if(skipped EQUAL -1 AND NOT EXISTS ${WORK}/plots/completion-rate.png)
    message(FATAL_ERROR "gnuplot ran but completion-rate.png is missing:\n${out}")
  endif()
  if(skipped EQUAL -1 AND NOT EXISTS ${WORK}/plots/distance.png)
    message(FATAL_ERROR "gnuplot ran but distance.png is missing:\n${out}")
  endif()
  # Both allocators: the ratio columns appear (the smoke runs are too short to complete, so
  # their cells show "-").
  run(0 out batch ${smoke} --allocator demircf,central --out ${WORK}/both.csv --progress none)
  run(0 out summarize ${WORK}/both.csv)
  expect_in("${out}" "24 runs in 8 cells")
  expect_in("${out}" "time / central  distance / central")
elseif(STEP STREQUAL "bad-experiment-file")
  file(WRITE ${WORK}/bad.xml
       "<experiment name=\"bad\">\n  <scenario label=\"default\"/>\n  <loss values=\"0 1.5\"/>\n"
       "  <seeds count=\"3\"/>\n</experiment>\n")
  run(2 out batch ${WORK}/bad.xml --dry-run)
  expect_in("${out}" "bad.xml:3: <loss>: values: '1.5' is not a number in [0, 1]")
  run(2 out batch ${smoke} --shard 3/2 --dry-run)
  expect_in("${out}" "--shard '3/2'")
elseif(STEP STREQUAL "bad-csv")
  set(header
      "loss,failures,seed,allocator,scenario,schedule,completed,turns,sim_seconds,"
      "tasks_achieved,messages_sent,messages_lost,robots_failed,overlaps,overlap_turns,")
  file(WRITE ${WORK}/bad.csv
       ${header} "distance_m,items_done,items_total,wall_seconds,trace_hash,world_hash,"
       "reason\n"
       "0,0,1,demircf,default,,1,3059,305.9,18,18302,0,0,0,0,1234.5,7,7,0.5,166728f383fbc70c,"
       "abf3d9452c191928,\n"
       "0,0,2,demircf,default,,1,3059\n")
  run(2 out summarize ${WORK}/bad.csv)
  expect_in("${out}" "bad.csv:3: expected 22 fields, found 8")
  # A file written before distance_m existed.
  file(WRITE ${WORK}/old.csv
       ${header} "items_done,items_total,wall_seconds,trace_hash,world_hash,reason\n"
       "0,0,1,demircf,default,,1,3059,305.9,18,18302,0,0,0,0,7,7,0.5,166728f383fbc70c,"
       "abf3d9452c191928,\n")
  run(2 out merge ${WORK}/old.csv)
  expect_in("${out}" "old.csv:1: missing column 'distance_m' in the header")
else()
  message(FATAL_ERROR "unknown STEP ${STEP}")
endif()
