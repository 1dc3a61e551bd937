# rtl/synth/: the synthesis report. `cmake --build <build> --target synth-report` synthesizes
# the 200 MHz core with Yosys for Xilinx 7-series, iCE40, ECP5 and Cyclone IV, places and
# routes it on an iCE40 HX8K with nextpnr-ice40, adds the decision latency of a co-simulation
# run and writes <build>/synth-report.json (and a table on the terminal).

find_program(YOSYS_BIN yosys REQUIRED)
find_program(NEXTPNR_ICE40_BIN nextpnr-ice40 REQUIRED)
find_package(Threads REQUIRED)

add_executable(topo-synth-report synth_report.cpp)
# topo_core for the shared command-line helpers (topo/cli.hpp).
target_link_libraries(topo-synth-report PRIVATE topo_core Boost::program_options
  nlohmann_json::nlohmann_json Threads::Threads)
topo_warnings(topo-synth-report)

# The capture window, for the latency goal (window + three cycles), from the one place that
# defines it.
file(READ "${CMAKE_SOURCE_DIR}/hls/include/topo_hls/config.hpp" synth_config_text)
if(NOT synth_config_text MATCHES "capture_window_ps = ([0-9']+);")
  message(FATAL_ERROR "rtl/synth: capture_window_ps not found in hls/include/topo_hls/config.hpp")
endif()
string(REPLACE "'" "" synth_window_ps "${CMAKE_MATCH_1}")
math(EXPR synth_window_ns "${synth_window_ps} / 1000")

set(synth_clock_mhz 200)
set(synth_top topo_veto_core_${synth_clock_mhz}mhz)
set(synth_rtl "${CMAKE_SOURCE_DIR}/rtl/${synth_top}.v")
set(synth_work "${CMAKE_BINARY_DIR}/synth")
set(synth_cosim_json "${synth_work}/cosim.json")

# The iCE40 misses the 200 MHz target (README.md), so the report states it without failing;
# -DTOPO_SYNTH_REQUIRE_CLOCK=ON makes synth-report fail when the target clock is missed.
option(TOPO_SYNTH_REQUIRE_CLOCK "synth-report fails when the iCE40 misses the target clock" OFF)
set(synth_require_clock "")
if(TOPO_SYNTH_REQUIRE_CLOCK)
  set(synth_require_clock --require-clock)
endif()

add_custom_target(synth-report
  COMMAND ${CMAKE_COMMAND} -E make_directory "${synth_work}"
  COMMAND topo-cosim --clock-mhz ${synth_clock_mhz} --json "${synth_cosim_json}"
  COMMAND topo-synth-report --rtl "${synth_rtl}" --top ${synth_top} --work-dir "${synth_work}"
          --json "${CMAKE_BINARY_DIR}/synth-report.json" --cosim-json "${synth_cosim_json}"
          --window-ns ${synth_window_ns} --target-mhz ${synth_clock_mhz}
          --yosys "${YOSYS_BIN}" --nextpnr "${NEXTPNR_ICE40_BIN}" ${synth_require_clock}
  DEPENDS topo-synth-report topo-cosim
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
  USES_TERMINAL
  COMMENT "Synthesis report (Yosys x4, nextpnr-ice40, co-simulation latency)")

# CTest: the whole report (four syntheses in parallel, place and route, a co-simulation run;
# about half a minute on two cores), into the test's own folder. It checks what the design
# achieves: it fits the HX8K, an fmax is reported, the latency meets its goal. The 200 MHz
# target clock is NOT enforced: the iCE40 does not reach it (see the README); --require-clock
# enforces it.
set(synth_test_dir "${CMAKE_CURRENT_BINARY_DIR}/test")
add_test(NAME synth_report_fits_hx8k
  COMMAND ${CMAKE_COMMAND} -DWORK=${synth_test_dir} -DCOSIM=$<TARGET_FILE:topo-cosim>
          -DREPORT=$<TARGET_FILE:topo-synth-report> -DRTL=${synth_rtl} -DTOP=${synth_top}
          -DCLOCK_MHZ=${synth_clock_mhz} -DWINDOW_NS=${synth_window_ns} -DYOSYS=${YOSYS_BIN}
          -DNEXTPNR=${NEXTPNR_ICE40_BIN} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_report.cmake)
set_tests_properties(synth_report_fits_hx8k PROPERTIES LABELS synth TIMEOUT 900)

# The report must fail (exit 1) when the design does not fit (the core on the smallest iCE40,
# the LP384) and, with --require-clock, when the target clock is missed (1000 MHz).
foreach(mode no_fit missed_clock)
  add_test(NAME synth_report_detects_${mode}
    COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DREPORT=$<TARGET_FILE:topo-synth-report>
            -DRTL=${synth_rtl} -DTOP=${synth_top} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${mode}
            -DYOSYS=${YOSYS_BIN} -DNEXTPNR=${NEXTPNR_ICE40_BIN}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_no_fit.cmake)
  set_tests_properties(synth_report_detects_${mode} PROPERTIES LABELS synth TIMEOUT 600)
endforeach()
