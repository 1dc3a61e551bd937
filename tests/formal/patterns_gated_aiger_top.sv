// The core's decision patterns are zero without a decision, as one "bad" output for ABC's PDR
// (proof_patterns_gated.ys.in): bad_o is 1 in a step in which decision_valid_o is 0 and
// decision_m1_o or decision_m2_o is not 0. The board's proofs of its mutants assume this of the
// core (tests/board/mutants/board_mutants_equiv.cpp, the assume-guarantee step: the board's
// LAST registers load the delayed patterns of cycles without a decision), so it is proved here
// on the core of every supported clock, the board's included.

// The core's generated instantiation (rtl/, read with -I rtl); another clock's with
// -DCORE_INST='"topo_veto_core_<f>mhz_inst.vh"'.
`ifndef CORE_INST
`define CORE_INST "topo_veto_core_200mhz_inst.vh"
`endif

module patterns_gated_aiger_top (
  input  wire clk_i,   // clock of the core
  input  wire rst_i,   // synchronous reset of the core, free in every step
  // The core's inputs but clk_i and rst_i (generated from the core's port list):
`define TOPO_CORE_INPUT_PORTS
`include `CORE_INST
  output wire bad_o    // a pattern is not zero in a step without a decision
);

`define TOPO_CORE_OUTPUT_WIRES
`include `CORE_INST
`include `CORE_INST

  assign bad_o = ~decision_valid_o & ((|decision_m1_o) | (|decision_m2_o));

endmodule
