// Checker for the bounded proofs (c) of the sequential core: the core and monitors of its
// inputs and outputs, and one ok output per property. The proofs start in the state right after
// a reset (every register zero) with rst_i held low, and check every step of the bound.
//
// Steps and samples: at step t the inputs are those of clock edge t and the outputs those of
// the registers before it. The trigger lines come as the two samples of the DDR input register
// of step t, {fall, rise}; sample s = 2 t + h is sample h of step t (h = 0 the rising-edge
// sample, bit 0 / bits [18:0]; h = 1 the falling-edge one, half a period later, bit 1 / bits
// [37:19]). A raw L1 rise is a sample high after a low one: the rising-edge sample after the
// previous step's falling-edge one, or the falling-edge sample after its step's rising-edge one.
// With delay d (constant) the core's edge detector sees sample s of the inputs as sample
// e = s + 2 (CORE_FRONT + d) of its stream (CORE_FRONT: the core's front latency, from its
// ports to the edge detector, after the DDR input register outside the core). A capture started at edge sample e
// completes at step floor((e + WINDOW - 1) / 2), WINDOW in samples; the pair formed there shows
// its decision STAGES steps later, on the outputs one step after that. So a decision whose later
// edge comes from raw sample 2 n + h is seen at step
//   n + CORE_FRONT + d + floor((h + WINDOW - 1) / 2) + STAGES + 1
// (with WINDOW = 2 w samples: n + CORE_FRONT + d + w - 1 + h + STAGES + 1; an edge in the
// falling-edge sample is decided one step later than one in the rising-edge sample of the same
// step). A decision at step t used the controls presented CTL_LAG = STAGES + TABLE_STAGES steps
// earlier.
//
// ok_veto_o       the veto line never rises without a vetoing decision (decision_valid_o with
//                 accept_o low, in the same step), and is high only within HOLD steps of one
// ok_fail_open_o  a vetoing decision only for a pair whose patterns are both non-empty and whose
//                 controls (presented CTL_LAG steps before the decision) had mode 0 or 1 and
//                 az_valid high; and, as a consequence, the veto line is low at step t when
//                 the controls presented failed open (bypass or reserved mode, or az_valid low)
//                 in each of the HOLD steps t - HOLD - CTL_LAG + 1 .. t - CTL_LAG (those used by
//                 every decision whose veto could still be held at t)
// ok_latency_o    for constant delays: every decision comes exactly at the step above after a
//                 raw L1 rise of one telescope (its delay d, its sample's half h), and the other
//                 telescope's raw L1 rose so that its edge sample lies at most COINC samples
//                 before that one's (or in the same sample): a paired coincidence
// Each ok is also 1 in every step once a delay input changed (ok_latency_o; the others hold
// for any delays).
//
// Strengthening invariants, for the unbounded proofs (sat -tempinduct) of ok_veto_o and
// ok_fail_open_o, proved with them (they are properties too):
// ok_veto_held_o      while the veto line is high, the last vetoing decision was veto_age steps
//                     ago (this step: 0), and the core's hold counter agrees: veto_left_q =
//                     HOLD - 1 - veto_age, veto_ending_q = (no decision this step and
//                     veto_left_q = 0)
// ok_fail_open_run_o  while the veto line is high, the run of fail-open controls ending CTL_LAG
//                     steps back is at most veto_age long (the vetoing decision's own controls,
//                     CTL_LAG steps before it, were not fail-open)
// The core's hold counter is internal: the unbounded proofs' script connects the probes
// core_veto_left and core_veto_ending to u_core.veto_left_q and u_core.veto_ending_q.

// The core's generated instantiation (rtl/, read with -I rtl); another clock's with
// -DCORE_INST='"topo_veto_core_<f>mhz_inst.vh"'.
`ifndef CORE_INST
`define CORE_INST "topo_veto_core_200mhz_inst.vh"
`endif

module props_checker #(
  parameter int CORE_FRONT   = 2,   // core front latency (ports -> edge detector), cycles
  parameter int WINDOW       = 4,   // capture window, samples
  parameter int STAGES       = 3,   // decision stages after the pairing register
  parameter int TABLE_STAGES = 6,   // slow control presented -> table rows in use
  parameter int COINC        = 36,  // coincidence window, +- samples
  parameter int HOLD         = 20,  // veto hold, cycles
  parameter int MAX_DELAY    = 15,  // largest input delay, cycles
  parameter int HOLD_BITS    = 5    // width of the core's veto hold counter (veto_left_q)
) (
  input  wire        clk_i,           // clock
  input  wire        rst_i,           // synchronous reset of the core (held low by the proofs)
  // The core's inputs but clk_i and rst_i (generated from the core's port list):
`define TOPO_CORE_INPUT_PORTS
`include `CORE_INST
  output wire        ok_veto_o,       // veto only after a vetoing decision, held at most HOLD
  output wire        ok_fail_open_o,  // no veto from fail-open controls or empty patterns
  output wire        ok_latency_o,    // constant decision latency after a paired coincidence
  output wire        ok_veto_held_o,  // invariant: the hold counter while the veto line is high
  output wire        ok_fail_open_run_o  // invariant: the fail-open run while it is high
);

  localparam int CTL_LAG = STAGES + TABLE_STAGES;

  // The core, its ports connected to the signals of their names (the generated include).
`define TOPO_CORE_OUTPUT_WIRES
`include `CORE_INST
`include `CORE_INST

  wire veto_decision = decision_valid_o & ~accept_o;

  // --- ok_veto_o ---------------------------------------------------------------------------
  reg       veto_prev_q;     // veto line one step earlier
  reg       seen_veto_q;     // a vetoing decision happened before this step
  reg [7:0] veto_age_q;      // steps from the last vetoing decision to the previous step
  wire [7:0] veto_age = veto_decision ? 8'd0 :
                        (veto_age_q == 8'hff) ? 8'hff : veto_age_q + 8'd1;
  always @(posedge clk_i) begin
    veto_prev_q <= veto_o;
    seen_veto_q <= seen_veto_q | veto_decision;
    veto_age_q  <= veto_age;
  end
  wire veto_recent = veto_decision | (seen_veto_q & (veto_age < HOLD));
  assign ok_veto_o = (~(veto_o & ~veto_prev_q) | veto_decision) & (~veto_o | veto_recent);

  // --- ok_fail_open_o ----------------------------------------------------------------------
  // bypass, reserved (the codes with the high bit set, topo/mode_codes.def), or no valid Az
  wire fail_open_ctl = mode_i[1] | ~az_valid_i;
  reg  [CTL_LAG-1:0] ctl_ok_q;  // bit j: the controls of j + 1 steps back were not fail-open
  reg  [7:0] fo_q [0:CTL_LAG-1];  // consecutive fail-open steps ending j + 1 steps back
  integer j;
  always @(posedge clk_i) begin
    ctl_ok_q <= {ctl_ok_q[CTL_LAG-2:0], ~fail_open_ctl};
    fo_q[0]  <= fail_open_ctl ? ((fo_q[0] == 8'hff) ? 8'hff : fo_q[0] + 8'd1) : 8'd0;
    for (j = 1; j < CTL_LAG; j = j + 1) fo_q[j] <= fo_q[j - 1];
  end
  wire vetoed_pair_ok = ctl_ok_q[CTL_LAG-1] & (|decision_m1_o) & (|decision_m2_o);
  assign ok_fail_open_o = (~veto_decision | vetoed_pair_ok) &
                          ~(veto_o & (fo_q[CTL_LAG-1] >= HOLD));

  // --- ok_veto_held_o, ok_fail_open_run_o (the unbounded proofs' invariants) ----------------
  wire [HOLD_BITS-1:0] core_veto_left;    // u_core.veto_left_q (connected by the proof script)
  wire                 core_veto_ending;  // u_core.veto_ending_q
  assign ok_veto_held_o = ~veto_o |
      ((veto_decision | seen_veto_q) && ({1'b0, veto_age} + core_veto_left == HOLD - 1) &&
       (core_veto_ending == (~decision_valid_o && core_veto_left == 0)));
  assign ok_fail_open_run_o = ~veto_o | (fo_q[CTL_LAG-1] <= veto_age);

  // --- ok_latency_o ------------------------------------------------------------------------
  // The raw L1 rises, one bit per sample, the newest first: after step t - 1, bit j stands for
  // sample 2 t - 1 - j (bit 0: the falling-edge sample of step t - 1, bit 1: its rising-edge
  // sample). A rise in the rising-edge sample is one from the previous step's falling-edge one.
  localparam int K_RISE = 2 * (CORE_FRONT + (WINDOW - 1) / 2 + STAGES + 1) - 1;
  localparam int K_FALL = 2 * (CORE_FRONT + WINDOW / 2 + STAGES + 1) - 2;
  localparam int K_MAX = (K_RISE > K_FALL) ? K_RISE : K_FALL;
  localparam int HIST = 2 * MAX_DELAY + K_MAX + COINC + 1;  // raw L1 rises kept, samples
  reg            m1_l1_prev_q;   // raw L1 lines, the falling-edge sample of one step earlier
  reg            m2_l1_prev_q;
  reg [HIST-1:0] m1_rise_q;      // bit j: the raw MAGIC-I L1 rose in sample 2 t - 1 - j
  reg [HIST-1:0] m2_rise_q;
  reg            started_q;      // not the first step
  reg [3:0]      m1_delay_q;     // delays of the previous step
  reg [3:0]      m2_delay_q;
  reg            delay_changed_q;
  wire m1_rise_r = m1_l1_i[0] & ~m1_l1_prev_q;  // rose in the rising-edge sample
  wire m1_rise_f = m1_l1_i[1] & ~m1_l1_i[0];    // rose in the falling-edge sample
  wire m2_rise_r = m2_l1_i[0] & ~m2_l1_prev_q;
  wire m2_rise_f = m2_l1_i[1] & ~m2_l1_i[0];
  wire delay_changed = delay_changed_q |
                       (started_q & ((m1_delay_i != m1_delay_q) | (m2_delay_i != m2_delay_q)));
  always @(posedge clk_i) begin
    m1_l1_prev_q    <= m1_l1_i[1];
    m2_l1_prev_q    <= m2_l1_i[1];
    m1_rise_q       <= {m1_rise_q[HIST-3:0], m1_rise_r, m1_rise_f};
    m2_rise_q       <= {m2_rise_q[HIST-3:0], m2_rise_r, m2_rise_f};
    started_q       <= 1'b1;
    m1_delay_q      <= m1_delay_i;
    m2_delay_q      <= m2_delay_i;
    delay_changed_q <= delay_changed;
  end
  // Aligned by the delay: bit k of m*_at is a rise whose sample reached the edge detector as
  // stream sample 2 t - 1 - k + 2 CORE_FRONT (2 d samples later than its raw sample), the same
  // for both telescopes, so that bit distances are edge distances in samples. A decision shown
  // at step t is that of the later capture's edge in bit K_RISE (a rising-edge sample) or
  // K_FALL (a falling-edge sample, whose window completes one step later).
  wire [HIST-1:0] m1_at = m1_rise_q >> (2 * m1_delay_i);
  wire [HIST-1:0] m2_at = m2_rise_q >> (2 * m2_delay_i);
  wire [HIST-1:0] coinc_mask = {{(HIST - COINC - 1){1'b0}}, {(COINC + 1){1'b1}}};
  // The later edge at bit k, the other telescope's at bit k .. k + COINC (at most COINC samples
  // earlier, or in the same sample).
  wire m1_later = (m1_at[K_RISE] & (|((m2_at >> K_RISE) & coinc_mask))) |
                  (m1_at[K_FALL] & (|((m2_at >> K_FALL) & coinc_mask)));
  wire m2_later = (m2_at[K_RISE] & (|((m1_at >> K_RISE) & coinc_mask))) |
                  (m2_at[K_FALL] & (|((m1_at >> K_FALL) & coinc_mask)));
  assign ok_latency_o = delay_changed | ~decision_valid_o | m1_later | m2_later;

endmodule
