# Installs the build to a temporary prefix, builds tests/core/sdk_example out of tree against it with
# find_package(stride) (nothing of the framework is rebuilt), then runs the example's check program,
# which loads the example plugin from an XML file and checks its rows reach the solver.
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -DEXAMPLE_DIR=... -DGENERATOR=... -P sdk_test.cmake
include(${CMAKE_CURRENT_LIST_DIR}/../support/script_steps.cmake)
require_variables(sdk_test.cmake BUILD_DIR WORK_DIR EXAMPLE_DIR)
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

# cmake --install installs every target of the build: it needs the whole build (./stride build), not only
# the targets of the plugins label.
run("install (needs the whole build)" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
if(NOT EXISTS ${prefix}/lib/cmake/stride/strideConfig.cmake)
  message(FATAL_ERROR "no strideConfig.cmake in ${prefix}/lib/cmake/stride")
endif()
# A sanitized framework needs a sanitized program (the sanitizer's runtime must come first).
set(sanitize_flags "")
if(SANITIZE)
  set(sanitize_flags "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
      "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
run("configure example" ${CMAKE_COMMAND} -S ${EXAMPLE_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} ${sanitize_flags})
run("build example" ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j 2)
run("run example" ${WORK_DIR}/build/check_posture ${WORK_DIR}/build/posture.xml)
message(STATUS "${last_output}")
run("count the example's allocations" ${WORK_DIR}/build/check_allocations ${WORK_DIR}/build/posture.xml)
if(NOT last_output MATCHES "200 cycles: [0-9]+ allocations in the first, 0 in the others")
  message(FATAL_ERROR "unexpected check_allocations output: ${last_output}")
endif()
message(STATUS "${last_output}")
# The robots and the shipped hierarchies are installed, and the installed tools load them as they are.
foreach(f share/stride/robots/hrp2/hrp2.robot.xml share/stride/configs/hrp2_walking.xml)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install has no ${f}")
  endif()
endforeach()
file(READ ${WORK_DIR}/build/posture.xml example_xml)
if(NOT example_xml MATCHES "${prefix}/share/stride/robots/hrp2/hrp2.robot.xml")
  message(FATAL_ERROR "the example does not use the installed robot: ${example_xml}")
endif()
run("stride-check installed hierarchy" ${prefix}/bin/stride-check ${prefix}/share/stride/configs/hrp2_walking.xml)
# The installed stride-check sees the same rows.
run("stride-check" ${prefix}/bin/stride-check --json ${WORK_DIR}/build/posture.xml)
if(NOT last_output MATCHES "\"variables\": 36, \"levels\": \\[{\"name\": \"posture\", \"equalities\": 36, \"inequalities\": 0, \"bounds\": 0}\\]")
  message(FATAL_ERROR "unexpected stride-check output: ${last_output}")
endif()
