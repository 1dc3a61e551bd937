# The synthesis report as a CTest test: a co-simulation run for the latency, then
# topo-synth-report, which exits non-zero when the design does not fit the HX8K, a tool fails
# or the latency misses its goal; then the JSON must carry every field scripts rely on.
#   cmake -DWORK=<dir> -DCOSIM=<topo-cosim> -DREPORT=<topo-synth-report> -DRTL=<v> -DTOP=<m>
#         -DCLOCK_MHZ=<n> -DWINDOW_NS=<n> -DYOSYS=<yosys> -DNEXTPNR=<nextpnr-ice40>
#         -P run_report.cmake
foreach(var WORK COSIM REPORT RTL TOP CLOCK_MHZ WINDOW_NS YOSYS NEXTPNR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_report: -D${var}=... is required")
  endif()
endforeach()
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND ${COSIM} --clock-mhz ${CLOCK_MHZ} --json ${WORK}/cosim.json
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run_report: topo-cosim failed (exit ${rc})")
endif()
execute_process(COMMAND ${REPORT} --rtl ${RTL} --top ${TOP} --work-dir ${WORK}
    --json ${WORK}/synth-report.json --cosim-json ${WORK}/cosim.json --window-ns ${WINDOW_NS}
    --target-mhz ${CLOCK_MHZ} --yosys ${YOSYS} --nextpnr ${NEXTPNR}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run_report: topo-synth-report failed (exit ${rc}); see ${WORK}")
endif()
file(READ "${WORK}/synth-report.json" json)
foreach(target xc7 ice40 ecp5 cyclone)
  foreach(key luts ffs memories logic_depth)
    string(JSON value ERROR_VARIABLE err GET "${json}" targets ${target} ${key})
    if(err OR NOT value MATCHES "^[0-9]+$")
      message(FATAL_ERROR "run_report: targets.${target}.${key} missing or not a count: ${err}")
    endif()
  endforeach()
endforeach()
string(JSON fmax ERROR_VARIABLE err GET "${json}" targets ice40 fmax_mhz)
if(err OR NOT fmax MATCHES "^[0-9]+(\\.[0-9]+)?$")
  message(FATAL_ERROR "run_report: targets.ice40.fmax_mhz missing: ${err}")
endif()
string(JSON lat ERROR_VARIABLE err GET "${json}" decision_latency latency_ns_max)
if(err)
  message(FATAL_ERROR "run_report: decision_latency.latency_ns_max missing: ${err}")
endif()
message(STATUS "run_report: fits the HX8K; iCE40 fmax ${fmax} MHz (target ${CLOCK_MHZ} MHz "
  "reported, not enforced); latency up to ${lat} ns")
