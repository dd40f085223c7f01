# Builds plugins/collision exactly as a user builds a plugin outside the Stride tree, and loads it into the
# stride-sim and stride-check of the build tree, which are not rebuilt:
#  1. installs the build to a temporary prefix (cmake --install; needs the whole build);
#  2. configures plugins/collision as its own project against that prefix (find_package(stride)), builds it;
#  3. writes a hierarchy that puts the out-of-tree build's plugin directory first (<plugins path>) and
#     includes configs/hrp2_walking.xml; stride-check must find the collision types in that directory and
#     count the self-collision rows; stride-sim runs 1 s of reach_around_obstacle on it (ideal engine) and
#     must report a finite robot-obstacle distance above the margin.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DGENERATOR=... -DSTRIDE_SIM=... -DSTRIDE_CHECK=... -P oot_test.cmake
include(${CMAKE_CURRENT_LIST_DIR}/../support/script_steps.cmake)
require_variables(oot_test.cmake BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR STRIDE_SIM STRIDE_CHECK)
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

# The executables under test exist before anything is built here, and must not change.
foreach(exe ${STRIDE_SIM} ${STRIDE_CHECK})
  if(NOT EXISTS ${exe})
    message(FATAL_ERROR "${exe} does not exist: build stride-sim and stride-check first")
  endif()
  file(TIMESTAMP ${exe} stamp_${exe} "%s")
endforeach()

run("install (needs the whole build)" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
run("configure plugins/collision out of tree" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/plugins/collision -B ${WORK_DIR}/build
    -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
run("build plugins/collision out of tree" ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j 2)
set(plugin_dir ${WORK_DIR}/build/plugins)
if(NOT EXISTS ${plugin_dir}/libstride_collision.so)
  message(FATAL_ERROR "the out-of-tree build wrote no ${plugin_dir}/libstride_collision.so")
endif()

file(WRITE ${WORK_DIR}/walking_oot.xml "<?xml version=\"1.0\"?>
<stride version=\"1\">
  <plugins path=\"${plugin_dir}\"/>
  <include file=\"${SOURCE_DIR}/configs/hrp2_walking.xml\"/>
</stride>
")
run("stride-check --describe" ${STRIDE_CHECK} --describe collision_avoidance ${WORK_DIR}/walking_oot.xml)
if(NOT last_output MATCHES "library stride_collision at ${plugin_dir}/libstride_collision.so")
  message(FATAL_ERROR "collision_avoidance was not loaded from the out-of-tree build:\n${last_output}")
endif()
run("stride-check" ${STRIDE_CHECK} ${WORK_DIR}/walking_oot.xml)
if(NOT last_output MATCHES "self_collision +collision_avoidance +20 rows")
  message(FATAL_ERROR "no self-collision rows in:\n${last_output}")
endif()

file(READ ${SOURCE_DIR}/configs/scenarios/reach_around_obstacle.xml scenario)
string(REPLACE "hierarchy=\"../hrp2_walking.xml\"" "hierarchy=\"${WORK_DIR}/walking_oot.xml\"" scenario "${scenario}")
file(WRITE ${WORK_DIR}/scenario_oot.xml "${scenario}")
run("stride-sim" ${STRIDE_SIM} ${WORK_DIR}/scenario_oot.xml --engine ideal --duration 1 --out ${WORK_DIR}/out --no-plots)
file(READ ${WORK_DIR}/out/summary.json summary)
string(JSON d GET "${summary}" min_obstacle_distance_m)
string(JSON fell GET "${summary}" fell)
if(NOT fell STREQUAL "OFF" OR NOT d GREATER_EQUAL 0.03)
  message(FATAL_ERROR "stride-sim with the out-of-tree plugin: fell = ${fell}, min_obstacle_distance_m = ${d}")
endif()
message(STATUS "min_obstacle_distance_m = ${d}")

foreach(exe ${STRIDE_SIM} ${STRIDE_CHECK})
  file(TIMESTAMP ${exe} now "%s")
  if(NOT now STREQUAL stamp_${exe})
    message(FATAL_ERROR "${exe} changed during the test")
  endif()
endforeach()
