# stride-log against the CSV writer: a stride-sim run with --log-csv writes log.csv from the same samples as
# log.stlog; `stride-log csv` must give the same text byte for byte. Then columns, info, a time slice and
# a column selection, and a usage error.
#   -DSTRIDE_SIM=<exe> -DSTRIDE_LOG=<exe> -DSCENARIO=<xml> -DOUT=<dir>
function(run expected_rc)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expected_rc)
    list(JOIN ARGN " " command)
    message(FATAL_ERROR "${command}: exit ${rc}, expected ${expected_rc}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()
function(expect_match text regex what)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "${what}: expected to match '${regex}', got:\n${text}")
  endif()
endfunction()

file(REMOVE_RECURSE ${OUT})
run(0 ${STRIDE_SIM} ${SCENARIO} --engine ideal --duration 1.2 --no-plots --log-csv --out ${OUT})

# The whole log as CSV: the same bytes as the run's own CSV.
run(0 ${STRIDE_LOG} csv ${OUT}/log.stlog -o ${OUT}/converted.csv)
file(SHA256 ${OUT}/log.csv expected)
file(SHA256 ${OUT}/converted.csv got)
if(NOT expected STREQUAL got)
  message(FATAL_ERROR "stride-log csv differs from the run's log.csv (diff ${OUT}/log.csv ${OUT}/converted.csv)")
endif()
message(STATUS "ok: stride-log csv == log.csv")

# info: the run's metadata, rows and time span.
run(0 ${STRIDE_LOG} info ${OUT}/log.stlog)
expect_match("${out}" "scenario +walk_in_place" "info")
expect_match("${out}" "engine +ideal" "info")
expect_match("${out}" " 240 rows in [0-9]+ chunks" "info")
expect_match("${out}" "time 0.000000 .. 1.195000 s" "info")
if(out MATCHES "incomplete")
  message(FATAL_ERROR "info: a finished run's log reported incomplete:\n${out}")
endif()

# columns: what each column is, as log_columns.csv says.
run(0 ${STRIDE_LOG} columns ${OUT}/log.stlog "com*")
expect_match("${out}" "^column\tquantity\tunit\tformat\twall_clock\ncom_x\tcom\tm\tgeneral\t0\n" "columns com*")
run(0 ${STRIDE_LOG} columns ${OUT}/log.stlog ms_solve)
expect_match("${out}" "ms_solve\tms\tms\tfixed\t1" "columns ms_solve")

# A time and column slice: time first, the selected columns, the rows in [0.5, 0.6] s, as the CSV has them.
run(0 ${STRIDE_LOG} csv ${OUT}/log.stlog --columns com_x,status --from 0.5 --to 0.6)
string(REGEX REPLACE "\n$" "" sliced "${out}")
string(REPLACE "\n" ";" sliced "${sliced}")
list(LENGTH sliced n)
if(NOT n EQUAL 22)  # header + 21 cycles, 0.500 .. 0.600 s at 5 ms
  message(FATAL_ERROR "csv --from 0.5 --to 0.6: ${n} lines, expected 22:\n${out}")
endif()
list(GET sliced 0 head)
if(NOT head STREQUAL "time,com_x,status")
  message(FATAL_ERROR "csv --columns com_x,status: header '${head}'")
endif()
file(STRINGS ${OUT}/log.csv full)
list(GET full 0 header)
string(REPLACE "," ";" header "${header}")
list(FIND header com_x icom)
list(FIND header status istatus)
list(GET full 101 row)  # cycle 100: t = 0.5 s
string(REPLACE "," ";" row "${row}")
list(GET row 0 t)
list(GET row ${icom} com)
list(GET row ${istatus} status)
list(GET sliced 1 first)
if(NOT first STREQUAL "${t},${com},${status}")
  message(FATAL_ERROR "csv slice: first row '${first}', log.csv has '${t},${com},${status}'")
endif()

# --exact: every number with 17 digits, the double itself (the run's time 0.005 s is not 0.005 exactly).
run(0 ${STRIDE_LOG} csv ${OUT}/log.stlog --columns time --to 0.005 --exact)
if(NOT out STREQUAL "time\n0\n0.0050000000000000001\n")
  message(FATAL_ERROR "csv --exact: got\n${out}")
endif()

# slice: a smaller log with the same rows.
run(0 ${STRIDE_LOG} slice ${OUT}/log.stlog -o ${OUT}/sliced.stlog --columns "q_*" --from 1.0)
run(0 ${STRIDE_LOG} info ${OUT}/sliced.stlog)
expect_match("${out}" " 40 rows in" "info of the slice")
expect_match("${out}" "sliced_from" "info of the slice")
run(0 ${STRIDE_LOG} csv ${OUT}/sliced.stlog)
string(REGEX MATCH "^[^\n]*" head "${out}")
expect_match("${head}" "^time,q_base_x,q_base_y,q_base_z,q_base_qx," "slice header")

# Usage errors name what is wrong.
run(2 ${STRIDE_LOG} csv ${OUT}/log.stlog --columns nothing_like_this)
expect_match("${err}" "'nothing_like_this' matches no column" "a pattern that matches nothing")
run(2 ${STRIDE_LOG} csv ${OUT}/log.stlog --from soon)
expect_match("${err}" "--from: 'soon' is not a time" "a bad time")
run(1 ${STRIDE_LOG} info ${OUT}/log.csv)
expect_match("${err}" "not a Stride log" "a CSV file given as a log")
message(STATUS "ok: stride-log info, columns, csv slices, slice and its errors")
