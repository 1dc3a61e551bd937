// decision_miter.v as one "bad" output, for proof (a) run by ABC (bmc3) on an AIGER file
// (proof_decision.ys.in): bad_o is 1 when ok_o is 0 at step CHECK_STEP (counted from 0, the
// first step of the run), the one step the proof checks (sat -seq N -prove-skip N - 1, which
// this proof used before, checked its step N the same way). The step counter is the one
// register with an initial value (0); every other register starts free (write_aiger -zinit
// gives each an input for its initial value), but those the proof script sets.

// The core's generated instantiation (rtl/, read with -I rtl); another clock's with
// -DCORE_INST='"topo_veto_core_<f>mhz_inst.vh"'.
`ifndef CORE_INST
`define CORE_INST "topo_veto_core_200mhz_inst.vh"
`endif

module decision_aiger_top #(
  parameter integer CHECK_STEP = 9  // the step whose ok_o is proved, from 0
) (
  input  wire clk_i,   // clock of the core and the miter
  input  wire rst_i,   // synchronous reset of the core (free)
  // The core's inputs but clk_i and rst_i (generated from the core's port list):
`define TOPO_CORE_INPUT_PORTS
`include `CORE_INST
  output wire bad_o    // ok_o is 0 at step CHECK_STEP
);

  wire ok_o;
  decision_miter u_miter (.*);

  // Steps from the first, saturating above CHECK_STEP.
  reg [7:0] step_q = 8'd0;
  always @(posedge clk_i)
    if (step_q <= CHECK_STEP) step_q <= step_q + 8'd1;
  assign bad_o = (step_q == CHECK_STEP) & ~ok_o;

endmodule
