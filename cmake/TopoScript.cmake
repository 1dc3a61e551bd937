# Helpers for the project's CMake scripts (cmake -P): include(<source>/cmake/TopoScript.cmake).

# Stops unless every named variable was given with -D.
macro(topo_script_require)
  foreach(topo_required_var ${ARGN})
    if(NOT DEFINED ${topo_required_var})
      message(FATAL_ERROR "-D${topo_required_var}=... is required")
    endif()
  endforeach()
endmacro()

# Runs a command; on a non-zero exit, stops with the command and its output.
function(topo_script_run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}")
  endif()
endfunction()
