# Writes a deliberately broken copy of the generated core, for the tests that show that each
# proof can fail. Each variant changes exactly one thing; the script fails if the text it
# changes is not found (so a test can never run on an unmodified copy) or found more than once.
#   cmake -DSRC=<rtl file> -DOUT=<copy> -DVARIANT=<name> -P break_core.cmake
# Variants:
#   rom_bit      one ROM bit flipped: Az bin 19-49, MAGIC-I macrocell 0 no longer accepts
#                MAGIC-II macrocell 1
#   hit_gate     a broken gate in the decision: table row 7 counts whether or not MAGIC-I
#                macrocell 7 fired
#   fail_open    a broken gate in the fail-open term: az_valid no longer forces an accept
#   veto_hold    the veto line rises with the raw MAGIC-I L1 line, either sample (veto without
#                a decision)
#   counter_wrap (rtl/topo_veto_board_counter.v) the counter no longer stops at all ones: the
#                saturation flag is never set, so the count wraps with its top segment
#   latency      MAGIC-II's completion of a capture from a rising-edge sample reads the start
#                in front of its register instead of the registered one: such captures complete
#                (and pair) one cycle early
#   latency_fall a MAGIC-I capture that starts in a falling-edge sample completes one step early,
#                in the step a capture from the rising-edge sample of its step completes (its
#                window shift reads the start instead of its first stage: one cycle short):
#                the decision no longer one step later for it
foreach(var SRC OUT VARIANT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "break_core: -D${var}=... is required")
  endif()
endforeach()
file(READ "${SRC}" text)
if(VARIANT STREQUAL "rom_bit")
  set(good "selection_rom[9'h0] = 19'b0000000000000000111;")
  set(bad  "selection_rom[9'h0] = 19'b0000000000000000101;")
elseif(VARIANT STREQUAL "hit_gate")
  set(good "(pair_m1_q[7] ? tc_row7_q : 19'h0)")
  set(bad  "(1'b1 ? tc_row7_q : 19'h0)")
elseif(VARIANT STREQUAL "fail_open")
  set(good "(ctrl_az_valid_q & ")
  set(bad  "(1'b1 & ")
elseif(VARIANT STREQUAL "veto_hold")
  set(good "assign veto_d = (vetoes | ")
  set(bad  "assign veto_d = (vetoes | (|m1_l1_i) | ")
elseif(VARIANT STREQUAL "latency")
  set(good "| m2_rise_done);")
  set(bad  "| m2_starts_d[0]);")
elseif(VARIANT STREQUAL "latency_fall")
  set(good "= m1_window_fall_q[0];")
  set(bad  "= m1_starts_q[1];")
elseif(VARIANT STREQUAL "counter_wrap")
  set(good "sat_d = sat_q | (")
  set(bad  "sat_d = 1'b0 & (")
else()
  message(FATAL_ERROR "break_core: unknown VARIANT '${VARIANT}'")
endif()
string(FIND "${text}" "${good}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "break_core: '${good}' not found in ${SRC} (variant ${VARIANT})")
endif()
string(FIND "${text}" "${good}" last REVERSE)
if(NOT last EQUAL at)
  message(FATAL_ERROR "break_core: '${good}' occurs more than once in ${SRC} (variant "
    "${VARIANT}): the change would not be one")
endif()
string(REPLACE "${good}" "${bad}" text "${text}")
file(WRITE "${OUT}.tmp" "${text}")
file(RENAME "${OUT}.tmp" "${OUT}")
