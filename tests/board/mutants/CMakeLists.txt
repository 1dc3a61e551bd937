# tests/board/mutants/: the board's mutants. Yosys's `mutate` draws them over the hand-written
# board modules (board/topo_veto_board.v, topo_veto_board_counter.v, topo_ddr_in.v; the generated
# core is read as a black box and not mutated), all in one netlist behind the selector mutsel
# (gen_board_mutants.cmake); Verilated once with the committed core; the runner library
# (topo_board_mutants: board_mutants.hpp) runs the board bench's checks on a mutant and proves a
# survivor equivalent with Yosys. The product tool that runs them all is topo-mutants.
#
# The iCE40 shell (board/examples/ice40_hx8k/) is not mutated: its PLL and SB_IO cells have no
# simulation model the board bench can clock (the shell's clock is the PLL's output from a
# 12 MHz pin), and Yosys's mutate finds no logic cell in them but the reset's AND gate.

find_program(YOSYS_BIN yosys REQUIRED)
# ABC as Yosys ships it (the yosys package): its PDR proves a counter's mutant in the module alone.
find_program(YOSYS_ABC_BIN yosys-abc REQUIRED)

# How many, which: one seed, Yosys's even sampling over the design (see gen_board_mutants.cmake).
set(TOPO_BOARD_MUTANTS_COUNT 600)
set(TOPO_BOARD_MUTANTS_SEED 1)
set(TOPO_BOARD_MUTANTS_SEL_BITS 10)

set(out "${CMAKE_CURRENT_BINARY_DIR}/generated")
set(TOPO_BOARD_MUTANTS_NETLIST "${out}/board_mutants.v")
set(TOPO_BOARD_MUTANTS_JSON "${out}/board_mutants.json")
set(mutant_sources "${TOPO_BOARD_DIR}/topo_veto_board.v" "${TOPO_BOARD_DIR}/topo_veto_board_counter.v"
  "${TOPO_BOARD_DDR_GENERIC}")
set(rel_sources "")
foreach(src ${mutant_sources})
  file(RELATIVE_PATH rel "${CMAKE_SOURCE_DIR}" "${src}")
  list(APPEND rel_sources "${rel}")
endforeach()
string(REPLACE ";" "|" rel_sources "${rel_sources}")
file(RELATIVE_PATH rel_core "${CMAKE_SOURCE_DIR}" "${TOPO_BOARD_CORE}")
set(rel_includes "")
foreach(dir ${TOPO_BOARD_INCLUDE_DIRS})
  file(RELATIVE_PATH rel "${CMAKE_SOURCE_DIR}" "${dir}")
  list(APPEND rel_includes "${rel}")
endforeach()
string(REPLACE ";" "|" rel_includes "${rel_includes}")
add_custom_command(
  OUTPUT "${TOPO_BOARD_MUTANTS_NETLIST}" "${out}/board_mutants.inc" "${TOPO_BOARD_MUTANTS_JSON}"
    "${out}/mutate.ys" "${out}/board_mutants_list.txt"
  COMMAND ${CMAKE_COMMAND} -DYOSYS=${YOSYS_BIN} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT_DIR=${out}
    -DCOUNT=${TOPO_BOARD_MUTANTS_COUNT} -DSEED=${TOPO_BOARD_MUTANTS_SEED}
    -DSEL_BITS=${TOPO_BOARD_MUTANTS_SEL_BITS} "-DSOURCES=${rel_sources}" -DBLACKBOX=${rel_core}
    "-DINCLUDE_DIRS=${rel_includes}" -P ${CMAKE_CURRENT_SOURCE_DIR}/gen_board_mutants.cmake
  DEPENDS ${mutant_sources} "${TOPO_BOARD_CORE}" "${TOPO_BOARD_DIR}/topo_veto_board_regs.vh"
    "${TOPO_BOARD_CORE_INST}"
    ${CMAKE_CURRENT_SOURCE_DIR}/gen_board_mutants.cmake
  COMMENT "Drawing the board's mutants (Yosys mutate, ${TOPO_BOARD_MUTANTS_COUNT}, seed ${TOPO_BOARD_MUTANTS_SEED})"
  VERBATIM)
add_custom_target(topo_board_mutants_generated DEPENDS "${TOPO_BOARD_MUTANTS_NETLIST}"
  "${out}/board_mutants.inc" "${TOPO_BOARD_MUTANTS_JSON}")

# One model: the mutant netlist with the committed core, under a top with the board's ports
# and mutsel (board_mutants_top.sv.in).
set(SEL_BITS ${TOPO_BOARD_MUTANTS_SEL_BITS})
configure_file(board_mutants_top.sv.in "${out}/board_mutants_top.sv" @ONLY)
topo_verilate_library(topo_board_mutants_model PREFIX Vtopo_veto_board_mutants
  TOP topo_veto_board RUNTIME
  SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/board_mutants.vlt" "${out}/board_mutants_top.sv"
    "${TOPO_BOARD_MUTANTS_NETLIST}" "${TOPO_BOARD_CORE}"
  INCLUDE_DIRS "${TOPO_BOARD_DIR}"
  # Without its DFG optimization: it dissolves the forceable seg_d of the 32-bit counters (seen
  # with five of them in the board), which the runner's preload needs.
  ARGS -fno-dfg)
# (The netlist is written by one target only: two targets running its command at once collide.)
add_dependencies(topo_board_mutants_model_verilated topo_board_mutants_generated)

# The runner and the equivalence check, for the tests here and for topo-mutants.
add_library(topo_board_mutants STATIC board_mutants.cpp board_mutants_equiv.cpp)
add_dependencies(topo_board_mutants topo_board_mutants_generated topo_abc_cpu_clock)
target_include_directories(topo_board_mutants PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
  PRIVATE "${out}" "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_compile_definitions(topo_board_mutants PRIVATE
  TOPO_YOSYS_BIN="${YOSYS_BIN}"
  TOPO_YOSYS_ABC_BIN="${YOSYS_ABC_BIN}"
  TOPO_ABC_CPU_CLOCK="$<TARGET_FILE:topo_abc_cpu_clock>"
  TOPO_BOARD_MUTANTS_NETLIST="${TOPO_BOARD_MUTANTS_NETLIST}"
  TOPO_BOARD_MUTANTS_CORE="${TOPO_BOARD_CORE}"
  # The board top's proof assumes a guarantee of the core, proven on it first with the formal
  # tests' harness and script (tests/formal: formal_induct_patterns_gated*).
  TOPO_BOARD_MUTANTS_CORE_INST="${TOPO_BOARD_CORE_INST}"
  TOPO_BOARD_MUTANTS_GUARANTEE_HARNESS="${CMAKE_SOURCE_DIR}/tests/formal/patterns_gated_aiger_top.sv"
  TOPO_BOARD_MUTANTS_GUARANTEE_SCRIPT="${CMAKE_SOURCE_DIR}/tests/formal/proof_patterns_gated.ys.in"
  TOPO_BOARD_MUTANTS_AIGER_LOWER="${CMAKE_SOURCE_DIR}/tests/formal/aiger_lower.ys"
  TOPO_BOARD_MUTANTS_SEL_BITS=${TOPO_BOARD_MUTANTS_SEL_BITS}
  TOPO_BOARD_MUTANTS_WORK="${CMAKE_CURRENT_BINARY_DIR}/equiv"
  # The local proof: the drawing's script (its reads, relative to the source tree) and list.
  TOPO_BOARD_MUTANTS_SCRIPT="${out}/mutate.ys"
  TOPO_BOARD_MUTANTS_LIST="${out}/board_mutants_list.txt"
  TOPO_BOARD_MUTANTS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(topo_board_mutants PRIVATE topo_board_mutants_model topo_tb topo_kernel
  topo_board_regs)
topo_warnings(topo_board_mutants)

# A command line for debugging: one mutant, all, or a seeded sample (the product tool is
# topo-mutants --module board).
add_executable(board_mutants_run board_mutants_run.cpp)
target_link_libraries(board_mutants_run PRIVATE topo_board_mutants)
topo_warnings(board_mutants_run)

# The tests: the list, the checks on the unmutated board and on known mutants, the equivalence
# check both ways.
add_executable(test_board_mutants test_board_mutants.cpp)
target_link_libraries(test_board_mutants PRIVATE topo_board_mutants GTest::gtest_main)
target_compile_definitions(test_board_mutants PRIVATE
  TOPO_BOARD_MUTANTS_NETLIST="${TOPO_BOARD_MUTANTS_NETLIST}"
  # The formal test's broken copy of the core for the guarantee (a pattern not AND-ed with valid).
  TOPO_BOARD_MUTANTS_UNGATED="${CMAKE_SOURCE_DIR}/tests/formal/mutate_patterns_ungated.ys")
topo_warnings(test_board_mutants)
# The proofs write their files into one folder per mutant (equiv/<id>), as topo-mutants does in
# mutants_sample: never at the same time (RESOURCE_LOCK).
gtest_discover_tests(test_board_mutants TEST_PREFIX "board_mutants." DISCOVERY_TIMEOUT 60
  TEST_FILTER "-*Equivalence*" PROPERTIES LABELS board RESOURCE_LOCK board_mutants_equiv)
# The equivalence check both ways runs Yosys on the whole board twice (minutes on this machine):
# not in the default suite; -DTOPO_BOARD_MUTANTS_EQUIV_TEST=ON adds it (label mutants_equiv).
option(TOPO_BOARD_MUTANTS_EQUIV_TEST "Test the board mutants' equivalence check (slow)" OFF)
if(TOPO_BOARD_MUTANTS_EQUIV_TEST)
  add_test(NAME board_mutants_equivalence COMMAND test_board_mutants
    --gtest_filter=*Equivalence*)
  set_tests_properties(board_mutants_equivalence PROPERTIES LABELS "board;mutants_equiv"
    TIMEOUT 3600)
endif()
# Same seed, same list: drawn again into another folder, the same records.
add_test(NAME board_mutants_list_reproducible
  COMMAND ${CMAKE_COMMAND} -DYOSYS=${YOSYS_BIN} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/redrawn
    -DCOUNT=${TOPO_BOARD_MUTANTS_COUNT} -DSEED=${TOPO_BOARD_MUTANTS_SEED}
    -DSEL_BITS=${TOPO_BOARD_MUTANTS_SEL_BITS} "-DSOURCES=${rel_sources}" -DBLACKBOX=${rel_core}
    "-DINCLUDE_DIRS=${rel_includes}" -DCOMPARE_WITH=${out}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/gen_board_mutants.cmake)
set_tests_properties(board_mutants_list_reproducible PROPERTIES LABELS board)
