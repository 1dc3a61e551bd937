# Writes a deliberately broken copy of the generated core, for the tests that show that each
# proof can fail. Each variant changes exactly one thing; the script fails if the text it
# changes is not found, so a test can never run on an unmodified copy.
#   cmake -DSRC=<rtl file> -DOUT=<copy> -DVARIANT=<name> -P break_core.cmake
# Variants:
#   rom_bit      one ROM bit flipped: Az bin 19-49, MAGIC-I macrocell 0 no longer accepts
#                MAGIC-II macrocell 1
#   hit_gate     a broken gate in the decision: row 7 of the ROM counts whether or not MAGIC-I
#                macrocell 7 fired
#   fail_open    a broken gate in the fail-open term: az_valid no longer forces an accept
#   veto_hold    the veto counter is reloaded without a decision (veto rises unpaired)
#   counter_wrap (rtl/topo_veto_board_counter.v) the counter no longer stops at all ones: the
#                saturation flag is never set, so the count wraps with its top segment
#   latency      MAGIC-II delay 0 takes the first delay register instead of the synchronizer:
#                one cycle more latency for MAGIC-II edges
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
  set(good "(pair_m1_q[7] ? selection_rom[{pair_table_q, 5'h7}] : 19'h0);")
  set(bad  "(1'b1 ? selection_rom[{pair_table_q, 5'h7}] : 19'h0);")
elseif(VARIANT STREQUAL "fail_open")
  set(good "| ~ctrl_az_valid_q |")
  set(bad  "| 1'b0 |")
elseif(VARIANT STREQUAL "veto_hold")
  set(good "(veto_count_q == 5'h0) ? 5'h0 :")
  set(bad  "(veto_count_q == 5'h0) ? {4'h0, m1_l1_i} :")
elseif(VARIANT STREQUAL "latency")
  set(good "(ctrl_m2_delay_q == 4'd1) ? m2_delay1_q :\n      m2_sync2_q;")
  set(bad  "(ctrl_m2_delay_q == 4'd1) ? m2_delay1_q :\n      m2_delay1_q;")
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
string(REPLACE "${good}" "${bad}" text "${text}")
file(WRITE "${OUT}.tmp" "${text}")
file(RENAME "${OUT}.tmp" "${OUT}")
