# Runs one Yosys proof and checks its outcome.
#   cmake -DYOSYS=<yosys> -DSOURCES=<a.v|b.v|...> -DSCRIPT=<proof.ys> -DLOG=<log file>
#         -DEXPECT=pass|fail -DPASS_REGEX=<regex> -DFAIL_REGEX=<regex> -P run_proof.cmake
# Optional -DSUBST=<NAME=path|NAME=path...>: each @NAME@ in the script is replaced by the path
# (the script then reads its own sources; SOURCES may be empty).
# Optional -DPRE=<yosys commands> run after reading the sources and before the script
# (e.g. chparam).
# EXPECT=pass: Yosys must exit 0 and its log must match PASS_REGEX.
# EXPECT=fail: (a proof on a deliberately broken copy) Yosys must exit non-zero and its log
# must match FAIL_REGEX, i.e. it failed because the proof found a counterexample, not because
# of a missing file or a syntax error.
foreach(var YOSYS SCRIPT LOG EXPECT PASS_REGEX FAIL_REGEX)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_proof: -D${var}=... is required")
  endif()
endforeach()
set(commands "")
get_filename_component(rtl_dir "${CMAKE_CURRENT_LIST_DIR}/../../rtl" ABSOLUTE)
string(REPLACE "|" ";" SOURCES "${SOURCES}")
foreach(src ${SOURCES})
  if(NOT EXISTS "${src}")
    message(FATAL_ERROR "run_proof: source ${src} does not exist")
  endif()
  # -I rtl/: the harnesses include the core's generated instantiation (topo_veto_core_*_inst.vh).
  string(APPEND commands "read_verilog -sv -I${rtl_dir} ${src}; ")
endforeach()
if(DEFINED PRE AND NOT PRE STREQUAL "")
  string(APPEND commands "${PRE}; ")
endif()
file(READ "${SCRIPT}" script_text)
if(DEFINED SUBST AND NOT SUBST STREQUAL "")
  string(REPLACE "|" ";" SUBST "${SUBST}")
  foreach(item ${SUBST})
    if(NOT item MATCHES "^([A-Z_]+)=(.+)$")
      message(FATAL_ERROR "run_proof: bad SUBST item '${item}' (NAME=path)")
    endif()
    if(NOT EXISTS "${CMAKE_MATCH_2}")
      message(FATAL_ERROR "run_proof: ${CMAKE_MATCH_2} (${CMAKE_MATCH_1}) does not exist")
    endif()
    string(REPLACE "@${CMAKE_MATCH_1}@" "${CMAKE_MATCH_2}" script_text "${script_text}")
  endforeach()
endif()
if(script_text MATCHES "@[A-Z_]+@")
  message(FATAL_ERROR "run_proof: ${SCRIPT} has a placeholder that SUBST does not set")
endif()
file(WRITE "${LOG}.ys" "${script_text}")
string(APPEND commands "script ${LOG}.ys")
string(TIMESTAMP start "%s")
execute_process(COMMAND ${YOSYS} -l "${LOG}" -q -p "${commands}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(TIMESTAMP stop "%s")
math(EXPR seconds "${stop} - ${start}")
file(READ "${LOG}" log)
if(EXPECT STREQUAL "pass")
  if(NOT rc EQUAL 0 OR NOT log MATCHES "${PASS_REGEX}")
    message(FATAL_ERROR "run_proof: proof FAILED (exit ${rc}); see ${LOG}\n${out}${err}")
  endif()
  message(STATUS "run_proof: proved in ${seconds} s (${SCRIPT}); log ${LOG}")
elseif(EXPECT STREQUAL "fail")
  if(rc EQUAL 0)
    message(FATAL_ERROR "run_proof: the proof PASSED on a deliberately broken copy: it cannot "
      "detect this defect; see ${LOG}")
  endif()
  if(NOT log MATCHES "${FAIL_REGEX}")
    message(FATAL_ERROR "run_proof: Yosys failed (exit ${rc}) but not with a counterexample "
      "(expected /${FAIL_REGEX}/); see ${LOG}\n${out}${err}")
  endif()
  message(STATUS "run_proof: counterexample found on the broken copy, as it must (${seconds} s)")
else()
  message(FATAL_ERROR "run_proof: EXPECT must be pass or fail, not '${EXPECT}'")
endif()
