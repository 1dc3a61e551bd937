// Example only (Lattice iCE40): the DDR input register of board/topo_ddr_in.v as the iCE40's
// I/O cell, one SB_IO per line. Same module name and ports as the generic file, which the
// iCE40 board's file list replaces with this one (see ../README.md).
//
// SB_IO with PIN_TYPE 6'b000000: no output (PIN_TYPE[5:2] = 0000), registered input
// (PIN_TYPE[1:0] = 00, the DDR input), NEG_TRIGGER 0, no pull-up. Its two input registers,
// clocked by INPUT_CLK = clk_i (Yosys's iCE40 simulation model, share/yosys/ice40/cells_sim.v,
// SB_IO with NEG_TRIGGER 0: din_q_0 on posedge INPUT_CLK, din_q_1 on negedge INPUT_CLK;
// nextpnr-ice40 times D_IN_0 from the rising and D_IN_1 from the falling edge):
//   D_IN_0 -> q_rise_o: registered on the RISING edge of clk_i;
//   D_IN_1 -> q_fall_o: registered on the FALLING edge of clk_i, half a period after it.
// The core (rising edge) registers both at the next rising edge: D_IN_1 -> core is a
// half-cycle path, which nextpnr constrains to the clock's low time (negedge -> posedge).
// CLOCK_ENABLE is left unconnected: the I/O tile then enables its registers (constant 1).

module topo_ddr_in #(
  parameter integer Width = 1  // number of lines
) (
  input  wire             clk_i,     // sampling clock (the core clock, from a global buffer)
  input  wire [Width-1:0] d_i,       // pins: the asynchronous lines (package pins)
  output wire [Width-1:0] q_rise_o,  // sampled at the rising edge (D_IN_0)
  output wire [Width-1:0] q_fall_o   // sampled at the falling edge after it (D_IN_1)
);

  genvar i;
  generate
    for (i = 0; i < Width; i = i + 1) begin : g_io
      SB_IO #(
        .PIN_TYPE    (6'b000000),  // no output; input registered, DDR (D_IN_0 and D_IN_1)
        .PULLUP      (1'b0),
        .NEG_TRIGGER (1'b0)        // D_IN_0 on the rising, D_IN_1 on the falling edge
      ) u_io (
        .PACKAGE_PIN (d_i[i]),
        .INPUT_CLK   (clk_i),
        .D_IN_0      (q_rise_o[i]),
        .D_IN_1      (q_fall_o[i])
      );
    end
  endgenerate

endmodule
