# stride-bench-ode_step: one dWorldStep of the HRP-2 world (standing on both feet / in free flight).
if(NOT TARGET stride_sim_ode)
  return()
endif()
find_package(spdlog REQUIRED)
add_executable(stride-bench-ode_step bench_ode_step.cpp)
target_link_libraries(stride-bench-ode_step PRIVATE stride_sim_ode stride_compile_options benchmark::benchmark spdlog::spdlog)
target_compile_definitions(stride-bench-ode_step PRIVATE STRIDE_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf")
# The half-sitting posture and the paths come from the ODE tests' support header.
target_include_directories(stride-bench-ode_step PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim)
target_compile_definitions(stride-bench-ode_step PRIVATE STRIDE_SIM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/sim/data")
