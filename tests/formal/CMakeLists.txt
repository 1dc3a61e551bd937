# tests/formal/: formal proofs of the generated RTL with Yosys (SAT and equivalence), at every
# supported clock. Each proof is a CTest test; each also runs on deliberately broken copies of
# the core (written by topo-rtlgen --mutate), where it must find a counterexample (tests named
# *_detects_*), so that it is known to be able to fail.

find_program(YOSYS_BIN yosys REQUIRED)
# ABC (yosys-abc, in Debian's yosys package) runs the decision, latency, veto and fail-open
# proofs on an AIGER file of their harness: its bmc3 and pdr take seconds where Yosys's sat took
# up to minutes.
find_program(YOSYS_ABC_BIN yosys-abc REQUIRED)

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
set(formal_mutants rom_bit hit_gate fail_open veto_hold latency latency_fall age_high_stuck
  age_no_saturate)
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
#                  [MUTATION <ys>] [VALUES N=text|...] [ABC abc-commands])
# ABC: cmd|cmd...: the proof runs in ABC on the AIGER file of the design the script leaves
# (run_proof.cmake says how).
function(topo_formal_test)
  cmake_parse_arguments(arg "" "NAME;SCRIPT;EXPECT;PASS_REGEX;FAIL_REGEX;PRE;SUBST;PARAMS;MUTATION;VALUES;ABC"
    "SOURCES" ${ARGN})
  set(abc_options "")
  if(arg_ABC)
    set(abc_options -DABC=${YOSYS_ABC_BIN} "-DABC_COMMANDS=${arg_ABC}")
  endif()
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
      -DMUTATION=${arg_MUTATION} "-DVALUES=${arg_VALUES}" ${abc_options}
      -DEXPECT=${arg_EXPECT} "-DPRE=${arg_PRE}" "-DSUBST=${arg_SUBST}" "-DPASS_REGEX=${arg_PASS_REGEX}" "-DFAIL_REGEX=${arg_FAIL_REGEX}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_proof.cmake)
  # 30 min: a margin far above any proof's time (the slowest take tens of seconds of CPU, and
  # several times that of wall time on two shared cores under load; docs/measurements.md).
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

set(az_age_checker "${CMAKE_CURRENT_SOURCE_DIR}/az_age_checker.sv")
set(az_age_prove "PROVE=-prove ok_tick_o 1 -prove ok_age_o 1")
set(az_stale_prove "PROVE=-prove ok_tick_o 1 -prove ok_age_o 1 -prove ok_stale_o 1")
set(induct_veto_prove "PROVE=-set PROVE_VETO 1 -set PROVE_VETO_HELD 1")
set(induct_fail_open_prove
  "PROVE=-set PROVE_FAIL_OPEN 1 -set PROVE_VETO_HELD 1 -set PROVE_FAIL_OPEN_RUN 1")
set(props_aiger_top "${CMAKE_CURRENT_SOURCE_DIR}/props_aiger_top.sv")
set(patterns_gated_aiger_top "${CMAKE_CURRENT_SOURCE_DIR}/patterns_gated_aiger_top.sv")
# The proofs run by ABC (props_aiger_top.sv, decision_aiger_top.sv: one output, the bad state).
# bmc3 -F N: every step of the first N from reset; pdr: every step (unbounded). A pass is ABC's
# own line saying so (bmc3: all N frames done, none failing: a time or resource limit that
# stopped it earlier names fewer frames); a failure is a counterexample (from reset, or from the
# arbitrary state of (a)), which testcex -a replays on the AIGER network.
set(abc_bmc "bmc3 -F @formal_bounded_seq@|testcex -a")
set(abc_bmc_pass "No output asserted in @formal_bounded_seq@ frames\\.")
set(abc_pdr "pdr -T 900|testcex -a")
set(abc_pdr_pass "Property proved\\.")
set(abc_cex "Output 0 of miter \"[^\"]*\" was asserted in frame [0-9]+\\..*Main AIG: The cex is correct\\.")
# (a), decision_aiger_top.sv: the first N steps from an arbitrary state, ok_o checked at the last.
set(decision_aiger_top "${CMAKE_CURRENT_SOURCE_DIR}/decision_aiger_top.sv")
set(abc_decision "bmc3 -F @formal_decision_seq@|testcex -a")
set(abc_decision_pass "No output asserted in @formal_decision_seq@ frames\\.")
set(tempinduct_pass "Induction step proven: SUCCESS!")
set(tempinduct_fail "SAT temporal induction proof finished - model found for base case: FAIL!")
# A broken copy whose failure no bounded search from reset reaches (a wrap after 2^32 events, an
# Az age past 1024 ms): the induction step fails at every length up to -maxsteps, the base case
# holding (run_proof.cmake checks that Yosys failed and its log says this).
set(tempinduct_unproven "Induction step failed. Incrementing induction length.*Reached maximum number of time steps -> proof failed.")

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
    EXPECT pass PRE "@formal_miter_params@"
    SOURCES "${decision_core}" "${formal_ref}" "${miter}" "${decision_aiger_top}"
    ABC "${abc_decision}" PASS_REGEX "${abc_decision_pass}" FAIL_REGEX "${abc_cex}")

  # (c) The latency (props_checker.sv states it), bounded (bmc3, the first N steps from reset)
  # and unbounded (pdr, every step), rst_i held low. The veto and fail-open properties are
  # proved unbounded below, rst_i free: that covers every run a bounded proof from the same
  # reset would, so none is run.
  formal_test_name(formal_bounded_latency ${mhz} name)
  topo_formal_test(NAME ${name} SCRIPT proof_latency.ys.in PARAMS "${params}"
    EXPECT pass PRE "@formal_checker_params@" SOURCES "${core}" "${checker}" "${props_aiger_top}"
    ABC "${abc_bmc}" PASS_REGEX "${abc_bmc_pass}" FAIL_REGEX "${abc_cex}")
  formal_test_name(formal_induct_latency ${mhz} name)
  topo_formal_test(NAME ${name} SCRIPT proof_latency.ys.in PARAMS "${params}"
    EXPECT pass PRE "@formal_checker_params@" SOURCES "${core}" "${checker}" "${props_aiger_top}"
    ABC "${abc_pdr}" PASS_REGEX "${abc_pdr_pass}" FAIL_REGEX "${abc_cex}")

  # (c) unbounded: the veto and fail-open properties, each with the strengthening invariants of
  # props_checker.sv that an induction needs (proved with it).
  foreach(property veto fail_open)
    formal_test_name(formal_induct_${property} ${mhz} name)
    topo_formal_test(NAME ${name} SCRIPT proof_induct.ys.in PARAMS "${params}" EXPECT pass
      PRE "@formal_checker_params@" SOURCES "${core}" "${checker}" "${props_aiger_top}"
      ABC "${abc_pdr}" PASS_REGEX "${abc_pdr_pass}" FAIL_REGEX "${abc_cex}"
      VALUES "${induct_${property}_prove}")
  endforeach()

  # The guarantee the board's mutant proofs assume of the core (patterns_gated_aiger_top.sv):
  # no pattern without a decision, unbounded (pdr), rst_i and every input free.
  formal_test_name(formal_induct_patterns_gated ${mhz} name)
  topo_formal_test(NAME ${name} SCRIPT proof_patterns_gated.ys.in PARAMS "${params}" EXPECT pass
    SOURCES "${core}" "${patterns_gated_aiger_top}"
    ABC "${abc_pdr}" PASS_REGEX "${abc_pdr_pass}" FAIL_REGEX "${abc_cex}")

  # The Az age, unbounded (az_age_checker.sv): (b) the age counts the model's millisecond ticks,
  # saturates and clears only on a write; (a) az_stale is "limit set and age at or past it",
  # STALE_LAG steps late, proved together with (b), which its induction needs.
  formal_test_name(formal_induct_az_age ${mhz} name)
  topo_formal_test(NAME ${name} SCRIPT proof_az_age.ys.in PARAMS "${params}" EXPECT pass
    PRE "@formal_az_age_params@" SOURCES "${core}" "${az_age_checker}"
    PASS_REGEX "${tempinduct_pass}" FAIL_REGEX "${tempinduct_fail}" VALUES "${az_age_prove}")
  formal_test_name(formal_induct_az_stale ${mhz} name)
  topo_formal_test(NAME ${name} SCRIPT proof_az_age.ys.in PARAMS "${params}" EXPECT pass
    PRE "@formal_az_age_params@" SOURCES "${core}" "${az_age_checker}"
    PASS_REGEX "${tempinduct_pass}" FAIL_REGEX "${tempinduct_fail}" VALUES "${az_stale_prove}")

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
        SOURCES "${broken}" "${formal_ref}" "${miter}" "${decision_aiger_top}"
        ABC "${abc_decision}" PASS_REGEX "${abc_decision_pass}" FAIL_REGEX "${abc_cex}")
    endforeach()
    # The latency proofs on the broken copies they must catch: a counterexample from reset.
    foreach(mutant latency latency_fall)
      broken_core(${mutant} broken)
      foreach(kind bounded:bmc induct:pdr)
        string(REPLACE ":" ";" kind "${kind}")
        list(GET kind 0 prefix)
        list(GET kind 1 engine)
        topo_formal_test(NAME formal_${prefix}_latency_detects_${mutant}
          SCRIPT proof_latency.ys.in PARAMS "${params}" EXPECT fail PRE "@formal_checker_params@"
          SOURCES "${broken}" "${checker}" "${props_aiger_top}"
          ABC "${abc_${engine}}" PASS_REGEX "${abc_${engine}_pass}" FAIL_REGEX "${abc_cex}")
      endforeach()
    endforeach()
    # The unbounded (c) on the broken copies they must catch: a counterexample from reset.
    foreach(pair "veto:veto_hold" "fail_open:fail_open")
      string(REPLACE ":" ";" pair "${pair}")
      list(GET pair 0 property)
      list(GET pair 1 mutant)
      broken_core(${mutant} broken)
      topo_formal_test(NAME formal_induct_${property}_detects_${mutant} SCRIPT proof_induct.ys.in
        PARAMS "${params}" EXPECT fail PRE "@formal_checker_params@"
        SOURCES "${broken}" "${checker}" "${props_aiger_top}" ABC "${abc_pdr}"
        PASS_REGEX "${abc_pdr_pass}" FAIL_REGEX "${abc_cex}" VALUES "${induct_${property}_prove}")
    endforeach()
    # The guarantee's proof on a core whose MAGIC-I pattern is not AND-ed with the valid bit
    # (made in Yosys by mutate_patterns_ungated.ys): a counterexample from reset.
    topo_formal_test(NAME formal_induct_patterns_gated_detects_pattern_ungated
      SCRIPT proof_patterns_gated.ys.in PARAMS "${params}" EXPECT fail
      SOURCES "${core}" "${patterns_gated_aiger_top}"
      MUTATION "${CMAKE_CURRENT_SOURCE_DIR}/mutate_patterns_ungated.ys"
      ABC "${abc_pdr}" PASS_REGEX "${abc_pdr_pass}" FAIL_REGEX "${abc_cex}")
    # The Az age proofs on the broken copies, whose failures come only after 1024 ms
    # (age_high_stuck) and 65,535 ms (age_no_saturate) from a write: no bounded search reaches
    # them, the induction step fails.
    foreach(triple "az_stale:age_high_stuck:az_stale_prove" "az_age:age_no_saturate:az_age_prove")
      string(REPLACE ":" ";" triple "${triple}")
      list(GET triple 0 property)
      list(GET triple 1 mutant)
      list(GET triple 2 prove)
      broken_core(${mutant} broken)
      topo_formal_test(NAME formal_induct_${property}_detects_${mutant} SCRIPT proof_az_age.ys.in
        PARAMS "${params}" EXPECT fail PRE "@formal_az_age_params@"
        SOURCES "${broken}" "${az_age_checker}" PASS_REGEX "${tempinduct_pass}"
        FAIL_REGEX "${tempinduct_unproven}" VALUES "${${prove}}")
    endforeach()
    topo_formal_test(NAME formal_synth_detects_broken_lut SCRIPT proof_synth.ys EXPECT fail
      PARAMS "${params}" SUBST "GOLD=${core}|GATE=${netlist_broken}.il"
      PASS_REGEX "${equiv_pass}" FAIL_REGEX "${equiv_fail}")
    set_tests_properties(formal_synth_detects_broken_lut PROPERTIES
      FIXTURES_REQUIRED formal_netlist_${mhz}mhz)
  endif()
endforeach()

# The board's counters saturate; and the proof fails on a counter that wraps. The counter
# (board/topo_veto_board_counter.v) is written by hand, not by a project tool, so its broken
# copy is made in the proof itself: mutate_board_counter_wrap.ys cuts the saturation flag's next
# state from its logic and ties it to 0 in Yosys's netlist of the counter (failing if the one
# cell it replaces is not found).
set(counter_v "${TOPO_BOARD_DIR}/topo_veto_board_counter.v")
set(counter_checker "${CMAKE_CURRENT_SOURCE_DIR}/board_counter_checker.v")
# The counter at width 5 / segment 2 (three segments, the top one narrower, which the board
# does not use) : there the broken copy wraps within 40 steps, a counterexample from reset.
topo_formal_test(NAME formal_board_counter_saturates SCRIPT proof_board_counter.ys EXPECT pass
  SOURCES "${counter_v}" "${counter_checker}" PASS_REGEX "${tempinduct_pass}"
  FAIL_REGEX "${tempinduct_fail}" VALUES "MAXSTEPS=40"
  PRE "chparam -set Width 5 -set SegWidth 2 counter_checker")
topo_formal_test(NAME formal_board_counter_detects_counter_wrap SCRIPT proof_board_counter.ys
  EXPECT fail SOURCES "${counter_v}" "${counter_checker}" PASS_REGEX "${tempinduct_pass}"
  FAIL_REGEX "${tempinduct_fail}" VALUES "MAXSTEPS=40"
  PRE "chparam -set Width 5 -set SegWidth 2 counter_checker"
  MUTATION "${CMAKE_CURRENT_SOURCE_DIR}/mutate_board_counter_wrap.ys")
# The counter at every width / segment width the board top instantiates it with, read from
# board/topo_veto_board.v (a parameter the instance does not set: the module's default, read
# from topo_veto_board_counter.v), so that they are not written down twice.
file(READ "${TOPO_BOARD_TOP}" board_top_text)
file(READ "${counter_v}" counter_text)
foreach(param Width SegWidth)
  if(NOT counter_text MATCHES "parameter +integer +${param} *= *([0-9]+)")
    message(FATAL_ERROR "tests/formal: no default of parameter ${param} in ${counter_v}")
  endif()
  set(counter_default_${param} ${CMAKE_MATCH_1})
endforeach()
string(REGEX MATCHALL "topo_veto_board_counter *#\\([^;]*\\) *u_[a-z0-9_]+" counter_insts
  "${board_top_text}")
string(REGEX MATCHALL "topo_veto_board_counter +u_[a-z0-9_]+" counter_plain "${board_top_text}")
list(APPEND counter_insts ${counter_plain})
if(NOT counter_insts)
  message(FATAL_ERROR "tests/formal: no instance of topo_veto_board_counter in ${TOPO_BOARD_TOP}")
endif()
set(board_counter_shapes "")
foreach(inst ${counter_insts})
  foreach(param Width SegWidth)
    set(${param} ${counter_default_${param}})
    if(inst MATCHES "\\.${param} *\\(([^)]*)\\)")
      set(${param} "${CMAKE_MATCH_1}")
      if(NOT ${param} MATCHES "^[0-9]+$")
        message(FATAL_ERROR "tests/formal: ${TOPO_BOARD_TOP}: counter parameter ${param} is "
          "'${${param}}', not a number this file can read: '${inst}'")
      endif()
    endif()
  endforeach()
  list(APPEND board_counter_shapes "${Width}x${SegWidth}")
endforeach()
list(REMOVE_DUPLICATES board_counter_shapes)
foreach(shape ${board_counter_shapes})
  string(REPLACE "x" ";" ws "${shape}")
  list(GET ws 0 width)
  list(GET ws 1 seg)
  # Proven at induction length Latency = ceil(width / seg) + 2 or less; twice that bounds the
  # search of the broken copy, whose wrap (after 2^width events) no bounded search reaches.
  math(EXPR steps "2 * ((${width} + ${seg} - 1) / ${seg} + 2)")
  set(pre "chparam -set Width ${width} -set SegWidth ${seg} counter_checker")
  topo_formal_test(NAME formal_board_counter_saturates_${width}_${seg} SCRIPT proof_board_counter.ys
    EXPECT pass SOURCES "${counter_v}" "${counter_checker}" PASS_REGEX "${tempinduct_pass}"
    FAIL_REGEX "${tempinduct_fail}" VALUES "MAXSTEPS=${steps}" PRE "${pre}")
  topo_formal_test(NAME formal_board_counter_${width}_${seg}_detects_counter_wrap
    SCRIPT proof_board_counter.ys EXPECT fail SOURCES "${counter_v}" "${counter_checker}"
    PASS_REGEX "${tempinduct_pass}" FAIL_REGEX "${tempinduct_unproven}" VALUES "MAXSTEPS=${steps}"
    PRE "${pre}" MUTATION "${CMAKE_CURRENT_SOURCE_DIR}/mutate_board_counter_wrap.ys")
endforeach()

# The order in which ctest -j starts these on a machine without its cost data (a fresh clone,
# as in CI): the longest first, so that the suite does not end with one proof running alone.
# The figures are approximate run times in seconds on two cores, for the order only.
foreach(test_cost formal_synth_netlist:40 formal_induct_fail_open_400mhz:20
        formal_induct_latency_400mhz:12)
  string(REPLACE ":" ";" test_cost "${test_cost}")
  list(GET test_cost 0 test_name)
  list(GET test_cost 1 seconds)
  set_tests_properties(${test_name} PROPERTIES COST ${seconds})
endforeach()
