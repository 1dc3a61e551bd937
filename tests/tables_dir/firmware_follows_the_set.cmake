# cmake -DSOURCE=<project> -DWORK=<scratch dir> -DYOSYS=<yosys> -DYOSYS_ABC=<yosys-abc>
#       -P firmware_follows_the_set.cmake
#
# 1. An altered set: tables/ with one pair removed and one added in bin 19-49.
# 2. A build of the project with -DTOPO_TABLES_DIR=<altered set>: only the generated core and
#    the formal reference (a Debug build without debug information, to compile fast).
# 3. The core generated there differs from the committed one; the decision proof passes on it
#    and fails (a counterexample) on the committed core; rtl/ is unchanged.
include("${CMAKE_CURRENT_LIST_DIR}/../../cmake/TopoScript.cmake")
topo_script_require(SOURCE WORK YOSYS YOSYS_ABC)
set(set_dir "${WORK}/altered_tables")
set(build "${WORK}/build")
set(committed "${SOURCE}/rtl/topo_veto_core_200mhz.v")
file(SHA256 "${committed}" committed_before)

file(REMOVE_RECURSE "${set_dir}")
file(MAKE_DIRECTORY "${set_dir}")
file(COPY "${SOURCE}/tables/geometry.txt" "${SOURCE}/tables/az_bins.txt" DESTINATION "${set_dir}")
file(READ "${SOURCE}/tables/selection.txt" selection)
foreach(edit "19-49     0 : 0, 1, 2=19-49     0 : 0, 1" "19-49     8 : 8=19-49     8 : 1, 8")
  string(REPLACE "=" ";" edit "${edit}")
  list(GET edit 0 from)
  list(GET edit 1 to)
  string(FIND "${selection}" "\n${from}\n" at)
  if(at LESS 0)
    message(FATAL_ERROR "tables/selection.txt has no line '${from}'")
  endif()
  string(REPLACE "\n${from}\n" "\n${to}\n" selection "${selection}")
endforeach()
file(WRITE "${set_dir}/selection.txt" "${selection}")

# Debug without debug information (-O0 alone): the generators compile about a fifth faster.
topo_script_run(${CMAKE_COMMAND} -S "${SOURCE}" -B "${build}" -DTOPO_TABLES_DIR=${set_dir}
    -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0)
topo_script_run(${CMAKE_COMMAND} --build "${build}" --target topo_rtl_generated topo_formal_inputs)

set(generated "${build}/rtl_generated/topo_veto_core_200mhz.v")
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${generated}" "${committed}"
                RESULT_VARIABLE same)
if(same EQUAL 0)
  message(FATAL_ERROR "the core built from the altered set equals the committed one")
endif()

# The miter's parameters and the proof's depth from the configuration, as tests/formal takes
# them: formal_params_200mhz.cmake, written in that build by topo-rtlgen --formal-params.
# The proof is run by ABC's bmc3, with the commands and the outcomes tests/formal uses for
# formal_decision_equals_tables (its CMakeLists.txt: abc_decision, abc_decision_pass, abc_cex).
set(proof_args -DYOSYS=${YOSYS} -DABC=${YOSYS_ABC} -DSCRIPT=${SOURCE}/tests/formal/proof_decision.ys.in
    -DPARAMS=${build}/tests/formal/formal_params_200mhz.cmake
    "-DPRE=@formal_miter_params@"
    "-DABC_COMMANDS=bmc3 -F @formal_decision_seq@|testcex -a"
    "-DPASS_REGEX=No output asserted in @formal_decision_seq@ frames\\."
    "-DFAIL_REGEX=Output 0 of miter \"[^\"]*\" was asserted in frame [0-9]+\\..*Main AIG: The cex is correct\\.")
set(reference "${build}/tests/formal/topo_decision_ref.v")
set(miter "${SOURCE}/tests/formal/decision_miter.v")
set(top "${SOURCE}/tests/formal/decision_aiger_top.sv")
topo_script_run(${CMAKE_COMMAND} ${proof_args} -DEXPECT=pass
    "-DSOURCES=${generated}|${reference}|${miter}|${top}"
    -DLOG=${WORK}/proof_generated.log -P ${SOURCE}/tests/formal/run_proof.cmake)
topo_script_run(${CMAKE_COMMAND} ${proof_args} -DEXPECT=fail
    "-DSOURCES=${committed}|${reference}|${miter}|${top}"
    -DLOG=${WORK}/proof_committed.log -P ${SOURCE}/tests/formal/run_proof.cmake)

file(SHA256 "${committed}" committed_after)
if(NOT committed_before STREQUAL committed_after)
  message(FATAL_ERROR "rtl/ was changed by a build of another table set")
endif()
message(STATUS "the core follows ${set_dir}; rtl/ unchanged")
