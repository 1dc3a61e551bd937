# board/synth/: the synthesis report. `cmake --build <build> --target synth-report` synthesizes
# the 200 MHz core with Yosys for Xilinx 7-series, iCE40, ECP5 and Cyclone IV, places and
# routes it and the iCE40 board example on an iCE40 HX8K with nextpnr-ice40 (five placement
# seeds, the worst reported), adds the decision latency of a co-simulation run and writes
# <build>/synth-report.json (and a table on the terminal).

find_program(YOSYS_BIN yosys REQUIRED)
find_program(NEXTPNR_ICE40_BIN nextpnr-ice40 REQUIRED)
find_package(Threads REQUIRED)

add_executable(topo-synth-report synth_report.cpp)
# topo_core for the shared command-line helpers (topo/cli.hpp).
target_link_libraries(topo-synth-report PRIVATE topo_core Boost::program_options
  nlohmann_json::nlohmann_json Threads::Threads)
topo_warnings(topo-synth-report)
topo_tool(topo-synth-report)

set(synth_clock_mhz 200)
set(synth_top topo_veto_core_${synth_clock_mhz}mhz)
set(synth_rtl "${CMAKE_SOURCE_DIR}/rtl/${synth_top}.v")
set(synth_work "${CMAKE_BINARY_DIR}/synth")
set(synth_cosim_json "${synth_work}/cosim.json")

# The iCE40 board example (the PLL shell around the board top, board/examples/ice40_hx8k/),
# reported at the PLL clock that nextpnr derives from its PLL parameters and the oscillator
# frequency in its pcf. Its DDR input registers are the iCE40's SB_IO, not the generic
# board/topo_ddr_in.v. The report searches includes in the folders of the listed files.
set(synth_board_top ${TOPO_BOARD_ICE40_TOP})
string(REPLACE ";" "," synth_board_rtl_list "${TOPO_BOARD_ICE40_RTL}")
set(synth_board_pcf "${TOPO_BOARD_ICE40_PCF}")
set(synth_board_args --board-rtl "${synth_board_rtl_list}" --board-top ${synth_board_top}
  --board-pcf "${synth_board_pcf}")

# Clock enforcement: with TOPO_SYNTH_REQUIRE_CLOCK the synth-report target fails (exit 1) when
# the worst placement seed of the core misses its target clock or the board example's is less
# than 5% over its PLL clock (topo-synth-report's --board-margin-percent default). The CTest
# test synth_report_fits_hx8k (CI) enforces the same when TOPO_SYNTH_REQUIRE_CLOCK and
# TOPO_SYNTH_TEST_REQUIRE_CLOCK are both on (the default): a change that loses either clock, or
# the board example's margin, fails CI. TOPO_SYNTH_TEST_REQUIRE_CORE_CLOCK alone enforces only the
# core's, for experiments with a board top that does not close.
option(TOPO_SYNTH_REQUIRE_CLOCK "synth-report fails when a target clock is missed" ON)
option(TOPO_SYNTH_TEST_REQUIRE_CLOCK "synth_report_fits_hx8k (CI) fails on a missed clock" ON)
option(TOPO_SYNTH_TEST_REQUIRE_CORE_CLOCK
  "synth_report_fits_hx8k (CI) fails when the core misses its clock" ON)
set(synth_require_clock "")
if(TOPO_SYNTH_REQUIRE_CLOCK)
  set(synth_require_clock --require-clock)
endif()
if(TOPO_SYNTH_REQUIRE_CLOCK AND TOPO_SYNTH_TEST_REQUIRE_CLOCK)
  set(synth_test_require_clock ON)
else()
  set(synth_test_require_clock OFF)
endif()

add_custom_target(synth-report
  COMMAND ${CMAKE_COMMAND} -E make_directory "${synth_work}"
  COMMAND topo-cosim --clock-mhz ${synth_clock_mhz} --json "${synth_cosim_json}"
  COMMAND topo-synth-report --rtl "${synth_rtl}" --top ${synth_top} --work-dir "${synth_work}"
          --json "${CMAKE_BINARY_DIR}/synth-report.json" --cosim-json "${synth_cosim_json}"
          --target-mhz ${synth_clock_mhz} ${synth_board_args}
          --yosys "${YOSYS_BIN}" --nextpnr "${NEXTPNR_ICE40_BIN}" ${synth_require_clock}
  DEPENDS topo-synth-report topo-cosim
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
  USES_TERMINAL
  COMMENT "Synthesis report (Yosys x4, nextpnr-ice40 x5 seeds, board example, cosim latency)")

# CTest: the whole report (four syntheses and the board example's, five seeds of place and
# route for the core and for the board, a co-simulation run; a few minutes on two cores), into
# the test's own folder. It checks that the design fits the HX8K, every JSON field is there,
# the latency meets the co-simulation's deadline (when it gives one) and, with
# synth_test_require_clock (above), that the core and the board example meet their clocks.
set(synth_test_dir "${CMAKE_CURRENT_BINARY_DIR}/test")
add_test(NAME synth_report_fits_hx8k
  COMMAND ${CMAKE_COMMAND} -DWORK=${synth_test_dir} -DCOSIM=$<TARGET_FILE:topo-cosim>
          -DREPORT=$<TARGET_FILE:topo-synth-report> -DRTL=${synth_rtl} -DTOP=${synth_top}
          -DCLOCK_MHZ=${synth_clock_mhz} -DYOSYS=${YOSYS_BIN} -DNEXTPNR=${NEXTPNR_ICE40_BIN}
          "-DBOARD_RTL=${synth_board_rtl_list}" -DBOARD_TOP=${synth_board_top}
          -DBOARD_PCF=${synth_board_pcf} -DREQUIRE_CLOCK=${synth_test_require_clock}
          -DREQUIRE_CORE_CLOCK=${TOPO_SYNTH_TEST_REQUIRE_CORE_CLOCK}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_report.cmake)
# COST (its run time in seconds): started first by ctest -j on a machine without cost data.
set_tests_properties(synth_report_fits_hx8k PROPERTIES LABELS synth TIMEOUT 900 COST 164)

# The report must fail (exit 1) when the design does not fit (the core on the smallest iCE40,
# the LP384), when it exceeds its size budget (100 flip-flops) and, with --require-clock, when
# the target clock is missed (1000 MHz); and the
# per-seed list: the default five seeds, the reported fmax the worst of them.
foreach(mode no_fit missed_clock over_size worst_of_seeds)
  set(name synth_report_detects_${mode})
  if(mode STREQUAL "worst_of_seeds")
    set(name synth_report_worst_of_seeds)
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DREPORT=$<TARGET_FILE:topo-synth-report>
            -DRTL=${synth_rtl} -DTOP=${synth_top} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${mode}
            -DYOSYS=${YOSYS_BIN} -DNEXTPNR=${NEXTPNR_ICE40_BIN}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_no_fit.cmake)
  set_tests_properties(${name} PROPERTIES LABELS synth TIMEOUT 600)
endforeach()

# With --require-clock the report must fail (exit 1) when the board example's worst seed is less
# than --board-margin-percent over its PLL clock, although the clock itself is met: a probe with
# the board example's clocking (probe/: the PLL, one DDR input) that runs about three times
# faster than its clock, with a margin of 500%. A few seconds: the probe places and routes in
# under one.
set(synth_probe_dir "${CMAKE_CURRENT_SOURCE_DIR}/probe")
add_test(NAME synth_report_detects_missed_margin
  COMMAND ${CMAKE_COMMAND} -DMODE=missed_margin -DREPORT=$<TARGET_FILE:topo-synth-report>
          -DRTL=${synth_rtl} -DTOP=${synth_top} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/missed_margin
          -DYOSYS=${YOSYS_BIN} -DNEXTPNR=${NEXTPNR_ICE40_BIN}
          "-DBOARD_RTL=${synth_probe_dir}/topo_synth_probe.v,${TOPO_BOARD_ICE40_DIR}/topo_ddr_in.v"
          -DBOARD_TOP=topo_synth_probe -DBOARD_PCF=${synth_probe_dir}/topo_synth_probe.pcf
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_no_fit.cmake)
set_tests_properties(synth_report_detects_missed_margin PROPERTIES LABELS synth TIMEOUT 600)

# The flow's defaults (synth_ice40 and nextpnr options) are written once, at the top of
# synth_report.cpp; the bitstream and the one-seed place and route below take them from there.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/synth_report.cpp" flow_defaults
  REGEX "^const char\\* const default_(ice40_synth|nextpnr)_options = \"[^\"]*\";")
set(TOPO_ICE40_SYNTH_OPTIONS "")
set(TOPO_NEXTPNR_OPTIONS "")
foreach(line ${flow_defaults})
  if(line MATCHES "default_ice40_synth_options = \"([^\"]*)\"")
    set(TOPO_ICE40_SYNTH_OPTIONS "${CMAKE_MATCH_1}")
  elseif(line MATCHES "default_nextpnr_options = \"([^\"]*)\"")
    set(TOPO_NEXTPNR_OPTIONS "${CMAKE_MATCH_1}")
  endif()
endforeach()
if(TOPO_ICE40_SYNTH_OPTIONS STREQUAL "" OR TOPO_NEXTPNR_OPTIONS STREQUAL "")
  message(FATAL_ERROR "board/synth: the flow's default options not found in synth_report.cpp "
    "(default_ice40_synth_options, default_nextpnr_options)")
endif()

# The iCE40 HX8K example's bitstream: `cmake --build <build> --target bitstream` synthesizes
# the shell (Yosys synth_ice40), places and routes it with every port on its pin (nextpnr-ice40,
# one seed; it fails unless the PLL clock is met) and packs it (icepack) into
# <build>/bitstream/topo_veto_board_ice40_hx8k.bin, with <build>/bitstream/report.json (clock,
# fmax, half-cycle paths, resources, tool versions, inputs' SHA-256); the routed design (.asc)
# next to it. docs/board.md says how to load it.
find_program(ICEPACK_BIN icepack REQUIRED)
string(REPLACE ";" "|" board_example_sources "${TOPO_BOARD_ICE40_RTL}")
set(bitstream_dir "${CMAKE_BINARY_DIR}/bitstream")
set(TOPO_BITSTREAM_BIN "${bitstream_dir}/${TOPO_BOARD_ICE40_TOP}.bin")
set(TOPO_BITSTREAM_ASC "${bitstream_dir}/${TOPO_BOARD_ICE40_TOP}.asc")
set(TOPO_BITSTREAM_REPORT "${bitstream_dir}/report.json")
set(bitstream_args -DYOSYS=${YOSYS_BIN} -DNEXTPNR=${NEXTPNR_ICE40_BIN} -DICEPACK=${ICEPACK_BIN}
  "-DSOURCES=${board_example_sources}" -DPCF=${TOPO_BOARD_ICE40_PCF}
  -DTOP=${TOPO_BOARD_ICE40_TOP} -DDDR_LINES=40 "-DYOSYS_OPTIONS=${TOPO_ICE40_SYNTH_OPTIONS}"
  "-DNEXTPNR_OPTIONS=${TOPO_NEXTPNR_OPTIONS}")
add_custom_target(bitstream
  COMMAND ${CMAKE_COMMAND} ${bitstream_args} -DWORK=${bitstream_dir}/work
          -DBIN=${TOPO_BITSTREAM_BIN} -DREPORT_JSON=${TOPO_BITSTREAM_REPORT}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_board_pnr.cmake
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
  USES_TERMINAL
  COMMENT "Bitstream of the iCE40-HX8K breakout board (Yosys, nextpnr-ice40, icepack)"
  VERBATIM)

# CTest: the same bitstream, into the test's folder (one seed; what `--target bitstream` runs).
# It checks that every trigger line is on an I/O pin that is not a global-buffer input, that the
# 40 paths from the SB_IOs' falling-edge registers (D_IN_1) into the core are timed as half a
# period and close, and that the PLL clock is met, and packs the bitstream.
add_test(NAME board_bitstream_ice40_hx8k
  COMMAND ${CMAKE_COMMAND} ${bitstream_args} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bitstream
    -DBIN=${CMAKE_CURRENT_BINARY_DIR}/bitstream/out/${TOPO_BOARD_ICE40_TOP}.bin
    -DREPORT_JSON=${CMAKE_CURRENT_BINARY_DIR}/bitstream/out/report.json
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_board_pnr.cmake)
set_tests_properties(board_bitstream_ice40_hx8k PROPERTIES LABELS board TIMEOUT 900
  FIXTURES_SETUP board_bitstream)

# The bitstream checked: its routed design (what icepack packed) read back into Verilog by
# icebox_vlog and simulated with the iCE40 cell models and the behavioural PLL, AZ written
# through the serial line, veto_o compared with the golden reference's on every cycle of 3000
# cycles of trigger traffic (run_netlist_check.cmake); and the same with two trigger pins
# swapped (MAGIC-I's L1 and macrocell 0) in the pcf icebox_vlog names the ports from, which
# must give mismatches.
find_program(ICEBOX_VLOG_BIN icebox_vlog REQUIRED)
find_program(IVERILOG_BIN iverilog REQUIRED)
find_program(VVP_BIN vvp REQUIRED)
if(TOPO_YOSYS_ICE40_CELLS_SIM)
  set(netlist_check_args -DICEBOX_VLOG=${ICEBOX_VLOG_BIN} -DIVERILOG=${IVERILOG_BIN}
    -DVVP=${VVP_BIN} -DVECTORS_TOOL=$<TARGET_FILE:ice40_netlist_vectors>
    -DASC=${CMAKE_CURRENT_BINARY_DIR}/bitstream/board.asc -DPCF=${TOPO_BOARD_ICE40_PCF}
    -DCELLS_SIM=${TOPO_YOSYS_ICE40_CELLS_SIM} -DPLL_MODEL=${TOPO_BOARD_ICE40_PLL_MODEL}
    -DTB=${CMAKE_SOURCE_DIR}/tests/board/ice40_netlist_tb.v -DCYCLES=3000 -DSEED=1)
  add_test(NAME board_bitstream_netlist_matches_reference
    COMMAND ${CMAKE_COMMAND} ${netlist_check_args} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/netlist
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_netlist_check.cmake)
  add_test(NAME board_bitstream_netlist_detects_swapped_pins
    COMMAND ${CMAKE_COMMAND} ${netlist_check_args}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/netlist_swapped "-DSWAP=m1_l1_i,m1_mc_i[0]"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_netlist_check.cmake)
  set_tests_properties(board_bitstream_netlist_detects_swapped_pins PROPERTIES
    PASS_REGULAR_EXPRESSION "FAIL: cycle [0-9]+: veto_o")
  set_tests_properties(board_bitstream_netlist_matches_reference
    board_bitstream_netlist_detects_swapped_pins PROPERTIES LABELS board TIMEOUT 600
    FIXTURES_REQUIRED board_bitstream)
else()
  message(WARNING "board/synth: Yosys's ice40/cells_sim.v not found: the bitstream's netlist "
    "is not checked")
endif()

# Every port of the shell has a pin on the board (its pcf against its port list, and every
# ball on a header or device of the breakout), and the check fails on a port without one.
set(board_pins_args -DYOSYS=${YOSYS_BIN}
  -DSHELL=${TOPO_BOARD_ICE40_DIR}/${TOPO_BOARD_ICE40_TOP}.v -DTOP=${TOPO_BOARD_ICE40_TOP}
  -DPCF=${TOPO_BOARD_ICE40_PCF} -DPINS=${TOPO_BOARD_ICE40_PINS})
add_test(NAME board_ice40_pins
  COMMAND ${CMAKE_COMMAND} ${board_pins_args} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pins
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_board_pins.cmake)
add_test(NAME board_ice40_pins_detects_missing
  COMMAND ${CMAKE_COMMAND} ${board_pins_args} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pins_missing
    -DDROP_PORT=veto_o -P ${CMAKE_CURRENT_SOURCE_DIR}/run_board_pins.cmake)
set_tests_properties(board_ice40_pins_detects_missing PROPERTIES
  PASS_REGULAR_EXPRESSION "no[ \n]+pin[ \n]+for[ \n]+port\\(s\\)[ \n]+of[ \n]+${TOPO_BOARD_ICE40_TOP}[^:]*:[ \n]+veto_o")
set_tests_properties(board_ice40_pins board_ice40_pins_detects_missing PROPERTIES LABELS board)
