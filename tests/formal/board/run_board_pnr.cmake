# The iCE40 HX8K board example synthesizes, places and routes (timing is reported by nextpnr,
# not enforced: the iCE40 does not reach 200 MHz).
#   cmake -DYOSYS=<yosys> -DNEXTPNR=<nextpnr-ice40> -DSOURCES=<a.v|b.v|...> -DPCF=<pcf>
#         -DWORK=<dir> -P run_board_pnr.cmake
foreach(var YOSYS NEXTPNR SOURCES PCF WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_board_pnr: -D${var}=... is required")
  endif()
endforeach()
file(MAKE_DIRECTORY "${WORK}")
string(REPLACE "|" " " sources "${SOURCES}")
execute_process(COMMAND ${YOSYS} -q -l ${WORK}/yosys.log
    -p "read_verilog -sv ${sources}; synth_ice40 -top topo_veto_board_ice40_hx8k -json ${WORK}/board.json"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run_board_pnr: synth_ice40 failed (exit ${rc}); see ${WORK}/yosys.log")
endif()
execute_process(COMMAND ${NEXTPNR} --hx8k --package ct256 --json ${WORK}/board.json
    --pcf ${PCF} --pcf-allow-unconstrained --freq 200 --timing-allow-fail --seed 1
    --report ${WORK}/nextpnr.json
  RESULT_VARIABLE rc OUTPUT_FILE ${WORK}/nextpnr.log ERROR_FILE ${WORK}/nextpnr.log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run_board_pnr: nextpnr-ice40 failed (exit ${rc}); see ${WORK}/nextpnr.log")
endif()
file(READ ${WORK}/nextpnr.json report)
string(JSON fmax GET "${report}" fmax clk achieved)
message(STATUS "run_board_pnr: placed and routed; fmax of clk ${fmax} MHz (not enforced)")
