# Shows that topo-synth-report can fail. MODE=no_fit: the core on an iCE40 LP384 (qn32), which
# it does not fit; passes only if the report exits 1 and says so. MODE=missed_clock: the HX8K
# with --require-clock and a 1000 MHz target no iCE40 reaches; passes only if the report exits
# 1 and says the target is not met.
#   cmake -DMODE=no_fit|missed_clock -DREPORT=<topo-synth-report> -DRTL=<v> -DTOP=<m>
#         -DWORK=<dir> -DYOSYS=<yosys> -DNEXTPNR=<nextpnr-ice40> -P run_no_fit.cmake
foreach(var MODE REPORT RTL TOP WORK YOSYS NEXTPNR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_no_fit: -D${var}=... is required")
  endif()
endforeach()
if(MODE STREQUAL "no_fit")
  set(args --device lp384 --package qn32)
  set(expect "does NOT fit")
elseif(MODE STREQUAL "missed_clock")
  set(args --target-mhz 1000 --require-clock)
  set(expect "target 1000 MHz, margin .*NOT met")
else()
  message(FATAL_ERROR "run_no_fit: MODE must be no_fit or missed_clock")
endif()
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND ${REPORT} --rtl ${RTL} --top ${TOP} --work-dir ${WORK}
    --json ${WORK}/synth-report.json --targets ice40 ${args} --yosys ${YOSYS} --nextpnr ${NEXTPNR}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT out MATCHES "${expect}")
  message(FATAL_ERROR "run_no_fit: expected exit 1 and /${expect}/, got exit ${rc}:\n${out}${err}")
endif()
message(STATUS "run_no_fit: the report fails (${MODE}), as it must")
