# tests/interface/: the one list of the core's ports (sim/include/topo/board_interface.def)
# against what is built from it: the recorded kernel's ports, the committed cores and their
# generated instantiation includes. All labelled "interface".

find_program(VERILATOR_BIN verilator REQUIRED)
find_program(YOSYS_BIN yosys REQUIRED)

add_executable(test_board_interface test_board_interface.cpp)
target_link_libraries(test_board_interface PRIVATE topo_netlist topo_rtl_models
  GTest::gtest_main)
target_compile_definitions(test_board_interface PRIVATE
  TOPO_RTL_DIR="${CMAKE_SOURCE_DIR}/rtl")
topo_warnings(test_board_interface)
gtest_discover_tests(test_board_interface DISCOVERY_TIMEOUT 60 PROPERTIES LABELS interface)

# Each include, used the way the harnesses use it, against its committed core: a port of the
# list missing from the core, or one the include connects that the core lacks, fails the lint
# (Verilator -Wall: PINMISSING / PINNOTFOUND) and the read (Yosys: hierarchy -check).
foreach(mhz ${TOPO_RTL_CLOCKS})
  set(core "${CMAKE_SOURCE_DIR}/rtl/topo_veto_core_${mhz}mhz.v")
  set(inst "topo_veto_core_${mhz}mhz_inst.vh")
  add_test(NAME interface_inst_verilator_lint_${mhz}mhz
    COMMAND ${VERILATOR_BIN} --lint-only -Wall -I${CMAKE_SOURCE_DIR}/rtl
      "-DCORE_INST=\"${inst}\"" --top-module inst_user
      ${CMAKE_CURRENT_SOURCE_DIR}/inst_user.v ${core})
  add_test(NAME interface_inst_yosys_read_${mhz}mhz
    COMMAND ${YOSYS_BIN} -q -e ".*" -p
      "read_verilog -sv -I${CMAKE_SOURCE_DIR}/rtl -DCORE_INST=\"${inst}\" ${CMAKE_CURRENT_SOURCE_DIR}/inst_user.v ${core}; hierarchy -check -top inst_user; proc; check -assert")
  set_tests_properties(interface_inst_verilator_lint_${mhz}mhz interface_inst_yosys_read_${mhz}mhz
    PROPERTIES LABELS interface)
endforeach()
