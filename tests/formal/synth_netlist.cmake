# Fixture of the synthesis-equivalence proof (b): synthesizes the core with synth_ice40 (the
# flow of the synthesis report) into a gate-level netlist, and writes a deliberately broken copy
# of that netlist: the first SB_LUT4 of the netlist with its truth table inverted (every entry
# flipped). Fails if no LUT is found, so the broken copy always differs. Both netlists are then
# flattened with Yosys's iCE40 cell models (+/ice40/cells_sim.v, read once: it takes a minute)
# and written as RTLIL (<OUT>.il, <BROKEN>.il) for the proofs.
#   cmake -DYOSYS=<yosys> -DRTL=<core.v> -DTOP=<module> -DOUT=<netlist.v> -DBROKEN=<copy.v>
#         -P synth_netlist.cmake
foreach(var YOSYS RTL TOP OUT BROKEN)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "synth_netlist: -D${var}=... is required")
  endif()
endforeach()
execute_process(COMMAND ${YOSYS} -q -l ${OUT}.log
    -p "read_verilog ${RTL}; synth_ice40 -top ${TOP}; write_verilog -noattr ${OUT}.tmp"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "synth_netlist: synth_ice40 failed (exit ${rc}); see ${OUT}.log")
endif()
file(RENAME ${OUT}.tmp ${OUT})
file(READ ${OUT} text)
string(REGEX MATCH "\\.LUT_INIT\\(16'h([0-9a-fA-F]+)\\)" lut "${text}")
if(NOT lut)
  message(FATAL_ERROR "synth_netlist: no SB_LUT4 with a LUT_INIT in ${OUT}")
endif()
set(init "${CMAKE_MATCH_1}")
math(EXPR inverted "0xffff ^ 0x${init}" OUTPUT_FORMAT HEXADECIMAL)
string(REGEX REPLACE "^0x" "" inverted "${inverted}")
string(FIND "${text}" "${lut}" at)
string(LENGTH "${lut}" len)
string(SUBSTRING "${text}" 0 ${at} head)
math(EXPR rest "${at} + ${len}")
string(SUBSTRING "${text}" ${rest} -1 tail)
file(WRITE ${BROKEN}.tmp "${head}.LUT_INIT(16'h${inverted})${tail}")
file(RENAME ${BROKEN}.tmp ${BROKEN})
message(STATUS "synth_netlist: ${OUT}; broken copy ${BROKEN}: LUT_INIT ${init} -> ${inverted}")

execute_process(COMMAND ${YOSYS} -q -l ${OUT}.flatten.log -p "read_verilog +/ice40/cells_sim.v; blackbox SB_RAM40_4K; design -save cells; read_verilog ${OUT}; hierarchy -top ${TOP}; proc; flatten; opt_clean; write_rtlil ${OUT}.il.tmp; design -load cells; read_verilog ${BROKEN}; hierarchy -top ${TOP}; proc; flatten; opt_clean; write_rtlil ${BROKEN}.il.tmp"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "synth_netlist: flattening with the cell models failed (exit ${rc}); see ${OUT}.flatten.log")
endif()
file(RENAME ${OUT}.il.tmp ${OUT}.il)
file(RENAME ${BROKEN}.il.tmp ${BROKEN}.il)
