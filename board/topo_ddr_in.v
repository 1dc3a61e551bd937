// DDR input register, vendor-neutral (behavioural). Hand-written (not generated).
//
// It models the I/O cell's DDR input register in front of the core: each of the Width
// asynchronous lines is sampled at the rising edge of clk_i (q_rise_o) and again half a period
// later, at the falling edge (q_fall_o). It is the first of the two synchronizer stages of the
// trigger lines (sim/TIMING.md; the second is the core's m1_sync0_q / m2_sync0_q): the core,
// clocked on the rising edge, registers at edge n both samples of the cycle that began at edge
// n - 1, q_rise_o taken at that edge and q_fall_o half a period after it. The path from the
// falling-edge register to the core is a half-cycle path.
//
// A board substitutes its vendor's DDR input cell in a file of the same module name and ports
// (board/examples/<board>/topo_ddr_in.v, e.g. the iCE40's SB_IO), which its file list
// names instead of this one: this file is for the generic flow (lint, Yosys read, simulation).
// No reset, as in the I/O cells: the core's own synchronizer stage is reset.

module topo_ddr_in #(
  parameter integer Width = 1  // number of lines
) (
  input  wire             clk_i,     // sampling clock (the core clock)
  input  wire [Width-1:0] d_i,       // pins: the asynchronous lines
  output wire [Width-1:0] q_rise_o,  // sampled at the rising edge
  output wire [Width-1:0] q_fall_o   // sampled at the falling edge after it
);

  reg [Width-1:0] rise_q;  // the lines at the last rising edge of clk_i
  reg [Width-1:0] fall_q;  // the lines at the last falling edge of clk_i

  always @(posedge clk_i) begin
    rise_q <= d_i;
  end

  always @(negedge clk_i) begin
    fall_q <= d_i;
  end

  assign q_rise_o = rise_q;
  assign q_fall_o = fall_q;

endmodule
