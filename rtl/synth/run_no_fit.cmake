# Shows that topo-synth-report fails when the design does not fit: the core on an iCE40 LP384
# (qn32 package). Passes only if the report exits 1 and says the design does not fit.
#   cmake -DREPORT=<topo-synth-report> -DRTL=<v> -DTOP=<m> -DWORK=<dir> -DYOSYS=<yosys>
#         -DNEXTPNR=<nextpnr-ice40> -P run_no_fit.cmake
foreach(var REPORT RTL TOP WORK YOSYS NEXTPNR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_no_fit: -D${var}=... is required")
  endif()
endforeach()
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND ${REPORT} --rtl ${RTL} --top ${TOP} --work-dir ${WORK}
    --json ${WORK}/synth-report.json --targets ice40 --device lp384 --package qn32
    --yosys ${YOSYS} --nextpnr ${NEXTPNR}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT out MATCHES "does NOT fit")
  message(FATAL_ERROR "run_no_fit: expected exit 1 and 'does NOT fit', got exit ${rc}:\n${out}${err}")
endif()
message(STATUS "run_no_fit: the report fails on the LP384, as it must")
