# The coverage-report target's steps (tests/coverage/CMakeLists.txt passes the -D variables).
# Run after ctest in the coverage build; each step's failure stops the report with its message.

function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "coverage-report: ${what} failed (exit ${rc})")
  endif()
endfunction()

file(GLOB dat_files "${RAW_DIR}/*.dat")
list(LENGTH dat_files n_dat)
if(n_dat EQUAL 0)
  message(FATAL_ERROR "coverage-report: no Verilator counts in ${RAW_DIR}: run ctest in the "
    "coverage build first")
endif()
message(STATUS "coverage-report: ${n_dat} processes' Verilator counts")

set(lcov_rc --rc lcov_branch_coverage=1)
# The Verilog: the counts summed over every process (verilator_coverage merges by adding),
# as lcov data: its lines and toggle points per source line.
step("verilator_coverage --write-info" ${VERILATOR_COVERAGE}
  --write-info "${COVERAGE_DIR}/verilog.info" ${dat_files})
# The project's C++ (gcov data of every test process), without the build tree's generated
# code, the tests themselves and the system's headers.
step("lcov --capture" ${LCOV} --quiet ${lcov_rc} --gcov-tool ${GCOV} --capture
  --directory "${BINARY_DIR}" --base-directory "${SOURCE_DIR}"
  --output-file "${COVERAGE_DIR}/cpp_all.info")
step("lcov --extract" ${LCOV} --quiet ${lcov_rc} --extract "${COVERAGE_DIR}/cpp_all.info"
  "${SOURCE_DIR}/sim/*" "${SOURCE_DIR}/tb/*" "${SOURCE_DIR}/hls/*" "${SOURCE_DIR}/board/*"
  --output-file "${COVERAGE_DIR}/cpp.info")
step("genhtml" ${GENHTML} --quiet ${lcov_rc} --branch-coverage --prefix "${SOURCE_DIR}"
  --title "Topo-trigger veto: C++ (gcov) and Verilog (Verilator line and toggle)"
  --output-directory "${COVERAGE_DIR}" "${COVERAGE_DIR}/cpp.info" "${COVERAGE_DIR}/verilog.info")
# The figures per folder: gcovr, whose branch counts leave out the branches the compiler adds
# for exceptions thrown and for code it proves unreachable (lcov 1.16 cannot), so a branch is
# one of the source's decisions.
string(REPLACE "." "\\." source_re "${SOURCE_DIR}")
step("gcovr" ${GCOVR} --root "${SOURCE_DIR}" --gcov-executable ${GCOV} -j 2
  --filter "${source_re}/(sim|tb|hls|board)/"
  --exclude-throw-branches --exclude-unreachable-branches
  --json-summary "${COVERAGE_DIR}/gcovr_summary.json" --json-summary-pretty
  "${BINARY_DIR}")
string(REPLACE "|" ";" flop_files "${FLOP_FILES}")
set(flop_args "")
foreach(f ${flop_files})
  list(APPEND flop_args --flop-file "${f}")
endforeach()
string(REPLACE "|" ";" goals "${BRANCH_GOALS}")
set(goal_args "")
foreach(g ${goals})
  list(APPEND goal_args --branch-goal "${g}")
endforeach()
step("topo-coverage-summary (the goals: see its messages above)" ${SUMMARY_TOOL}
  --raw-dir "${RAW_DIR}" --source-dir "${SOURCE_DIR}" ${flop_args} --waivers "${WAIVERS}"
  --gcovr-json "${COVERAGE_DIR}/gcovr_summary.json" ${goal_args}
  --branch-goal-pct ${BRANCH_GOAL_PCT}
  --json "${COVERAGE_DIR}/summary.json" --misses "${COVERAGE_DIR}/toggle_misses.txt")
message(STATUS "coverage-report: ${COVERAGE_DIR}/index.html, ${COVERAGE_DIR}/summary.json")
