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
# One capture per folder the compiler ran in: a source name in the gcov data may be relative
# to it (ccache's base_dir rewrites the paths so), and lcov takes one base folder per capture.
file(GLOB_RECURSE gcda_files "${BINARY_DIR}/*.gcda")
set(compile_dirs "")
foreach(f ${gcda_files})
  string(REGEX REPLACE "/CMakeFiles/.*$" "" d "${f}")
  list(APPEND compile_dirs "${d}")
endforeach()
list(REMOVE_DUPLICATES compile_dirs)
if(NOT compile_dirs)
  message(FATAL_ERROR "coverage-report: no gcov data (*.gcda) in ${BINARY_DIR}: run ctest first")
endif()
set(captures "")
set(i 0)
foreach(d ${compile_dirs})
  math(EXPR i "${i} + 1")
  set(info "${COVERAGE_DIR}/cpp_capture_${i}.info")
  step("lcov --capture in ${d}" ${LCOV} --quiet ${lcov_rc} --gcov-tool ${GCOV} --capture
    --directory "${d}/CMakeFiles" --base-directory "${d}" --output-file "${info}")
  list(APPEND captures --add-tracefile "${info}")
endforeach()
step("lcov --add-tracefile" ${LCOV} --quiet ${lcov_rc} ${captures}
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
# The goal folders (sim/ref, sim/src, sim/include) over sim/'s own objects only. Their headers
# are compiled into every translation unit that includes them, and the port list
# (topo/board_interface.def) is an X-macro list whose lines carry the branches of every function
# that expands it (topo/board_io.hpp's records among them), tb/'s lockstep and bench code and the
# tests that include tb/'s headers too. Measured over the objects of sim/'s libraries and tools
# (whatever test runs them: a library's counts are its objects') and of sim/'s own unit tests
# (tests/*.cpp, which link nothing of tb/ or hls/), a line's branches are those of sim/'s code.
# From gcov's own JSON (one file per object), not gcovr's: a header's function is compiled
# into each tool that uses it, and where a block of it did not run in a tool gcov's text output
# prints its arcs as "never executed" without telling the exception arcs ("throw") from the
# branches, which gcovr 5.2 then counts as branches and merges by position with the other
# tools' lists (a tool that never took an error path of the header added its exception arcs as
# missed branches). The JSON flags every arc, run or not; topo-coverage-summary leaves the
# exception arcs out, as --exclude-throw-branches does for the rest.
string(REPLACE "|" ";" own_dirs "${SIM_OWN_OBJECT_DIRS}")
set(gcov_json_dir "${COVERAGE_DIR}/gcov_json_sim_own")
file(REMOVE_RECURSE "${gcov_json_dir}")
file(MAKE_DIRECTORY "${gcov_json_dir}")
set(n_own 0)
foreach(d ${own_dirs})
  file(GLOB_RECURSE own_gcda "${d}/*.gcda")
  foreach(g ${own_gcda})
    math(EXPR n_own "${n_own} + 1")
    get_filename_component(obj_dir "${g}" DIRECTORY)
    execute_process(COMMAND ${GCOV} --json-format --stdout --branch-probabilities
        --object-directory "${obj_dir}" "${g}"
      WORKING_DIRECTORY "${gcov_json_dir}" OUTPUT_FILE "${gcov_json_dir}/${n_own}.json"
      ERROR_VARIABLE gcov_err RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "coverage-report: gcov --json-format ${g} failed (exit ${rc}): ${gcov_err}")
    endif()
  endforeach()
endforeach()
if(n_own EQUAL 0)
  message(FATAL_ERROR "coverage-report: no gcov data (*.gcda) of sim/'s own objects in "
    "${SIM_OWN_OBJECT_DIRS}: run ctest first")
endif()
message(STATUS "coverage-report: the goal folders over ${n_own} of sim/'s own objects")
string(REPLACE "|" ";" flop_files "${FLOP_FILES}")
set(flop_args "")
foreach(f ${flop_files})
  list(APPEND flop_args --flop-file "${f}")
endforeach()
string(REPLACE "|" ";" goals "${BRANCH_GOALS}")
set(goal_args "")
foreach(g ${goals})
  list(APPEND goal_args --branch-goal "${g}" --folder-gcov-json "${g}=${gcov_json_dir}")
endforeach()
step("topo-coverage-summary (the goals: see its messages above)" ${SUMMARY_TOOL}
  --raw-dir "${RAW_DIR}" --source-dir "${SOURCE_DIR}" ${flop_args} --waivers "${WAIVERS}"
  --gcovr-json "${COVERAGE_DIR}/gcovr_summary.json"
  ${goal_args}
  --branch-goal-pct ${BRANCH_GOAL_PCT}
  --json "${COVERAGE_DIR}/summary.json" --misses "${COVERAGE_DIR}/toggle_misses.txt")
message(STATUS "coverage-report: ${COVERAGE_DIR}/index.html, ${COVERAGE_DIR}/summary.json")
