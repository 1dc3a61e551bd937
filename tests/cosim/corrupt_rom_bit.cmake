# Writes a copy of the generated 200 MHz core with one ROM bit flipped: bin 19-49, MAGIC-I
# macrocell 0 no longer accepts MAGIC-II macrocell 1. Fails if the line is not found, so the
# test can never run against an unmodified copy.
#   cmake -DIN=<rtl file> -DOUT=<copy> -P corrupt_rom_bit.cmake
file(READ "${IN}" text)
set(good "selection_rom[9'h0] = 19'b0000000000000000111;")
set(bad  "selection_rom[9'h0] = 19'b0000000000000000101;")
string(FIND "${text}" "${good}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "corrupt_rom_bit: ROM word for bin 0, M1 0 not found in ${IN}")
endif()
string(REPLACE "${good}" "${bad}" text "${text}")
file(WRITE "${OUT}" "${text}")
