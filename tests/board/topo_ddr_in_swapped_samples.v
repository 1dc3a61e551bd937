// Deliberately broken copy of board/topo_ddr_in.v for board_smoke_detects_swapped_samples: both
// samples are taken, but each on the other output (the rising-edge sample as q_fall_o, the
// falling-edge one as q_rise_o), as a DDR cell wired with D_IN_0 and D_IN_1 swapped would
// give them. The board smoke test must then pair L1 samples 37 apart and miss those 35 apart.

module topo_ddr_in #(
  parameter integer Width = 1  // number of lines
) (
  input  wire             clk_i,     // sampling clock
  input  wire [Width-1:0] d_i,       // pins
  output wire [Width-1:0] q_rise_o,  // BROKEN: sampled at the falling edge
  output wire [Width-1:0] q_fall_o   // BROKEN: sampled at the rising edge before it
);

  reg [Width-1:0] rise_q;  // the lines at the last rising edge of clk_i
  reg [Width-1:0] fall_q;  // the lines at the last falling edge of clk_i

  always @(posedge clk_i) begin
    rise_q <= d_i;
  end

  always @(negedge clk_i) begin
    fall_q <= d_i;
  end

  assign q_rise_o = fall_q;
  assign q_fall_o = rise_q;

endmodule
