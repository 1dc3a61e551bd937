# Runs one Yosys proof and checks its outcome.
#   cmake -DYOSYS=<yosys> -DSOURCES=<a.v|b.v|...> -DSCRIPT=<proof.ys> -DLOG=<log file>
#         -DEXPECT=pass|fail -DPASS_REGEX=<regex> -DFAIL_REGEX=<regex> -P run_proof.cmake
# Optional -DSUBST=<NAME=path|NAME=path...>: each @NAME@ in the script is replaced by the path
# (the script then reads its own sources; SOURCES may be empty).
# Optional -DVALUES=<NAME=text|NAME=text...>: each @NAME@ in the script is replaced by the text
# (e.g. the properties a script proves).
# Optional -DPRE=<yosys commands> run after reading the sources and before the script
# (e.g. chparam).
# Optional -DPARAMS=<formal_params_<f>mhz.cmake>: the proofs' parameters at one clock, written by
# topo-rtlgen --formal-params from the configuration; included here, each @formal_<name>@ in the
# script and in PRE is replaced by its value, and the sources are read with the macro
# CORE_INST naming the core's generated instantiation include (topo_veto_core_<f>mhz_inst.vh).
# Optional -DMUTATION=<ys file>: a deliberately broken copy made in Yosys's netlist (for a
# hand-written module): the script's line @MUTATION@ becomes `script <file>` (without MUTATION,
# a comment).
# Optional -DABC=<yosys-abc> -DABC_COMMANDS=<cmd|cmd...> (ABC commands, | for ABC's ;): the proof is run by ABC, not by
# Yosys's sat: after the script, which leaves the checker with one output, its bad state
# (props_aiger_top.sv), aiger_lower.ys lowers the design and Yosys writes it as <log>.aig
# (write_aiger -zinit: every register zero at the start); then ABC reads the file and runs
# ABC_COMMANDS (@formal_<name>@ filled in as above), its output appended to the log, and the
# outcome is read from ABC's output alone (ABC exits 0 whatever it found).
# EXPECT=pass: Yosys (and ABC) must exit 0 and the log must match PASS_REGEX.
# EXPECT=fail: (a proof on a deliberately broken copy) Yosys must exit non-zero and its log
# must match FAIL_REGEX, i.e. it failed because the proof found a counterexample, not because
# of a missing file or a syntax error. With ABC: Yosys must exit 0 (the design was written),
# and ABC's output must match FAIL_REGEX (the counterexample).
# PASS_REGEX and FAIL_REGEX may name @formal_<name>@ parameters (e.g. the bound).
cmake_policy(VERSION 3.20)  # script mode: today's rules for @...@ in strings (CMP0053)
foreach(var YOSYS SCRIPT LOG EXPECT PASS_REGEX FAIL_REGEX)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_proof: -D${var}=... is required")
  endif()
endforeach()
set(read_options "")
if(DEFINED PARAMS AND NOT PARAMS STREQUAL "")
  if(NOT EXISTS "${PARAMS}")
    message(FATAL_ERROR "run_proof: parameters ${PARAMS} do not exist (built by topo_formal_inputs)")
  endif()
  include("${PARAMS}")
  foreach(var formal_core formal_bounded_seq formal_decision_seq)
    if(NOT DEFINED ${var})
      message(FATAL_ERROR "run_proof: ${PARAMS} does not set ${var}")
    endif()
  endforeach()
  # The harnesses instantiate the core through its generated include (CORE_INST).
  set(read_options " -DCORE_INST=\"${formal_core}_inst.vh\"")
endif()
# Replaces each @formal_<name>@ in the variable `text_var` by the value PARAMS sets; fails on one
# it does not set.
function(fill_params text_var)
  set(text "${${text_var}}")
  string(REGEX MATCHALL "@formal_[a-z_]+@" used "${text}")
  list(REMOVE_DUPLICATES used)
  foreach(placeholder ${used})
    string(REGEX REPLACE "^@(.*)@$" "\\1" var "${placeholder}")
    if(NOT DEFINED ${var})
      message(FATAL_ERROR "run_proof: ${placeholder} is not set (-DPARAMS=${PARAMS})")
    endif()
    string(REPLACE "${placeholder}" "${${var}}" text "${text}")
  endforeach()
  set(${text_var} "${text}" PARENT_SCOPE)
endfunction()
fill_params(PRE)
fill_params(PASS_REGEX)
fill_params(FAIL_REGEX)
set(with_abc FALSE)
if(DEFINED ABC AND NOT ABC STREQUAL "")
  set(with_abc TRUE)
  if(NOT DEFINED ABC_COMMANDS OR ABC_COMMANDS STREQUAL "")
    message(FATAL_ERROR "run_proof: -DABC=${ABC} without -DABC_COMMANDS=...")
  endif()
  fill_params(ABC_COMMANDS)
  string(REPLACE "|" "; " ABC_COMMANDS "${ABC_COMMANDS}")
endif()
set(commands "")
get_filename_component(rtl_dir "${CMAKE_CURRENT_LIST_DIR}/../../rtl" ABSOLUTE)
string(REPLACE "|" ";" SOURCES "${SOURCES}")
foreach(src ${SOURCES})
  if(NOT EXISTS "${src}")
    message(FATAL_ERROR "run_proof: source ${src} does not exist")
  endif()
  # -I rtl/: the harnesses include the core's generated instantiation (topo_veto_core_*_inst.vh).
  string(APPEND commands "read_verilog -sv -I${rtl_dir}${read_options} ${src}; ")
endforeach()
if(DEFINED PRE AND NOT PRE STREQUAL "")
  string(APPEND commands "${PRE}; ")
endif()
file(READ "${SCRIPT}" script_text)
fill_params(script_text)
if(DEFINED MUTATION AND NOT MUTATION STREQUAL "")
  if(NOT EXISTS "${MUTATION}")
    message(FATAL_ERROR "run_proof: mutation ${MUTATION} does not exist")
  endif()
  if(NOT script_text MATCHES "\n@MUTATION@\n")
    message(FATAL_ERROR "run_proof: ${SCRIPT} has no line @MUTATION@ for ${MUTATION}")
  endif()
  string(REPLACE "\n@MUTATION@\n" "\nscript ${MUTATION}\n" script_text "${script_text}")
else()
  string(REPLACE "\n@MUTATION@\n" "\n# (no mutation: the design as written)\n" script_text
    "${script_text}")
endif()
if(DEFINED VALUES AND NOT VALUES STREQUAL "")
  string(REPLACE "|" ";" VALUES "${VALUES}")
  foreach(item ${VALUES})
    if(NOT item MATCHES "^([A-Z_]+)=(.+)$")
      message(FATAL_ERROR "run_proof: bad VALUES item '${item}' (NAME=text)")
    endif()
    set(name "${CMAKE_MATCH_1}")
    set(text "${CMAKE_MATCH_2}")
    string(FIND "${script_text}" "@${name}@" at)
    if(at LESS 0)
      message(FATAL_ERROR "run_proof: ${SCRIPT} has no @${name}@ (VALUES)")
    endif()
    string(REPLACE "@${name}@" "${text}" script_text "${script_text}")
  endforeach()
endif()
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
foreach(text_var script_text PRE)
  if("${${text_var}}" MATCHES "@[A-Za-z_]+@")
    message(FATAL_ERROR "run_proof: ${SCRIPT} or PRE has a placeholder that neither SUBST nor "
      "PARAMS sets: ${CMAKE_MATCH_0}")
  endif()
endforeach()
file(WRITE "${LOG}.ys" "${script_text}")
string(APPEND commands "script ${LOG}.ys")
set(aiger "${LOG}.aig")
if(with_abc)
  file(REMOVE "${aiger}")
  string(APPEND commands "; script ${CMAKE_CURRENT_LIST_DIR}/aiger_lower.ys; write_aiger -zinit ${aiger}")
endif()
string(TIMESTAMP start "%s")
execute_process(COMMAND ${YOSYS} -l "${LOG}" -q -p "${commands}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(with_abc)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${aiger}")
    message(FATAL_ERROR "run_proof: Yosys did not write the AIGER file for ABC (exit ${rc}); "
      "see ${LOG}\n${out}${err}")
  endif()
  execute_process(COMMAND ${ABC} -c "read_aiger ${aiger}; print_stats; ${ABC_COMMANDS}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE abc_out ERROR_VARIABLE abc_err)
  file(APPEND "${LOG}" "\n-- ABC: ${ABC_COMMANDS}\n${abc_out}${abc_err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "run_proof: ABC failed (exit ${rc}); see ${LOG}\n${abc_out}${abc_err}")
  endif()
endif()
string(TIMESTAMP stop "%s")
math(EXPR seconds "${stop} - ${start}")
file(READ "${LOG}" log)
if(with_abc)
  # ABC exits 0 whatever it found: the outcome is read from its output alone.
  set(log "${abc_out}")
  set(failed TRUE)
  if(log MATCHES "${PASS_REGEX}" AND NOT log MATCHES "${FAIL_REGEX}")
    set(failed FALSE)
  endif()
else()
  set(failed TRUE)
  if(rc EQUAL 0)
    set(failed FALSE)
  endif()
endif()
if(EXPECT STREQUAL "pass")
  if(failed OR NOT log MATCHES "${PASS_REGEX}")
    message(FATAL_ERROR "run_proof: proof FAILED (exit ${rc}); see ${LOG}\n${out}${err}")
  endif()
  message(STATUS "run_proof: proved in ${seconds} s (${SCRIPT}); log ${LOG}")
elseif(EXPECT STREQUAL "fail")
  if(NOT failed)
    message(FATAL_ERROR "run_proof: the proof PASSED on a deliberately broken copy: it cannot "
      "detect this defect; see ${LOG}")
  endif()
  if(NOT log MATCHES "${FAIL_REGEX}")
    message(FATAL_ERROR "run_proof: the proof failed (exit ${rc}) but not with a counterexample "
      "(expected /${FAIL_REGEX}/); see ${LOG}\n${out}${err}")
  endif()
  message(STATUS "run_proof: counterexample found on the broken copy, as it must (${seconds} s)")
else()
  message(FATAL_ERROR "run_proof: EXPECT must be pass or fail, not '${EXPECT}'")
endif()
