// The checker of props_checker.sv as one "bad" output, for the proofs run by ABC (bmc3, pdr) on
// an AIGER file (proof_latency.ys.in, proof_induct.ys.in): an AIGER property is an output that
// is 1 in a failing step, so bad_o is the OR of the inverted ok outputs of the properties
// selected by the PROVE_* parameters (chparam in the proof script). A property set proves
// together exactly when each of them holds in every step (the OR is 0 in every step).

// The core's generated instantiation (rtl/, read with -I rtl); another clock's with
// -DCORE_INST='"topo_veto_core_<f>mhz_inst.vh"'.
`ifndef CORE_INST
`define CORE_INST "topo_veto_core_200mhz_inst.vh"
`endif

module props_aiger_top #(
  parameter bit PROVE_VETO          = 1'b0,  // ok_veto_o in bad_o
  parameter bit PROVE_FAIL_OPEN     = 1'b0,  // ok_fail_open_o in bad_o
  parameter bit PROVE_LATENCY       = 1'b0,  // ok_latency_o in bad_o
  parameter bit PROVE_VETO_HELD     = 1'b0,  // ok_veto_held_o in bad_o
  parameter bit PROVE_FAIL_OPEN_RUN = 1'b0,  // ok_fail_open_run_o in bad_o
  parameter bit RST_HELD_LOW        = 1'b0   // the core's rst_i tied low (the latency proof)
) (
  input  wire clk_i,   // clock
  input  wire rst_i,   // synchronous reset of the core, free in every step unless RST_HELD_LOW
  // The core's inputs but clk_i and rst_i (generated from the core's port list):
`define TOPO_CORE_INPUT_PORTS
`include `CORE_INST
  output wire bad_o    // a selected property fails in this step
);

  wire ok_veto_o;
  wire ok_fail_open_o;
  wire ok_latency_o;
  wire ok_veto_held_o;
  wire ok_fail_open_run_o;
  props_checker u_checker (.rst_i(rst_i & ~RST_HELD_LOW), .*);

  assign bad_o = (PROVE_VETO          & ~ok_veto_o) |
                 (PROVE_FAIL_OPEN     & ~ok_fail_open_o) |
                 (PROVE_LATENCY       & ~ok_latency_o) |
                 (PROVE_VETO_HELD     & ~ok_veto_held_o) |
                 (PROVE_FAIL_OPEN_RUN & ~ok_fail_open_run_o);

endmodule
