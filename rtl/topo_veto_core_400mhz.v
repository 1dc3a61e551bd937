// Generated file: do not edit. Regenerate with: cmake --build <build> --target regen-rtl
// Generator: topo-rtlgen, recording VetoKernel<BoardConfig<400>>::step()
// Timing (sim/TIMING.md): window 4, busy 40, coincidence +-36, veto hold 40 cycles at 400 MHz
// Sampling: trigger lines on both clock edges, 2 samples per cycle; window 8, busy 80, coincidence +-72 samples; core front latency 2 cycles (after the DDR input register)
// Pipeline: front latency 3, decision stages 3, table control stages 6, max delay 15 cycles
// Size: 152 registers, 1354 flip-flops
// Inputs (SHA-256):
//   2d6afafb768e2e14f0c7a96f960503a1e5698ccf93456b39bf44c5c1470fea32  tables/geometry.txt
//   e042d3726bbd455c2d7e851b265517efbe9d455782fa50c41b969d9f9ad032ce  tables/az_bins.txt
//   fbd0360201436903efcaa146b614d93d2516e8453a8cb7f778ee4bc5a5da6e49  tables/selection.txt
//   a43b6fbfb75e37409d18a5ef8d5c4437f94ec9f740f02fa23429ac813625ad71  BoardConfig<400> (its values, one 'name value' line each)
// Netlist: SHA-256 of topo_veto_core_400mhz.v without this header:
//   6a8bef81f932fe5f0294ebdc5bcb4f04660ff4995a348945f47deacc25035bcb

/* verilator lint_off MULTITOP */
module topo_veto_core_400mhz (
  input  wire         clk_i,                // board clock, 400 MHz
  input  wire         rst_i,                // synchronous reset, active high: loads each register's reset value
  input  wire [1:0]   m1_l1_i,              // MAGIC-I L1 line, DDR input register {fall, rise}
  input  wire [37:0]  m1_mc_i,              // MAGIC-I macrocell lines, DDR input register {fall, rise}
  input  wire [3:0]   m1_delay_i,           // MAGIC-I input delay, clock cycles (slow control)
  input  wire [1:0]   m2_l1_i,              // MAGIC-II L1 line, DDR input register {fall, rise}
  input  wire [37:0]  m2_mc_i,              // MAGIC-II macrocell lines, DDR input register {fall, rise}
  input  wire [3:0]   m2_delay_i,           // MAGIC-II input delay, clock cycles (slow control)
  input  wire [15:0]  az_turn_i,            // pointing Az, fraction of a turn (slow control)
  input  wire         az_valid_i,           // az_turn is current (slow control)
  input  wire [1:0]   mode_i,               // decision mode, a ModeCode (topo/mode_codes.def; slow control)
  input  wire [18:0]  m1_mask_i,            // MAGIC-I macrocells left out of the pattern (slow control)
  input  wire [18:0]  m2_mask_i,            // MAGIC-II macrocells left out of the pattern (slow control)
  input  wire         az_strobe_i,          // the Az was written this cycle (slow control)
  input  wire [15:0]  az_timeout_i,         // fail open once the Az is this many ms old; 0: never
  output wire         decision_valid_o,     // a pair is decided this cycle
  output wire         accept_o,             // verdict of the decided pair (1 = keep)
  output wire         veto_o,               // veto line to the prescaler, held after a veto
  output wire [18:0]  decision_m1_o,        // MAGIC-I macrocell pattern of the decided pair
  output wire [18:0]  decision_m2_o,        // MAGIC-II macrocell pattern of the decided pair
  output wire         az_stale_o,           // status: Az not written within its limit, no veto
  output wire         delay_out_of_contract_o, // status: an input delay in force misses the prescaler's latch at this clock, no veto
  output wire [15:0]  az_age_o,             // status: ms since the Az was last written (saturating)
  output wire         m1_l1_taken_o,        // a MAGIC-I L1 was taken: a capture completed this cycle
  output wire         m2_l1_taken_o         // a MAGIC-II L1 was taken: a capture completed this cycle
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

  // Memory (no reset; a word counts only with its valid bit): delay line: {fall, rise} x {mc, l1} samples, by the cycle they leave (mod depth)
  (* no_rw_check *) reg [39:0] m1_delay_mem [0:15];

  // Memory (no reset; a word counts only with its valid bit): delay line: {fall, rise} x {mc, l1} samples, by the cycle they leave (mod depth)
  (* no_rw_check *) reg [39:0] m2_delay_mem [0:15];

  // Registers of the kernel that are constants at this configuration (no flip-flop):
  //   ctrl_delay_above_limit = 1'd0: an input delay of the previous cycle above the largest delay in contract
  //   ctrl_delay_out_of_contract = 1'd0: an input delay in force above the largest delay in contract: decisions fail open

  // Registers: <name>_q is the register, <name>_d its next state.
  reg  [3:0]   ctrl_m1_delay_q;      // MAGIC-I input delay, previous cycle (no reset)
  wire [3:0]   ctrl_m1_delay_d;
  reg  [3:0]   ctrl_m2_delay_q;      // MAGIC-II input delay, previous cycle (no reset)
  wire [3:0]   ctrl_m2_delay_d;
  reg  [15:0]  ctrl_m1_delay_one_hot_q; // MAGIC-I input delay (one-hot), previous cycle (no reset)
  wire [15:0]  ctrl_m1_delay_one_hot_d;
  reg  [15:0]  ctrl_m2_delay_one_hot_q; // MAGIC-II input delay (one-hot), previous cycle (no reset)
  wire [15:0]  ctrl_m2_delay_one_hot_d;
  reg          ctrl_m1_uses_memory_q; // MAGIC-I input delay 4 or more (through the delay memory), previous cycle (no reset)
  wire         ctrl_m1_uses_memory_d;
  reg          ctrl_m2_uses_memory_q; // MAGIC-II input delay 4 or more (through the delay memory), previous cycle (no reset)
  wire         ctrl_m2_uses_memory_d;
  (* keep *) reg  [7:0]   ctrl_az_high0_q;      // pointing Az of the previous cycle, high byte, copy 0
  wire [7:0]   ctrl_az_high0_d;
  (* keep *) reg  [7:0]   ctrl_az_high1_q;      // pointing Az of the previous cycle, high byte, copy 1
  wire [7:0]   ctrl_az_high1_d;
  reg  [7:0]   ctrl_az_low_q;        // pointing Az of the previous cycle, low byte
  wire [7:0]   ctrl_az_low_d;
  reg          ctrl_az_valid_q;      // Az valid flag of the previous cycle
  wire         ctrl_az_valid_d;
  reg  [1:0]   ctrl_mode_q;          // mode of the previous cycle (ModeCode)
  wire [1:0]   ctrl_mode_d;
  reg  [18:0]  ctrl_m1_mask_q;       // MAGIC-I macrocell mask of the previous cycle
  wire [18:0]  ctrl_m1_mask_d;
  reg  [18:0]  ctrl_m2_mask_q;       // MAGIC-II macrocell mask of the previous cycle
  wire [18:0]  ctrl_m2_mask_d;
  reg          ctrl_az_strobe_q;     // Az write strobe of the previous cycle
  wire         ctrl_az_strobe_d;
  reg  [15:0]  ctrl_az_timeout_q;    // Az age limit of the previous cycle, ms
  wire [15:0]  ctrl_az_timeout_d;
  reg  [11:0]  az_high_above_edge_q; // Az high byte above each bin edge's
  wire [11:0]  az_high_above_edge_d;
  reg  [11:0]  az_high_equal_edge_q; // Az high byte equal to each bin edge's
  wire [11:0]  az_high_equal_edge_d;
  reg  [11:0]  az_low_at_least_edge_q; // Az low byte at or above each bin edge's
  wire [11:0]  az_low_at_least_edge_d;
  reg  [11:0]  az_at_least_edge_q;   // Az at or above each bin's lower edge (stage 2)
  wire [11:0]  az_at_least_edge_d;
  reg          tables_decide1_q;     // controls let the tables decide (mode 0/1, Az valid), stage 1
  wire         tables_decide1_d;
  reg          ring_selected1_q;     // ring selection, stage 1
  wire         ring_selected1_d;
  reg  [11:0]  table_one_hot_q;      // selection table, one-hot (bit t - 1: table t; none: table 0) (no reset) (loads when lookup_load_q)
  reg  [3:0]   table_index_q;        // selection table in use (Az bin or ring) (no reset) (loads when lookup_load_q)
  reg  [5:0]   table_row0_q;         // MAGIC-II cells accepted with MAGIC-I cell 0 (bits 6:1 of 19; bit 0 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [5:0]   table_row1_q;         // MAGIC-II cells accepted with MAGIC-I cell 1 (bits 18, 8:6, 2, 0 of 19; bit 1 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [5:0]   table_row2_q;         // MAGIC-II cells accepted with MAGIC-I cell 2 (bits 10:8, 3, 1:0 of 19; bit 2 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [5:0]   table_row3_q;         // MAGIC-II cells accepted with MAGIC-I cell 3 (bits 12:10, 4, 2, 0 of 19; bit 3 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [5:0]   table_row4_q;         // MAGIC-II cells accepted with MAGIC-I cell 4 (bits 14:12, 5, 3, 0 of 19; bit 4 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [5:0]   table_row5_q;         // MAGIC-II cells accepted with MAGIC-I cell 5 (bits 16:14, 6, 4, 0 of 19; bit 5 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [5:0]   table_row6_q;         // MAGIC-II cells accepted with MAGIC-I cell 6 (bits 18:16, 5, 1:0 of 19; bit 6 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [2:0]   table_row7_q;         // MAGIC-II cells accepted with MAGIC-I cell 7 (bits 18, 8, 1 of 19; bit 7 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [3:0]   table_row8_q;         // MAGIC-II cells accepted with MAGIC-I cell 8 (bits 9, 7, 2:1 of 19; bit 8 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [2:0]   table_row9_q;         // MAGIC-II cells accepted with MAGIC-I cell 9 (bits 10, 8, 2 of 19; bit 9 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [3:0]   table_row10_q;        // MAGIC-II cells accepted with MAGIC-I cell 10 (bits 11, 9, 3:2 of 19; bit 10 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [2:0]   table_row11_q;        // MAGIC-II cells accepted with MAGIC-I cell 11 (bits 12, 10, 3 of 19; bit 11 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [3:0]   table_row12_q;        // MAGIC-II cells accepted with MAGIC-I cell 12 (bits 13, 11, 4:3 of 19; bit 12 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [2:0]   table_row13_q;        // MAGIC-II cells accepted with MAGIC-I cell 13 (bits 14, 12, 4 of 19; bit 13 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [3:0]   table_row14_q;        // MAGIC-II cells accepted with MAGIC-I cell 14 (bits 15, 13, 5:4 of 19; bit 14 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [2:0]   table_row15_q;        // MAGIC-II cells accepted with MAGIC-I cell 15 (bits 16, 14, 5 of 19; bit 15 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [3:0]   table_row16_q;        // MAGIC-II cells accepted with MAGIC-I cell 16 (bits 17, 15, 6:5 of 19; bit 16 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [2:0]   table_row17_q;        // MAGIC-II cells accepted with MAGIC-I cell 17 (bits 18, 16, 6 of 19; bit 17 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg  [3:0]   table_row18_q;        // MAGIC-II cells accepted with MAGIC-I cell 18 (bits 17, 7:6, 1 of 19; bit 18 always 1, the others always 0) (no reset) (loads when lookup_load_q)
  reg          tables_decide2_q;     // controls let the tables decide (mode 0/1, Az valid), stage 2
  wire         tables_decide2_d;
  reg          tables_decide3_q;     // controls let the tables decide (mode 0/1, Az valid), stage 3
  wire         tables_decide3_d;
  reg          tables_decide4_q;     // controls let the tables decide (mode 0/1, Az valid), stage 4
  wire         tables_decide4_d;
  reg          tables_decide5_q;     // controls let the tables decide (mode 0/1, Az valid), stage 5
  wire         tables_decide5_d;
  reg          ring_selected2_q;     // ring selection, stage 2
  wire         ring_selected2_d;
  reg  [2:0]   controls_changed_q;   // Az low byte, high byte, mode or Az valid changed (reset to 3'd7)
  wire [2:0]   controls_changed_d;
  reg          change_seen_q;        // the decision's controls changed (reset to 1'd1)
  wire         change_seen_d;
  reg  [2:0]   change_recent_q;      // change_seen of 1 .. 3 steps ago, one bit each (reset to 3'd7)
  wire [2:0]   change_recent_d;
  reg          lookup_load_q;        // table lookup stages 3 to 5 load this step (reset to 1'd1)
  wire         lookup_load_d;
  reg  [39:0]  m1_sync0_q;           // synchronizer after the DDR input register, {fall, rise} x {mc, l1}
  wire [39:0]  m1_sync0_d;
  reg  [3:0]   m1_current_slot_q;    // delay line: this cycle, mod its depth
  wire [3:0]   m1_current_slot_d;
  reg  [3:0]   m1_read_slot_q;       // delay line: three cycles on, mod its depth (reset to 4'd3)
  wire [3:0]   m1_read_slot_d;
  reg  [39:0]  m1_read_word_q;       // delay line word leaving in two cycles (the memory's read) (no reset)
  wire [39:0]  m1_read_word_d;
  reg  [12:0]  m1_memory_holds_q;    // bit i: the memory holds a word leaving in i + 2 cycles (bit 0: read_word's)
  wire [12:0]  m1_memory_holds_d;
  reg  [39:0]  m1_memory_word_q;     // memory word leaving next cycle, 0 if none was written
  wire [39:0]  m1_memory_word_d;
  reg  [39:0]  m1_short_delay_word_q; // sample leaving next cycle after a delay of 2 or 3 (no reset)
  wire [39:0]  m1_short_delay_word_d;
  reg          m1_short_delay_valid_q; // short_delay_word holds a sample
  wire         m1_short_delay_valid_d;
  reg  [39:0]  m1_sync_prev_q;       // synchronizer output of last cycle (no reset)
  wire [39:0]  m1_sync_prev_d;
  reg          m1_sync_prev_delay3_q; // sync_prev came with delay 3
  wire         m1_sync_prev_delay3_d;
  reg  [39:0]  m1_delay_out_q;       // delay line output of next cycle (delays 1 to max)
  wire [39:0]  m1_delay_out_d;
  reg  [38:0]  m1_masked_lines_q;    // delayed, masked lines but the rising-edge L1 (line register)
  wire [38:0]  m1_masked_lines_d;
  reg  [1:0]   m1_capture_starts_q;  // captures starting in this cycle's samples {fall, rise}
  wire [1:0]   m1_capture_starts_d;
  reg          m1_blocked_rise_q;    // busy in this cycle after an earlier capture (no edge starts)
  wire         m1_blocked_rise_d;
  reg          m1_blocked_fall_q;    // busy in this cycle's falling-edge sample after an earlier capture
  wire         m1_blocked_fall_d;
  reg          m1_edge_was_fall_q;   // the latest capture's edge was a falling-edge sample
  wire         m1_edge_was_fall_d;
  reg          m1_busy_q;            // busy after an accepted L1 edge
  wire         m1_busy_d;
  reg  [5:0]   m1_busy_left_q;       // busy cycles left after the next one (no reset)
  wire [5:0]   m1_busy_left_d;
  reg          m1_busy_ending_q;     // this is the last busy cycle
  wire         m1_busy_ending_d;
  reg          m1_may_pair_q;        // the latest capture may still pair next cycle
  wire         m1_may_pair_d;
  reg          m1_may_pair_fall_only_q; // the latest capture may pair next cycle with a falling-edge partner only
  wire         m1_may_pair_fall_only_d;
  reg  [1:0]   m1_window_rise_q;     // capture window after a rising-edge sample, one-hot
  wire [1:0]   m1_window_rise_d;
  reg          m1_capture_done_q;    // a capture completes in this cycle
  wire         m1_capture_done_d;
  reg  [3:0]   m1_window_fall_q;     // capture window after a falling-edge sample, one-hot
  wire [3:0]   m1_window_fall_d;
  reg  [18:0]  m1_pattern_rise_q;    // rising-edge macrocell samples OR-ed so far (no reset)
  wire [18:0]  m1_pattern_rise_d;
  reg  [18:0]  m1_pattern_fall_q;    // falling-edge macrocell samples OR-ed so far (no reset)
  wire [18:0]  m1_pattern_fall_d;
  reg          m1_waiting_q;         // a completed capture waits for a partner
  wire         m1_waiting_d;
  reg          m1_waiting_fall_only_q; // it waits for a falling-edge partner only
  wire         m1_waiting_fall_only_d;
  reg  [18:0]  m1_waiting_pattern_q; // pattern of the waiting capture (no reset)
  wire [18:0]  m1_waiting_pattern_d;
  reg          m1_l1_taken_q;        // a capture completed last step: an L1 was taken (output)
  wire         m1_l1_taken_d;
  reg  [39:0]  m2_sync0_q;           // synchronizer after the DDR input register, {fall, rise} x {mc, l1}
  wire [39:0]  m2_sync0_d;
  reg  [3:0]   m2_current_slot_q;    // delay line: this cycle, mod its depth
  wire [3:0]   m2_current_slot_d;
  reg  [3:0]   m2_read_slot_q;       // delay line: three cycles on, mod its depth (reset to 4'd3)
  wire [3:0]   m2_read_slot_d;
  reg  [39:0]  m2_read_word_q;       // delay line word leaving in two cycles (the memory's read) (no reset)
  wire [39:0]  m2_read_word_d;
  reg  [12:0]  m2_memory_holds_q;    // bit i: the memory holds a word leaving in i + 2 cycles (bit 0: read_word's)
  wire [12:0]  m2_memory_holds_d;
  reg  [39:0]  m2_memory_word_q;     // memory word leaving next cycle, 0 if none was written
  wire [39:0]  m2_memory_word_d;
  reg  [39:0]  m2_short_delay_word_q; // sample leaving next cycle after a delay of 2 or 3 (no reset)
  wire [39:0]  m2_short_delay_word_d;
  reg          m2_short_delay_valid_q; // short_delay_word holds a sample
  wire         m2_short_delay_valid_d;
  reg  [39:0]  m2_sync_prev_q;       // synchronizer output of last cycle (no reset)
  wire [39:0]  m2_sync_prev_d;
  reg          m2_sync_prev_delay3_q; // sync_prev came with delay 3
  wire         m2_sync_prev_delay3_d;
  reg  [39:0]  m2_delay_out_q;       // delay line output of next cycle (delays 1 to max)
  wire [39:0]  m2_delay_out_d;
  reg  [38:0]  m2_masked_lines_q;    // delayed, masked lines but the rising-edge L1 (line register)
  wire [38:0]  m2_masked_lines_d;
  reg  [1:0]   m2_capture_starts_q;  // captures starting in this cycle's samples {fall, rise}
  wire [1:0]   m2_capture_starts_d;
  reg          m2_blocked_rise_q;    // busy in this cycle after an earlier capture (no edge starts)
  wire         m2_blocked_rise_d;
  reg          m2_blocked_fall_q;    // busy in this cycle's falling-edge sample after an earlier capture
  wire         m2_blocked_fall_d;
  reg          m2_edge_was_fall_q;   // the latest capture's edge was a falling-edge sample
  wire         m2_edge_was_fall_d;
  reg          m2_busy_q;            // busy after an accepted L1 edge
  wire         m2_busy_d;
  reg  [5:0]   m2_busy_left_q;       // busy cycles left after the next one (no reset)
  wire [5:0]   m2_busy_left_d;
  reg          m2_busy_ending_q;     // this is the last busy cycle
  wire         m2_busy_ending_d;
  reg          m2_may_pair_q;        // the latest capture may still pair next cycle
  wire         m2_may_pair_d;
  reg          m2_may_pair_fall_only_q; // the latest capture may pair next cycle with a falling-edge partner only
  wire         m2_may_pair_fall_only_d;
  reg  [1:0]   m2_window_rise_q;     // capture window after a rising-edge sample, one-hot
  wire [1:0]   m2_window_rise_d;
  reg          m2_capture_done_q;    // a capture completes in this cycle
  wire         m2_capture_done_d;
  reg  [3:0]   m2_window_fall_q;     // capture window after a falling-edge sample, one-hot
  wire [3:0]   m2_window_fall_d;
  reg  [18:0]  m2_pattern_rise_q;    // rising-edge macrocell samples OR-ed so far (no reset)
  wire [18:0]  m2_pattern_rise_d;
  reg  [18:0]  m2_pattern_fall_q;    // falling-edge macrocell samples OR-ed so far (no reset)
  wire [18:0]  m2_pattern_fall_d;
  reg          m2_waiting_q;         // a completed capture waits for a partner
  wire         m2_waiting_d;
  reg          m2_waiting_fall_only_q; // it waits for a falling-edge partner only
  wire         m2_waiting_fall_only_d;
  reg  [18:0]  m2_waiting_pattern_q; // pattern of the waiting capture (no reset)
  wire [18:0]  m2_waiting_pattern_d;
  reg          m2_l1_taken_q;        // a capture completed last step: an L1 was taken (output)
  wire         m2_l1_taken_d;
  reg          pair_valid_q;         // a pair of captures formed last cycle
  wire         pair_valid_d;
  (* keep *) reg  [18:0]  pair_m1_q;            // MAGIC-I pattern of the pair (no reset)
  wire [18:0]  pair_m1_d;
  (* keep *) reg  [18:0]  pair_m2_q;            // MAGIC-II pattern of the pair (no reset)
  wire [18:0]  pair_m2_d;
  reg          accept_stage_valid_q; // the accept stage holds a pair
  wire         accept_stage_valid_d;
  reg  [18:0]  accept_stage_cells_q; // MAGIC-II cells accepted by the MAGIC-I pattern (no reset)
  wire [18:0]  accept_stage_cells_d;
  reg  [18:0]  accept_stage_m1_q;    // MAGIC-I pattern of the pair in the accept stage (no reset)
  wire [18:0]  accept_stage_m1_d;
  reg  [18:0]  accept_stage_m2_q;    // MAGIC-II pattern of the pair in the accept stage (no reset)
  wire [18:0]  accept_stage_m2_d;
  reg  [1:0]   accept_stage_m1_any_q; // MAGIC-I pattern not empty (two partial ORs) (no reset)
  wire [1:0]   accept_stage_m1_any_d;
  reg  [1:0]   accept_stage_m2_any_q; // MAGIC-II pattern not empty (two partial ORs) (no reset)
  wire [1:0]   accept_stage_m2_any_d;
  reg          accept_stage_fail_open_q; // fail open by slow control or a stale Az (no reset)
  wire         accept_stage_fail_open_d;
  reg          match_stage_valid_q;  // the match stage holds a pair
  wire         match_stage_valid_d;
  reg  [2:0]   match_stage_hit_q;    // a selected pair fired, per group of MAGIC-II cells (no reset)
  wire [2:0]   match_stage_hit_d;
  reg          match_stage_tables_decide_q; // the tables decide the pair (no fail open, both patterns non-empty)
  wire         match_stage_tables_decide_d;
  reg  [18:0]  match_stage_m1_q;     // MAGIC-I pattern of the pair in the match stage (no reset)
  wire [18:0]  match_stage_m1_d;
  reg  [18:0]  match_stage_m2_q;     // MAGIC-II pattern of the pair in the match stage (no reset)
  wire [18:0]  match_stage_m2_d;
  reg          decision_valid_q;     // a pair is decided (output register)
  wire         decision_valid_d;
  reg          accept_q;             // verdict of the decided pair, 1 = keep (output register)
  wire         accept_d;
  reg  [18:0]  decision_m1_q;        // decided MAGIC-I pattern
  wire [18:0]  decision_m1_d;
  reg  [18:0]  decision_m2_q;        // decided MAGIC-II pattern
  wire [18:0]  decision_m2_d;
  reg          veto_q;               // veto line to the prescaler
  wire         veto_d;
  reg  [5:0]   veto_left_q;          // veto cycles left after the next one (no reset)
  wire [5:0]   veto_left_d;
  reg          veto_ending_q;        // the veto line falls after this cycle
  wire         veto_ending_d;
  reg  [6:0]   ms_cycle_count_q;     // cycles into the millisecond of Az age, low bits
  wire [6:0]   ms_cycle_count_d;
  reg  [11:0]  ms_wrap_count_q;      // wraps of ms_cycle_count in the millisecond
  wire [11:0]  ms_wrap_count_d;
  reg  [11:0]  ms_wrap_count_plus1_q; // ms_wrap_count plus one, for the next wrap (no reset)
  wire [11:0]  ms_wrap_count_plus1_d;
  reg          ms_wrap_count_at_last_q; // ms_wrap_count at its last value
  wire         ms_wrap_count_at_last_d;
  reg          ms_tick_q;            // last cycle of a millisecond of Az age
  wire         ms_tick_d;
  reg  [15:0]  az_age_q;             // ms since the last Az write (saturating)
  wire [15:0]  az_age_d;
  reg          az_strobe_prev_q;     // Az write strobe in force one step earlier
  wire         az_strobe_prev_d;
  reg  [15:0]  az_age_plus1_q;       // Az age plus one (no reset)
  wire [15:0]  az_age_plus1_d;
  reg  [15:0]  az_age_next_q;        // Az age after the next tick (1 after a write) (no reset)
  wire [15:0]  az_age_next_d;
  reg          az_age_at_max_q;      // Az age at its maximum (no reset)
  wire         az_age_at_max_d;
  reg          az_age_full_q;        // Az age at its maximum and not just written (no reset)
  wire         az_age_full_d;
  reg  [7:0]   age_above_limit_q;    // per 2-bit chunk: Az age above its limit
  wire [7:0]   age_above_limit_d;
  reg  [7:0]   age_equal_limit_q;    // per 2-bit chunk: Az age equal to its limit
  wire [7:0]   age_equal_limit_d;
  reg          age_low_at_least_limit_q; // low byte of the Az age at or above the limit's
  wire         age_low_at_least_limit_d;
  reg          age_high_above_limit_q; // high byte of the Az age above the limit's
  wire         age_high_above_limit_d;
  reg          age_high_equal_limit_q; // high byte of the Az age equal to the limit's
  wire         age_high_equal_limit_d;
  reg          age_limit_set_q;      // a non-zero Az age limit is set
  wire         age_limit_set_d;
  reg          age_limit_set_prev_q; // a non-zero limit was set one step earlier
  wire         age_limit_set_prev_d;
  reg          az_stale_q;           // Az older than its limit: decisions fail open
  wire         az_stale_d;

  // Combinational logic, in the order the kernel computes it.
  wire [7:0] t425 = az_turn_i[15:8];
  wire [7:0] t426 = az_turn_i[7:0];
  wire t427 = ctrl_az_high0_q[0];
  wire t428 = ctrl_az_high0_q[1];
  wire t429 = ctrl_az_high0_q[2];
  wire t431 = ctrl_az_high0_q[3];
  wire t433 = ctrl_az_high0_q[4];
  wire t435 = ctrl_az_high0_q[5];
  wire t436 = ((t428 & t429 & t431) | t433 | t435);
  wire t437 = ctrl_az_high0_q[6];
  wire t438 = (t436 | t437);
  wire t439 = ctrl_az_high0_q[7];
  wire t446 = ctrl_az_low_q[0];
  wire t447 = ctrl_az_low_q[1];
  wire t449 = ctrl_az_low_q[2];
  wire t451 = ctrl_az_low_q[3];
  wire t453 = ctrl_az_low_q[4];
  wire t455 = ctrl_az_low_q[5];
  wire t457 = ctrl_az_low_q[6];
  wire t459 = ctrl_az_low_q[7];
  wire t460 = (((t446 & t447) | t449 | t451 | t453 | t455 | t457) & t459);
  wire t466 = (t435 & (t433 | t431 | t429 | (t427 & t428)));
  wire t467 = (t437 | t466);
  wire t482 = (t459 & t457 & (t455 | (t453 & t451 & (t449 | t446 | t447))));
  wire t489 = (t435 & t433 & t431 & (t429 | t427 | t428));
  wire t490 = (t437 | t489);
  wire t504 = (t459 | t457 | (t455 & (t453 | (t451 & t447 & t449))));
  wire t507 = (t436 & t437);
  wire t518 = (t437 & t466);
  wire t529 = (t437 & t489);
  wire t603 = (ctrl_mode_q == 2'd1);
  wire [19:0] t813 = {~ctrl_m1_mask_q, 1'd1};
  wire t829 = ctrl_m1_delay_one_hot_q[2];
  wire [39:0] t838 = ({t813, t813} & (ctrl_m1_delay_one_hot_q[0] ? m1_sync0_q : m1_delay_out_q));
  wire t840 = m1_window_fall_q[2];
  wire t851 = t838[0];
  wire [18:0] t856 = m1_masked_lines_q[18:0];
  wire [18:0] t857 = m1_masked_lines_q[38:20];
  wire t858 = m1_capture_starts_q[0];
  wire t859 = m1_capture_starts_q[1];
  wire m1_start = (t858 | t859);
  wire t861 = (m1_start ? t859 : m1_edge_was_fall_q);
  wire t864 = (m1_start | (m1_busy_q & ~m1_busy_ending_q));
  wire t869 = (m1_busy_left_q == 6'h1);
  wire t870 = (m1_busy_q & t869);
  wire t877 = ~m1_start;
  wire t885 = (t864 & ~t870);
  wire t890 = (t869 & m1_busy_q & m1_may_pair_q);
  wire [18:0] m1_pattern = (t857 | t856 | m1_pattern_rise_q | m1_pattern_fall_q);
  wire [18:0] t902 = (t877 ? 19'h7ffff : 19'h0);
  wire m1_rise_done = m1_window_rise_q[1];
  wire [19:0] t920 = {~ctrl_m2_mask_q, 1'd1};
  wire t934 = ctrl_m2_delay_one_hot_q[2];
  wire [39:0] t943 = ({t920, t920} & (ctrl_m2_delay_one_hot_q[0] ? m2_sync0_q : m2_delay_out_q));
  wire t945 = m2_window_fall_q[2];
  wire t954 = t943[0];
  wire [18:0] t959 = m2_masked_lines_q[18:0];
  wire [18:0] t960 = m2_masked_lines_q[38:20];
  wire t961 = m2_capture_starts_q[0];
  wire t962 = m2_capture_starts_q[1];
  wire m2_start = (t961 | t962);
  wire t964 = (m2_start ? t962 : m2_edge_was_fall_q);
  wire t967 = (m2_start | (m2_busy_q & ~m2_busy_ending_q));
  wire t970 = (m2_busy_left_q == 6'h1);
  wire t971 = (m2_busy_q & t970);
  wire t978 = ~m2_start;
  wire t986 = (t967 & ~t971);
  wire t991 = (t970 & m2_busy_q & m2_may_pair_q);
  wire [18:0] m2_pattern = (t960 | t959 | m2_pattern_rise_q | m2_pattern_fall_q);
  wire [18:0] t1003 = (t978 ? 19'h7ffff : 19'h0);
  wire m2_rise_done = m2_window_rise_q[1];
  wire t1017 = (m1_capture_done_q & ~m2_capture_done_q);
  wire t1019 = ((m1_window_fall_q[3] | ~m2_waiting_fall_only_q) & m2_waiting_q & t1017);
  wire t1023 = (m2_capture_done_q & ~m1_capture_done_q);
  wire t1025 = ((m2_window_fall_q[3] | ~m1_waiting_fall_only_q) & m1_waiting_q & t1023);
  wire paired = (t1025 | (m1_capture_done_q & m2_capture_done_q) | t1019);
  wire t1028 = ~t1019;
  wire m1_waits = (t1017 & t1028);
  wire t1030 = ~t1025;
  wire t1031 = (m1_waiting_q & t1030);
  wire m1_keeps = (m1_may_pair_q & t1031);
  wire t1033 = (m1_may_pair_fall_only_q & t1031);
  wire [18:0] t1038 = (m1_capture_done_q ? m1_pattern : m1_waiting_pattern_q);
  wire m2_waits = (t1023 & t1030);
  wire t1040 = (m2_waiting_q & t1028);
  wire m2_keeps = (m2_may_pair_q & t1040);
  wire t1042 = (m2_may_pair_fall_only_q & t1040);
  wire [18:0] t1047 = (m2_capture_done_q ? m2_pattern : m2_waiting_pattern_q);
  wire [18:0] accepted = ((pair_m1_q[18] ? {{{{{{1'd1, table_row18_q[3]}, 9'h0}, table_row18_q[2:1]}, 4'd0}, table_row18_q[0]}, 1'd0} : 19'h0) | (pair_m1_q[16] ? {{{{{{1'd0, table_row16_q[3]}, 1'd1}, table_row16_q[2]}, 8'h0}, table_row16_q[1:0]}, 5'h0} : 19'h0) | (pair_m1_q[17] ? {{{{{table_row17_q[2], 1'd1}, table_row17_q[1]}, 9'h0}, table_row17_q[0]}, 6'h0} : 19'h0) | (pair_m1_q[0] ? {{12'h0, table_row0_q}, 1'd1} : 19'h0) | (pair_m1_q[1] ? {{{{{{table_row1_q[5], 9'h0}, table_row1_q[4:2]}, 3'd0}, table_row1_q[1]}, 1'd1}, table_row1_q[0]} : 19'h0) | (pair_m1_q[2] ? {{{{{8'h0, table_row2_q[5:3]}, 4'd0}, table_row2_q[2]}, 1'd1}, table_row2_q[1:0]} : 19'h0) | (pair_m1_q[3] ? {{{{{{{6'h0, table_row3_q[5:3]}, 5'h0}, table_row3_q[2]}, 1'd1}, table_row3_q[1]}, 1'd0}, table_row3_q[0]} : 19'h0) | (pair_m1_q[4] ? {{{{{{{4'd0, table_row4_q[5:3]}, 6'h0}, table_row4_q[2]}, 1'd1}, table_row4_q[1]}, 2'd0}, table_row4_q[0]} : 19'h0) | (pair_m1_q[5] ? {{{{{{{2'd0, table_row5_q[5:3]}, 7'h0}, table_row5_q[2]}, 1'd1}, table_row5_q[1]}, 3'd0}, table_row5_q[0]} : 19'h0) | (pair_m1_q[6] ? {{{{table_row6_q[5:3], 10'h1}, table_row6_q[2]}, 3'd0}, table_row6_q[1:0]} : 19'h0) | (pair_m1_q[7] ? {{{{{table_row7_q[2], 9'h0}, table_row7_q[1]}, 6'h20}, table_row7_q[0]}, 1'd0} : 19'h0) | (pair_m1_q[8] ? {{{{{{9'h0, table_row8_q[3]}, 1'd1}, table_row8_q[2]}, 4'd0}, table_row8_q[1:0]}, 1'd0} : 19'h0) | (pair_m1_q[9] ? {{{{{{8'h0, table_row9_q[2]}, 1'd1}, table_row9_q[1]}, 5'h0}, table_row9_q[0]}, 2'd0} : 19'h0) | (pair_m1_q[10] ? {{{{{{7'h0, table_row10_q[3]}, 1'd1}, table_row10_q[2]}, 5'h0}, table_row10_q[1:0]}, 2'd0} : 19'h0) | (pair_m1_q[11] ? {{{{{{6'h0, table_row11_q[2]}, 1'd1}, table_row11_q[1]}, 6'h0}, table_row11_q[0]}, 3'd0} : 19'h0) | (pair_m1_q[12] ? {{{{{{5'h0, table_row12_q[3]}, 1'd1}, table_row12_q[2]}, 6'h0}, table_row12_q[1:0]}, 3'd0} : 19'h0) | (pair_m1_q[13] ? {{{{{{4'd0, table_row13_q[2]}, 1'd1}, table_row13_q[1]}, 7'h0}, table_row13_q[0]}, 4'd0} : 19'h0) | (pair_m1_q[14] ? {{{{{{3'd0, table_row14_q[3]}, 1'd1}, table_row14_q[2]}, 7'h0}, table_row14_q[1:0]}, 4'd0} : 19'h0) | (pair_m1_q[15] ? {{{{{{2'd0, table_row15_q[2]}, 1'd1}, table_row15_q[1]}, 8'h0}, table_row15_q[0]}, 5'h0} : 19'h0));
  wire [18:0] t1116 = (accept_stage_cells_q & accept_stage_m2_q);
  wire [2:0] hit_parts = {(|t1116[18:16]), {(|t1116[15:8]), (|t1116[7:0])}};
  wire vetoes = (match_stage_tables_decide_q & ~(|match_stage_hit_q));
  wire [18:0] t1136 = (match_stage_valid_q ? 19'h7ffff : 19'h0);
  wire t1139 = ~match_stage_valid_q;
  wire t1162 = (ctrl_az_strobe_q | az_strobe_prev_q);
  wire [1:0] t1175 = az_age_q[1:0];
  wire [1:0] t1176 = ctrl_az_timeout_q[1:0];
  wire [1:0] t1182 = az_age_q[3:2];
  wire [1:0] t1183 = ctrl_az_timeout_q[3:2];
  wire [1:0] t1191 = az_age_q[5:4];
  wire [1:0] t1192 = ctrl_az_timeout_q[5:4];
  wire [1:0] t1200 = az_age_q[7:6];
  wire [1:0] t1201 = ctrl_az_timeout_q[7:6];
  wire [1:0] t1209 = az_age_q[9:8];
  wire [1:0] t1210 = ctrl_az_timeout_q[9:8];
  wire [1:0] t1218 = az_age_q[11:10];
  wire [1:0] t1219 = ctrl_az_timeout_q[11:10];
  wire [1:0] t1227 = az_age_q[13:12];
  wire [1:0] t1228 = ctrl_az_timeout_q[13:12];
  wire [1:0] t1236 = az_age_q[15:14];
  wire [1:0] t1237 = ctrl_az_timeout_q[15:14];
  wire t1262 = age_equal_limit_q[5];
  wire t1267 = age_equal_limit_q[6];
  wire t1272 = age_equal_limit_q[7];
  wire az_too_old = (age_limit_set_prev_q & (age_high_above_limit_q | (age_low_at_least_limit_q & age_high_equal_limit_q)));

  // Next state of every register.
  assign ctrl_m1_delay_d = m1_delay_i;
  assign ctrl_m2_delay_d = m2_delay_i;
  assign ctrl_m1_delay_one_hot_d = {{{{{{{{{{{{{{{(m1_delay_i == 4'd15), (m1_delay_i == 4'd14)}, (m1_delay_i == 4'd13)}, (m1_delay_i == 4'd12)}, (m1_delay_i == 4'd11)}, (m1_delay_i == 4'd10)}, (m1_delay_i == 4'd9)}, (m1_delay_i == 4'd8)}, (m1_delay_i == 4'd7)}, (m1_delay_i == 4'd6)}, (m1_delay_i == 4'd5)}, (m1_delay_i == 4'd4)}, (m1_delay_i == 4'd3)}, (m1_delay_i == 4'd2)}, (m1_delay_i == 4'd1)}, (m1_delay_i == 4'd0)};
  assign ctrl_m2_delay_one_hot_d = {{{{{{{{{{{{{{{(m2_delay_i == 4'd15), (m2_delay_i == 4'd14)}, (m2_delay_i == 4'd13)}, (m2_delay_i == 4'd12)}, (m2_delay_i == 4'd11)}, (m2_delay_i == 4'd10)}, (m2_delay_i == 4'd9)}, (m2_delay_i == 4'd8)}, (m2_delay_i == 4'd7)}, (m2_delay_i == 4'd6)}, (m2_delay_i == 4'd5)}, (m2_delay_i == 4'd4)}, (m2_delay_i == 4'd3)}, (m2_delay_i == 4'd2)}, (m2_delay_i == 4'd1)}, (m2_delay_i == 4'd0)};
  assign ctrl_m1_uses_memory_d = (m1_delay_i >= 4'd4);
  assign ctrl_m2_uses_memory_d = (m2_delay_i >= 4'd4);
  assign ctrl_az_high0_d = t425;
  assign ctrl_az_high1_d = t425;
  assign ctrl_az_low_d = t426;
  assign ctrl_az_valid_d = az_valid_i;
  assign ctrl_mode_d = mode_i;
  assign ctrl_m1_mask_d = m1_mask_i;
  assign ctrl_m2_mask_d = m2_mask_i;
  assign ctrl_az_strobe_d = az_strobe_i;
  assign ctrl_az_timeout_d = az_timeout_i;
  assign az_high_above_edge_d = (((t438 | t439) ? 12'h1 : 12'h0) | ((t439 | t467) ? 12'h2 : 12'h0) | ((t439 | t490) ? 12'h4 : 12'h0) | ((t439 | t507) ? 12'h8 : 12'h0) | ((t439 | t518) ? 12'h10 : 12'h0) | ((t439 | t529) ? 12'h20 : 12'h0) | ((t438 & t439) ? 12'h40 : 12'h0) | ((t439 & t467) ? 12'h80 : 12'h0) | ((t439 & t490) ? 12'h100 : 12'h0) | ((t439 & t507) ? 12'h200 : 12'h0) | ((t439 & t518) ? 12'h400 : 12'h0) | ((t439 & t529) ? 12'h800 : 12'h0));
  assign az_high_equal_edge_d = (((ctrl_az_high1_q == 8'hd) ? 12'h1 : 12'h0) | ((ctrl_az_high1_q == 8'h22) ? 12'h2 : 12'h0) | ((ctrl_az_high1_q == 8'h38) ? 12'h4 : 12'h0) | ((ctrl_az_high1_q == 8'h4d) ? 12'h8 : 12'h0) | ((ctrl_az_high1_q == 8'h62) ? 12'h10 : 12'h0) | ((ctrl_az_high1_q == 8'h78) ? 12'h20 : 12'h0) | ((ctrl_az_high1_q == 8'h8d) ? 12'h40 : 12'h0) | ((ctrl_az_high1_q == 8'ha2) ? 12'h80 : 12'h0) | ((ctrl_az_high1_q == 8'hb8) ? 12'h100 : 12'h0) | ((ctrl_az_high1_q == 8'hcd) ? 12'h200 : 12'h0) | ((ctrl_az_high1_q == 8'he2) ? 12'h400 : 12'h0) | ((ctrl_az_high1_q == 8'hf8) ? 12'h800 : 12'h0));
  assign az_low_at_least_edge_d = ((t460 ? 12'h1 : 12'h0) | (t482 ? 12'h2 : 12'h0) | (t504 ? 12'h4 : 12'h0) | (t460 ? 12'h8 : 12'h0) | (t482 ? 12'h10 : 12'h0) | (t504 ? 12'h20 : 12'h0) | (t460 ? 12'h40 : 12'h0) | (t482 ? 12'h80 : 12'h0) | (t504 ? 12'h100 : 12'h0) | (t460 ? 12'h200 : 12'h0) | (t482 ? 12'h400 : 12'h0) | (t504 ? 12'h800 : 12'h0));
  assign az_at_least_edge_d = (az_high_above_edge_q | (az_high_equal_edge_q & az_low_at_least_edge_q));
  assign tables_decide1_d = (ctrl_az_valid_q & (t603 | (ctrl_mode_q == 2'd0)));
  assign ring_selected1_d = t603;
  assign tables_decide2_d = tables_decide1_q;
  assign tables_decide3_d = tables_decide2_q;
  assign tables_decide4_d = tables_decide3_q;
  assign tables_decide5_d = tables_decide4_q;
  assign ring_selected2_d = ring_selected1_q;
  assign controls_changed_d = {((az_valid_i != ctrl_az_valid_q) | (mode_i != ctrl_mode_q)), {(ctrl_az_high0_q != t425), (ctrl_az_low_q != t426)}};
  assign change_seen_d = (|controls_changed_q);
  assign change_recent_d = {change_recent_q[1:0], change_seen_q};
  assign lookup_load_d = (change_seen_q | (|change_recent_q));
  assign m1_sync0_d = {{m1_mc_i[37:19], m1_l1_i[1]}, {m1_mc_i[18:0], m1_l1_i[0]}};
  assign m1_current_slot_d = (m1_current_slot_q + 4'd1);
  assign m1_read_slot_d = (m1_read_slot_q + 4'd1);
  assign m1_read_word_d = m1_delay_mem[m1_read_slot_q];
  assign m1_memory_holds_d = ({ctrl_m1_delay_one_hot_q[15:4], 1'd0} | {1'd0, m1_memory_holds_q[12:1]});
  assign m1_memory_word_d = (m1_read_word_q & (m1_memory_holds_q[0] ? 40'hffffffffff : 40'h0));
  assign m1_short_delay_word_d = (t829 ? m1_sync0_q : m1_sync_prev_q);
  assign m1_short_delay_valid_d = (m1_sync_prev_delay3_q | t829);
  assign m1_sync_prev_d = m1_sync0_q;
  assign m1_sync_prev_delay3_d = ctrl_m1_delay_one_hot_q[3];
  assign m1_delay_out_d =
      ctrl_m1_delay_one_hot_q[1] ? m1_sync0_q :
      m1_short_delay_valid_q ? m1_short_delay_word_q :
      m1_memory_word_q;
  assign m1_masked_lines_d = ({{(~t840 ? 19'h7ffff : 19'h0), 1'd1}, 19'h7ffff} & t838[39:1]);
  assign m1_capture_starts_d = {(~m1_blocked_fall_q & ~t851 & t838[20] & t877), (~m1_blocked_rise_q & ~m1_masked_lines_q[19] & t851 & t877)};
  assign m1_blocked_rise_d = (t885 | (t861 & t864 & t870));
  assign m1_blocked_fall_d = t885;
  assign m1_edge_was_fall_d = t861;
  assign m1_busy_d = t864;
  assign m1_busy_left_d = (m1_start ? 6'h26 : (m1_busy_left_q - 6'h1));
  assign m1_busy_ending_d = t870;
  assign m1_may_pair_d = (m1_start | (m1_may_pair_q & ~t890));
  assign m1_may_pair_fall_only_d = (m1_edge_was_fall_q & t890);
  assign m1_window_rise_d = {m1_window_rise_q[0], t858};
  assign m1_capture_done_d = (t840 | m1_rise_done);
  assign m1_window_fall_d = {m1_window_fall_q[2:0], t859};
  assign m1_pattern_rise_d = ((~t859 ? 19'h7ffff : 19'h0) & (t856 | (m1_pattern_rise_q & t902)));
  assign m1_pattern_fall_d = (t857 | (m1_pattern_fall_q & t902));
  assign m1_waiting_d = (t1033 | m1_waits | m1_keeps);
  assign m1_waiting_fall_only_d = (t1033 & ~m1_waits);
  assign m1_waiting_pattern_d = t1038;
  assign m1_l1_taken_d = m1_capture_done_q;
  assign m2_sync0_d = {{m2_mc_i[37:19], m2_l1_i[1]}, {m2_mc_i[18:0], m2_l1_i[0]}};
  assign m2_current_slot_d = (m2_current_slot_q + 4'd1);
  assign m2_read_slot_d = (m2_read_slot_q + 4'd1);
  assign m2_read_word_d = m2_delay_mem[m2_read_slot_q];
  assign m2_memory_holds_d = ({ctrl_m2_delay_one_hot_q[15:4], 1'd0} | {1'd0, m2_memory_holds_q[12:1]});
  assign m2_memory_word_d = (m2_read_word_q & (m2_memory_holds_q[0] ? 40'hffffffffff : 40'h0));
  assign m2_short_delay_word_d = (t934 ? m2_sync0_q : m2_sync_prev_q);
  assign m2_short_delay_valid_d = (m2_sync_prev_delay3_q | t934);
  assign m2_sync_prev_d = m2_sync0_q;
  assign m2_sync_prev_delay3_d = ctrl_m2_delay_one_hot_q[3];
  assign m2_delay_out_d =
      ctrl_m2_delay_one_hot_q[1] ? m2_sync0_q :
      m2_short_delay_valid_q ? m2_short_delay_word_q :
      m2_memory_word_q;
  assign m2_masked_lines_d = ({{(~t945 ? 19'h7ffff : 19'h0), 1'd1}, 19'h7ffff} & t943[39:1]);
  assign m2_capture_starts_d = {(~m2_blocked_fall_q & ~t954 & t943[20] & t978), (~m2_blocked_rise_q & ~m2_masked_lines_q[19] & t954 & t978)};
  assign m2_blocked_rise_d = (t986 | (t964 & t967 & t971));
  assign m2_blocked_fall_d = t986;
  assign m2_edge_was_fall_d = t964;
  assign m2_busy_d = t967;
  assign m2_busy_left_d = (m2_start ? 6'h26 : (m2_busy_left_q - 6'h1));
  assign m2_busy_ending_d = t971;
  assign m2_may_pair_d = (m2_start | (m2_may_pair_q & ~t991));
  assign m2_may_pair_fall_only_d = (m2_edge_was_fall_q & t991);
  assign m2_window_rise_d = {m2_window_rise_q[0], t961};
  assign m2_capture_done_d = (t945 | m2_rise_done);
  assign m2_window_fall_d = {m2_window_fall_q[2:0], t962};
  assign m2_pattern_rise_d = ((~t962 ? 19'h7ffff : 19'h0) & (t959 | (m2_pattern_rise_q & t1003)));
  assign m2_pattern_fall_d = (t960 | (m2_pattern_fall_q & t1003));
  assign m2_waiting_d = (t1042 | m2_waits | m2_keeps);
  assign m2_waiting_fall_only_d = (t1042 & ~m2_waits);
  assign m2_waiting_pattern_d = t1047;
  assign m2_l1_taken_d = m2_capture_done_q;
  assign pair_valid_d = paired;
  assign pair_m1_d = t1038;
  assign pair_m2_d = t1047;
  assign accept_stage_valid_d = pair_valid_q;
  assign accept_stage_cells_d = accepted;
  assign accept_stage_m1_d = pair_m1_q;
  assign accept_stage_m2_d = pair_m2_q;
  assign accept_stage_m1_any_d = {(|pair_m1_q[18:16]), (|pair_m1_q[15:0])};
  assign accept_stage_m2_any_d = {(|pair_m2_q[18:16]), (|pair_m2_q[15:0])};
  assign accept_stage_fail_open_d = (az_stale_q | ~tables_decide5_q);
  assign match_stage_valid_d = accept_stage_valid_q;
  assign match_stage_hit_d = hit_parts;
  assign match_stage_tables_decide_d = ((|accept_stage_m2_any_q) & (|accept_stage_m1_any_q) & accept_stage_valid_q & ~accept_stage_fail_open_q);
  assign match_stage_m1_d = accept_stage_m1_q;
  assign match_stage_m2_d = accept_stage_m2_q;
  assign decision_valid_d = match_stage_valid_q;
  assign accept_d = (match_stage_valid_q & ~vetoes);
  assign decision_m1_d = (match_stage_m1_q & t1136);
  assign decision_m2_d = (match_stage_m2_q & t1136);
  assign veto_d = (vetoes | (t1139 & veto_q & ~veto_ending_q));
  assign veto_left_d = (match_stage_valid_q ? 6'h27 : (veto_left_q - 6'h1));
  assign veto_ending_d = (t1139 & (veto_left_q == 6'h1));
  assign ms_cycle_count_d = (ms_cycle_count_q + 7'h1);
  assign ms_wrap_count_d = ((ms_cycle_count_q == 7'h7f) ? (ms_wrap_count_at_last_q ? 12'h0 : ms_wrap_count_plus1_q) : ms_wrap_count_q);
  assign ms_wrap_count_plus1_d = (ms_wrap_count_q + 12'h1);
  assign ms_wrap_count_at_last_d = (ms_wrap_count_q == 12'hc34);
  assign ms_tick_d = (ms_wrap_count_at_last_q & (ms_cycle_count_q == 7'h7e));
  assign az_age_d = (((ms_tick_q & ~az_age_full_q) ? az_age_next_q : az_age_q) & (ctrl_az_strobe_q ? 16'h0 : 16'hffff));
  assign az_strobe_prev_d = ctrl_az_strobe_q;
  assign az_age_plus1_d = (az_age_q + 16'h1);
  assign az_age_next_d = (t1162 ? 16'h1 : az_age_plus1_q);
  assign az_age_at_max_d = (az_age_q == 16'hffff);
  assign az_age_full_d = (az_age_at_max_q & ~t1162);
  assign age_above_limit_d = (((t1176 < t1175) ? 8'h1 : 8'h0) | ((t1183 < t1182) ? 8'h2 : 8'h0) | ((t1192 < t1191) ? 8'h4 : 8'h0) | ((t1201 < t1200) ? 8'h8 : 8'h0) | ((t1210 < t1209) ? 8'h10 : 8'h0) | ((t1219 < t1218) ? 8'h20 : 8'h0) | ((t1228 < t1227) ? 8'h40 : 8'h0) | ((t1237 < t1236) ? 8'h80 : 8'h0));
  assign age_equal_limit_d = (((t1175 == t1176) ? 8'h1 : 8'h0) | ((t1182 == t1183) ? 8'h2 : 8'h0) | ((t1191 == t1192) ? 8'h4 : 8'h0) | ((t1200 == t1201) ? 8'h8 : 8'h0) | ((t1209 == t1210) ? 8'h10 : 8'h0) | ((t1218 == t1219) ? 8'h20 : 8'h0) | ((t1227 == t1228) ? 8'h40 : 8'h0) | ((t1236 == t1237) ? 8'h80 : 8'h0));
  assign age_low_at_least_limit_d = (((((((age_equal_limit_q[0] | age_above_limit_q[0]) & age_equal_limit_q[1]) | age_above_limit_q[1]) & age_equal_limit_q[2]) | age_above_limit_q[2]) & age_equal_limit_q[3]) | age_above_limit_q[3]);
  assign age_high_above_limit_d = ((((((age_above_limit_q[4] & t1262) | age_above_limit_q[5]) & t1267) | age_above_limit_q[6]) & t1272) | age_above_limit_q[7]);
  assign age_high_equal_limit_d = (age_equal_limit_q[4] & t1262 & t1267 & t1272);
  assign age_limit_set_d = (ctrl_az_timeout_q != 16'h0);
  assign age_limit_set_prev_d = age_limit_set_q;
  assign az_stale_d = az_too_old;

  always @(posedge clk_i) begin
    if (rst_i) begin
      ctrl_az_high0_q <= 8'h0;
      ctrl_az_high1_q <= 8'h0;
      ctrl_az_low_q <= 8'h0;
      ctrl_az_valid_q <= 1'd0;
      ctrl_mode_q <= 2'd0;
      ctrl_m1_mask_q <= 19'h0;
      ctrl_m2_mask_q <= 19'h0;
      ctrl_az_strobe_q <= 1'd0;
      ctrl_az_timeout_q <= 16'h0;
      az_high_above_edge_q <= 12'h0;
      az_high_equal_edge_q <= 12'h0;
      az_low_at_least_edge_q <= 12'h0;
      az_at_least_edge_q <= 12'h0;
      tables_decide1_q <= 1'd0;
      ring_selected1_q <= 1'd0;
      tables_decide2_q <= 1'd0;
      tables_decide3_q <= 1'd0;
      tables_decide4_q <= 1'd0;
      tables_decide5_q <= 1'd0;
      ring_selected2_q <= 1'd0;
      controls_changed_q <= 3'd7;
      change_seen_q <= 1'd1;
      change_recent_q <= 3'd7;
      lookup_load_q <= 1'd1;
      m1_sync0_q <= 40'h0;
      m1_current_slot_q <= 4'd0;
      m1_read_slot_q <= 4'd3;
      m1_memory_holds_q <= 13'h0;
      m1_memory_word_q <= 40'h0;
      m1_short_delay_valid_q <= 1'd0;
      m1_sync_prev_delay3_q <= 1'd0;
      m1_delay_out_q <= 40'h0;
      m1_masked_lines_q <= 39'h0;
      m1_capture_starts_q <= 2'd0;
      m1_blocked_rise_q <= 1'd0;
      m1_blocked_fall_q <= 1'd0;
      m1_edge_was_fall_q <= 1'd0;
      m1_busy_q <= 1'd0;
      m1_busy_ending_q <= 1'd0;
      m1_may_pair_q <= 1'd0;
      m1_may_pair_fall_only_q <= 1'd0;
      m1_window_rise_q <= 2'd0;
      m1_capture_done_q <= 1'd0;
      m1_window_fall_q <= 4'd0;
      m1_waiting_q <= 1'd0;
      m1_waiting_fall_only_q <= 1'd0;
      m1_l1_taken_q <= 1'd0;
      m2_sync0_q <= 40'h0;
      m2_current_slot_q <= 4'd0;
      m2_read_slot_q <= 4'd3;
      m2_memory_holds_q <= 13'h0;
      m2_memory_word_q <= 40'h0;
      m2_short_delay_valid_q <= 1'd0;
      m2_sync_prev_delay3_q <= 1'd0;
      m2_delay_out_q <= 40'h0;
      m2_masked_lines_q <= 39'h0;
      m2_capture_starts_q <= 2'd0;
      m2_blocked_rise_q <= 1'd0;
      m2_blocked_fall_q <= 1'd0;
      m2_edge_was_fall_q <= 1'd0;
      m2_busy_q <= 1'd0;
      m2_busy_ending_q <= 1'd0;
      m2_may_pair_q <= 1'd0;
      m2_may_pair_fall_only_q <= 1'd0;
      m2_window_rise_q <= 2'd0;
      m2_capture_done_q <= 1'd0;
      m2_window_fall_q <= 4'd0;
      m2_waiting_q <= 1'd0;
      m2_waiting_fall_only_q <= 1'd0;
      m2_l1_taken_q <= 1'd0;
      pair_valid_q <= 1'd0;
      accept_stage_valid_q <= 1'd0;
      match_stage_valid_q <= 1'd0;
      match_stage_tables_decide_q <= 1'd0;
      decision_valid_q <= 1'd0;
      accept_q <= 1'd0;
      decision_m1_q <= 19'h0;
      decision_m2_q <= 19'h0;
      veto_q <= 1'd0;
      veto_ending_q <= 1'd0;
      ms_cycle_count_q <= 7'h0;
      ms_wrap_count_q <= 12'h0;
      ms_wrap_count_at_last_q <= 1'd0;
      ms_tick_q <= 1'd0;
      az_age_q <= 16'h0;
      az_strobe_prev_q <= 1'd0;
      age_above_limit_q <= 8'h0;
      age_equal_limit_q <= 8'h0;
      age_low_at_least_limit_q <= 1'd0;
      age_high_above_limit_q <= 1'd0;
      age_high_equal_limit_q <= 1'd0;
      age_limit_set_q <= 1'd0;
      age_limit_set_prev_q <= 1'd0;
      az_stale_q <= 1'd0;
    end else begin
      ctrl_az_high0_q <= ctrl_az_high0_d;
      ctrl_az_high1_q <= ctrl_az_high1_d;
      ctrl_az_low_q <= ctrl_az_low_d;
      ctrl_az_valid_q <= ctrl_az_valid_d;
      ctrl_mode_q <= ctrl_mode_d;
      ctrl_m1_mask_q <= ctrl_m1_mask_d;
      ctrl_m2_mask_q <= ctrl_m2_mask_d;
      ctrl_az_strobe_q <= ctrl_az_strobe_d;
      ctrl_az_timeout_q <= ctrl_az_timeout_d;
      az_high_above_edge_q <= az_high_above_edge_d;
      az_high_equal_edge_q <= az_high_equal_edge_d;
      az_low_at_least_edge_q <= az_low_at_least_edge_d;
      az_at_least_edge_q <= az_at_least_edge_d;
      tables_decide1_q <= tables_decide1_d;
      ring_selected1_q <= ring_selected1_d;
      tables_decide2_q <= tables_decide2_d;
      tables_decide3_q <= tables_decide3_d;
      tables_decide4_q <= tables_decide4_d;
      tables_decide5_q <= tables_decide5_d;
      ring_selected2_q <= ring_selected2_d;
      controls_changed_q <= controls_changed_d;
      change_seen_q <= change_seen_d;
      change_recent_q <= change_recent_d;
      lookup_load_q <= lookup_load_d;
      m1_sync0_q <= m1_sync0_d;
      m1_current_slot_q <= m1_current_slot_d;
      m1_read_slot_q <= m1_read_slot_d;
      m1_memory_holds_q <= m1_memory_holds_d;
      m1_memory_word_q <= m1_memory_word_d;
      m1_short_delay_valid_q <= m1_short_delay_valid_d;
      m1_sync_prev_delay3_q <= m1_sync_prev_delay3_d;
      m1_delay_out_q <= m1_delay_out_d;
      m1_masked_lines_q <= m1_masked_lines_d;
      m1_capture_starts_q <= m1_capture_starts_d;
      m1_blocked_rise_q <= m1_blocked_rise_d;
      m1_blocked_fall_q <= m1_blocked_fall_d;
      m1_edge_was_fall_q <= m1_edge_was_fall_d;
      m1_busy_q <= m1_busy_d;
      m1_busy_ending_q <= m1_busy_ending_d;
      m1_may_pair_q <= m1_may_pair_d;
      m1_may_pair_fall_only_q <= m1_may_pair_fall_only_d;
      m1_window_rise_q <= m1_window_rise_d;
      m1_capture_done_q <= m1_capture_done_d;
      m1_window_fall_q <= m1_window_fall_d;
      m1_waiting_q <= m1_waiting_d;
      m1_waiting_fall_only_q <= m1_waiting_fall_only_d;
      m1_l1_taken_q <= m1_l1_taken_d;
      m2_sync0_q <= m2_sync0_d;
      m2_current_slot_q <= m2_current_slot_d;
      m2_read_slot_q <= m2_read_slot_d;
      m2_memory_holds_q <= m2_memory_holds_d;
      m2_memory_word_q <= m2_memory_word_d;
      m2_short_delay_valid_q <= m2_short_delay_valid_d;
      m2_sync_prev_delay3_q <= m2_sync_prev_delay3_d;
      m2_delay_out_q <= m2_delay_out_d;
      m2_masked_lines_q <= m2_masked_lines_d;
      m2_capture_starts_q <= m2_capture_starts_d;
      m2_blocked_rise_q <= m2_blocked_rise_d;
      m2_blocked_fall_q <= m2_blocked_fall_d;
      m2_edge_was_fall_q <= m2_edge_was_fall_d;
      m2_busy_q <= m2_busy_d;
      m2_busy_ending_q <= m2_busy_ending_d;
      m2_may_pair_q <= m2_may_pair_d;
      m2_may_pair_fall_only_q <= m2_may_pair_fall_only_d;
      m2_window_rise_q <= m2_window_rise_d;
      m2_capture_done_q <= m2_capture_done_d;
      m2_window_fall_q <= m2_window_fall_d;
      m2_waiting_q <= m2_waiting_d;
      m2_waiting_fall_only_q <= m2_waiting_fall_only_d;
      m2_l1_taken_q <= m2_l1_taken_d;
      pair_valid_q <= pair_valid_d;
      accept_stage_valid_q <= accept_stage_valid_d;
      match_stage_valid_q <= match_stage_valid_d;
      match_stage_tables_decide_q <= match_stage_tables_decide_d;
      decision_valid_q <= decision_valid_d;
      accept_q <= accept_d;
      decision_m1_q <= decision_m1_d;
      decision_m2_q <= decision_m2_d;
      veto_q <= veto_d;
      veto_ending_q <= veto_ending_d;
      ms_cycle_count_q <= ms_cycle_count_d;
      ms_wrap_count_q <= ms_wrap_count_d;
      ms_wrap_count_at_last_q <= ms_wrap_count_at_last_d;
      ms_tick_q <= ms_tick_d;
      az_age_q <= az_age_d;
      az_strobe_prev_q <= az_strobe_prev_d;
      age_above_limit_q <= age_above_limit_d;
      age_equal_limit_q <= age_equal_limit_d;
      age_low_at_least_limit_q <= age_low_at_least_limit_d;
      age_high_above_limit_q <= age_high_above_limit_d;
      age_high_equal_limit_q <= age_high_equal_limit_d;
      age_limit_set_q <= age_limit_set_d;
      age_limit_set_prev_q <= age_limit_set_prev_d;
      az_stale_q <= az_stale_d;
    end
  end

  // Pipeline stages and memories without reset: their contents count only with a valid bit.
  always @(posedge clk_i) begin
    ctrl_m1_delay_q <= ctrl_m1_delay_d;
    ctrl_m2_delay_q <= ctrl_m2_delay_d;
    ctrl_m1_delay_one_hot_q <= ctrl_m1_delay_one_hot_d;
    ctrl_m2_delay_one_hot_q <= ctrl_m2_delay_one_hot_d;
    ctrl_m1_uses_memory_q <= ctrl_m1_uses_memory_d;
    ctrl_m2_uses_memory_q <= ctrl_m2_uses_memory_d;
    m1_read_word_q <= m1_read_word_d;
    m1_short_delay_word_q <= m1_short_delay_word_d;
    m1_sync_prev_q <= m1_sync_prev_d;
    m1_busy_left_q <= m1_busy_left_d;
    m1_pattern_rise_q <= m1_pattern_rise_d;
    m1_pattern_fall_q <= m1_pattern_fall_d;
    m1_waiting_pattern_q <= m1_waiting_pattern_d;
    m2_read_word_q <= m2_read_word_d;
    m2_short_delay_word_q <= m2_short_delay_word_d;
    m2_sync_prev_q <= m2_sync_prev_d;
    m2_busy_left_q <= m2_busy_left_d;
    m2_pattern_rise_q <= m2_pattern_rise_d;
    m2_pattern_fall_q <= m2_pattern_fall_d;
    m2_waiting_pattern_q <= m2_waiting_pattern_d;
    pair_m1_q <= pair_m1_d;
    pair_m2_q <= pair_m2_d;
    accept_stage_cells_q <= accept_stage_cells_d;
    accept_stage_m1_q <= accept_stage_m1_d;
    accept_stage_m2_q <= accept_stage_m2_d;
    accept_stage_m1_any_q <= accept_stage_m1_any_d;
    accept_stage_m2_any_q <= accept_stage_m2_any_d;
    accept_stage_fail_open_q <= accept_stage_fail_open_d;
    match_stage_hit_q <= match_stage_hit_d;
    match_stage_m1_q <= match_stage_m1_d;
    match_stage_m2_q <= match_stage_m2_d;
    veto_left_q <= veto_left_d;
    ms_wrap_count_plus1_q <= ms_wrap_count_plus1_d;
    az_age_plus1_q <= az_age_plus1_d;
    az_age_next_q <= az_age_next_d;
    az_age_at_max_q <= az_age_at_max_d;
    az_age_full_q <= az_age_full_d;
    if (lookup_load_q) begin
      table_one_hot_q <= ((ring_selected2_q ? 12'h800 : 12'h0) | ((~ring_selected2_q & ~az_at_least_edge_q[0]) ? 12'h400 : 12'h0) | ((~ring_selected2_q & az_at_least_edge_q[1] & ~az_at_least_edge_q[2]) ? 12'h1 : 12'h0) | ((~ring_selected2_q & az_at_least_edge_q[2] & ~az_at_least_edge_q[3]) ? 12'h2 : 12'h0) | ((~ring_selected2_q & az_at_least_edge_q[3] & ~az_at_least_edge_q[4]) ? 12'h4 : 12'h0) | ((~ring_selected2_q & az_at_least_edge_q[4] & ~az_at_least_edge_q[5]) ? 12'h8 : 12'h0) | ((~ring_selected2_q & az_at_least_edge_q[5] & ~az_at_least_edge_q[6]) ? 12'h10 : 12'h0) | ((~ring_selected2_q & az_at_least_edge_q[6] & ~az_at_least_edge_q[7]) ? 12'h20 : 12'h0) | ((~ring_selected2_q & az_at_least_edge_q[7] & ~az_at_least_edge_q[8]) ? 12'h40 : 12'h0) | ((~ring_selected2_q & az_at_least_edge_q[8] & ~az_at_least_edge_q[9]) ? 12'h80 : 12'h0) | ((~ring_selected2_q & az_at_least_edge_q[9] & ~az_at_least_edge_q[10]) ? 12'h100 : 12'h0) | ((~ring_selected2_q & az_at_least_edge_q[10] & ~az_at_least_edge_q[11]) ? 12'h200 : 12'h0) | ((~ring_selected2_q & az_at_least_edge_q[11]) ? 12'h400 : 12'h0));
      table_index_q <= ((table_one_hot_q[0] ? 4'd1 : 4'd0) | (table_one_hot_q[1] ? 4'd2 : 4'd0) | (table_one_hot_q[2] ? 4'd3 : 4'd0) | (table_one_hot_q[3] ? 4'd4 : 4'd0) | (table_one_hot_q[4] ? 4'd5 : 4'd0) | (table_one_hot_q[5] ? 4'd6 : 4'd0) | (table_one_hot_q[6] ? 4'd7 : 4'd0) | (table_one_hot_q[7] ? 4'd8 : 4'd0) | (table_one_hot_q[8] ? 4'd9 : 4'd0) | (table_one_hot_q[9] ? 4'd10 : 4'd0) | (table_one_hot_q[10] ? 4'd11 : 4'd0) | (table_one_hot_q[11] ? 4'd12 : 4'd0));
      table_row0_q <= selection_rom[{table_index_q, 5'h0}][6:1];
      table_row1_q <= {{{selection_rom[{table_index_q, 5'h1}][18], selection_rom[{table_index_q, 5'h1}][8:6]}, selection_rom[{table_index_q, 5'h1}][2]}, selection_rom[{table_index_q, 5'h1}][0]};
      table_row2_q <= {{selection_rom[{table_index_q, 5'h2}][10:8], selection_rom[{table_index_q, 5'h2}][3]}, selection_rom[{table_index_q, 5'h2}][1:0]};
      table_row3_q <= {{{selection_rom[{table_index_q, 5'h3}][12:10], selection_rom[{table_index_q, 5'h3}][4]}, selection_rom[{table_index_q, 5'h3}][2]}, selection_rom[{table_index_q, 5'h3}][0]};
      table_row4_q <= {{{selection_rom[{table_index_q, 5'h4}][14:12], selection_rom[{table_index_q, 5'h4}][5]}, selection_rom[{table_index_q, 5'h4}][3]}, selection_rom[{table_index_q, 5'h4}][0]};
      table_row5_q <= {{{selection_rom[{table_index_q, 5'h5}][16:14], selection_rom[{table_index_q, 5'h5}][6]}, selection_rom[{table_index_q, 5'h5}][4]}, selection_rom[{table_index_q, 5'h5}][0]};
      table_row6_q <= {{selection_rom[{table_index_q, 5'h6}][18:16], selection_rom[{table_index_q, 5'h6}][5]}, selection_rom[{table_index_q, 5'h6}][1:0]};
      table_row7_q <= {{selection_rom[{table_index_q, 5'h7}][18], selection_rom[{table_index_q, 5'h7}][8]}, selection_rom[{table_index_q, 5'h7}][1]};
      table_row8_q <= {{selection_rom[{table_index_q, 5'h8}][9], selection_rom[{table_index_q, 5'h8}][7]}, selection_rom[{table_index_q, 5'h8}][2:1]};
      table_row9_q <= {{selection_rom[{table_index_q, 5'h9}][10], selection_rom[{table_index_q, 5'h9}][8]}, selection_rom[{table_index_q, 5'h9}][2]};
      table_row10_q <= {{selection_rom[{table_index_q, 5'ha}][11], selection_rom[{table_index_q, 5'ha}][9]}, selection_rom[{table_index_q, 5'ha}][3:2]};
      table_row11_q <= {{selection_rom[{table_index_q, 5'hb}][12], selection_rom[{table_index_q, 5'hb}][10]}, selection_rom[{table_index_q, 5'hb}][3]};
      table_row12_q <= {{selection_rom[{table_index_q, 5'hc}][13], selection_rom[{table_index_q, 5'hc}][11]}, selection_rom[{table_index_q, 5'hc}][4:3]};
      table_row13_q <= {{selection_rom[{table_index_q, 5'hd}][14], selection_rom[{table_index_q, 5'hd}][12]}, selection_rom[{table_index_q, 5'hd}][4]};
      table_row14_q <= {{selection_rom[{table_index_q, 5'he}][15], selection_rom[{table_index_q, 5'he}][13]}, selection_rom[{table_index_q, 5'he}][5:4]};
      table_row15_q <= {{selection_rom[{table_index_q, 5'hf}][16], selection_rom[{table_index_q, 5'hf}][14]}, selection_rom[{table_index_q, 5'hf}][5]};
      table_row16_q <= {{selection_rom[{table_index_q, 5'h10}][17], selection_rom[{table_index_q, 5'h10}][15]}, selection_rom[{table_index_q, 5'h10}][6:5]};
      table_row17_q <= {{selection_rom[{table_index_q, 5'h11}][18], selection_rom[{table_index_q, 5'h11}][16]}, selection_rom[{table_index_q, 5'h11}][6]};
      table_row18_q <= {{selection_rom[{table_index_q, 5'h12}][17], selection_rom[{table_index_q, 5'h12}][7:6]}, selection_rom[{table_index_q, 5'h12}][1]};
    end
    if (ctrl_m1_uses_memory_q) m1_delay_mem[(ctrl_m1_delay_q + m1_current_slot_q)] <= m1_sync0_q;
    if (ctrl_m2_uses_memory_q) m2_delay_mem[(ctrl_m2_delay_q + m2_current_slot_q)] <= m2_sync0_q;
  end

  assign decision_valid_o = decision_valid_q;
  assign accept_o = accept_q;
  assign veto_o = veto_q;
  assign decision_m1_o = decision_m1_q;
  assign decision_m2_o = decision_m2_q;
  assign az_stale_o = az_stale_q;
  assign delay_out_of_contract_o = 1'd0;
  assign az_age_o = az_age_q;
  assign m1_l1_taken_o = m1_l1_taken_q;
  assign m2_l1_taken_o = m2_l1_taken_q;

endmodule
