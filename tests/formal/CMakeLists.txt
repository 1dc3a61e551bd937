# tests/formal/: formal proofs of the generated RTL with Yosys (SAT and equivalence). Each proof
# is a CTest test; each also runs on deliberately broken copies of the core, where it must find
# a counterexample (tests named *_detects_*), so that it is known to be able to fail.

find_program(YOSYS_BIN yosys REQUIRED)

set(formal_core "${CMAKE_SOURCE_DIR}/rtl/topo_veto_core_200mhz.v")
set(formal_out "${CMAKE_CURRENT_BINARY_DIR}")

# The independent reference, written from tables/ alone.
add_executable(topo-formal-ref gen_decision_ref.cpp)
target_link_libraries(topo-formal-ref PRIVATE topo_core Boost::program_options)
topo_warnings(topo-formal-ref)

set(formal_ref "${formal_out}/topo_decision_ref.v")
add_custom_command(
  OUTPUT "${formal_ref}"
  COMMAND topo-formal-ref --tables "${TOPO_TABLES_DIR}" --out "${formal_ref}"
  DEPENDS topo-formal-ref
          "${TOPO_TABLES_DIR}/geometry.txt" "${TOPO_TABLES_DIR}/az_bins.txt"
          "${TOPO_TABLES_DIR}/selection.txt"
  COMMENT "Writing the reference decision for the formal proofs from ${TOPO_TABLES_DIR}"
  VERBATIM)

# Deliberately broken copies of the core (break_core.cmake lists what each variant changes).
set(formal_variants rom_bit hit_gate fail_open veto_hold latency latency_fall)
set(formal_broken "")
foreach(variant ${formal_variants})
  set(out "${formal_out}/broken_${variant}/topo_veto_core_200mhz.v")
  add_custom_command(
    OUTPUT "${out}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${formal_out}/broken_${variant}"
    COMMAND ${CMAKE_COMMAND} -DSRC=${formal_core} -DOUT=${out} -DVARIANT=${variant}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/break_core.cmake"
    DEPENDS "${formal_core}" "${CMAKE_CURRENT_SOURCE_DIR}/break_core.cmake"
    COMMENT "Writing a broken copy of the core (${variant}) for the formal tests"
    VERBATIM)
  list(APPEND formal_broken "${out}")
endforeach()
add_custom_target(topo_formal_inputs ALL DEPENDS "${formal_ref}" ${formal_broken})

set(sat_pass "SAT proof finished - no model found: SUCCESS!")
set(sat_fail "SAT proof finished - model found: FAIL!")

# topo_formal_test(NAME <test> SCRIPT <ys> EXPECT pass|fail SOURCES <v...>
#                  [PASS_REGEX r] [FAIL_REGEX r] [PRE yosys-commands] [SUBST N=path|...])
function(topo_formal_test)
  cmake_parse_arguments(arg "" "NAME;SCRIPT;EXPECT;PASS_REGEX;FAIL_REGEX;PRE;SUBST" "SOURCES" ${ARGN})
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
      -DSCRIPT=${script} -DLOG=${formal_out}/${arg_NAME}.log
      -DEXPECT=${arg_EXPECT} "-DPRE=${arg_PRE}" "-DSUBST=${arg_SUBST}" "-DPASS_REGEX=${arg_PASS_REGEX}" "-DFAIL_REGEX=${arg_FAIL_REGEX}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_proof.cmake)
  set_tests_properties(${arg_NAME} PROPERTIES LABELS formal TIMEOUT 900)
endfunction()

function(broken_core variant out_var)
  set(${out_var} "${formal_out}/broken_${variant}/topo_veto_core_200mhz.v" PARENT_SCOPE)
endfunction()

# (a) The decision equals the tables' OR over selected pairs (the tests are below, after the
# pipeline figures they need). In a build of another table set (-DTOPO_TABLES_DIR) the core
# proved is the one generated in the build folder from that set.
set(formal_decision_core "${formal_core}")
if(TOPO_OTHER_TABLES)
  set(formal_decision_core "${TOPO_RTL_GENERATED_DIR}/topo_veto_core_200mhz.v")
endif()

# (c) Bounded properties of the sequential core (props_checker.v states them). Its parameters
# come from the header lines of the generated core (written by topo-rtlgen from config.hpp),
# never typed in here: the trigger path's figures in samples from the Sampling line (the lines
# are sampled on both clock edges), the veto hold from the Timing line, the pipeline from the
# Pipeline line. The front latency of the checker is the core's own (ports to edge detector),
# not the Pipeline line's, which counts the DDR input register outside the core too.
file(READ "${formal_core}" formal_core_text)
if(NOT formal_core_text MATCHES
   "// Timing \\(sim/TIMING.md\\): window [0-9]+, busy [0-9]+, coincidence \\+-[0-9]+, veto hold ([0-9]+) cycles")
  message(FATAL_ERROR "tests/formal: timing line not found in ${formal_core}")
endif()
set(formal_hold ${CMAKE_MATCH_1})
if(NOT formal_core_text MATCHES
   "// Sampling: trigger lines on both clock edges, ([0-9]+) samples per cycle; window ([0-9]+), busy [0-9]+, coincidence \\+-([0-9]+) samples; core front latency ([0-9]+) cycles")
  message(FATAL_ERROR "tests/formal: sampling line not found in ${formal_core}")
endif()
set(formal_samples_per_cycle ${CMAKE_MATCH_1})
set(formal_window ${CMAKE_MATCH_2})
set(formal_coinc ${CMAKE_MATCH_3})
set(formal_core_front ${CMAKE_MATCH_4})
# props_checker.v and decision_miter.v take the core's ports as two samples a step.
if(NOT formal_samples_per_cycle EQUAL 2)
  message(FATAL_ERROR "tests/formal: the checkers take 2 samples per cycle, the core "
    "${formal_core} has ${formal_samples_per_cycle}")
endif()
if(NOT formal_core_text MATCHES
   "// Pipeline: front latency [0-9]+, decision stages ([0-9]+), table control stages ([0-9]+), max delay ([0-9]+) cycles")
  message(FATAL_ERROR "tests/formal: pipeline line not found in ${formal_core}")
endif()
set(formal_stages ${CMAKE_MATCH_1})
set(formal_table_stages ${CMAKE_MATCH_2})
set(formal_max_delay ${CMAKE_MATCH_3})
set(set_params "chparam -set CORE_FRONT ${formal_core_front} -set WINDOW ${formal_window} -set COINC ${formal_coinc} -set HOLD ${formal_hold} -set MAX_DELAY ${formal_max_delay} -set STAGES ${formal_stages} -set TABLE_STAGES ${formal_table_stages} props_checker")
# The miter's control history: a decision shown at step t used the controls presented at
# t - (decision stages + table control stages) and the az_stale shown at t - decision stages.
math(EXPR formal_ctl_lag "${formal_stages} + ${formal_table_stages}")
set(miter_params "chparam -set CTL_LAG ${formal_ctl_lag} -set STALE_LAG ${formal_stages} decision_miter")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${formal_core}")

# The proofs' depths, from the pipeline: the decision proof runs until the decision on the
# outputs depends only on steps of the run (the control history); the bounded proofs until the
# latest decision of a pair whose earlier L1 rises in the first step (step 0), with the largest
# delay and edge distance. That rise is latest in the falling-edge sample (raw sample 1; one in
# sample 0 is decided no later); with delay MAX_DELAY it is edge sample
# e = 2 (CORE_FRONT + MAX_DELAY) + 1, the later edge is e + COINC, its window completes at step
# floor((e + COINC + WINDOW - 1) / 2) = CORE_FRONT + MAX_DELAY + floor((COINC + WINDOW) / 2),
# the decision is on the outputs STAGES + 1 steps after that, and sat counts steps from 1:
#   N = CORE_FRONT + MAX_DELAY + floor((COINC + WINDOW) / 2) + STAGES + 2  (COINC and WINDOW
#   in samples).
math(EXPR formal_decision_seq "${formal_ctl_lag} + 1")
math(EXPR formal_decision_skip "${formal_ctl_lag}")
# The table control's later stages (all but the input register and the two compare stages) load
# while tc_later is set and tc_recent, one bit per stage, remembers a change: all set after a reset.
math(EXPR formal_refresh_all "(1 << (${formal_table_stages} - 3)) - 1")
math(EXPR formal_bounded_seq
  "${formal_core_front} + ${formal_max_delay} + (${formal_coinc} + ${formal_window}) / 2 + ${formal_stages} + 2")
foreach(proof decision veto fail_open latency)
  configure_file(proof_${proof}.ys.in "${formal_out}/proof_${proof}.ys" @ONLY)
endforeach()

set(miter "${CMAKE_CURRENT_SOURCE_DIR}/decision_miter.v")
topo_formal_test(NAME formal_decision_equals_tables SCRIPT "${formal_out}/proof_decision.ys"
  EXPECT pass PRE "${miter_params}" SOURCES "${formal_decision_core}" "${formal_ref}" "${miter}")
foreach(variant rom_bit hit_gate)
  broken_core(${variant} broken)
  topo_formal_test(NAME formal_decision_detects_${variant} SCRIPT "${formal_out}/proof_decision.ys"
    EXPECT fail PRE "${miter_params}" SOURCES "${broken}" "${formal_ref}" "${miter}")
endforeach()

set(checker "${CMAKE_CURRENT_SOURCE_DIR}/props_checker.v")
foreach(property veto fail_open latency)
  topo_formal_test(NAME formal_bounded_${property} SCRIPT "${formal_out}/proof_${property}.ys"
    EXPECT pass PRE "${set_params}" SOURCES "${formal_core}" "${checker}")
endforeach()
# property -> a broken copy it must catch
foreach(pair "veto:veto_hold" "fail_open:fail_open" "latency:latency" "latency:latency_fall")
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 property)
  list(GET pair 1 variant)
  broken_core(${variant} broken)
  topo_formal_test(NAME formal_bounded_${property}_detects_${variant}
    SCRIPT "${formal_out}/proof_${property}.ys"
    EXPECT fail PRE "${set_params}" SOURCES "${broken}" "${checker}")
endforeach()

# (b) The synth_ice40 netlist equals the RTL. The fixture test synthesizes the core, writes the
# broken netlist (one LUT inverted) and flattens both with the cell models (about 1-2 min).
set(netlist "${formal_out}/ice40_netlist.v")
set(netlist_broken "${formal_out}/ice40_netlist_broken_lut.v")
add_test(NAME formal_synth_netlist
  COMMAND ${CMAKE_COMMAND} -DYOSYS=${YOSYS_BIN} -DRTL=${formal_core} -DTOP=topo_veto_core_200mhz
    -DOUT=${netlist} -DBROKEN=${netlist_broken} -P ${CMAKE_CURRENT_SOURCE_DIR}/synth_netlist.cmake)
set_tests_properties(formal_synth_netlist PROPERTIES LABELS formal TIMEOUT 600
  FIXTURES_SETUP formal_netlist)
set(equiv_pass "Equivalence successfully proven!")
set(equiv_fail "Found [0-9]+ unproven \\$equiv cells")
topo_formal_test(NAME formal_synth_equals_rtl SCRIPT proof_synth.ys EXPECT pass
  SUBST "GOLD=${formal_core}|GATE=${netlist}.il" PASS_REGEX "${equiv_pass}" FAIL_REGEX "${equiv_fail}")
topo_formal_test(NAME formal_synth_detects_broken_lut SCRIPT proof_synth.ys EXPECT fail
  SUBST "GOLD=${formal_core}|GATE=${netlist_broken}.il" PASS_REGEX "${equiv_pass}"
  FAIL_REGEX "${equiv_fail}")
set_tests_properties(formal_synth_equals_rtl formal_synth_detects_broken_lut PROPERTIES
  FIXTURES_REQUIRED formal_netlist)

# --- The board top (rtl/topo_veto_board.v) ---------------------------------------------------
find_program(VERILATOR_BIN verilator REQUIRED)
find_program(IVERILOG_BIN iverilog REQUIRED)
find_program(VVP_BIN vvp REQUIRED)
# The board top with the vendor-neutral DDR input register (rtl/topo_ddr_in.v, behavioural);
# a board's own file list replaces that file with its vendor cell of the same module name
# (the iCE40 example below: board_examples/ice40_hx8k/topo_ddr_in.v, SB_IO).
set(board_sources_common "${CMAKE_SOURCE_DIR}/rtl/topo_veto_board.v"
  "${CMAKE_SOURCE_DIR}/rtl/topo_veto_board_counter.v" "${formal_core}")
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

# The counters saturate; and the proof fails on a counter that wraps.
set(counter_v "${CMAKE_SOURCE_DIR}/rtl/topo_veto_board_counter.v")
set(counter_broken "${formal_out}/broken_counter_wrap/topo_veto_board_counter.v")
add_custom_command(
  OUTPUT "${counter_broken}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${formal_out}/broken_counter_wrap"
  COMMAND ${CMAKE_COMMAND} -DSRC=${counter_v} -DOUT=${counter_broken} -DVARIANT=counter_wrap
          -P "${CMAKE_CURRENT_SOURCE_DIR}/break_core.cmake"
  DEPENDS "${counter_v}" "${CMAKE_CURRENT_SOURCE_DIR}/break_core.cmake"
  COMMENT "Writing a broken copy of the board counter (wraps) for the formal tests"
  VERBATIM)
add_custom_target(topo_formal_board_inputs ALL DEPENDS "${counter_broken}")
set(tempinduct_pass "Induction step proven: SUCCESS!")
set(tempinduct_fail "SAT temporal induction proof finished - model found for base case: FAIL!")
set(counter_checker "${CMAKE_CURRENT_SOURCE_DIR}/board/counter_checker.v")
topo_formal_test(NAME formal_board_counter_saturates SCRIPT board/proof_counter.ys EXPECT pass
  SOURCES "${counter_v}" "${counter_checker}" PASS_REGEX "${tempinduct_pass}"
  FAIL_REGEX "${tempinduct_fail}")
topo_formal_test(NAME formal_board_counter_detects_counter_wrap SCRIPT board/proof_counter.ys
  EXPECT fail SOURCES "${counter_broken}" "${counter_checker}" PASS_REGEX "${tempinduct_pass}"
  FAIL_REGEX "${tempinduct_fail}")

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
