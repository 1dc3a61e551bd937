// Checker for the unbounded proofs of the Az age (sim/TIMING.md step 10): the core, and a model
// of the age written from the timing contract and the core's ports alone, with one ok output
// per property. Proved by induction (sat -tempinduct) over every state reachable from a reset,
// for every input sequence, rst_i included (a reset at any step).
//
// The model: the controls are in force one step after they are presented (strobe_q, limit_q);
// a millisecond tick every CYCLES_PER_MS steps, the first CYCLES_PER_MS - 1 steps after the
// step after a reset (step_q counts the steps since then, modulo CYCLES_PER_MS); the age is 0
// after a step whose strobe in force is 1, otherwise it grows by one at a tick up to all ones,
// where it stays.
//
// ok_age_o    the core's age (az_age_q) is the model's in every step: it counts one per tick,
//             saturates at all ones and clears only on a write (or a reset)
// ok_stale_o  az_stale_o = (limit in force STALE_LAG steps earlier != 0) and (the age of
//             STALE_LAG steps earlier >= that limit): the flag's lag, STALE_LAG steps
// ok_tick_o   a strengthening invariant (proved like the others): the core's millisecond
//             counter, ms_wrap_count_q * 2^MS_CYCLE_BITS + ms_cycle_count_q, is the model's
//             step count, below CYCLES_PER_MS; so is its tick (ms_tick_q, set one step ahead)
// The core's age and millisecond counter are internal: the proof script connects the probe
// wires core_* below to them by their generated names (u_core.az_age_q, ...) after flatten.

// The core's generated instantiation (rtl/, read with -I rtl); another clock's with
// -DCORE_INST='"topo_veto_core_<f>mhz_inst.vh"'.
`ifndef CORE_INST
`define CORE_INST "topo_veto_core_200mhz_inst.vh"
`endif

module az_age_checker #(
  parameter int CYCLES_PER_MS  = 200000,  // steps per millisecond of Az age
  parameter int MS_CYCLE_BITS  = 6,       // the core's ms_cycle_count width
  parameter int MS_WRAP_BITS   = 12,      // the core's ms_wrap_count width
  parameter int AGE_BITS       = 16,      // the Az age's width, ms
  parameter int STALE_LAG      = 3        // steps from the age to az_stale
) (
  input  wire        clk_i,           // clock
  input  wire        rst_i,           // synchronous reset of the core (free: any step)
  // The core's inputs but clk_i and rst_i (generated from the core's port list):
`define TOPO_CORE_INPUT_PORTS
`include `CORE_INST
  output wire        ok_age_o,        // the core's age is the model's
  output wire        ok_stale_o,      // az_stale_o is the model's compare, STALE_LAG late
  output wire        ok_tick_o        // the core's millisecond counter is the model's
);

  localparam int STEP_BITS = $clog2(CYCLES_PER_MS);
  localparam [AGE_BITS-1:0] AGE_MAX = {AGE_BITS{1'b1}};

  // The core, its ports connected to the signals of their names (the generated include).
`define TOPO_CORE_OUTPUT_WIRES
`include `CORE_INST
`include `CORE_INST

  // Probes of the core's internal registers, connected by the proof script (connect -set).
  wire [AGE_BITS-1:0]      core_az_age;          // u_core.az_age_q
  wire [MS_CYCLE_BITS-1:0] core_ms_cycle_count;  // u_core.ms_cycle_count_q
  wire [MS_WRAP_BITS-1:0]  core_ms_wrap_count;   // u_core.ms_wrap_count_q
  wire                     core_ms_tick;         // u_core.ms_tick_q

  // --- The model -----------------------------------------------------------------------------
  reg                 strobe_q;  // az_strobe in force
  reg [AGE_BITS-1:0]  limit_q;   // az_timeout in force
  reg [STEP_BITS-1:0] step_q;    // steps since the step after the last reset, mod CYCLES_PER_MS
  reg [AGE_BITS-1:0]  age_q;     // the age after the previous step
  reg [AGE_BITS-1:0]  age_h_q   [0:STALE_LAG-1];  // age_q of 1 .. STALE_LAG steps earlier
  reg [AGE_BITS-1:0]  limit_h_q [0:STALE_LAG-1];  // limit_q of 1 .. STALE_LAG steps earlier
  wire tick = step_q == CYCLES_PER_MS - 1;
  integer j;
  always @(posedge clk_i) begin
    if (rst_i) begin
      strobe_q <= 1'b0;
      limit_q  <= {AGE_BITS{1'b0}};
      step_q   <= {STEP_BITS{1'b0}};
      age_q    <= {AGE_BITS{1'b0}};
      for (j = 0; j < STALE_LAG; j = j + 1) begin
        age_h_q[j]   <= {AGE_BITS{1'b0}};
        limit_h_q[j] <= {AGE_BITS{1'b0}};
      end
    end else begin
      strobe_q <= az_strobe_i;
      limit_q  <= az_timeout_i;
      step_q   <= tick ? {STEP_BITS{1'b0}} : step_q + 1'b1;
      age_q    <= strobe_q ? {AGE_BITS{1'b0}} :
                  (tick && age_q != AGE_MAX) ? age_q + 1'b1 : age_q;
      age_h_q[0]   <= age_q;
      limit_h_q[0] <= limit_q;
      for (j = 1; j < STALE_LAG; j = j + 1) begin
        age_h_q[j]   <= age_h_q[j - 1];
        limit_h_q[j] <= limit_h_q[j - 1];
      end
    end
  end

  // --- The properties ------------------------------------------------------------------------
  wire [AGE_BITS-1:0] age_then   = age_h_q[STALE_LAG-1];
  wire [AGE_BITS-1:0] limit_then = limit_h_q[STALE_LAG-1];
  wire [STEP_BITS:0] core_steps = {core_ms_wrap_count, {MS_CYCLE_BITS{1'b0}}} + core_ms_cycle_count;
  assign ok_age_o   = core_az_age == age_q;
  assign ok_stale_o = az_stale_o == ((limit_then != 0) && (age_then >= limit_then));
  assign ok_tick_o  = (step_q < CYCLES_PER_MS) && (core_steps == step_q) &&
                      (core_ms_tick == tick);

endmodule
