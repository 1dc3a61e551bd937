# tests/coverage/: the coverage build's report (-DTOPO_COVERAGE=ON only; docs/verification.md
# "Coverage"). After ctest, `cmake --build build-cov --target coverage-report` writes
# build-cov/coverage/index.html (lcov's genhtml: the project's C++ and the Verilog's lines and
# toggles) and build-cov/coverage/summary.json, and fails when a flip-flop's toggle point of the
# core or the board top is not seen both ways and no waiver (toggle_waivers.txt) covers it, when
# a waiver matches no such point, when the waivers exceed 1% of the points, or when the branch
# coverage of sim/ref, sim/src or sim/include is below 95%.

# Reads Verilator's per-process counts and gcovr's summary, applies the waivers, writes
# summary.json (not a user's tool: built in the coverage build only, not installed).
add_executable(topo-coverage-summary coverage_summary.cpp)
target_link_libraries(topo-coverage-summary PRIVATE nlohmann_json::nlohmann_json
  Boost::program_options)
topo_warnings(topo-coverage-summary)
# Not measured itself: it runs after the measurement.
target_compile_options(topo-coverage-summary PRIVATE ${TOPO_COVERAGE_NOT_PROJECT_OPTIONS})

find_program(VERILATOR_COVERAGE_BIN verilator_coverage REQUIRED)
set(TOPO_TOGGLE_WAIVERS "${CMAKE_CURRENT_SOURCE_DIR}/toggle_waivers.txt")
# The flip-flops counted: every *_q of the cores at each clock and of the board top with its
# counter and DDR input modules.
set(flop_files "")
foreach(mhz ${TOPO_SUPPORTED_CLOCKS_MHZ})
  list(APPEND flop_files "${CMAKE_SOURCE_DIR}/rtl/topo_veto_core_${mhz}mhz.v")
endforeach()
list(APPEND flop_files ${TOPO_BOARD_RTL} ${TOPO_BOARD_DDR_GENERIC})
string(REPLACE ";" "|" flop_files "${flop_files}")
# The issue's goal: at least 95% branch coverage of the golden reference and the specification.
set(TOPO_COVERAGE_BRANCH_GOAL_PCT 95)
set(branch_goals "sim/ref|sim/src|sim/include")
# The objects the goal folders (sim/ref, sim/src, sim/include) are measured over
# (coverage_report.cmake): sim/'s libraries and tools, and sim/'s own unit tests (tests/*.cpp:
# topo_test() in tests/CMakeLists.txt).
set(sim_own_object_dirs "${CMAKE_BINARY_DIR}/sim|${CMAKE_BINARY_DIR}/tests/CMakeFiles")
add_custom_target(coverage-report
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DBINARY_DIR=${CMAKE_BINARY_DIR}
    -DCOVERAGE_DIR=${TOPO_COVERAGE_DIR} -DRAW_DIR=${TOPO_COVERAGE_RAW_DIR}
    -DLCOV=${LCOV_BIN} -DGENHTML=${GENHTML_BIN} -DGCOVR=${GCOVR_BIN} -DGCOV=${GCOV_BIN}
    -DVERILATOR_COVERAGE=${VERILATOR_COVERAGE_BIN}
    -DSUMMARY_TOOL=$<TARGET_FILE:topo-coverage-summary> -DWAIVERS=${TOPO_TOGGLE_WAIVERS}
    "-DFLOP_FILES=${flop_files}" "-DBRANCH_GOALS=${branch_goals}"
    "-DSIM_OWN_OBJECT_DIRS=${sim_own_object_dirs}"
    -DBRANCH_GOAL_PCT=${TOPO_COVERAGE_BRANCH_GOAL_PCT}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/coverage_report.cmake
  DEPENDS topo-coverage-summary
  COMMENT "Coverage report: build-cov/coverage/index.html and summary.json"
  VERBATIM)
