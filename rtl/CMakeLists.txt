# rtl/: the generated cores (one per supported clock) and their instance includes, written from
# hls/ by topo-rtlgen and committed. The tests here check that it is up to date and clean for Verilator and Yosys.

find_program(VERILATOR_BIN verilator REQUIRED)
find_program(YOSYS_BIN yosys REQUIRED)

foreach(mhz ${TOPO_RTL_CLOCKS})
  set(module topo_veto_core_${mhz}mhz)
  set(committed "${CMAKE_CURRENT_SOURCE_DIR}/${module}.v")

  # The committed file must be exactly what the generator writes from the current kernel and
  # tables (regenerate with the regen-rtl target).
  add_test(NAME rtl_up_to_date_${mhz}mhz
    COMMAND ${CMAKE_COMMAND} -E compare_files "${TOPO_RTL_GENERATED_DIR}/${module}.v" "${committed}")

  add_test(NAME rtl_inst_up_to_date_${mhz}mhz
    COMMAND ${CMAKE_COMMAND} -E compare_files "${TOPO_RTL_GENERATED_DIR}/${module}_inst.vh"
      "${CMAKE_CURRENT_SOURCE_DIR}/${module}_inst.vh")

  add_test(NAME rtl_verilator_lint_${mhz}mhz
    COMMAND ${VERILATOR_BIN} --lint-only -Wall "${committed}")

  # Any Yosys warning fails the read.
  add_test(NAME rtl_yosys_read_${mhz}mhz
    COMMAND ${YOSYS_BIN} -q -e ".*"
      -p "read_verilog ${committed}; hierarchy -check -top ${module}; proc; check -assert")
endforeach()
