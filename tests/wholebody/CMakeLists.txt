# Whole-body term tests (label controller): every row of stride_wholebody_rows on the HRP-2 model at random
# states, against closed forms (RNEA, forward dynamics, CoP of the wrench) and central finite differences.
set(lexls_test01 "${PROJECT_SOURCE_DIR}/../shared/data/lexls/test_01.dat")
if(NOT EXISTS ${lexls_test01} AND EXISTS "${PROJECT_SOURCE_DIR}/../../shared/data/lexls/test_01.dat")
  set(lexls_test01 "${PROJECT_SOURCE_DIR}/../../shared/data/lexls/test_01.dat")
endif()
set(wholebody_test_definitions
  STRIDE_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf"
  STRIDE_LEXLS_TEST01="${lexls_test01}")

add_executable(test_wholebody_rows
  contact_test.cpp
  dynamics_rows_test.cpp
  kinematic_rows_test.cpp
  support.cpp
  joint_rows_test.cpp
  snapshot_test.cpp)
target_link_libraries(test_wholebody_rows PRIVATE stride_wholebody_rows GTest::gtest_main stride_compile_options)
target_compile_definitions(test_wholebody_rows PRIVATE ${wholebody_test_definitions})
gtest_discover_tests(test_wholebody_rows PROPERTIES LABELS controller DISCOVERY_TIMEOUT 30)

# The same sources compiled with Eigen's run-time malloc check, to prove every term is allocation-free.
file(GLOB wholebody_sources ${PROJECT_SOURCE_DIR}/plugins/wholebody/src/*.cpp)
add_executable(test_wholebody_allocation allocation_test.cpp support.cpp ${wholebody_sources})
target_include_directories(test_wholebody_allocation PRIVATE ${PROJECT_SOURCE_DIR}/plugins/wholebody/include)
target_link_libraries(test_wholebody_allocation PRIVATE stride_model GTest::gtest_main stride_compile_options)
target_compile_definitions(test_wholebody_allocation PRIVATE ${wholebody_test_definitions} EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(test_wholebody_allocation PRIVATE "SHELL:-include ${CMAKE_CURRENT_SOURCE_DIR}/eigen_checks.hpp")
gtest_discover_tests(test_wholebody_allocation PROPERTIES LABELS controller DISCOVERY_TIMEOUT 30)
