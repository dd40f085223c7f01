# HQP solver tests (label hqp): closed forms, KKT certificates on random hierarchies, hot start, limits,
# invalid input, the LexLS snapshot test_01.dat, and allocation-freedom of solve().
# The data lives beside the repository (../shared); from a git worktree one level deeper, ../../shared.
set(STRIDE_LEXLS_TEST01 "${PROJECT_SOURCE_DIR}/../shared/data/lexls/test_01.dat")
if(NOT EXISTS ${STRIDE_LEXLS_TEST01} AND EXISTS "${PROJECT_SOURCE_DIR}/../../shared/data/lexls/test_01.dat")
  set(STRIDE_LEXLS_TEST01 "${PROJECT_SOURCE_DIR}/../../shared/data/lexls/test_01.dat")
endif()

add_executable(test_hqp_solver
  test_closed_form.cpp test_kkt_random.cpp test_hot_start_limits.cpp test_invalid_input.cpp test_lexls_test01.cpp
  test_walking_regressions.cpp test_incremental_vs_fresh.cpp test_last_level_blocks.cpp test_degenerate.cpp
  test_nnls.cpp test_parametric_start.cpp)
target_link_libraries(test_hqp_solver PRIVATE stride_hqp GTest::gtest GTest::gtest_main stride_compile_options)
# The first-order test's non-negative least squares is the solver's own (framework/hqp/src), tested directly.
target_include_directories(test_hqp_solver PRIVATE ${PROJECT_SOURCE_DIR}/framework/hqp/src)
target_compile_definitions(test_hqp_solver PRIVATE STRIDE_LEXLS_TEST01="${STRIDE_LEXLS_TEST01}"
  STRIDE_HQP_REGRESSIONS="${PROJECT_SOURCE_DIR}/tests/hqp/oracle/regressions"
  STRIDE_HQP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_hqp_solver PROPERTIES LABELS hqp)

# Separate program: it links the malloc-family interposer of tests/support to count allocations made anywhere.
add_executable(test_hqp_solver_allocation test_no_allocation.cpp)
target_link_libraries(test_hqp_solver_allocation PRIVATE stride_hqp stride_testing GTest::gtest
  stride_compile_options)
target_compile_definitions(test_hqp_solver_allocation PRIVATE STRIDE_LEXLS_TEST01="${STRIDE_LEXLS_TEST01}")
add_test(NAME hqp.solver.NoAllocationInSolve COMMAND test_hqp_solver_allocation)
set_tests_properties(hqp.solver.NoAllocationInSolve PROPERTIES LABELS hqp)
