# tests/board/: the board top (rtl/topo_veto_board.v) Verilated and driven through its register
# bus and trigger pins, with the golden reference in lockstep (test_board_regs), the same tests
# against a board whose register map has two addresses swapped (must fail), and the register
# description's generator, topo-regmap (test_regmap). All labelled "board".

# The board with the generic behavioural DDR input register (rtl/topo_ddr_in.v).
set(board_test_rtl
  "${CMAKE_SOURCE_DIR}/rtl/topo_veto_board.v"
  "${CMAKE_SOURCE_DIR}/rtl/topo_veto_board_counter.v"
  "${CMAKE_SOURCE_DIR}/rtl/topo_veto_core_200mhz.v"
  "${CMAKE_SOURCE_DIR}/rtl/topo_ddr_in.v")

# topo_board_test(<test executable> <model prefix> <folder of topo_veto_board_regs.vh> <its
# file>): the board Verilated with that register map into model <prefix> (at build time: the
# mutant's register map is written by topo-regmap), and the test built against it.
function(topo_board_test name prefix regs_dir regs_file)
  topo_verilate_library(${prefix}_model PREFIX ${prefix} TOP topo_veto_board RUNTIME
    SOURCES ${board_test_rtl}
    INCLUDE_DIRS "${regs_dir}" "${CMAKE_SOURCE_DIR}/rtl"
    DEPENDS "${regs_file}" "${CMAKE_SOURCE_DIR}/rtl/topo_veto_core_200mhz_inst.vh")
  add_executable(${name} test_board_regs.cpp)
  target_compile_definitions(${name} PRIVATE TOPO_BOARD_MODEL=${prefix}
    "TOPO_BOARD_MODEL_HEADER=\"${prefix}.h\"")
  target_link_libraries(${name} PRIVATE ${prefix}_model topo_tb topo_kernel topo_board_regs
    GTest::gtest_main)
  topo_warnings(${name})
endfunction()

# The board as committed.
topo_board_test(test_board_regs Vtopo_veto_board "${CMAKE_SOURCE_DIR}/rtl"
  "${CMAKE_SOURCE_DIR}/rtl/topo_veto_board_regs.vh")
gtest_discover_tests(test_board_regs TEST_PREFIX "board_regs." DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS board)

# The mutant: MASK_M1 and MASK_M2 trade addresses in the register map (the write decode and the
# read table alike, so every register still reads back what was written to its address). The
# tests must fail, and the one that must catch it is the masks' effect on the trigger path.
set(swap_dir "${CMAKE_CURRENT_BINARY_DIR}/regs_swap_decode")
set(swap_vh "${swap_dir}/topo_veto_board_regs.vh")
add_custom_command(
  OUTPUT "${swap_vh}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${swap_dir}"
  COMMAND topo-regmap --regs "${TOPO_REGS_DESCRIPTION}" --source-root "${CMAKE_SOURCE_DIR}"
          --mutate swap_decode --swap MASK_M1,MASK_M2 --verilog "${swap_vh}"
  DEPENDS topo-regmap "${TOPO_REGS_DESCRIPTION}"
  COMMENT "Writing a broken register map (MASK_M1 and MASK_M2 swapped) for tests/board"
  VERBATIM)
topo_board_test(test_board_regs_swap_decode Vtopo_veto_board_swap_decode "${swap_dir}" "${swap_vh}")
add_test(NAME board_regs_detects_swap_decode COMMAND test_board_regs_swap_decode)
set_tests_properties(board_regs_detects_swap_decode PROPERTIES LABELS board
  PASS_REGULAR_EXPRESSION "\\[  FAILED  \\] BoardTriggerPath\\.MasksTakeEffect")

# The generator: parsing, its checks with FILE:LINE messages, and the tool's behaviour.
add_executable(test_regmap test_regmap.cpp)
target_link_libraries(test_regmap PRIVATE topo_regmap topo_test_run_tool GTest::gtest_main)
target_compile_definitions(test_regmap PRIVATE TOPO_REGMAP_BIN="$<TARGET_FILE:topo-regmap>"
  TOPO_REGS_DESCRIPTION="${TOPO_REGS_DESCRIPTION}")
add_dependencies(test_regmap topo-regmap)
topo_warnings(test_regmap)
gtest_discover_tests(test_regmap TEST_PREFIX "regs." PROPERTIES LABELS board)
