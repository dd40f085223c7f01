# build/bin/stride-bench-hqp: the HQP solver on the LexLS snapshot test_01.dat and on random hierarchies
# of the paper's size.
set(STRIDE_LEXLS_TEST01 "${PROJECT_SOURCE_DIR}/../shared/data/lexls/test_01.dat")
if(NOT EXISTS ${STRIDE_LEXLS_TEST01} AND EXISTS "${PROJECT_SOURCE_DIR}/../../shared/data/lexls/test_01.dat")
  set(STRIDE_LEXLS_TEST01 "${PROJECT_SOURCE_DIR}/../../shared/data/lexls/test_01.dat")
endif()
add_executable(stride-bench-hqp bench_hqp_solver.cpp)
target_link_libraries(stride-bench-hqp PRIVATE stride_hqp benchmark::benchmark stride_compile_options)
target_compile_definitions(stride-bench-hqp PRIVATE STRIDE_LEXLS_TEST01="${STRIDE_LEXLS_TEST01}"
  STRIDE_HQP_WALKING_CYCLE="${PROJECT_SOURCE_DIR}/tests/hqp/oracle/regressions/walking_hand_t1.635.dat")
