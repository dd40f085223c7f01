# stride_sim_host: scenarios, the ode and ideal engines, the host loop; stride-sim.
if(NOT TARGET stride_core OR NOT TARGET stride_geometry)
  message(STATUS "sim/host: needs framework/core and framework/geometry; skipped")
  return()
endif()
find_package(tinyxml2 REQUIRED CONFIG)
find_package(spdlog REQUIRED CONFIG)

# stride_sim_scenario: what reads the scenario file and the command line's changes to it (--push, --set,
# --perturb), an object library of its own so that the readers' fuzz targets (tests/fuzz) build without ODE
# or the engines. Its objects are part of stride_sim_host.
add_library(stride_sim_scenario OBJECT src/scenario.cpp src/overrides.cpp src/obstacles.cpp)
target_include_directories(stride_sim_scenario PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  # stride/sim/ode_geometry.hpp (SimGeometry, header only) without linking the ODE world
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../ode/include>)
target_link_libraries(stride_sim_scenario
  PUBLIC stride_core stride_geometry Eigen3::Eigen
  PRIVATE stride_compile_options tinyxml2::tinyxml2)

if(NOT TARGET stride_sim_ode OR NOT TARGET stride_model)
  message(STATUS "sim/host: the host needs sim/ode and framework/model; only the scenario reader is built")
  return()
endif()

# The figures are drawn by a Python interpreter that imports matplotlib (Debian's /usr/bin/python3 first).
set(STRIDE_SIM_PYTHON "" CACHE FILEPATH "Python interpreter with matplotlib for stride-sim's figures")
if(NOT STRIDE_SIM_PYTHON)
  find_program(_stride_sim_py_path NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(_stride_sim_py_any NAMES python3)
  foreach(candidate IN ITEMS ${_stride_sim_py_path} ${_stride_sim_py_any})
    if(candidate AND NOT STRIDE_SIM_PYTHON)
      execute_process(COMMAND ${candidate} -c "import matplotlib, numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
      if(rc EQUAL 0)
        set(STRIDE_SIM_PYTHON ${candidate} CACHE FILEPATH "Python interpreter with matplotlib for stride-sim's figures" FORCE)
      endif()
    endif()
  endforeach()
endif()
if(STRIDE_SIM_PYTHON)
  message(STATUS "sim/host: figures with ${STRIDE_SIM_PYTHON}")
else()
  message(STATUS "sim/host: no Python interpreter imports matplotlib; stride-sim writes no figures")
endif()

add_library(stride_sim_host SHARED
  $<TARGET_OBJECTS:stride_sim_scenario>
  src/impact.cpp
  src/ideal_engine.cpp
  src/ode_engine.cpp
  src/perturbed_urdf.cpp
  src/recovery.cpp
  src/support.cpp
  src/timeline.cpp
  src/host_setup.cpp
  src/measure.cpp
  src/host_columns.cpp
  src/run_log.cpp
  src/support_tracker.cpp
  src/footstep_plan.cpp
  src/recovery_tracker.cpp
  src/hand_tracker.cpp
  src/fall_detector.cpp
  src/cycle_stats.cpp
  src/drift.cpp
  src/obstacle_tracker.cpp
  src/contact_mismatch.cpp
  src/host_trackers.cpp
  src/summary_json.cpp
  src/vector_mirrors.cpp
  src/hierarchy_switch.cpp
  src/live_reloader.cpp
  src/run_reloads.cpp
  src/host.cpp
  src/session.cpp)
add_library(stride::sim_host ALIAS stride_sim_host)
# A live run's cycle boundary (RunOptions::live); the session's server is sim/live's (stride-sim --live).
target_sources(stride_sim_host PRIVATE src/live_pacer.cpp src/live_apply.cpp src/live_record.cpp src/live_describe.cpp
               src/live_control.cpp)
target_link_libraries(stride_sim_host PRIVATE stride_sim_live_channel)
target_include_directories(stride_sim_host PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stride_sim_host
  PUBLIC stride_core stride_model stride_sim_ode Eigen3::Eigen
  PRIVATE stride_log stride_geometry stride_compile_options tinyxml2::tinyxml2 spdlog::spdlog)
# The figures read log.stlog with the package's stride.log: only a build with the Python package draws them.
if(STRIDE_PYTHON_PACKAGE_DIR)
  set(_stride_sim_plot_script ${CMAKE_CURRENT_SOURCE_DIR}/plots/plot_run.py)
else()
  set(_stride_sim_plot_script "")
endif()
target_compile_definitions(stride_sim_host PRIVATE
  STRIDE_SIM_PYTHON="${STRIDE_SIM_PYTHON}"
  STRIDE_SIM_PLOT_SCRIPT="${_stride_sim_plot_script}"
  STRIDE_SIM_PYTHON_PACKAGE_DIR="${STRIDE_PYTHON_PACKAGE_DIR}")
install(TARGETS stride_sim_host EXPORT strideTargets)
install(DIRECTORY include/stride DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_executable(stride-sim tools/stride_sim.cpp tools/live_session.cpp)
target_link_libraries(stride-sim PRIVATE stride_sim_host stride_compile_options spdlog::spdlog)
if(TARGET stride_sim_live)
  target_link_libraries(stride-sim PRIVATE stride_sim_live)
  # The live page's files: the viewer's bundle in this build (--viewer DIR for another).
  target_compile_definitions(stride-sim PRIVATE STRIDE_SIM_LIVE=1 STRIDE_VIEWER_DIR="${PROJECT_BINARY_DIR}/viewer")
endif()
install(TARGETS stride-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
