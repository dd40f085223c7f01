# Whole-body term tests (label controller): every row of stride_wholebody_rows on the HRP-2 model at random
# states, against closed forms (RNEA, forward dynamics, CoP of the wrench) and central finite differences.
set(lexls_test01 "${PROJECT_SOURCE_DIR}/../shared/data/lexls/test_01.dat")
if(NOT EXISTS ${lexls_test01} AND EXISTS "${PROJECT_SOURCE_DIR}/../../shared/data/lexls/test_01.dat")
  set(lexls_test01 "${PROJECT_SOURCE_DIR}/../../shared/data/lexls/test_01.dat")
endif()
set(wholebody_test_definitions
  STRIDE_LEXLS_TEST01="${lexls_test01}")

add_executable(test_wholebody_rows
  test_contact.cpp
  test_dynamics_rows.cpp
  test_kinematic_rows.cpp
  support.cpp
  test_joint_rows.cpp
  test_snapshot.cpp
  test_torque_guard.cpp)
target_link_libraries(test_wholebody_rows PRIVATE stride_wholebody_rows stride_test_hrp2 GTest::gtest_main
  stride_compile_options)
target_compile_definitions(test_wholebody_rows PRIVATE ${wholebody_test_definitions})
gtest_discover_tests(test_wholebody_rows PROPERTIES LABELS controller DISCOVERY_TIMEOUT 30)

# The same sources compiled with Eigen's run-time malloc check, to prove every term is allocation-free.
file(GLOB wholebody_sources ${PROJECT_SOURCE_DIR}/plugins/wholebody/src/*.cpp)
add_executable(test_wholebody_allocation test_allocation.cpp support.cpp ${wholebody_sources})
target_include_directories(test_wholebody_allocation PRIVATE ${PROJECT_SOURCE_DIR}/plugins/wholebody/include)
target_link_libraries(test_wholebody_allocation PRIVATE stride_model stride_test_hrp2 GTest::gtest_main
  stride_compile_options)
target_compile_definitions(test_wholebody_allocation PRIVATE ${wholebody_test_definitions} EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(test_wholebody_allocation PRIVATE "SHELL:-include ${CMAKE_CURRENT_SOURCE_DIR}/eigen_checks.hpp")
gtest_discover_tests(test_wholebody_allocation PROPERTIES LABELS controller DISCOVERY_TIMEOUT 30)

# Plugin tests (label plugins): every type of stride_wholebody loaded from XML through the Controller, rows
# against the row library, the standing hierarchy configs/hrp2_stand.xml (eq. 1, 2, 8, forward dynamics, closed
# loop on an ideal integrator), allocation-free cycles, the safety limits (velocity bounds, the torque guard).
if(TARGET stride_wholebody AND TARGET stride_core)
  set(wholebody_fixture_dir ${CMAKE_CURRENT_BINARY_DIR}/plugins)
  stride_add_plugin(stride_wholebody_fixtures SOURCES plugins/fixtures.cpp
    LINK stride::plugin_interfaces OUTPUT_DIRECTORY ${wholebody_fixture_dir} NO_INSTALL)
  set(wholebody_plugin_definitions
    STRIDE_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots"
    STRIDE_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs"
    STRIDE_WHOLEBODY_PLUGIN_DIR="$<TARGET_FILE_DIR:stride_wholebody>"
    STRIDE_WHOLEBODY_FIXTURE_DIR="${wholebody_fixture_dir}"
    STRIDE_CHECK_EXE="$<TARGET_FILE:stride-check>")
  add_library(wholebody_plugin_test_support STATIC plugin_support.cpp)
  target_link_libraries(wholebody_plugin_test_support PUBLIC stride_core stride_wholebody_rows stride_test_hrp2
    GTest::gtest PRIVATE stride_test_scratch stride_compile_options)
  target_compile_definitions(wholebody_plugin_test_support PUBLIC ${wholebody_plugin_definitions})
  foreach(t plugin_terms plugin_standing plugin_allocation plugin_safety contact_fault)
    add_executable(test_wholebody_${t} test_${t}.cpp)
    target_link_libraries(test_wholebody_${t} PRIVATE wholebody_plugin_test_support GTest::gtest_main
      stride_compile_options)
    add_dependencies(test_wholebody_${t} stride_wholebody stride_wholebody_fixtures stride-check)
    if(t STREQUAL "plugin_allocation")
      target_link_libraries(test_wholebody_${t} PRIVATE stride_testing)
    endif()
    set(prefix "")
    if(t STREQUAL "contact_fault")
      set(prefix TEST_PREFIX "wholebody_fault.")  # `ctest -R fault` selects every fault test
    endif()
    gtest_discover_tests(test_wholebody_${t} ${prefix} PROPERTIES LABELS plugins DISCOVERY_TIMEOUT 60)
  endforeach()
endif()
