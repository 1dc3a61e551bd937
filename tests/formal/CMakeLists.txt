# tests/formal/: formal proofs of the generated RTL with Yosys (SAT and equivalence), at every
# supported clock. Each proof is a CTest test; each also runs on deliberately broken copies of
# the core (written by topo-rtlgen --mutate), where it must find a counterexample (tests named
# *_detects_*), so that it is known to be able to fail.

find_program(YOSYS_BIN yosys REQUIRED)

set(formal_out "${CMAKE_CURRENT_BINARY_DIR}")
# The proofs run at every supported clock (sim/CMakeLists.txt, the one list); the proofs on the
# deliberately broken copies (*_detects_*) at the default board clock only (README.md in this
# folder says why).
set(formal_clocks ${TOPO_SUPPORTED_CLOCKS_MHZ})
set(formal_detects_clock 200)
# The synthesis equivalence (b) costs as much CPU per clock as all the other proofs of a clock
# together (synth_ice40 and the cell models): by default at the default clock only; ON proves
# the synthesized netlist of every clock's core.
option(TOPO_FORMAL_SYNTH_EVERY_CLOCK "tests/formal: the synthesis equivalence at every clock" OFF)
if(NOT formal_detects_clock IN_LIST formal_clocks)
  message(FATAL_ERROR "tests/formal: the broken copies' clock ${formal_detects_clock} MHz is "
    "not a supported clock (${formal_clocks})")
endif()
# A test at the default clock keeps its plain name; at another clock it ends in _<f>mhz.
function(formal_test_name base mhz out_var)
  if(mhz EQUAL formal_detects_clock)
    set(${out_var} "${base}" PARENT_SCOPE)
  else()
    set(${out_var} "${base}_${mhz}mhz" PARENT_SCOPE)
  endif()
endfunction()

# The independent reference, written from tables/ alone.
add_executable(topo-formal-ref gen_decision_ref.cpp)
target_link_libraries(topo-formal-ref PRIVATE topo_core Boost::program_options)
topo_warnings(topo-formal-ref)
topo_tool(topo-formal-ref)

set(formal_ref "${formal_out}/topo_decision_ref.v")
add_custom_command(
  OUTPUT "${formal_ref}"
  COMMAND topo-formal-ref --tables "${TOPO_TABLES_DIR}" --out "${formal_ref}"
  DEPENDS topo-formal-ref
          "${TOPO_TABLES_DIR}/geometry.txt" "${TOPO_TABLES_DIR}/az_bins.txt"
          "${TOPO_TABLES_DIR}/selection.txt"
  COMMENT "Writing the reference decision for the formal proofs from ${TOPO_TABLES_DIR}"
  VERBATIM)

# The proofs' parameters and depths at each clock, written by topo-rtlgen from the
# configuration (hls/gen/formal_params.hpp) as formal_params_<f>mhz.cmake; run_proof.cmake
# includes the file when the proof runs and fills in the scripts' @formal_...@ from it.
set(formal_params "")
foreach(mhz ${formal_clocks})
  list(APPEND formal_params "${formal_out}/formal_params_${mhz}mhz.cmake")
endforeach()
add_custom_command(
  OUTPUT ${formal_params}
  COMMAND topo-rtlgen --formal-params "${formal_out}"
  DEPENDS topo-rtlgen "${CMAKE_SOURCE_DIR}/hls/gen/formal_params.hpp"
          "${CMAKE_SOURCE_DIR}/hls/include/topo_hls/config.hpp"
          "${CMAKE_SOURCE_DIR}/sim/include/topo/timing_contract.hpp"
  COMMENT "Writing the formal proofs' parameters from the configuration"
  VERBATIM)

# Deliberately broken copies of the core, written by topo-rtlgen --mutate (hls/gen/mutate.cpp
# says what each changes), at the clock of the *_detects_* tests.
set(formal_mutants rom_bit hit_gate fail_open veto_hold latency latency_fall)
set(formal_broken "")
foreach(mutant ${formal_mutants})
  set(out "${formal_out}/mutant_${mutant}/topo_veto_core_${formal_detects_clock}mhz.v")
  add_custom_command(
    OUTPUT "${out}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${formal_out}/mutant_${mutant}"
    COMMAND topo-rtlgen --out-dir "${formal_out}/mutant_${mutant}" --mutate ${mutant}
            --clock ${formal_detects_clock}
    DEPENDS topo-rtlgen ${TOPO_RTL_INPUTS}
    COMMENT "Writing a broken copy of the core (mutant ${mutant}) for the formal tests"
    VERBATIM)
  list(APPEND formal_broken "${out}")
endforeach()
add_custom_target(topo_formal_inputs ALL DEPENDS "${formal_ref}" ${formal_params} ${formal_broken})

set(sat_pass "SAT proof finished - no model found: SUCCESS!")
set(sat_fail "SAT proof finished - model found: FAIL!")

# topo_formal_test(NAME <test> SCRIPT <ys> EXPECT pass|fail SOURCES <v...> [PARAMS <cmake>]
#                  [PASS_REGEX r] [FAIL_REGEX r] [PRE yosys-commands] [SUBST N=path|...]
#                  [MUTATION <ys>])
function(topo_formal_test)
  cmake_parse_arguments(arg "" "NAME;SCRIPT;EXPECT;PASS_REGEX;FAIL_REGEX;PRE;SUBST;PARAMS;MUTATION"
    "SOURCES" ${ARGN})
  if(NOT arg_PASS_REGEX)
    set(arg_PASS_REGEX "${sat_pass}")
  endif()
  if(NOT arg_FAIL_REGEX)
    set(arg_FAIL_REGEX "${sat_fail}")
  endif()
  string(REPLACE ";" "|" sources "${arg_SOURCES}")
  set(script "${arg_SCRIPT}")
  if(NOT IS_ABSOLUTE "${script}")
    set(script "${CMAKE_CURRENT_SOURCE_DIR}/${script}")
  endif()
  add_test(NAME ${arg_NAME}
    COMMAND ${CMAKE_COMMAND} -DYOSYS=${YOSYS_BIN} "-DSOURCES=${sources}"
      -DSCRIPT=${script} -DLOG=${formal_out}/${arg_NAME}.log -DPARAMS=${arg_PARAMS}
      -DMUTATION=${arg_MUTATION}
      -DEXPECT=${arg_EXPECT} "-DPRE=${arg_PRE}" "-DSUBST=${arg_SUBST}" "-DPASS_REGEX=${arg_PASS_REGEX}" "-DFAIL_REGEX=${arg_FAIL_REGEX}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_proof.cmake)
  # 30 min: the slowest proof (400 MHz latency) takes minutes of CPU and several times that
  # of wall time on two shared cores under load (docs/measurements.md).
  set_tests_properties(${arg_NAME} PROPERTIES LABELS formal TIMEOUT 1800)
endfunction()

function(broken_core mutant out_var)
  set(${out_var} "${formal_out}/mutant_${mutant}/topo_veto_core_${formal_detects_clock}mhz.v"
    PARENT_SCOPE)
endfunction()

set(miter "${CMAKE_CURRENT_SOURCE_DIR}/decision_miter.v")
set(checker "${CMAKE_CURRENT_SOURCE_DIR}/props_checker.sv")
set(equiv_pass "Equivalence successfully proven!")
set(equiv_fail "Found [0-9]+ unproven \\$equiv cells")

foreach(mhz ${formal_clocks})
  set(core "${CMAKE_SOURCE_DIR}/rtl/topo_veto_core_${mhz}mhz.v")
  set(params "${formal_out}/formal_params_${mhz}mhz.cmake")
  # (a) The decision equals the tables' OR over selected pairs. In a build of another table set
  # (-DTOPO_TABLES_DIR) the core proved is the one generated in the build folder from that set.
  set(decision_core "${core}")
  if(TOPO_OTHER_TABLES)
    set(decision_core "${TOPO_RTL_GENERATED_DIR}/topo_veto_core_${mhz}mhz.v")
  endif()
  formal_test_name(formal_decision_equals_tables ${mhz} name)
  topo_formal_test(NAME ${name} SCRIPT proof_decision.ys.in PARAMS "${params}"
    EXPECT pass PRE "@formal_miter_params@" SOURCES "${decision_core}" "${formal_ref}" "${miter}")

  # (c) Bounded properties of the sequential core (props_checker.sv states them).
  foreach(property veto fail_open latency)
    formal_test_name(formal_bounded_${property} ${mhz} name)
    topo_formal_test(NAME ${name} SCRIPT proof_${property}.ys.in PARAMS "${params}"
      EXPECT pass PRE "@formal_checker_params@" SOURCES "${core}" "${checker}")
  endforeach()

  # (b) The synth_ice40 netlist equals the RTL. The fixture test synthesizes the core, writes
  # the broken netlist (one LUT inverted) and flattens both with the cell models (1-2 min).
  if(NOT mhz EQUAL formal_detects_clock AND NOT TOPO_FORMAL_SYNTH_EVERY_CLOCK)
    continue()
  endif()
  formal_test_name(formal_synth_netlist ${mhz} fixture)
  formal_test_name(formal_synth_equals_rtl ${mhz} name)
  set(netlist "${formal_out}/ice40_netlist_${mhz}mhz.v")
  set(netlist_broken "${formal_out}/ice40_netlist_${mhz}mhz_broken_lut.v")
  add_test(NAME ${fixture}
    COMMAND ${CMAKE_COMMAND} -DYOSYS=${YOSYS_BIN} -DRTL=${core} -DTOP=topo_veto_core_${mhz}mhz
      -DOUT=${netlist} -DBROKEN=${netlist_broken} -P ${CMAKE_CURRENT_SOURCE_DIR}/synth_netlist.cmake)
  set_tests_properties(${fixture} PROPERTIES LABELS formal TIMEOUT 600
    FIXTURES_SETUP formal_netlist_${mhz}mhz)
  topo_formal_test(NAME ${name} SCRIPT proof_synth.ys EXPECT pass PARAMS "${params}"
    SUBST "GOLD=${core}|GATE=${netlist}.il" PASS_REGEX "${equiv_pass}" FAIL_REGEX "${equiv_fail}")
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED formal_netlist_${mhz}mhz)

  if(mhz EQUAL formal_detects_clock)
    # Each proof on the broken copies it must catch.
    foreach(mutant rom_bit hit_gate)
      broken_core(${mutant} broken)
      topo_formal_test(NAME formal_decision_detects_${mutant} SCRIPT proof_decision.ys.in
        PARAMS "${params}" EXPECT fail PRE "@formal_miter_params@"
        SOURCES "${broken}" "${formal_ref}" "${miter}")
    endforeach()
    # property -> a broken copy it must catch
    foreach(pair "veto:veto_hold" "fail_open:fail_open" "latency:latency" "latency:latency_fall")
      string(REPLACE ":" ";" pair "${pair}")
      list(GET pair 0 property)
      list(GET pair 1 mutant)
      broken_core(${mutant} broken)
      topo_formal_test(NAME formal_bounded_${property}_detects_${mutant}
        SCRIPT proof_${property}.ys.in PARAMS "${params}"
        EXPECT fail PRE "@formal_checker_params@" SOURCES "${broken}" "${checker}")
    endforeach()
    topo_formal_test(NAME formal_synth_detects_broken_lut SCRIPT proof_synth.ys EXPECT fail
      PARAMS "${params}" SUBST "GOLD=${core}|GATE=${netlist_broken}.il"
      PASS_REGEX "${equiv_pass}" FAIL_REGEX "${equiv_fail}")
    set_tests_properties(formal_synth_detects_broken_lut PROPERTIES
      FIXTURES_REQUIRED formal_netlist_${mhz}mhz)
  endif()
endforeach()

# --- The board top (rtl/topo_veto_board.v) ---------------------------------------------------
find_program(VERILATOR_BIN verilator REQUIRED)
find_program(IVERILOG_BIN iverilog REQUIRED)
find_program(VVP_BIN vvp REQUIRED)
# The board top with the vendor-neutral DDR input register (rtl/topo_ddr_in.v, behavioural);
# a board's own file list replaces that file with its vendor cell of the same module name
# (the iCE40 example below: board_examples/ice40_hx8k/topo_ddr_in.v, SB_IO).
set(board_sources_common "${CMAKE_SOURCE_DIR}/rtl/topo_veto_board.v"
  "${CMAKE_SOURCE_DIR}/rtl/topo_veto_board_counter.v"
  "${CMAKE_SOURCE_DIR}/rtl/topo_veto_core_200mhz.v")
set(board_sources ${board_sources_common} "${CMAKE_SOURCE_DIR}/rtl/topo_ddr_in.v")
add_test(NAME board_verilator_lint
  COMMAND ${VERILATOR_BIN} --lint-only -Wall -I${CMAKE_SOURCE_DIR}/rtl --top-module topo_veto_board
    ${board_sources})
string(REPLACE ";" " " board_sources_words "${board_sources}")
add_test(NAME board_yosys_read
  COMMAND ${YOSYS_BIN} -q -e ".*" -p "read_verilog -sv ${board_sources_words}; hierarchy -check -top topo_veto_board; proc; check -assert")
string(REPLACE ";" "|" board_smoke_sources "${board_sources};${CMAKE_CURRENT_SOURCE_DIR}/board/board_smoke_tb.v")
add_test(NAME board_smoke
  COMMAND ${CMAKE_COMMAND} -DTABLES_TOOL=$<TARGET_FILE:topo-tables>
    -DAZ_BINS=${TOPO_TABLES_DIR}/az_bins.txt -DIVERILOG=${IVERILOG_BIN} -DVVP=${VVP_BIN}
      -DREGS_INCLUDE_DIR=${CMAKE_SOURCE_DIR}/rtl
    "-DSOURCES=${board_smoke_sources}" -DWORK=${formal_out}/board_smoke
    -P ${CMAKE_CURRENT_SOURCE_DIR}/board/run_board_smoke.cmake)
# The smoke test's DDR checks must be able to fail: with input registers that sample on the
# rising edge only, the short coincidence that only a falling edge samples is missed; with the
# two samples of a cycle swapped, L1 samples 37 apart pair and 35 apart do not.
set(board_smoke_tb "${CMAKE_CURRENT_SOURCE_DIR}/board/board_smoke_tb.v")
foreach(broken "single_edge:FAIL: no veto on a 3.5 ns coincidence that only a falling clock edge samples"
    "swapped_samples:FAIL: veto on L1 samples 92.5 ns apart")
  string(FIND "${broken}" ":" colon)
  string(SUBSTRING "${broken}" 0 ${colon} variant)
  math(EXPR colon "${colon} + 1")
  string(SUBSTRING "${broken}" ${colon} -1 fail_regex)
  string(REPLACE ";" "|" broken_sources
    "${board_sources_common};${CMAKE_CURRENT_SOURCE_DIR}/board/topo_ddr_in_${variant}.v;${board_smoke_tb}")
  add_test(NAME board_smoke_detects_${variant}
    COMMAND ${CMAKE_COMMAND} -DTABLES_TOOL=$<TARGET_FILE:topo-tables>
      -DAZ_BINS=${TOPO_TABLES_DIR}/az_bins.txt -DIVERILOG=${IVERILOG_BIN} -DVVP=${VVP_BIN}
      -DREGS_INCLUDE_DIR=${CMAKE_SOURCE_DIR}/rtl
      "-DSOURCES=${broken_sources}" -DWORK=${formal_out}/board_smoke_${variant}
      -DEXPECT=fail "-DFAIL_REGEX=${fail_regex}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/board/run_board_smoke.cmake)
  set_tests_properties(board_smoke_detects_${variant} PROPERTIES LABELS board)
endforeach()
# The same smoke test on the iCE40 example's DDR input register (SB_IO, PIN_TYPE 6'b000000)
# with Yosys's iCE40 simulation model of SB_IO: the D_IN_0 / D_IN_1 edges and their order.
set(yosys_datdir "")
find_program(YOSYS_CONFIG_BIN yosys-config)
if(YOSYS_CONFIG_BIN)
  execute_process(COMMAND ${YOSYS_CONFIG_BIN} --datdir OUTPUT_VARIABLE yosys_datdir
    OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    set(yosys_datdir "")
  endif()
endif()
if(yosys_datdir STREQUAL "")
  get_filename_component(yosys_bin_dir "${YOSYS_BIN}" DIRECTORY)
  get_filename_component(yosys_datdir "${yosys_bin_dir}/../share/yosys" ABSOLUTE)
endif()
find_file(TOPO_YOSYS_ICE40_CELLS_SIM cells_sim.v PATHS "${yosys_datdir}/ice40" NO_DEFAULT_PATH)
if(TOPO_YOSYS_ICE40_CELLS_SIM)
  string(REPLACE ";" "|" board_smoke_ice40_sources
    "${board_sources_common};${CMAKE_SOURCE_DIR}/rtl/board_examples/ice40_hx8k/topo_ddr_in.v;${TOPO_YOSYS_ICE40_CELLS_SIM};${board_smoke_tb}")
  add_test(NAME board_smoke_ice40_sb_io
    COMMAND ${CMAKE_COMMAND} -DTABLES_TOOL=$<TARGET_FILE:topo-tables>
      -DAZ_BINS=${TOPO_TABLES_DIR}/az_bins.txt -DIVERILOG=${IVERILOG_BIN} -DVVP=${VVP_BIN}
      -DREGS_INCLUDE_DIR=${CMAKE_SOURCE_DIR}/rtl
      "-DSOURCES=${board_smoke_ice40_sources}" -DWORK=${formal_out}/board_smoke_ice40_sb_io
      -DDEFINES=NO_ICE40_DEFAULT_ASSIGNMENTS
      -P ${CMAKE_CURRENT_SOURCE_DIR}/board/run_board_smoke.cmake)
  set_tests_properties(board_smoke_ice40_sb_io PROPERTIES LABELS board)
else()
  message(WARNING "tests/formal: Yosys's ice40/cells_sim.v not found under ${yosys_datdir}: "
    "board_smoke_ice40_sb_io is not run")
endif()
set_tests_properties(board_verilator_lint board_yosys_read board_smoke PROPERTIES LABELS board)

# The counters saturate; and the proof fails on a counter that wraps. The counter
# (rtl/topo_veto_board_counter.v) is written by hand, not by a project tool, so its broken copy
# is made in the proof itself: board/mutate_counter_wrap.ys cuts the saturation flag's next
# state from its logic and ties it to 0 in Yosys's netlist of the counter (failing if the one
# cell it replaces is not found).
set(counter_v "${CMAKE_SOURCE_DIR}/rtl/topo_veto_board_counter.v")
set(tempinduct_pass "Induction step proven: SUCCESS!")
set(tempinduct_fail "SAT temporal induction proof finished - model found for base case: FAIL!")
set(counter_checker "${CMAKE_CURRENT_SOURCE_DIR}/board/counter_checker.v")
topo_formal_test(NAME formal_board_counter_saturates SCRIPT board/proof_counter.ys EXPECT pass
  SOURCES "${counter_v}" "${counter_checker}" PASS_REGEX "${tempinduct_pass}"
  FAIL_REGEX "${tempinduct_fail}")
topo_formal_test(NAME formal_board_counter_detects_counter_wrap SCRIPT board/proof_counter.ys
  EXPECT fail SOURCES "${counter_v}" "${counter_checker}" PASS_REGEX "${tempinduct_pass}"
  FAIL_REGEX "${tempinduct_fail}"
  MUTATION "${CMAKE_CURRENT_SOURCE_DIR}/board/mutate_counter_wrap.ys")

# The iCE40 HX8K example shell places and routes (about 1-2 minutes), with its own DDR input
# register (SB_IO) instead of rtl/topo_ddr_in.v; the script checks that the pcf puts the 40
# trigger lines on I/O pins that are not global-buffer inputs, and that the paths from their
# SB_IOs' falling-edge registers (D_IN_1) into the core are timed as half a period and close.
find_program(NEXTPNR_ICE40_BIN nextpnr-ice40 REQUIRED)
set(board_example "${CMAKE_SOURCE_DIR}/rtl/board_examples/ice40_hx8k")
string(REPLACE ";" "|" board_example_sources
  "${board_sources_common};${board_example}/topo_ddr_in.v;${board_example}/topo_veto_board_ice40_hx8k.v")
add_test(NAME board_example_ice40_pnr
  COMMAND ${CMAKE_COMMAND} -DYOSYS=${YOSYS_BIN} -DNEXTPNR=${NEXTPNR_ICE40_BIN}
    "-DSOURCES=${board_example_sources}" -DPCF=${board_example}/topo_veto_board_ice40_hx8k.pcf
    -DWORK=${formal_out}/board_example -DDDR_LINES=40
    -P ${CMAKE_CURRENT_SOURCE_DIR}/board/run_board_pnr.cmake)
set_tests_properties(board_example_ice40_pnr PROPERTIES LABELS board TIMEOUT 900)

# The order in which ctest -j starts these on a machine without its cost data (a fresh clone,
# as in CI): the longest first, so that the suite does not end with one proof running alone.
# The figures are approximate run times in seconds on two cores, for the order only.
foreach(test_cost formal_bounded_latency_400mhz:180 formal_bounded_fail_open_400mhz:115
        formal_bounded_veto_400mhz:108 formal_bounded_latency:77 formal_synth_netlist:76
        formal_bounded_latency_detects_latency_fall:73 formal_bounded_latency_detects_latency:66
        formal_bounded_veto_detects_veto_hold:56 formal_bounded_fail_open_detects_fail_open:54
        formal_bounded_fail_open:53 formal_bounded_veto_100mhz:52)
  string(REPLACE ":" ";" test_cost "${test_cost}")
  list(GET test_cost 0 test_name)
  list(GET test_cost 1 seconds)
  set_tests_properties(${test_name} PROPERTIES COST ${seconds})
endforeach()
