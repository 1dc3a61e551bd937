// Deliberately broken copy of board/topo_ddr_in.v for board_smoke_detects_single_edge: the
// "falling-edge" sample is taken at the rising edge, as a board whose I/O cells sample on one
// edge only would (or a DDR cell wired with D_IN_0 and D_IN_1 swapped for D_IN_0 twice). The
// board smoke test must then miss the short coincidence that only a falling edge samples.

module topo_ddr_in #(
  parameter integer Width = 1  // number of lines
) (
  input  wire             clk_i,     // sampling clock
  input  wire [Width-1:0] d_i,       // pins
  output wire [Width-1:0] q_rise_o,  // sampled at the rising edge
  output wire [Width-1:0] q_fall_o   // BROKEN: also sampled at the rising edge
);

  reg [Width-1:0] rise_q;  // the lines at the last rising edge of clk_i

  always @(posedge clk_i) begin
    rise_q <= d_i;
  end

  assign q_rise_o = rise_q;
  assign q_fall_o = rise_q;

endmodule
