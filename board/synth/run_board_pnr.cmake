# The iCE40 HX8K board example synthesizes, places and routes (the clock's fmax is reported by
# nextpnr, not enforced here: the synthesis report, board/synth/, enforces it on five seeds).
# Enforced here, on the DDR inputs (the trigger lines, DDR_LINES of them):
# - every trigger line is constrained by the pcf to an I/O pin that is not one of the HX8K's
#   eight global-buffer input pins (nextpnr's "constrained ... to bel" lines);
# - the paths from the falling-edge input registers (SB_IO D_IN_1, launched on the negative
#   clock edge; no other register is) into the core's rising-edge flip-flops: exactly DDR_LINES
#   of them, each required within half the clock period (nextpnr-ice40 times them against the
#   clock's low time) and each with non-negative slack (from nextpnr's detailed net timings:
#   per endpoint the arrival with setup, "delay", and the required time, "budget").
# Includes are searched in the folders of the listed files.
#   cmake -DYOSYS=<yosys> -DNEXTPNR=<nextpnr-ice40> -DSOURCES=<a.v|b.v|...> -DPCF=<pcf>
#         -DTOP=<shell module> -DWORK=<dir> -DDDR_LINES=<n> -P run_board_pnr.cmake
foreach(var YOSYS NEXTPNR SOURCES PCF TOP WORK DDR_LINES)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_board_pnr: -D${var}=... is required")
  endif()
endforeach()
file(MAKE_DIRECTORY "${WORK}")
string(REPLACE "|" ";" source_list "${SOURCES}")
set(include_dirs "")
foreach(source ${source_list})
  get_filename_component(dir "${source}" DIRECTORY)
  list(APPEND include_dirs "-I${dir}")
endforeach()
list(REMOVE_DUPLICATES include_dirs)
string(REPLACE ";" " " include_words "${include_dirs}")
string(REPLACE "|" " " sources "${SOURCES}")
execute_process(COMMAND ${YOSYS} -q -l ${WORK}/yosys.log
    -p "read_verilog -sv ${include_words} ${sources}; synth_ice40 -top ${TOP} -json ${WORK}/board.json"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run_board_pnr: synth_ice40 failed (exit ${rc}); see ${WORK}/yosys.log")
endif()
execute_process(COMMAND ${NEXTPNR} --hx8k --package ct256 --json ${WORK}/board.json
    --pcf ${PCF} --pcf-allow-unconstrained --freq 200 --timing-allow-fail --seed 1
    --report ${WORK}/nextpnr.json --detailed-timing-report
  RESULT_VARIABLE rc OUTPUT_FILE ${WORK}/nextpnr.log ERROR_FILE ${WORK}/nextpnr.log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run_board_pnr: nextpnr-ice40 failed (exit ${rc}); see ${WORK}/nextpnr.log")
endif()
file(READ ${WORK}/nextpnr.json report)
string(JSON clocks LENGTH "${report}" fmax)
if(NOT clocks EQUAL 1)
  message(FATAL_ERROR "run_board_pnr: expected one clock in ${WORK}/nextpnr.json, found ${clocks}")
endif()
string(JSON clk MEMBER "${report}" fmax 0)
string(JSON fmax GET "${report}" fmax ${clk} achieved)
string(JSON constraint GET "${report}" fmax ${clk} constraint)

# The trigger lines' pins: constrained, and none on a global-buffer input pin (the HX8K's
# GBIN pads: C8, F7, G1, H11, H16, J3, K9, R9).
set(gbin_bels X17/Y33/io0 X16/Y33/io1 X0/Y17/io0 X33/Y16/io1 X33/Y17/io0 X0/Y16/io1
  X17/Y0/io0 X16/Y0/io1)
file(STRINGS ${WORK}/nextpnr.log placed REGEX "constrained '[^']+' to bel '[^']+'")
set(trigger_pins 0)
foreach(line ${placed})
  string(REGEX MATCH "constrained '([^']+)' to bel '([^']+)'" _ "${line}")
  set(port "${CMAKE_MATCH_1}")
  set(bel "${CMAKE_MATCH_2}")
  if(port MATCHES "^m[12]_(l1_i|mc_i\\[[0-9]+\\])$")
    math(EXPR trigger_pins "${trigger_pins} + 1")
    list(FIND gbin_bels "${bel}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "run_board_pnr: trigger line ${port} is on a global-buffer input pin "
        "(${bel}); see ${PCF}")
    endif()
  endif()
endforeach()
if(NOT trigger_pins EQUAL DDR_LINES)
  message(FATAL_ERROR "run_board_pnr: ${trigger_pins} trigger lines constrained to pins by "
    "${PCF}, expected ${DDR_LINES}")
endif()

# Times in the report are ns with up to 16 digits; to_ps writes them as whole ps (rounded).
function(to_ps ns out)
  if(NOT ns MATCHES "^([0-9]+)(\\.([0-9]*))?$")
    message(FATAL_ERROR "run_board_pnr: not a time in ns: ${ns}")
  endif()
  set(whole "${CMAKE_MATCH_1}")
  set(frac "${CMAKE_MATCH_3}0000")
  string(SUBSTRING "${frac}" 0 4 frac)
  string(REGEX REPLACE "^0+([0-9])" "\\1" frac "${frac}")
  math(EXPR ps "(${whole} * 10000 + ${frac} + 5) / 10")
  set(${out} ${ps} PARENT_SCOPE)
endfunction()

# The half-cycle paths: every net timed from the falling edge, with its endpoints (flat objects,
# keys sorted, as nextpnr writes them).
set(num "[0-9.]+")
set(endpoint "\\{\"budget\": ${num}, \"cell\": \"[^\"]*\", \"delay\": ${num}, \"event\": \"[^\"]*\", \"port\": \"[^\"]*\"\\}")
string(REGEX MATCHALL
  "\\{\"driver\": \"[^\"]*\", \"endpoints\": \\[(${endpoint}(, )?)+\\], \"event\": \"negedge ${clk}\", \"net\": \"[^\"]*\", \"port\": \"[^\"]*\"\\}"
  nets "${report}")
# The clock's constraint (MHz, e.g. 201.1262969970703) in kHz, for half its period in ps.
string(REGEX MATCH "\\.([0-9]*)" _ "${constraint}")
set(frac "${CMAKE_MATCH_1}000")
string(SUBSTRING "${frac}" 0 3 frac)
string(REGEX REPLACE "\\..*$" "" mhz_int "${constraint}")
string(REGEX REPLACE "^0+([0-9])" "\\1" frac "${frac}")
math(EXPR half_period_ps "500000000 / (${mhz_int} * 1000 + ${frac})")
set(paths 0)
set(worst_slack "")
set(worst_path "")
foreach(net ${nets})
  string(REGEX MATCH "\"driver\": \"([^\"]*)\"" _ "${net}")
  set(driver "${CMAKE_MATCH_1}")
  string(REGEX MATCH "\"net\": \"([^\"]*)\", \"port\": \"([^\"]*)\"\\}$" _ "${net}")
  set(net_name "${CMAKE_MATCH_1}")
  set(driver_port "${CMAKE_MATCH_2}")
  if(NOT driver_port STREQUAL "D_IN_1")
    message(FATAL_ERROR "run_board_pnr: ${driver}.${driver_port} is launched on the falling edge "
      "but is not an SB_IO's D_IN_1 (the board's DDR inputs must be the I/O cells' registers)")
  endif()
  string(REGEX MATCHALL "${endpoint}" endpoints "${net}")
  foreach(ep ${endpoints})
    string(REGEX MATCH "\"budget\": (${num}), \"cell\": \"([^\"]*)\", \"delay\": (${num}), \"event\": \"([^\"]*)\", \"port\": \"([^\"]*)\"" _ "${ep}")
    set(budget "${CMAKE_MATCH_1}")
    set(sink "${CMAKE_MATCH_2}.${CMAKE_MATCH_5}")
    set(delay "${CMAKE_MATCH_3}")
    set(event "${CMAKE_MATCH_4}")
    if(NOT event STREQUAL "posedge ${clk}")
      message(FATAL_ERROR "run_board_pnr: a falling-edge path ends at ${event}: ${driver}.${driver_port} -> ${sink}")
    endif()
    to_ps(${budget} budget_ps)
    to_ps(${delay} delay_ps)
    math(EXPR off "${budget_ps} - ${half_period_ps}")
    if(off GREATER 2 OR off LESS -2)
      message(FATAL_ERROR "run_board_pnr: the falling-edge path ${driver}.${driver_port} -> "
        "${sink} is required in ${budget_ps} ps, not half the period (${half_period_ps} ps)")
    endif()
    math(EXPR slack "${budget_ps} - ${delay_ps}")
    if(worst_slack STREQUAL "" OR slack LESS worst_slack)
      set(worst_slack ${slack})
      set(worst_delay ${delay_ps})
      set(worst_path "${driver}.${driver_port} -> ${sink} (net ${net_name})")
    endif()
    math(EXPR paths "${paths} + 1")
  endforeach()
endforeach()
if(NOT paths EQUAL DDR_LINES)
  message(FATAL_ERROR "run_board_pnr: ${paths} paths timed from the falling edge of ${clk}, "
    "expected ${DDR_LINES} (one per DDR input); see ${WORK}/nextpnr.json")
endif()
if(worst_slack LESS 0)
  message(FATAL_ERROR "run_board_pnr: a half-cycle path misses its ${half_period_ps} ps: "
    "${worst_path}, ${worst_delay} ps, slack ${worst_slack} ps")
endif()
message(STATUS "run_board_pnr: placed and routed; fmax of ${clk} ${fmax} MHz (constraint "
  "${constraint} MHz; not enforced here). ${DDR_LINES} trigger lines on I/O pins (no global-"
  "buffer pin); ${paths} half-cycle paths (negedge -> posedge ${clk}), each required in "
  "${half_period_ps} ps, half the period; worst ${worst_delay} ps, slack ${worst_slack} ps: "
  "${worst_path}")
