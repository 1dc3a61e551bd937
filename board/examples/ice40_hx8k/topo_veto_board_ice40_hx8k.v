// Example only (Lattice iCE40 HX8K, e.g. the iCE40-HX8K breakout board): the vendor-specific
// shell around the vendor-neutral board top board/topo_veto_board.v. It derives the core clock
// from the board's 12 MHz oscillator with the iCE40 PLL (SB_PLL40_CORE: the oscillator pin J3 of
// the breakout board is not a PLL input pin, so the reference comes through the fabric) and
// passes everything else through. The trigger lines go to the board top's DDR input registers
// (topo_ddr_in): in this board's file list that is topo_ddr_in.v of this folder, one SB_IO per
// line in DDR input mode (D_IN_0 on the rising, D_IN_1 on the falling edge of the PLL clock),
// instead of the generic board/topo_ddr_in.v; their pins are in topo_veto_board_ice40_hx8k.pcf.
// The board top's ports and its instance come from its port list (board/topo_veto_board_inst.vh,
// written by topo-regmap); this shell adds its oscillator and reset button, and drives the
// board top's clock and reset.
//
// PLL: f_out = 12 MHz * (DIVF + 1) / ((DIVR + 1) * 2^DIVQ) = 12 * 67 / 4 = 201 MHz
// (VCO 804 MHz, phase-detector input 12 MHz; the nearest the PLL gets to 200 MHz from 12 MHz).
// Whether it closes at that clock: board/synth/README.md.

module topo_veto_board_ice40_hx8k (
  input  wire        clk_12mhz_i,  // 12 MHz board oscillator
  input  wire        rst_ni,       // reset button, active low
`define TOPO_BOARD_SHELL_PORTS
`include "topo_veto_board_inst.vh"
);

  wire clk;         // PLL output, the board clock
  wire pll_locked;  // PLL lock: the board is held in reset until the clock is stable

  SB_PLL40_CORE #(
    .FEEDBACK_PATH ("SIMPLE"),
    .DIVR          (4'b0000),    // reference divider 1
    .DIVF          (7'b1000010), // feedback divider 67
    .DIVQ          (3'b010),     // output divider 4
    .FILTER_RANGE  (3'b001)
  ) u_pll (
    .REFERENCECLK (clk_12mhz_i),
    .PLLOUTGLOBAL (clk),
    .LOCK         (pll_locked),
    .RESETB       (1'b1),
    .BYPASS       (1'b0)
  );

  // The board top, held in reset until the PLL locks.
`define TOPO_BOARD_CLK clk
`define TOPO_BOARD_RST_N rst_ni & pll_locked
`define TOPO_BOARD_SHELL_INSTANCE
`include "topo_veto_board_inst.vh"

endmodule
