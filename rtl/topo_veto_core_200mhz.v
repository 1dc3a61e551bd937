// Generated file: do not edit. Regenerate with: cmake --build <build> --target regen-rtl
// Generator: topo-rtlgen (hls/gen/rtlgen.cpp), recording VetoKernel<BoardConfig<200>>::step() of hls/include/topo_hls/kernel.hpp
// Timing (sim/TIMING.md): window 2, busy 20, coincidence +-18, veto hold 20 cycles at 200 MHz
// Size: 71 registers, 989 flip-flops
// Inputs (SHA-256):
//   0d3b309bac48fd131d95e5881dafe24b5241b204332b5ae5430ee2fdbd8c99a5  hls/include/topo_hls/config.hpp
//   4a9e10735a5596c74f45f1c444d1f5dc2b8d6a98baf3aac3896a39cc3f512fab  hls/include/topo_hls/kernel.hpp
//   f2390331a48cc08360984a5cfe75daa37c9ade17fd84f3be9c96347fbb55dd93  hls/include/topo_hls/bits.hpp
//   170512a1d2973f096aaef9130d73e06b19f930d00dc48def2c6cdaa0d93c8b58  hls/include/topo_hls/rom.hpp
//   123380e8907ffc7ebc4a90952c1825646a722476b2eab1b9274afe51180aa0dc  hls/include/topo_hls/sym.hpp
//   5e4666a9f69a1b18301317df505e984558d7c6c53546d8868dfe1c3ca473e4b4  hls/include/topo_hls/record.hpp
//   0c5289a766c089652ac3eeb76df4d17f40f8369714d443a8030e5d0899f15231  hls/include/topo_hls/netlist.hpp
//   be95e17d6724a9cbb246887dabedbd0ec03653c61a295fb608ed5a7c38605ca5  hls/gen/netlist.cpp
//   4e3fb45f503118dbe22580b9e6a971fe22ac6b4caab5026bb2f3449605a527bf  hls/gen/verilog.cpp
//   7bfa235a162da06cd031248c91a30e437782184da73a87890bbb24baf255b31e  hls/gen/rtlgen.cpp
//   2d6afafb768e2e14f0c7a96f960503a1e5698ccf93456b39bf44c5c1470fea32  tables/geometry.txt
//   e042d3726bbd455c2d7e851b265517efbe9d455782fa50c41b969d9f9ad032ce  tables/az_bins.txt
//   fbd0360201436903efcaa146b614d93d2516e8453a8cb7f778ee4bc5a5da6e49  tables/selection.txt

/* verilator lint_off MULTITOP */
module topo_veto_core_200mhz (
  input  wire         clk_i,                // board clock, 200 MHz
  input  wire         rst_i,                // synchronous reset, active high: clears every register
  input  wire         m1_l1_i,              // MAGIC-I L1 trigger line (asynchronous)
  input  wire [18:0]  m1_mc_i,              // MAGIC-I macrocell lines (asynchronous)
  input  wire [3:0]   m1_delay_i,           // MAGIC-I input delay, clock cycles (slow control)
  input  wire         m2_l1_i,              // MAGIC-II L1 trigger line (asynchronous)
  input  wire [18:0]  m2_mc_i,              // MAGIC-II macrocell lines (asynchronous)
  input  wire [3:0]   m2_delay_i,           // MAGIC-II input delay, clock cycles (slow control)
  input  wire [15:0]  az_turn_i,            // pointing Az, fraction of a turn (slow control)
  input  wire         az_valid_i,           // az_turn is current (slow control)
  input  wire [1:0]   mode_i,               // 0 Az tables, 1 ring, 2 bypass, 3 reserved = bypass
  input  wire [18:0]  m1_mask_i,            // MAGIC-I macrocells left out of the pattern (slow control)
  input  wire [18:0]  m2_mask_i,            // MAGIC-II macrocells left out of the pattern (slow control)
  input  wire         az_strobe_i,          // the Az was written this cycle (slow control)
  input  wire [15:0]  az_timeout_i,         // fail open once the Az is this many ms old; 0: never
  output wire         decision_valid_o,     // a pair is decided this cycle
  output wire         accept_o,             // verdict of the decided pair (1 = keep)
  output wire         veto_o,               // veto line to the prescaler, held after a veto
  output wire [18:0]  decision_m1_o,        // MAGIC-I macrocell pattern of the decided pair
  output wire [18:0]  decision_m2_o,        // MAGIC-II macrocell pattern of the decided pair
  output wire         az_stale_o            // status: Az not written within its limit, no veto
);

  // ROM: selection tables: word {table, M1 macrocell} = accepted M2 macrocells
  reg [18:0] selection_rom [0:511];
  integer selection_rom_addr;
  initial begin
    for (selection_rom_addr = 0; selection_rom_addr < 512; selection_rom_addr = selection_rom_addr + 1)
      selection_rom[selection_rom_addr] = 19'h0;
    selection_rom[9'h0] = 19'b0000000000000000111;  // Az 19-49, M1 0: 0 1 2
    selection_rom[9'h1] = 19'b0000000000110000010;  // Az 19-49, M1 1: 1 7 8
    selection_rom[9'h2] = 19'b0000000001100000100;  // Az 19-49, M1 2: 2 8 9
    selection_rom[9'h3] = 19'b0000000010000001100;  // Az 19-49, M1 3: 2 3 10
    selection_rom[9'h4] = 19'b0000000000000011001;  // Az 19-49, M1 4: 0 3 4
    selection_rom[9'h5] = 19'b0000000000001100001;  // Az 19-49, M1 5: 0 5 6
    selection_rom[9'h6] = 19'b1000000000001000010;  // Az 19-49, M1 6: 1 6 18
    selection_rom[9'h7] = 19'b0000000000110000000;  // Az 19-49, M1 7: 7 8
    selection_rom[9'h8] = 19'b0000000000100000000;  // Az 19-49, M1 8: 8
    selection_rom[9'h9] = 19'b0000000001000000000;  // Az 19-49, M1 9: 9
    selection_rom[9'ha] = 19'b0000000011000000000;  // Az 19-49, M1 10: 9 10
    selection_rom[9'hb] = 19'b0000000110000000000;  // Az 19-49, M1 11: 10 11
    selection_rom[9'hc] = 19'b0000001100000001000;  // Az 19-49, M1 12: 3 11 12
    selection_rom[9'hd] = 19'b0000011000000010000;  // Az 19-49, M1 13: 4 12 13
    selection_rom[9'he] = 19'b0000110000000110000;  // Az 19-49, M1 14: 4 5 13 14
    selection_rom[9'hf] = 19'b0011000000000100000;  // Az 19-49, M1 15: 5 15 16
    selection_rom[9'h10] = 19'b0110000000001000000;  // Az 19-49, M1 16: 6 16 17
    selection_rom[9'h11] = 19'b1100000000000000000;  // Az 19-49, M1 17: 17 18
    selection_rom[9'h12] = 19'b1000000000010000000;  // Az 19-49, M1 18: 7 18
    selection_rom[9'h20] = 19'b0000000000001000111;  // Az 49-79, M1 0: 0 1 2 6
    selection_rom[9'h21] = 19'b1000000000110000010;  // Az 49-79, M1 1: 1 7 8 18
    selection_rom[9'h22] = 19'b0000000001100000110;  // Az 49-79, M1 2: 1 2 8 9
    selection_rom[9'h23] = 19'b0000000010000001101;  // Az 49-79, M1 3: 0 2 3 10
    selection_rom[9'h24] = 19'b0000000000000111001;  // Az 49-79, M1 4: 0 3 4 5
    selection_rom[9'h25] = 19'b0000000000001100001;  // Az 49-79, M1 5: 0 5 6
    selection_rom[9'h26] = 19'b1100000000001000010;  // Az 49-79, M1 6: 1 6 17 18
    selection_rom[9'h27] = 19'b0000000000010000000;  // Az 49-79, M1 7: 7
    selection_rom[9'h28] = 19'b0000000000110000000;  // Az 49-79, M1 8: 7 8
    selection_rom[9'h29] = 19'b0000000001100000000;  // Az 49-79, M1 9: 8 9
    selection_rom[9'h2a] = 19'b0000000011000000000;  // Az 49-79, M1 10: 9 10
    selection_rom[9'h2b] = 19'b0000000110000000000;  // Az 49-79, M1 11: 10 11
    selection_rom[9'h2c] = 19'b0000001100000011000;  // Az 49-79, M1 12: 3 4 11 12
    selection_rom[9'h2d] = 19'b0000111000000010000;  // Az 49-79, M1 13: 4 12 13 14
    selection_rom[9'h2e] = 19'b0001100000000110000;  // Az 49-79, M1 14: 4 5 14 15
    selection_rom[9'h2f] = 19'b0011000000000100000;  // Az 49-79, M1 15: 5 15 16
    selection_rom[9'h30] = 19'b0110000000001000000;  // Az 49-79, M1 16: 6 16 17
    selection_rom[9'h31] = 19'b1100000000000000000;  // Az 49-79, M1 17: 17 18
    selection_rom[9'h32] = 19'b1000000000010000000;  // Az 49-79, M1 18: 7 18
    selection_rom[9'h40] = 19'b0000000000001000011;  // Az 79-109, M1 0: 0 1 6
    selection_rom[9'h41] = 19'b1000000000010000010;  // Az 79-109, M1 1: 1 7 18
    selection_rom[9'h42] = 19'b0000000000100000110;  // Az 79-109, M1 2: 1 2 8
    selection_rom[9'h43] = 19'b0000000000000001101;  // Az 79-109, M1 3: 0 2 3
    selection_rom[9'h44] = 19'b0000000000000110001;  // Az 79-109, M1 4: 0 4 5
    selection_rom[9'h45] = 19'b0010000000001100000;  // Az 79-109, M1 5: 5 6 16
    selection_rom[9'h46] = 19'b1100000000001000000;  // Az 79-109, M1 6: 6 17 18
    selection_rom[9'h47] = 19'b0000000000010000000;  // Az 79-109, M1 7: 7
    selection_rom[9'h48] = 19'b0000000000110000000;  // Az 79-109, M1 8: 7 8
    selection_rom[9'h49] = 19'b0000000001100000000;  // Az 79-109, M1 9: 8 9
    selection_rom[9'h4a] = 19'b0000000011000000100;  // Az 79-109, M1 10: 2 9 10
    selection_rom[9'h4b] = 19'b0000000110000001000;  // Az 79-109, M1 11: 3 10 11
    selection_rom[9'h4c] = 19'b0000001100000011000;  // Az 79-109, M1 12: 3 4 11 12
    selection_rom[9'h4d] = 19'b0000110000000010000;  // Az 79-109, M1 13: 4 13 14
    selection_rom[9'h4e] = 19'b0001100000000100000;  // Az 79-109, M1 14: 5 14 15
    selection_rom[9'h4f] = 19'b0011000000000000000;  // Az 79-109, M1 15: 15 16
    selection_rom[9'h50] = 19'b0110000000000000000;  // Az 79-109, M1 16: 16 17
    selection_rom[9'h51] = 19'b1100000000000000000;  // Az 79-109, M1 17: 17 18
    selection_rom[9'h52] = 19'b1000000000000000000;  // Az 79-109, M1 18: 18
    selection_rom[9'h60] = 19'b0000000000001100011;  // Az 109-139, M1 0: 0 1 5 6
    selection_rom[9'h61] = 19'b1000000000010000010;  // Az 109-139, M1 1: 1 7 18
    selection_rom[9'h62] = 19'b0000000000100000111;  // Az 109-139, M1 2: 0 1 2 8
    selection_rom[9'h63] = 19'b0000000000000001101;  // Az 109-139, M1 3: 0 2 3
    selection_rom[9'h64] = 19'b0000000000000110001;  // Az 109-139, M1 4: 0 4 5
    selection_rom[9'h65] = 19'b0010000000001100000;  // Az 109-139, M1 5: 5 6 16
    selection_rom[9'h66] = 19'b1100000000001000000;  // Az 109-139, M1 6: 6 17 18
    selection_rom[9'h67] = 19'b1000000000010000000;  // Az 109-139, M1 7: 7 18
    selection_rom[9'h68] = 19'b0000000000110000000;  // Az 109-139, M1 8: 7 8
    selection_rom[9'h69] = 19'b0000000001100000000;  // Az 109-139, M1 9: 8 9
    selection_rom[9'h6a] = 19'b0000000011000000100;  // Az 109-139, M1 10: 2 9 10
    selection_rom[9'h6b] = 19'b0000001110000001000;  // Az 109-139, M1 11: 3 10 11 12
    selection_rom[9'h6c] = 19'b0000011000000011000;  // Az 109-139, M1 12: 3 4 12 13
    selection_rom[9'h6d] = 19'b0000110000000010000;  // Az 109-139, M1 13: 4 13 14
    selection_rom[9'h6e] = 19'b0001100000000100000;  // Az 109-139, M1 14: 5 14 15
    selection_rom[9'h6f] = 19'b0011000000000000000;  // Az 109-139, M1 15: 15 16
    selection_rom[9'h70] = 19'b0110000000000000000;  // Az 109-139, M1 16: 16 17
    selection_rom[9'h71] = 19'b0100000000000000000;  // Az 109-139, M1 17: 17
    selection_rom[9'h72] = 19'b1100000000000000000;  // Az 109-139, M1 18: 17 18
    selection_rom[9'h80] = 19'b0000000000001100001;  // Az 139-169, M1 0: 0 5 6
    selection_rom[9'h81] = 19'b1000000000001000010;  // Az 139-169, M1 1: 1 6 18
    selection_rom[9'h82] = 19'b0000000000000000111;  // Az 139-169, M1 2: 0 1 2
    selection_rom[9'h83] = 19'b0000000000000011001;  // Az 139-169, M1 3: 0 3 4
    selection_rom[9'h84] = 19'b0000100000000110000;  // Az 139-169, M1 4: 4 5 14
    selection_rom[9'h85] = 19'b0011000000000100000;  // Az 139-169, M1 5: 5 15 16
    selection_rom[9'h86] = 19'b0110000000001000000;  // Az 139-169, M1 6: 6 16 17
    selection_rom[9'h87] = 19'b1000000000010000000;  // Az 139-169, M1 7: 7 18
    selection_rom[9'h88] = 19'b0000000000110000010;  // Az 139-169, M1 8: 1 7 8
    selection_rom[9'h89] = 19'b0000000001100000100;  // Az 139-169, M1 9: 2 8 9
    selection_rom[9'h8a] = 19'b0000000011000001100;  // Az 139-169, M1 10: 2 3 9 10
    selection_rom[9'h8b] = 19'b0000001100000001000;  // Az 139-169, M1 11: 3 11 12
    selection_rom[9'h8c] = 19'b0000011000000010000;  // Az 139-169, M1 12: 4 12 13
    selection_rom[9'h8d] = 19'b0000110000000000000;  // Az 139-169, M1 13: 13 14
    selection_rom[9'h8e] = 19'b0001100000000100000;  // Az 139-169, M1 14: 5 14 15
    selection_rom[9'h8f] = 19'b0011000000000000000;  // Az 139-169, M1 15: 15 16
    selection_rom[9'h90] = 19'b0110000000000000000;  // Az 139-169, M1 16: 16 17
    selection_rom[9'h91] = 19'b0100000000000000000;  // Az 139-169, M1 17: 17
    selection_rom[9'h92] = 19'b1100000000000000000;  // Az 139-169, M1 18: 17 18
    selection_rom[9'ha0] = 19'b0000000000001100001;  // Az 169-199, M1 0: 0 5 6
    selection_rom[9'ha1] = 19'b1000000000001000010;  // Az 169-199, M1 1: 1 6 18
    selection_rom[9'ha2] = 19'b0000000000000001111;  // Az 169-199, M1 2: 0 1 2 3
    selection_rom[9'ha3] = 19'b0000000000000011001;  // Az 169-199, M1 3: 0 3 4
    selection_rom[9'ha4] = 19'b0000100000000110000;  // Az 169-199, M1 4: 4 5 14
    selection_rom[9'ha5] = 19'b0011000000000100000;  // Az 169-199, M1 5: 5 15 16
    selection_rom[9'ha6] = 19'b0110000000001100000;  // Az 169-199, M1 6: 5 6 16 17
    selection_rom[9'ha7] = 19'b1000000000010000000;  // Az 169-199, M1 7: 7 18
    selection_rom[9'ha8] = 19'b0000000000110000110;  // Az 169-199, M1 8: 1 2 7 8
    selection_rom[9'ha9] = 19'b0000000011100000100;  // Az 169-199, M1 9: 2 8 9 10
    selection_rom[9'haa] = 19'b0000000110000001100;  // Az 169-199, M1 10: 2 3 10 11
    selection_rom[9'hab] = 19'b0000001100000001000;  // Az 169-199, M1 11: 3 11 12
    selection_rom[9'hac] = 19'b0000011000000010000;  // Az 169-199, M1 12: 4 12 13
    selection_rom[9'had] = 19'b0000110000000000000;  // Az 169-199, M1 13: 13 14
    selection_rom[9'hae] = 19'b0001100000000000000;  // Az 169-199, M1 14: 14 15
    selection_rom[9'haf] = 19'b0001000000000000000;  // Az 169-199, M1 15: 15
    selection_rom[9'hb0] = 19'b0011000000000000000;  // Az 169-199, M1 16: 15 16
    selection_rom[9'hb1] = 19'b0110000000000000000;  // Az 169-199, M1 17: 16 17
    selection_rom[9'hb2] = 19'b1100000000000000000;  // Az 169-199, M1 18: 17 18
    selection_rom[9'hc0] = 19'b0000000000000110001;  // Az 199-229, M1 0: 0 4 5
    selection_rom[9'hc1] = 19'b0000000000001000011;  // Az 199-229, M1 1: 0 1 6
    selection_rom[9'hc2] = 19'b0000000000000001101;  // Az 199-229, M1 2: 0 2 3
    selection_rom[9'hc3] = 19'b0000001000000011000;  // Az 199-229, M1 3: 3 4 12
    selection_rom[9'hc4] = 19'b0000110000000010000;  // Az 199-229, M1 4: 4 13 14
    selection_rom[9'hc5] = 19'b0001100000000100000;  // Az 199-229, M1 5: 5 14 15
    selection_rom[9'hc6] = 19'b0010000000001100000;  // Az 199-229, M1 6: 5 6 16
    selection_rom[9'hc7] = 19'b1000000000010000010;  // Az 199-229, M1 7: 1 7 18
    selection_rom[9'hc8] = 19'b0000000000110000110;  // Az 199-229, M1 8: 1 2 7 8
    selection_rom[9'hc9] = 19'b0000000011000000100;  // Az 199-229, M1 9: 2 9 10
    selection_rom[9'hca] = 19'b0000000110000001000;  // Az 199-229, M1 10: 3 10 11
    selection_rom[9'hcb] = 19'b0000001100000000000;  // Az 199-229, M1 11: 11 12
    selection_rom[9'hcc] = 19'b0000011000000000000;  // Az 199-229, M1 12: 12 13
    selection_rom[9'hcd] = 19'b0000110000000000000;  // Az 199-229, M1 13: 13 14
    selection_rom[9'hce] = 19'b0000100000000000000;  // Az 199-229, M1 14: 14
    selection_rom[9'hcf] = 19'b0001000000000000000;  // Az 199-229, M1 15: 15
    selection_rom[9'hd0] = 19'b0011000000000000000;  // Az 199-229, M1 16: 15 16
    selection_rom[9'hd1] = 19'b0110000000000000000;  // Az 199-229, M1 17: 16 17
    selection_rom[9'hd2] = 19'b1100000000001000000;  // Az 199-229, M1 18: 6 17 18
    selection_rom[9'he0] = 19'b0000000000000111001;  // Az 229-259, M1 0: 0 3 4 5
    selection_rom[9'he1] = 19'b0000000000001000111;  // Az 229-259, M1 1: 0 1 2 6
    selection_rom[9'he2] = 19'b0000000000000001101;  // Az 229-259, M1 2: 0 2 3
    selection_rom[9'he3] = 19'b0000001000000011000;  // Az 229-259, M1 3: 3 4 12
    selection_rom[9'he4] = 19'b0000111000000010000;  // Az 229-259, M1 4: 4 12 13 14
    selection_rom[9'he5] = 19'b0001100000000110000;  // Az 229-259, M1 5: 4 5 14 15
    selection_rom[9'he6] = 19'b0010000000001100001;  // Az 229-259, M1 6: 0 5 6 16
    selection_rom[9'he7] = 19'b1000000000110000010;  // Az 229-259, M1 7: 1 7 8 18
    selection_rom[9'he8] = 19'b0000000001100000110;  // Az 229-259, M1 8: 1 2 8 9
    selection_rom[9'he9] = 19'b0000000011000000100;  // Az 229-259, M1 9: 2 9 10
    selection_rom[9'hea] = 19'b0000000110000001000;  // Az 229-259, M1 10: 3 10 11
    selection_rom[9'heb] = 19'b0000001100000000000;  // Az 229-259, M1 11: 11 12
    selection_rom[9'hec] = 19'b0000011000000000000;  // Az 229-259, M1 12: 12 13
    selection_rom[9'hed] = 19'b0000010000000000000;  // Az 229-259, M1 13: 13
    selection_rom[9'hee] = 19'b0000110000000000000;  // Az 229-259, M1 14: 13 14
    selection_rom[9'hef] = 19'b0001100000000000000;  // Az 229-259, M1 15: 14 15
    selection_rom[9'hf0] = 19'b0011000000000000000;  // Az 229-259, M1 16: 15 16
    selection_rom[9'hf1] = 19'b0110000000001000000;  // Az 229-259, M1 17: 6 16 17
    selection_rom[9'hf2] = 19'b1100000000001000010;  // Az 229-259, M1 18: 1 6 17 18
    selection_rom[9'h100] = 19'b0000000000000011001;  // Az 259-289, M1 0: 0 3 4
    selection_rom[9'h101] = 19'b0000000000000000111;  // Az 259-289, M1 1: 0 1 2
    selection_rom[9'h102] = 19'b0000000010000001100;  // Az 259-289, M1 2: 2 3 10
    selection_rom[9'h103] = 19'b0000001100000001000;  // Az 259-289, M1 3: 3 11 12
    selection_rom[9'h104] = 19'b0000011000000010000;  // Az 259-289, M1 4: 4 12 13
    selection_rom[9'h105] = 19'b0000100000000110000;  // Az 259-289, M1 5: 4 5 14
    selection_rom[9'h106] = 19'b0000000000001100001;  // Az 259-289, M1 6: 0 5 6
    selection_rom[9'h107] = 19'b0000000000110000010;  // Az 259-289, M1 7: 1 7 8
    selection_rom[9'h108] = 19'b0000000001100000100;  // Az 259-289, M1 8: 2 8 9
    selection_rom[9'h109] = 19'b0000000011000000000;  // Az 259-289, M1 9: 9 10
    selection_rom[9'h10a] = 19'b0000000110000000000;  // Az 259-289, M1 10: 10 11
    selection_rom[9'h10b] = 19'b0000001100000000000;  // Az 259-289, M1 11: 11 12
    selection_rom[9'h10c] = 19'b0000001000000000000;  // Az 259-289, M1 12: 12
    selection_rom[9'h10d] = 19'b0000010000000000000;  // Az 259-289, M1 13: 13
    selection_rom[9'h10e] = 19'b0000110000000000000;  // Az 259-289, M1 14: 13 14
    selection_rom[9'h10f] = 19'b0001100000000000000;  // Az 259-289, M1 15: 14 15
    selection_rom[9'h110] = 19'b0011000000000100000;  // Az 259-289, M1 16: 5 15 16
    selection_rom[9'h111] = 19'b0110000000001000000;  // Az 259-289, M1 17: 6 16 17
    selection_rom[9'h112] = 19'b1100000000001000010;  // Az 259-289, M1 18: 1 6 17 18
    selection_rom[9'h120] = 19'b0000000000000011101;  // Az 289-319, M1 0: 0 2 3 4
    selection_rom[9'h121] = 19'b0000000000000000111;  // Az 289-319, M1 1: 0 1 2
    selection_rom[9'h122] = 19'b0000000011000001100;  // Az 289-319, M1 2: 2 3 9 10
    selection_rom[9'h123] = 19'b0000001100000001000;  // Az 289-319, M1 3: 3 11 12
    selection_rom[9'h124] = 19'b0000011000000010000;  // Az 289-319, M1 4: 4 12 13
    selection_rom[9'h125] = 19'b0000100000000110001;  // Az 289-319, M1 5: 0 4 5 14
    selection_rom[9'h126] = 19'b0000000000001100001;  // Az 289-319, M1 6: 0 5 6
    selection_rom[9'h127] = 19'b0000000000110000010;  // Az 289-319, M1 7: 1 7 8
    selection_rom[9'h128] = 19'b0000000001100000100;  // Az 289-319, M1 8: 2 8 9
    selection_rom[9'h129] = 19'b0000000011000000000;  // Az 289-319, M1 9: 9 10
    selection_rom[9'h12a] = 19'b0000000110000000000;  // Az 289-319, M1 10: 10 11
    selection_rom[9'h12b] = 19'b0000000100000000000;  // Az 289-319, M1 11: 11
    selection_rom[9'h12c] = 19'b0000001100000000000;  // Az 289-319, M1 12: 11 12
    selection_rom[9'h12d] = 19'b0000011000000000000;  // Az 289-319, M1 13: 12 13
    selection_rom[9'h12e] = 19'b0000110000000000000;  // Az 289-319, M1 14: 13 14
    selection_rom[9'h12f] = 19'b0001100000000000000;  // Az 289-319, M1 15: 14 15
    selection_rom[9'h130] = 19'b0011000000000100000;  // Az 289-319, M1 16: 5 15 16
    selection_rom[9'h131] = 19'b1110000000001000000;  // Az 289-319, M1 17: 6 16 17 18
    selection_rom[9'h132] = 19'b1000000000011000010;  // Az 289-319, M1 18: 1 6 7 18
    selection_rom[9'h140] = 19'b0000000000000001101;  // Az 319-349, M1 0: 0 2 3
    selection_rom[9'h141] = 19'b0000000000100000110;  // Az 319-349, M1 1: 1 2 8
    selection_rom[9'h142] = 19'b0000000011000000100;  // Az 319-349, M1 2: 2 9 10
    selection_rom[9'h143] = 19'b0000000110000001000;  // Az 319-349, M1 3: 3 10 11
    selection_rom[9'h144] = 19'b0000001000000011000;  // Az 319-349, M1 4: 3 4 12
    selection_rom[9'h145] = 19'b0000100000000110001;  // Az 319-349, M1 5: 0 4 5 14
    selection_rom[9'h146] = 19'b0000000000001000011;  // Az 319-349, M1 6: 0 1 6
    selection_rom[9'h147] = 19'b0000000000110000000;  // Az 319-349, M1 7: 7 8
    selection_rom[9'h148] = 19'b0000000001100000000;  // Az 319-349, M1 8: 8 9
    selection_rom[9'h149] = 19'b0000000011000000000;  // Az 319-349, M1 9: 9 10
    selection_rom[9'h14a] = 19'b0000000010000000000;  // Az 319-349, M1 10: 10
    selection_rom[9'h14b] = 19'b0000000100000000000;  // Az 319-349, M1 11: 11
    selection_rom[9'h14c] = 19'b0000001100000000000;  // Az 319-349, M1 12: 11 12
    selection_rom[9'h14d] = 19'b0000011000000000000;  // Az 319-349, M1 13: 12 13
    selection_rom[9'h14e] = 19'b0000110000000010000;  // Az 319-349, M1 14: 4 13 14
    selection_rom[9'h14f] = 19'b0001100000000100000;  // Az 319-349, M1 15: 5 14 15
    selection_rom[9'h150] = 19'b0011000000001100000;  // Az 319-349, M1 16: 5 6 15 16
    selection_rom[9'h151] = 19'b1110000000001000000;  // Az 319-349, M1 17: 6 16 17 18
    selection_rom[9'h152] = 19'b1000000000010000010;  // Az 319-349, M1 18: 1 7 18
    selection_rom[9'h160] = 19'b0000000000000001101;  // Az 349-19, M1 0: 0 2 3
    selection_rom[9'h161] = 19'b0000000000100000110;  // Az 349-19, M1 1: 1 2 8
    selection_rom[9'h162] = 19'b0000000011100000100;  // Az 349-19, M1 2: 2 8 9 10
    selection_rom[9'h163] = 19'b0000000110000001100;  // Az 349-19, M1 3: 2 3 10 11
    selection_rom[9'h164] = 19'b0000001000000011000;  // Az 349-19, M1 4: 3 4 12
    selection_rom[9'h165] = 19'b0000000000001110001;  // Az 349-19, M1 5: 0 4 5 6
    selection_rom[9'h166] = 19'b0000000000001000011;  // Az 349-19, M1 6: 0 1 6
    selection_rom[9'h167] = 19'b0000000000110000000;  // Az 349-19, M1 7: 7 8
    selection_rom[9'h168] = 19'b0000000001100000000;  // Az 349-19, M1 8: 8 9
    selection_rom[9'h169] = 19'b0000000001000000000;  // Az 349-19, M1 9: 9
    selection_rom[9'h16a] = 19'b0000000011000000000;  // Az 349-19, M1 10: 9 10
    selection_rom[9'h16b] = 19'b0000000110000000000;  // Az 349-19, M1 11: 10 11
    selection_rom[9'h16c] = 19'b0000001100000000000;  // Az 349-19, M1 12: 11 12
    selection_rom[9'h16d] = 19'b0000011000000000000;  // Az 349-19, M1 13: 12 13
    selection_rom[9'h16e] = 19'b0000110000000010000;  // Az 349-19, M1 14: 4 13 14
    selection_rom[9'h16f] = 19'b0011100000000100000;  // Az 349-19, M1 15: 5 14 15 16
    selection_rom[9'h170] = 19'b0110000000001100000;  // Az 349-19, M1 16: 5 6 16 17
    selection_rom[9'h171] = 19'b1100000000001000000;  // Az 349-19, M1 17: 6 17 18
    selection_rom[9'h172] = 19'b1000000000010000010;  // Az 349-19, M1 18: 1 7 18
    selection_rom[9'h180] = 19'b0000000000001111111;  // ring, M1 0: 0 1 2 3 4 5 6
    selection_rom[9'h181] = 19'b1000000000111000111;  // ring, M1 1: 0 1 2 6 7 8 18
    selection_rom[9'h182] = 19'b0000000011100001111;  // ring, M1 2: 0 1 2 3 8 9 10
    selection_rom[9'h183] = 19'b0000001110000011101;  // ring, M1 3: 0 2 3 4 10 11 12
    selection_rom[9'h184] = 19'b0000111000000111001;  // ring, M1 4: 0 3 4 5 12 13 14
    selection_rom[9'h185] = 19'b0011100000001110001;  // ring, M1 5: 0 4 5 6 14 15 16
    selection_rom[9'h186] = 19'b1110000000001100011;  // ring, M1 6: 0 1 5 6 16 17 18
    selection_rom[9'h187] = 19'b1000000000110000010;  // ring, M1 7: 1 7 8 18
    selection_rom[9'h188] = 19'b0000000001110000110;  // ring, M1 8: 1 2 7 8 9
    selection_rom[9'h189] = 19'b0000000011100000100;  // ring, M1 9: 2 8 9 10
    selection_rom[9'h18a] = 19'b0000000111000001100;  // ring, M1 10: 2 3 9 10 11
    selection_rom[9'h18b] = 19'b0000001110000001000;  // ring, M1 11: 3 10 11 12
    selection_rom[9'h18c] = 19'b0000011100000011000;  // ring, M1 12: 3 4 11 12 13
    selection_rom[9'h18d] = 19'b0000111000000010000;  // ring, M1 13: 4 12 13 14
    selection_rom[9'h18e] = 19'b0001110000000110000;  // ring, M1 14: 4 5 13 14 15
    selection_rom[9'h18f] = 19'b0011100000000100000;  // ring, M1 15: 5 14 15 16
    selection_rom[9'h190] = 19'b0111000000001100000;  // ring, M1 16: 5 6 15 16 17
    selection_rom[9'h191] = 19'b1110000000001000000;  // ring, M1 17: 6 16 17 18
    selection_rom[9'h192] = 19'b1100000000011000010;  // ring, M1 18: 1 6 7 17 18
  end

  // Registers: <name>_q is the register, <name>_d its next state.
  reg  [3:0]   ctrl_m1_delay_q;      // MAGIC-I input delay of the previous cycle
  wire [3:0]   ctrl_m1_delay_d;
  reg  [3:0]   ctrl_m2_delay_q;      // MAGIC-II input delay of the previous cycle
  wire [3:0]   ctrl_m2_delay_d;
  reg  [15:0]  ctrl_az_turn_q;       // pointing Az of the previous cycle
  wire [15:0]  ctrl_az_turn_d;
  reg          ctrl_az_valid_q;      // Az valid flag of the previous cycle
  wire         ctrl_az_valid_d;
  reg  [1:0]   ctrl_mode_q;          // mode of the previous cycle
  wire [1:0]   ctrl_mode_d;
  reg  [18:0]  ctrl_m1_mask_q;       // MAGIC-I macrocell mask of the previous cycle
  wire [18:0]  ctrl_m1_mask_d;
  reg  [18:0]  ctrl_m2_mask_q;       // MAGIC-II macrocell mask of the previous cycle
  wire [18:0]  ctrl_m2_mask_d;
  reg          ctrl_az_strobe_q;     // Az write strobe of the previous cycle
  wire         ctrl_az_strobe_d;
  reg  [15:0]  ctrl_az_timeout_q;    // Az age limit of the previous cycle, ms
  wire [15:0]  ctrl_az_timeout_d;
  reg  [19:0]  m1_sync1_q;           // two-flop synchronizer, first flop {mc, l1}
  wire [19:0]  m1_sync1_d;
  reg  [19:0]  m1_sync2_q;           // two-flop synchronizer, second flop {mc, l1}
  wire [19:0]  m1_sync2_d;
  reg  [19:0]  m1_delay1_q;          // input delay line, 1 cycle(s) after sync2
  wire [19:0]  m1_delay1_d;
  reg  [19:0]  m1_delay2_q;          // input delay line, 2 cycle(s) after sync2
  wire [19:0]  m1_delay2_d;
  reg  [19:0]  m1_delay3_q;          // input delay line, 3 cycle(s) after sync2
  wire [19:0]  m1_delay3_d;
  reg  [19:0]  m1_delay4_q;          // input delay line, 4 cycle(s) after sync2
  wire [19:0]  m1_delay4_d;
  reg  [19:0]  m1_delay5_q;          // input delay line, 5 cycle(s) after sync2
  wire [19:0]  m1_delay5_d;
  reg  [19:0]  m1_delay6_q;          // input delay line, 6 cycle(s) after sync2
  wire [19:0]  m1_delay6_d;
  reg  [19:0]  m1_delay7_q;          // input delay line, 7 cycle(s) after sync2
  wire [19:0]  m1_delay7_d;
  reg  [19:0]  m1_delay8_q;          // input delay line, 8 cycle(s) after sync2
  wire [19:0]  m1_delay8_d;
  reg  [19:0]  m1_delay9_q;          // input delay line, 9 cycle(s) after sync2
  wire [19:0]  m1_delay9_d;
  reg  [19:0]  m1_delay10_q;         // input delay line, 10 cycle(s) after sync2
  wire [19:0]  m1_delay10_d;
  reg  [19:0]  m1_delay11_q;         // input delay line, 11 cycle(s) after sync2
  wire [19:0]  m1_delay11_d;
  reg  [19:0]  m1_delay12_q;         // input delay line, 12 cycle(s) after sync2
  wire [19:0]  m1_delay12_d;
  reg  [19:0]  m1_delay13_q;         // input delay line, 13 cycle(s) after sync2
  wire [19:0]  m1_delay13_d;
  reg  [19:0]  m1_delay14_q;         // input delay line, 14 cycle(s) after sync2
  wire [19:0]  m1_delay14_d;
  reg  [19:0]  m1_delay15_q;         // input delay line, 15 cycle(s) after sync2
  wire [19:0]  m1_delay15_d;
  reg          m1_l1_prev_q;         // delayed L1 of the previous cycle (edge detect)
  wire         m1_l1_prev_d;
  reg  [4:0]   m1_busy_q;            // busy cycles left after an accepted L1 edge
  wire [4:0]   m1_busy_d;
  reg          m1_window_q;          // capture window cycles left
  wire         m1_window_d;
  reg  [18:0]  m1_acc_q;             // macrocell pattern OR-ed so far
  wire [18:0]  m1_acc_d;
  reg          m1_pend_valid_q;      // a completed capture waits for a partner
  wire         m1_pend_valid_d;
  reg  [4:0]   m1_pend_age_q;        // cycles since the waiting capture's L1 edge
  wire [4:0]   m1_pend_age_d;
  reg  [18:0]  m1_pend_pattern_q;    // pattern of the waiting capture
  wire [18:0]  m1_pend_pattern_d;
  reg  [19:0]  m2_sync1_q;           // two-flop synchronizer, first flop {mc, l1}
  wire [19:0]  m2_sync1_d;
  reg  [19:0]  m2_sync2_q;           // two-flop synchronizer, second flop {mc, l1}
  wire [19:0]  m2_sync2_d;
  reg  [19:0]  m2_delay1_q;          // input delay line, 1 cycle(s) after sync2
  wire [19:0]  m2_delay1_d;
  reg  [19:0]  m2_delay2_q;          // input delay line, 2 cycle(s) after sync2
  wire [19:0]  m2_delay2_d;
  reg  [19:0]  m2_delay3_q;          // input delay line, 3 cycle(s) after sync2
  wire [19:0]  m2_delay3_d;
  reg  [19:0]  m2_delay4_q;          // input delay line, 4 cycle(s) after sync2
  wire [19:0]  m2_delay4_d;
  reg  [19:0]  m2_delay5_q;          // input delay line, 5 cycle(s) after sync2
  wire [19:0]  m2_delay5_d;
  reg  [19:0]  m2_delay6_q;          // input delay line, 6 cycle(s) after sync2
  wire [19:0]  m2_delay6_d;
  reg  [19:0]  m2_delay7_q;          // input delay line, 7 cycle(s) after sync2
  wire [19:0]  m2_delay7_d;
  reg  [19:0]  m2_delay8_q;          // input delay line, 8 cycle(s) after sync2
  wire [19:0]  m2_delay8_d;
  reg  [19:0]  m2_delay9_q;          // input delay line, 9 cycle(s) after sync2
  wire [19:0]  m2_delay9_d;
  reg  [19:0]  m2_delay10_q;         // input delay line, 10 cycle(s) after sync2
  wire [19:0]  m2_delay10_d;
  reg  [19:0]  m2_delay11_q;         // input delay line, 11 cycle(s) after sync2
  wire [19:0]  m2_delay11_d;
  reg  [19:0]  m2_delay12_q;         // input delay line, 12 cycle(s) after sync2
  wire [19:0]  m2_delay12_d;
  reg  [19:0]  m2_delay13_q;         // input delay line, 13 cycle(s) after sync2
  wire [19:0]  m2_delay13_d;
  reg  [19:0]  m2_delay14_q;         // input delay line, 14 cycle(s) after sync2
  wire [19:0]  m2_delay14_d;
  reg  [19:0]  m2_delay15_q;         // input delay line, 15 cycle(s) after sync2
  wire [19:0]  m2_delay15_d;
  reg          m2_l1_prev_q;         // delayed L1 of the previous cycle (edge detect)
  wire         m2_l1_prev_d;
  reg  [4:0]   m2_busy_q;            // busy cycles left after an accepted L1 edge
  wire [4:0]   m2_busy_d;
  reg          m2_window_q;          // capture window cycles left
  wire         m2_window_d;
  reg  [18:0]  m2_acc_q;             // macrocell pattern OR-ed so far
  wire [18:0]  m2_acc_d;
  reg          m2_pend_valid_q;      // a completed capture waits for a partner
  wire         m2_pend_valid_d;
  reg  [4:0]   m2_pend_age_q;        // cycles since the waiting capture's L1 edge
  wire [4:0]   m2_pend_age_d;
  reg  [18:0]  m2_pend_pattern_q;    // pattern of the waiting capture
  wire [18:0]  m2_pend_pattern_d;
  reg          pair_valid_q;         // a pair of captures formed last cycle
  wire         pair_valid_d;
  reg  [18:0]  pair_m1_q;            // MAGIC-I pattern of the pair
  wire [18:0]  pair_m1_d;
  reg  [18:0]  pair_m2_q;            // MAGIC-II pattern of the pair
  wire [18:0]  pair_m2_d;
  reg  [3:0]   pair_table_q;         // selection table for the pair (Az bin or ring)
  wire [3:0]   pair_table_d;
  reg          pair_fail_open_q;     // pair is accepted unseen (bypass, Az invalid, empty)
  wire         pair_fail_open_d;
  reg          dec_valid_q;          // decision output
  wire         dec_valid_d;
  reg          dec_accept_q;         // verdict output
  wire         dec_accept_d;
  reg  [18:0]  dec_m1_q;             // decided MAGIC-I pattern
  wire [18:0]  dec_m1_d;
  reg  [18:0]  dec_m2_q;             // decided MAGIC-II pattern
  wire [18:0]  dec_m2_d;
  reg  [4:0]   veto_count_q;         // veto cycles left
  wire [4:0]   veto_count_d;
  reg          veto_q;               // veto line to the prescaler
  wire         veto_d;
  reg  [17:0]  age_tick_q;           // cycles into the current millisecond of Az age
  wire [17:0]  age_tick_d;
  reg  [15:0]  az_age_q;             // ms since the last Az write (saturating)
  wire [15:0]  az_age_d;
  reg          az_stale_q;           // Az older than its limit: decisions fail open
  wire         az_stale_d;

  // Combinational logic, in the order the kernel computes it.
  wire [19:0] m1_lines =
      (ctrl_m1_delay_q == 4'd15) ? m1_delay15_q :
      (ctrl_m1_delay_q == 4'd14) ? m1_delay14_q :
      (ctrl_m1_delay_q == 4'd13) ? m1_delay13_q :
      (ctrl_m1_delay_q == 4'd12) ? m1_delay12_q :
      (ctrl_m1_delay_q == 4'd11) ? m1_delay11_q :
      (ctrl_m1_delay_q == 4'd10) ? m1_delay10_q :
      (ctrl_m1_delay_q == 4'd9) ? m1_delay9_q :
      (ctrl_m1_delay_q == 4'd8) ? m1_delay8_q :
      (ctrl_m1_delay_q == 4'd7) ? m1_delay7_q :
      (ctrl_m1_delay_q == 4'd6) ? m1_delay6_q :
      (ctrl_m1_delay_q == 4'd5) ? m1_delay5_q :
      (ctrl_m1_delay_q == 4'd4) ? m1_delay4_q :
      (ctrl_m1_delay_q == 4'd3) ? m1_delay3_q :
      (ctrl_m1_delay_q == 4'd2) ? m1_delay2_q :
      (ctrl_m1_delay_q == 4'd1) ? m1_delay1_q :
      m1_sync2_q;
  wire t130 = m1_lines[0];
  wire t135 = (m1_busy_q == 5'h0);
  wire m1_start = (t135 & t130 & ~m1_l1_prev_q);
  wire t145 = (m1_window_q != 1'd0);
  wire m1_done = (m1_window_q == 1'd1);
  wire [18:0] m1_pattern = ((~ctrl_m1_mask_q & m1_lines[19:1]) | (m1_start ? 19'h0 : m1_acc_q));
  wire t154 = ~m1_done;
  wire [19:0] m2_lines =
      (ctrl_m2_delay_q == 4'd15) ? m2_delay15_q :
      (ctrl_m2_delay_q == 4'd14) ? m2_delay14_q :
      (ctrl_m2_delay_q == 4'd13) ? m2_delay13_q :
      (ctrl_m2_delay_q == 4'd12) ? m2_delay12_q :
      (ctrl_m2_delay_q == 4'd11) ? m2_delay11_q :
      (ctrl_m2_delay_q == 4'd10) ? m2_delay10_q :
      (ctrl_m2_delay_q == 4'd9) ? m2_delay9_q :
      (ctrl_m2_delay_q == 4'd8) ? m2_delay8_q :
      (ctrl_m2_delay_q == 4'd7) ? m2_delay7_q :
      (ctrl_m2_delay_q == 4'd6) ? m2_delay6_q :
      (ctrl_m2_delay_q == 4'd5) ? m2_delay5_q :
      (ctrl_m2_delay_q == 4'd4) ? m2_delay4_q :
      (ctrl_m2_delay_q == 4'd3) ? m2_delay3_q :
      (ctrl_m2_delay_q == 4'd2) ? m2_delay2_q :
      (ctrl_m2_delay_q == 4'd1) ? m2_delay1_q :
      m2_sync2_q;
  wire t189 = m2_lines[0];
  wire t193 = (m2_busy_q == 5'h0);
  wire m2_start = (t193 & t189 & ~m2_l1_prev_q);
  wire t200 = (m2_window_q != 1'd0);
  wire m2_done = (m2_window_q == 1'd1);
  wire [18:0] m2_pattern = ((~ctrl_m2_mask_q & m2_lines[19:1]) | (m2_start ? 19'h0 : m2_acc_q));
  wire t207 = ~m2_done;
  wire t213 = (m2_pend_valid_q & m1_done & t207);
  wire t215 = (m1_pend_valid_q & t154 & m2_done);
  wire paired = (t215 | (m1_done & m2_done) | t213);
  wire t218 = ~paired;
  wire m1_waits = (m1_done & t218);
  wire m1_keeps = ((m1_pend_age_q < 5'h13) & m1_pend_valid_q & ~t215);
  wire m2_waits = (m2_done & t218);
  wire m2_keeps = ((m2_pend_age_q < 5'h13) & m2_pend_valid_q & ~t213);
  wire [18:0] t242 = (m1_done ? m1_pattern : m1_pend_pattern_q);
  wire [18:0] t243 = (m2_done ? m2_pattern : m2_pend_pattern_q);
  wire t247 = (ctrl_mode_q == 2'd1);
  wire [3:0] az_table =
      (ctrl_az_turn_q >= 16'hf82e) ? 4'd11 :
      (ctrl_az_turn_q >= 16'he2d9) ? 4'd10 :
      (ctrl_az_turn_q >= 16'hcd83) ? 4'd9 :
      (ctrl_az_turn_q >= 16'hb82e) ? 4'd8 :
      (ctrl_az_turn_q >= 16'ha2d9) ? 4'd7 :
      (ctrl_az_turn_q >= 16'h8d83) ? 4'd6 :
      (ctrl_az_turn_q >= 16'h782e) ? 4'd5 :
      (ctrl_az_turn_q >= 16'h62d9) ? 4'd4 :
      (ctrl_az_turn_q >= 16'h4d83) ? 4'd3 :
      (ctrl_az_turn_q >= 16'h382e) ? 4'd2 :
      (ctrl_az_turn_q >= 16'h22d9) ? 4'd1 :
      (ctrl_az_turn_q >= 16'hd83) ? 4'd0 :
      4'd11;
  wire [18:0] accepted_0 = (pair_m1_q[0] ? selection_rom[{pair_table_q, 5'h0}] : 19'h0);
  wire [18:0] accepted_1 = (pair_m1_q[1] ? selection_rom[{pair_table_q, 5'h1}] : 19'h0);
  wire [18:0] accepted_2 = (pair_m1_q[2] ? selection_rom[{pair_table_q, 5'h2}] : 19'h0);
  wire [18:0] accepted_3 = (pair_m1_q[3] ? selection_rom[{pair_table_q, 5'h3}] : 19'h0);
  wire [18:0] accepted_4 = (pair_m1_q[4] ? selection_rom[{pair_table_q, 5'h4}] : 19'h0);
  wire [18:0] accepted_5 = (pair_m1_q[5] ? selection_rom[{pair_table_q, 5'h5}] : 19'h0);
  wire [18:0] accepted_6 = (pair_m1_q[6] ? selection_rom[{pair_table_q, 5'h6}] : 19'h0);
  wire [18:0] accepted_7 = (pair_m1_q[7] ? selection_rom[{pair_table_q, 5'h7}] : 19'h0);
  wire [18:0] accepted_8 = (pair_m1_q[8] ? selection_rom[{pair_table_q, 5'h8}] : 19'h0);
  wire [18:0] accepted_9 = (pair_m1_q[9] ? selection_rom[{pair_table_q, 5'h9}] : 19'h0);
  wire [18:0] accepted_10 = (pair_m1_q[10] ? selection_rom[{pair_table_q, 5'ha}] : 19'h0);
  wire [18:0] accepted_11 = (pair_m1_q[11] ? selection_rom[{pair_table_q, 5'hb}] : 19'h0);
  wire [18:0] accepted_12 = (pair_m1_q[12] ? selection_rom[{pair_table_q, 5'hc}] : 19'h0);
  wire [18:0] accepted_13 = (pair_m1_q[13] ? selection_rom[{pair_table_q, 5'hd}] : 19'h0);
  wire [18:0] accepted_14 = (pair_m1_q[14] ? selection_rom[{pair_table_q, 5'he}] : 19'h0);
  wire [18:0] accepted_15 = (pair_m1_q[15] ? selection_rom[{pair_table_q, 5'hf}] : 19'h0);
  wire [18:0] accepted_16 = (pair_m1_q[16] ? selection_rom[{pair_table_q, 5'h10}] : 19'h0);
  wire [18:0] accepted_17 = (pair_m1_q[17] ? selection_rom[{pair_table_q, 5'h11}] : 19'h0);
  wire [18:0] accepted_18 = (pair_m1_q[18] ? selection_rom[{pair_table_q, 5'h12}] : 19'h0);
  wire hit = (|(pair_m2_q & (accepted_0 | accepted_1 | accepted_2 | accepted_3 | accepted_4 | accepted_5 | accepted_6 | accepted_7 | accepted_8 | accepted_9 | accepted_10 | accepted_11 | accepted_12 | accepted_13 | accepted_14 | accepted_15 | accepted_16 | accepted_17 | accepted_18)));
  wire accept = (pair_fail_open_q | hit);
  wire [4:0] t430 =
      (pair_valid_q & ~accept) ? 5'h14 :
      pair_valid_q ? 5'h0 :
      (veto_count_q == 5'h0) ? 5'h0 :
      (veto_count_q - 5'h1);
  wire t433 = (age_tick_q == 18'h30d3f);
  wire [15:0] t445 =
      ctrl_az_strobe_q ? 16'h0 :
      (t433 & (az_age_q != 16'hffff)) ? (az_age_q + 16'h1) :
      az_age_q;
  wire az_too_old = ((t445 >= ctrl_az_timeout_q) & (ctrl_az_timeout_q != 16'h0));

  // Next state of every register.
  assign ctrl_m1_delay_d = m1_delay_i;
  assign ctrl_m2_delay_d = m2_delay_i;
  assign ctrl_az_turn_d = az_turn_i;
  assign ctrl_az_valid_d = az_valid_i;
  assign ctrl_mode_d = mode_i;
  assign ctrl_m1_mask_d = m1_mask_i;
  assign ctrl_m2_mask_d = m2_mask_i;
  assign ctrl_az_strobe_d = az_strobe_i;
  assign ctrl_az_timeout_d = az_timeout_i;
  assign m1_sync1_d = {m1_mc_i, m1_l1_i};
  assign m1_sync2_d = m1_sync1_q;
  assign m1_delay1_d = m1_sync2_q;
  assign m1_delay2_d = m1_delay1_q;
  assign m1_delay3_d = m1_delay2_q;
  assign m1_delay4_d = m1_delay3_q;
  assign m1_delay5_d = m1_delay4_q;
  assign m1_delay6_d = m1_delay5_q;
  assign m1_delay7_d = m1_delay6_q;
  assign m1_delay8_d = m1_delay7_q;
  assign m1_delay9_d = m1_delay8_q;
  assign m1_delay10_d = m1_delay9_q;
  assign m1_delay11_d = m1_delay10_q;
  assign m1_delay12_d = m1_delay11_q;
  assign m1_delay13_d = m1_delay12_q;
  assign m1_delay14_d = m1_delay13_q;
  assign m1_delay15_d = m1_delay14_q;
  assign m1_l1_prev_d = t130;
  assign m1_busy_d =
      m1_start ? 5'h13 :
      t135 ? m1_busy_q :
      (m1_busy_q - 5'h1);
  assign m1_window_d =
      m1_start ? 1'd1 :
      t145 ? (m1_window_q - 1'd1) :
      m1_window_q;
  assign m1_acc_d = ((m1_start | (t145 & t154)) ? m1_pattern : 19'h0);
  assign m1_pend_valid_d = (m1_waits | m1_keeps);
  assign m1_pend_age_d =
      m1_waits ? 5'h2 :
      m1_keeps ? (m1_pend_age_q + 5'h1) :
      5'h0;
  assign m1_pend_pattern_d =
      m1_waits ? m1_pattern :
      m1_keeps ? m1_pend_pattern_q :
      19'h0;
  assign m2_sync1_d = {m2_mc_i, m2_l1_i};
  assign m2_sync2_d = m2_sync1_q;
  assign m2_delay1_d = m2_sync2_q;
  assign m2_delay2_d = m2_delay1_q;
  assign m2_delay3_d = m2_delay2_q;
  assign m2_delay4_d = m2_delay3_q;
  assign m2_delay5_d = m2_delay4_q;
  assign m2_delay6_d = m2_delay5_q;
  assign m2_delay7_d = m2_delay6_q;
  assign m2_delay8_d = m2_delay7_q;
  assign m2_delay9_d = m2_delay8_q;
  assign m2_delay10_d = m2_delay9_q;
  assign m2_delay11_d = m2_delay10_q;
  assign m2_delay12_d = m2_delay11_q;
  assign m2_delay13_d = m2_delay12_q;
  assign m2_delay14_d = m2_delay13_q;
  assign m2_delay15_d = m2_delay14_q;
  assign m2_l1_prev_d = t189;
  assign m2_busy_d =
      m2_start ? 5'h13 :
      t193 ? m2_busy_q :
      (m2_busy_q - 5'h1);
  assign m2_window_d =
      m2_start ? 1'd1 :
      t200 ? (m2_window_q - 1'd1) :
      m2_window_q;
  assign m2_acc_d = ((m2_start | (t200 & t207)) ? m2_pattern : 19'h0);
  assign m2_pend_valid_d = (m2_waits | m2_keeps);
  assign m2_pend_age_d =
      m2_waits ? 5'h2 :
      m2_keeps ? (m2_pend_age_q + 5'h1) :
      5'h0;
  assign m2_pend_pattern_d =
      m2_waits ? m2_pattern :
      m2_keeps ? m2_pend_pattern_q :
      19'h0;
  assign pair_valid_d = paired;
  assign pair_m1_d = (paired ? t242 : 19'h0);
  assign pair_m2_d = (paired ? t243 : 19'h0);
  assign pair_table_d = (t247 ? 4'd12 : az_table);
  assign pair_fail_open_d = ((19'h0 == t243) | (19'h0 == t242) | az_stale_q | ~ctrl_az_valid_q | ~(t247 | (ctrl_mode_q == 2'd0)));
  assign dec_valid_d = pair_valid_q;
  assign dec_accept_d = (pair_valid_q & accept);
  assign dec_m1_d = pair_m1_q;
  assign dec_m2_d = pair_m2_q;
  assign veto_count_d = t430;
  assign veto_d = (5'h0 != t430);
  assign age_tick_d = (t433 ? 18'h0 : (age_tick_q + 18'h1));
  assign az_age_d = t445;
  assign az_stale_d = az_too_old;

  always @(posedge clk_i) begin
    if (rst_i) begin
      ctrl_m1_delay_q <= 4'd0;
      ctrl_m2_delay_q <= 4'd0;
      ctrl_az_turn_q <= 16'h0;
      ctrl_az_valid_q <= 1'd0;
      ctrl_mode_q <= 2'd0;
      ctrl_m1_mask_q <= 19'h0;
      ctrl_m2_mask_q <= 19'h0;
      ctrl_az_strobe_q <= 1'd0;
      ctrl_az_timeout_q <= 16'h0;
      m1_sync1_q <= 20'h0;
      m1_sync2_q <= 20'h0;
      m1_delay1_q <= 20'h0;
      m1_delay2_q <= 20'h0;
      m1_delay3_q <= 20'h0;
      m1_delay4_q <= 20'h0;
      m1_delay5_q <= 20'h0;
      m1_delay6_q <= 20'h0;
      m1_delay7_q <= 20'h0;
      m1_delay8_q <= 20'h0;
      m1_delay9_q <= 20'h0;
      m1_delay10_q <= 20'h0;
      m1_delay11_q <= 20'h0;
      m1_delay12_q <= 20'h0;
      m1_delay13_q <= 20'h0;
      m1_delay14_q <= 20'h0;
      m1_delay15_q <= 20'h0;
      m1_l1_prev_q <= 1'd0;
      m1_busy_q <= 5'h0;
      m1_window_q <= 1'd0;
      m1_acc_q <= 19'h0;
      m1_pend_valid_q <= 1'd0;
      m1_pend_age_q <= 5'h0;
      m1_pend_pattern_q <= 19'h0;
      m2_sync1_q <= 20'h0;
      m2_sync2_q <= 20'h0;
      m2_delay1_q <= 20'h0;
      m2_delay2_q <= 20'h0;
      m2_delay3_q <= 20'h0;
      m2_delay4_q <= 20'h0;
      m2_delay5_q <= 20'h0;
      m2_delay6_q <= 20'h0;
      m2_delay7_q <= 20'h0;
      m2_delay8_q <= 20'h0;
      m2_delay9_q <= 20'h0;
      m2_delay10_q <= 20'h0;
      m2_delay11_q <= 20'h0;
      m2_delay12_q <= 20'h0;
      m2_delay13_q <= 20'h0;
      m2_delay14_q <= 20'h0;
      m2_delay15_q <= 20'h0;
      m2_l1_prev_q <= 1'd0;
      m2_busy_q <= 5'h0;
      m2_window_q <= 1'd0;
      m2_acc_q <= 19'h0;
      m2_pend_valid_q <= 1'd0;
      m2_pend_age_q <= 5'h0;
      m2_pend_pattern_q <= 19'h0;
      pair_valid_q <= 1'd0;
      pair_m1_q <= 19'h0;
      pair_m2_q <= 19'h0;
      pair_table_q <= 4'd0;
      pair_fail_open_q <= 1'd0;
      dec_valid_q <= 1'd0;
      dec_accept_q <= 1'd0;
      dec_m1_q <= 19'h0;
      dec_m2_q <= 19'h0;
      veto_count_q <= 5'h0;
      veto_q <= 1'd0;
      age_tick_q <= 18'h0;
      az_age_q <= 16'h0;
      az_stale_q <= 1'd0;
    end else begin
      ctrl_m1_delay_q <= ctrl_m1_delay_d;
      ctrl_m2_delay_q <= ctrl_m2_delay_d;
      ctrl_az_turn_q <= ctrl_az_turn_d;
      ctrl_az_valid_q <= ctrl_az_valid_d;
      ctrl_mode_q <= ctrl_mode_d;
      ctrl_m1_mask_q <= ctrl_m1_mask_d;
      ctrl_m2_mask_q <= ctrl_m2_mask_d;
      ctrl_az_strobe_q <= ctrl_az_strobe_d;
      ctrl_az_timeout_q <= ctrl_az_timeout_d;
      m1_sync1_q <= m1_sync1_d;
      m1_sync2_q <= m1_sync2_d;
      m1_delay1_q <= m1_delay1_d;
      m1_delay2_q <= m1_delay2_d;
      m1_delay3_q <= m1_delay3_d;
      m1_delay4_q <= m1_delay4_d;
      m1_delay5_q <= m1_delay5_d;
      m1_delay6_q <= m1_delay6_d;
      m1_delay7_q <= m1_delay7_d;
      m1_delay8_q <= m1_delay8_d;
      m1_delay9_q <= m1_delay9_d;
      m1_delay10_q <= m1_delay10_d;
      m1_delay11_q <= m1_delay11_d;
      m1_delay12_q <= m1_delay12_d;
      m1_delay13_q <= m1_delay13_d;
      m1_delay14_q <= m1_delay14_d;
      m1_delay15_q <= m1_delay15_d;
      m1_l1_prev_q <= m1_l1_prev_d;
      m1_busy_q <= m1_busy_d;
      m1_window_q <= m1_window_d;
      m1_acc_q <= m1_acc_d;
      m1_pend_valid_q <= m1_pend_valid_d;
      m1_pend_age_q <= m1_pend_age_d;
      m1_pend_pattern_q <= m1_pend_pattern_d;
      m2_sync1_q <= m2_sync1_d;
      m2_sync2_q <= m2_sync2_d;
      m2_delay1_q <= m2_delay1_d;
      m2_delay2_q <= m2_delay2_d;
      m2_delay3_q <= m2_delay3_d;
      m2_delay4_q <= m2_delay4_d;
      m2_delay5_q <= m2_delay5_d;
      m2_delay6_q <= m2_delay6_d;
      m2_delay7_q <= m2_delay7_d;
      m2_delay8_q <= m2_delay8_d;
      m2_delay9_q <= m2_delay9_d;
      m2_delay10_q <= m2_delay10_d;
      m2_delay11_q <= m2_delay11_d;
      m2_delay12_q <= m2_delay12_d;
      m2_delay13_q <= m2_delay13_d;
      m2_delay14_q <= m2_delay14_d;
      m2_delay15_q <= m2_delay15_d;
      m2_l1_prev_q <= m2_l1_prev_d;
      m2_busy_q <= m2_busy_d;
      m2_window_q <= m2_window_d;
      m2_acc_q <= m2_acc_d;
      m2_pend_valid_q <= m2_pend_valid_d;
      m2_pend_age_q <= m2_pend_age_d;
      m2_pend_pattern_q <= m2_pend_pattern_d;
      pair_valid_q <= pair_valid_d;
      pair_m1_q <= pair_m1_d;
      pair_m2_q <= pair_m2_d;
      pair_table_q <= pair_table_d;
      pair_fail_open_q <= pair_fail_open_d;
      dec_valid_q <= dec_valid_d;
      dec_accept_q <= dec_accept_d;
      dec_m1_q <= dec_m1_d;
      dec_m2_q <= dec_m2_d;
      veto_count_q <= veto_count_d;
      veto_q <= veto_d;
      age_tick_q <= age_tick_d;
      az_age_q <= az_age_d;
      az_stale_q <= az_stale_d;
    end
  end

  assign decision_valid_o = dec_valid_q;
  assign accept_o = dec_accept_q;
  assign veto_o = veto_q;
  assign decision_m1_o = dec_m1_q;
  assign decision_m2_o = dec_m2_q;
  assign az_stale_o = az_stale_q;

endmodule
