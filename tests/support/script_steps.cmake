# Steps shared by the ctest scripts that install the build and build against it (cmake -P scripts).
#   require_variables(<script> <VAR>...)  fails naming the script and the first variable that is not set
#   run(<what> <command>...)               runs a command; fails with its output, or sets last_output
include_guard(GLOBAL)

function(require_variables script)
  foreach(v ${ARGN})
    if(NOT DEFINED ${v})
      message(FATAL_ERROR "${script}: ${v} is not set")
    endif()
  endforeach()
endfunction()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
