// Generated file: do not edit. Regenerate with: cmake --build <build> --target regen-rtl
// Generator: topo-rtlgen, recording VetoKernel<BoardConfig<100>>::step()
// Timing (sim/TIMING.md): window 1, busy 10, coincidence +-9, veto hold 10 cycles at 100 MHz
// Sampling: trigger lines on both clock edges, 2 samples per cycle; window 2, busy 20, coincidence +-18 samples; core front latency 1 cycles (after the DDR input register)
// Pipeline: front latency 2, decision stages 2, table control stages 6, max delay 15 cycles
// Size: 141 registers, 1193 flip-flops
// Inputs (SHA-256):
//   2d6afafb768e2e14f0c7a96f960503a1e5698ccf93456b39bf44c5c1470fea32  tables/geometry.txt
//   e042d3726bbd455c2d7e851b265517efbe9d455782fa50c41b969d9f9ad032ce  tables/az_bins.txt
//   fbd0360201436903efcaa146b614d93d2516e8453a8cb7f778ee4bc5a5da6e49  tables/selection.txt
//   c2d80d3834ce7005b1ae478442b52cd06f9719ee4e37f8554f2b5b54e477a89a  BoardConfig<100> (its values, one 'name value' line each)
// Netlist: SHA-256 of topo_veto_core_100mhz.v without this header:
//   6b513d3a8d6f644cb608b469d11cbbfdaec98a4ee610037cd015bd8e5d22cf72
//
// Instantiates topo_veto_core_100mhz as u_core. Define one macro before the include:
//   (none)                    the instance, every port connected to the signal of its
//                             own name (clk_i, rst_i, m1_l1_i, ..., az_stale_o)
//   TOPO_CORE_INPUT_PORTS     the inputs but clk_i and rst_i as input ports, each line
//                             ending in a comma (inside an ANSI port list)
//   TOPO_CORE_INPUT_WIRES     the same inputs as wires
//   TOPO_CORE_OUTPUT_WIRES    the outputs as wires
//   TOPO_CORE_PACKING         `define TOPO_CORE_INPUTS / _OUTPUTS: {last, ..., first}
//                             of the same inputs / of the outputs, and their _BITS;
//                             TOPO_CORE_PREFIXED_INPUTS / _OUTPUTS: of core_<port>
//   TOPO_CORE_PREFIXED_WIRES  wires core_<port> for every port but clk_i
//   TOPO_CORE_PREFIXED        the instance connected to those core_<port> wires (for
//                             a top whose own pins have the core's port names)
// The file undefines the macro it used.

`ifdef TOPO_CORE_INPUT_PORTS
  input  wire [1:0]   m1_l1_i,                  // MAGIC-I L1 line, DDR input register {fall, rise}
  input  wire [37:0]  m1_mc_i,                  // MAGIC-I macrocell lines, DDR input register {fall, rise}
  input  wire [3:0]   m1_delay_i,               // MAGIC-I input delay, clock cycles (slow control)
  input  wire [1:0]   m2_l1_i,                  // MAGIC-II L1 line, DDR input register {fall, rise}
  input  wire [37:0]  m2_mc_i,                  // MAGIC-II macrocell lines, DDR input register {fall, rise}
  input  wire [3:0]   m2_delay_i,               // MAGIC-II input delay, clock cycles (slow control)
  input  wire [15:0]  az_turn_i,                // pointing Az, fraction of a turn (slow control)
  input  wire         az_valid_i,               // az_turn is current (slow control)
  input  wire [1:0]   mode_i,                   // decision mode, a ModeCode (topo/mode_codes.def; slow control)
  input  wire [18:0]  m1_mask_i,                // MAGIC-I macrocells left out of the pattern (slow control)
  input  wire [18:0]  m2_mask_i,                // MAGIC-II macrocells left out of the pattern (slow control)
  input  wire         az_strobe_i,              // the Az was written this cycle (slow control)
  input  wire [15:0]  az_timeout_i,             // fail open once the Az is this many ms old; 0: never
`undef TOPO_CORE_INPUT_PORTS
`elsif TOPO_CORE_INPUT_WIRES
  wire [1:0]          m1_l1_i;                  // MAGIC-I L1 line, DDR input register {fall, rise}
  wire [37:0]         m1_mc_i;                  // MAGIC-I macrocell lines, DDR input register {fall, rise}
  wire [3:0]          m1_delay_i;               // MAGIC-I input delay, clock cycles (slow control)
  wire [1:0]          m2_l1_i;                  // MAGIC-II L1 line, DDR input register {fall, rise}
  wire [37:0]         m2_mc_i;                  // MAGIC-II macrocell lines, DDR input register {fall, rise}
  wire [3:0]          m2_delay_i;               // MAGIC-II input delay, clock cycles (slow control)
  wire [15:0]         az_turn_i;                // pointing Az, fraction of a turn (slow control)
  wire                az_valid_i;               // az_turn is current (slow control)
  wire [1:0]          mode_i;                   // decision mode, a ModeCode (topo/mode_codes.def; slow control)
  wire [18:0]         m1_mask_i;                // MAGIC-I macrocells left out of the pattern (slow control)
  wire [18:0]         m2_mask_i;                // MAGIC-II macrocells left out of the pattern (slow control)
  wire                az_strobe_i;              // the Az was written this cycle (slow control)
  wire [15:0]         az_timeout_i;             // fail open once the Az is this many ms old; 0: never
`undef TOPO_CORE_INPUT_WIRES
`elsif TOPO_CORE_OUTPUT_WIRES
  wire                decision_valid_o;         // a pair is decided this cycle
  wire                accept_o;                 // verdict of the decided pair (1 = keep)
  wire                veto_o;                   // veto line to the prescaler, held after a veto
  wire [18:0]         decision_m1_o;            // MAGIC-I macrocell pattern of the decided pair
  wire [18:0]         decision_m2_o;            // MAGIC-II macrocell pattern of the decided pair
  wire                az_stale_o;               // status: Az not written within its limit, no veto
  wire                delay_out_of_contract_o;  // status: an input delay in force misses the prescaler's latch at this clock, no veto
  wire [15:0]         az_age_o;                 // status: ms since the Az was last written (saturating)
  wire                m1_l1_taken_o;            // a MAGIC-I L1 was taken: a capture completed this cycle
  wire                m2_l1_taken_o;            // a MAGIC-II L1 was taken: a capture completed this cycle
`undef TOPO_CORE_OUTPUT_WIRES
`elsif TOPO_CORE_PACKING
`define TOPO_CORE_INPUTS_BITS 162
`define TOPO_CORE_INPUTS {az_timeout_i, az_strobe_i, m2_mask_i, m1_mask_i, mode_i, az_valid_i, az_turn_i, m2_delay_i, m2_mc_i, m2_l1_i, m1_delay_i, m1_mc_i, m1_l1_i}
`define TOPO_CORE_OUTPUTS_BITS 61
`define TOPO_CORE_OUTPUTS {m2_l1_taken_o, m1_l1_taken_o, az_age_o, delay_out_of_contract_o, az_stale_o, decision_m2_o, decision_m1_o, veto_o, accept_o, decision_valid_o}
`define TOPO_CORE_PREFIXED_INPUTS {core_az_timeout_i, core_az_strobe_i, core_m2_mask_i, core_m1_mask_i, core_mode_i, core_az_valid_i, core_az_turn_i, core_m2_delay_i, core_m2_mc_i, core_m2_l1_i, core_m1_delay_i, core_m1_mc_i, core_m1_l1_i}
`define TOPO_CORE_PREFIXED_OUTPUTS {core_m2_l1_taken_o, core_m1_l1_taken_o, core_az_age_o, core_delay_out_of_contract_o, core_az_stale_o, core_decision_m2_o, core_decision_m1_o, core_veto_o, core_accept_o, core_decision_valid_o}
`undef TOPO_CORE_PACKING
`elsif TOPO_CORE_PREFIXED_WIRES
  wire                core_rst_i;               // synchronous reset, active high: loads each register's reset value
  wire [1:0]          core_m1_l1_i;             // MAGIC-I L1 line, DDR input register {fall, rise}
  wire [37:0]         core_m1_mc_i;             // MAGIC-I macrocell lines, DDR input register {fall, rise}
  wire [3:0]          core_m1_delay_i;          // MAGIC-I input delay, clock cycles (slow control)
  wire [1:0]          core_m2_l1_i;             // MAGIC-II L1 line, DDR input register {fall, rise}
  wire [37:0]         core_m2_mc_i;             // MAGIC-II macrocell lines, DDR input register {fall, rise}
  wire [3:0]          core_m2_delay_i;          // MAGIC-II input delay, clock cycles (slow control)
  wire [15:0]         core_az_turn_i;           // pointing Az, fraction of a turn (slow control)
  wire                core_az_valid_i;          // az_turn is current (slow control)
  wire [1:0]          core_mode_i;              // decision mode, a ModeCode (topo/mode_codes.def; slow control)
  wire [18:0]         core_m1_mask_i;           // MAGIC-I macrocells left out of the pattern (slow control)
  wire [18:0]         core_m2_mask_i;           // MAGIC-II macrocells left out of the pattern (slow control)
  wire                core_az_strobe_i;         // the Az was written this cycle (slow control)
  wire [15:0]         core_az_timeout_i;        // fail open once the Az is this many ms old; 0: never
  wire                core_decision_valid_o;    // a pair is decided this cycle
  wire                core_accept_o;            // verdict of the decided pair (1 = keep)
  wire                core_veto_o;              // veto line to the prescaler, held after a veto
  wire [18:0]         core_decision_m1_o;       // MAGIC-I macrocell pattern of the decided pair
  wire [18:0]         core_decision_m2_o;       // MAGIC-II macrocell pattern of the decided pair
  wire                core_az_stale_o;          // status: Az not written within its limit, no veto
  wire                core_delay_out_of_contract_o; // status: an input delay in force misses the prescaler's latch at this clock, no veto
  wire [15:0]         core_az_age_o;            // status: ms since the Az was last written (saturating)
  wire                core_m1_l1_taken_o;       // a MAGIC-I L1 was taken: a capture completed this cycle
  wire                core_m2_l1_taken_o;       // a MAGIC-II L1 was taken: a capture completed this cycle
`undef TOPO_CORE_PREFIXED_WIRES
`elsif TOPO_CORE_PREFIXED
  topo_veto_core_100mhz u_core (
    .clk_i                (clk_i),
    .rst_i                (core_rst_i),
    .m1_l1_i              (core_m1_l1_i),
    .m1_mc_i              (core_m1_mc_i),
    .m1_delay_i           (core_m1_delay_i),
    .m2_l1_i              (core_m2_l1_i),
    .m2_mc_i              (core_m2_mc_i),
    .m2_delay_i           (core_m2_delay_i),
    .az_turn_i            (core_az_turn_i),
    .az_valid_i           (core_az_valid_i),
    .mode_i               (core_mode_i),
    .m1_mask_i            (core_m1_mask_i),
    .m2_mask_i            (core_m2_mask_i),
    .az_strobe_i          (core_az_strobe_i),
    .az_timeout_i         (core_az_timeout_i),
    .decision_valid_o     (core_decision_valid_o),
    .accept_o             (core_accept_o),
    .veto_o               (core_veto_o),
    .decision_m1_o        (core_decision_m1_o),
    .decision_m2_o        (core_decision_m2_o),
    .az_stale_o           (core_az_stale_o),
    .delay_out_of_contract_o (core_delay_out_of_contract_o),
    .az_age_o             (core_az_age_o),
    .m1_l1_taken_o        (core_m1_l1_taken_o),
    .m2_l1_taken_o        (core_m2_l1_taken_o)
  );
`undef TOPO_CORE_PREFIXED
`else
  topo_veto_core_100mhz u_core (
    .clk_i                (clk_i),
    .rst_i                (rst_i),
    .m1_l1_i              (m1_l1_i),
    .m1_mc_i              (m1_mc_i),
    .m1_delay_i           (m1_delay_i),
    .m2_l1_i              (m2_l1_i),
    .m2_mc_i              (m2_mc_i),
    .m2_delay_i           (m2_delay_i),
    .az_turn_i            (az_turn_i),
    .az_valid_i           (az_valid_i),
    .mode_i               (mode_i),
    .m1_mask_i            (m1_mask_i),
    .m2_mask_i            (m2_mask_i),
    .az_strobe_i          (az_strobe_i),
    .az_timeout_i         (az_timeout_i),
    .decision_valid_o     (decision_valid_o),
    .accept_o             (accept_o),
    .veto_o               (veto_o),
    .decision_m1_o        (decision_m1_o),
    .decision_m2_o        (decision_m2_o),
    .az_stale_o           (az_stale_o),
    .delay_out_of_contract_o (delay_out_of_contract_o),
    .az_age_o             (az_age_o),
    .m1_l1_taken_o        (m1_l1_taken_o),
    .m2_l1_taken_o        (m2_l1_taken_o)
  );
`endif
