# Runs gaze_follow through stride-sim and checks the run with check_gaze_follow.py.
#   -DSTRIDE_SIM=<exe> -DPYTHON=<exe> -DSCENARIO=<xml> -DCHECK=<py> -DOUT=<dir> -DENGINE=ode|ideal
#   -DDURATION=<s> -DREACHABLE="t;..." -DBEHIND="t;..."
execute_process(COMMAND ${STRIDE_SIM} ${SCENARIO} --out ${OUT} --no-plots --log-csv --engine ${ENGINE} --duration ${DURATION}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "stride-sim exited with ${rc}")
endif()
execute_process(COMMAND ${PYTHON} ${CHECK} ${OUT} ${SCENARIO} --reachable ${REACHABLE} --behind ${BEHIND}
  --max-step-turn 0.3
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gaze_follow checks failed (${OUT}/gaze_metrics.json)")
endif()
