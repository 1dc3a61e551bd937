// The Topo-trigger veto kernel: the synthesizable description of the board's logic, one step()
// per clock. Written once over a bit-vector type B (bits<W> natively, sym<W> to record the
// netlist that becomes rtl/), configured by a BoardConfig (config.hpp). sim/TIMING.md is the
// contract it implements; the golden reference in sim/ref/ implements the same contract
// independently, and the co-simulation holds the two together on every cycle.
//
// Rules for this file: fixed widths, no heap, no floating point, no recursion, loops with
// compile-time bounds, no branching on signal values (mux() instead; when() is the one
// exception, for registers with an enable), all state in State.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>

#include "topo/board_interface.hpp"
#include "topo_hls/bits.hpp"
#include "topo_hls/config.hpp"
#include "topo_hls/ram.hpp"
#include "topo_hls/rom.hpp"
#include "topo_hls/rom_data.hpp"  // generated from tables/ at build time

namespace topo::hls {

inline constexpr int mc_lines = 19;                        // macrocells per camera
inline constexpr int row_bits = bits_for(mc_lines - 1);    // ROM row index: 5 bits
inline constexpr int table_bits = bits_for(rom::n_tables - 1);
inline constexpr int rom_addr_bits = table_bits + row_bits;

// ROM word for address {table, row}: the MAGIC-II macrocells accepted with MAGIC-I macrocell
// `row` in selection table `table` (0..n_az_bins-1 the Az bins, rom::ring_table the ring).
constexpr std::uint64_t selection_word(int address) {
  const int table = address >> row_bits;
  const int row = address & ((1 << row_bits) - 1);
  if (table >= rom::n_tables || row >= mc_lines) return 0;
  return rom::rows[table][row];
}

template <int Depth>
constexpr std::array<std::uint64_t, Depth> selection_words() {
  std::array<std::uint64_t, Depth> words{};
  for (int a = 0; a < Depth; ++a) words[a] = selection_word(a);
  return words;
}

inline constexpr auto selection_rom_words = selection_words<(1 << rom_addr_bits)>();

inline std::string selection_word_label(int address) {
  const int table = address >> row_bits;
  const int row = address & ((1 << row_bits) - 1);
  if (table >= rom::n_tables || row >= mc_lines) return std::string();
  std::string label = std::string(rom::table_labels[table]) + ", M1 " + std::to_string(row) + ":";
  for (int m2 = 0; m2 < mc_lines; ++m2)
    if ((rom::rows[table][row] >> m2) & 1) label += " " + std::to_string(m2);
  return label;
}

// How the generator writes a register: with or without the synchronous reset, and whether
// synthesis must keep it apart from registers with the same next state.
struct RegKind {
  bool reset;  // set to reset_value by rst_i (state); false: a pure pipeline stage, guarded by a
               // valid bit
  bool keep;   // a replica that spreads a high fan-out: not to be merged with its twins
  std::uint64_t reset_value = 0;  // the value rst_i loads
};
inline constexpr RegKind state_reg{true, false};
inline constexpr RegKind pipe_reg{false, false};
inline constexpr RegKind copy_reg{true, true};

inline constexpr Rom<rom_addr_bits, mc_lines> selection_rom{
    "selection_rom", "selection tables: word {table, M1 macrocell} = accepted M2 macrocells",
    selection_rom_words.data(), &selection_word_label};

template <class Cfg, template <int> class B>
struct VetoKernel {
  static constexpr int line_bits = mc_lines + 1;  // {mc[18:0], l1} of one telescope, one sample
  // Both samples of a cycle, {fall, rise}: the trigger lines are sampled on both clock edges.
  static constexpr int pair_bits = 2 * line_bits;
  static constexpr int az_bits = Cfg::az_bits;
  // The delay line is a memory of one word per step, addressed by the step its samples leave
  // (mod its depth); delays 0 to 3 come from registers, with no memory access (delay_step).
  static constexpr int slot_bits = Cfg::delay_bits;
  static constexpr int slots = 1 << slot_bits;
  static constexpr int near_delays = 4;  // delays 0 to 3 come from registers
  static constexpr int sel_bits = Cfg::max_delay_cycles + 1;  // one-hot delay 0..max
  // Words in the memory by the steps they leave in, 2 to max - 1 steps on (written_bits).
  static constexpr int written_bits = Cfg::max_delay_cycles - 2;
  static_assert(Cfg::max_delay_cycles > near_delays && Cfg::max_delay_cycles <= slots + 2,
                "a word written for d >= 4 steps ahead is read 3 steps before it leaves, and no "
                "slot is read between");
  // The capture window as one-hot shifts, after an edge in the rising-edge sample (it ends
  // window_cycles - 1 steps after the edge step) and in the falling-edge sample (one step later).
  // (The completion itself is a register, `done`, so the rising-edge shift stops one short.)
  static constexpr int win_bits = Cfg::window_cycles > 2 ? Cfg::window_cycles - 2 : 1;
  static constexpr int win_fall_bits = Cfg::window_cycles;
  static constexpr int table_sel_bits = rom::n_tables - 1;    // one-hot of tables 1..n-1
  static constexpr int age_chunks = Cfg::az_age_bits / 2;     // 2-bit chunks of the Az age
  static constexpr bool native = std::is_same_v<B<1>, bits<1>>;  // run natively, not recorded
  // The ports' widths come from the list (topo/board_interface.def); the logic's from Cfg.
  static_assert(BoardPortBits::delay == Cfg::delay_bits && BoardPortBits::az == az_bits &&
                    BoardPortBits::az_age == Cfg::az_age_bits && BoardPortBits::mc == mc_lines &&
                    BoardPortBits::l1 + BoardPortBits::mc_pair == pair_bits,
                "the ports and the logic agree on the widths");

  // One telescope's trigger lines, as the capture logic takes them (from Inputs).
  // The trigger lines come from the board's DDR input registers (TIMING.md, "Inputs"): two
  // samples of the last cycle, bit 0 (l1) or bits 0..18 (mc) at its rising clock edge, bit 1 or
  // bits 19..37 half a period later, at the falling edge.
  struct TelescopeInputs {
    B<BoardPortBits::l1> l1;       // L1 trigger line: {fall, rise} samples
    B<BoardPortBits::mc_pair> mc;  // macrocell lines: {fall[18:0], rise[18:0]} samples
  };

  // The core's input ports, from their one list (topo/board_interface.def), in port order:
  // <tel>_l1, <tel>_mc, the slow-control fields by their port names.
  struct Inputs {
#define TOPO_LINES(tel, kind, width, doc) B<width> tel##_##kind;
#define TOPO_CONTROL(port, field, type, width, format, doc) B<width> port;
#define TOPO_PULSE TOPO_CONTROL
#include "topo/board_interface.def"

    TelescopeInputs m1_lines() const { return {m1_l1, m1_mc}; }
    TelescopeInputs m2_lines() const { return {m2_l1, m2_mc}; }

    template <class F>
    void visit(F&& f) {
#define TOPO_LINES(tel, kind, width, doc) f(#tel "_" #kind, tel##_##kind, doc);
#define TOPO_CONTROL(port, field, type, width, format, doc) f(#port, port, doc);
#define TOPO_PULSE TOPO_CONTROL
#include "topo/board_interface.def"
    }
  };

  // The registers of one telescope's input and capture logic.
  struct TelescopeState {
    std::array<B<pair_bits>, Cfg::core_sync_stages> sync;  // synchronizer after the DDR register
    Ram<B, slot_bits, pair_bits> delay_mem;                 // delay line, by leaving step
    B<slot_bits> slot;                                     // this step, mod slots
    B<slot_bits> read_slot;                                // three steps on, mod slots
    B<pair_bits> read_word;                                // memory word for 2 steps on
    B<written_bits> written;                               // bit i: a word for i + 2 steps on
    B<pair_bits> mem_word;                                 // memory word for the next step, or 0
    B<pair_bits> late_word;                                // delay 2 or 3 sample: next step
    B<1> late_valid;                                       // ... there is one
    B<pair_bits> sync_prev;                                // the last step's synchronizer
    B<1> late3;                                            // ... came with delay 3
    B<pair_bits> out;                                      // the line's output next step
    B<pair_bits - 1> lines;                                // line register (line_stages == 1)
    B<2> starts;                                           // captures starting {fall, rise}
    B<1> l1_prev;                                          // L1 of the previous sample
    B<1> edge_fall;                                        // the latest edge: falling-edge sample
    B<1> busy;                                             // a capture started < B steps ago
    B<Cfg::busy_bits> busy_left;                           // busy steps left after the next
    B<1> busy_ending;                                      // the last busy step
    B<1> free_rise;                                        // not busy in either sample
    B<1> free_fall;                                        // not busy in the falling-edge sample
    B<1> blocked_rise;                                     // busy in either sample but for a
                                                           // capture starting now (L = 1)
    B<1> blocked_fall;                                     // ... in the falling-edge sample
    B<1> in_time;                                          // the capture may still pair
    B<1> in_time_tail;                                     // ... with a falling-edge partner only
    B<win_bits> window;                                    // window steps, one-hot shift
    B<1> done;                                             // a capture completes (window >= 2)
    B<win_fall_bits> window_fall;                          // ... after a falling-edge sample
    B<mc_lines> acc_rise;                                  // rising-edge samples OR-ed so far
    B<mc_lines> acc_fall;                                  // falling-edge samples OR-ed so far
    B<1> pend_valid;                                       // a completed capture waits
    B<1> pend_tail;                                        // ... for a falling-edge partner only
    B<mc_lines> pend_pattern;                              // its pattern

    template <class F>
    void visit_memories(const std::string& t, F&& f) {
      f(t + "_delay_mem", delay_mem,
        "delay line: {fall, rise} x {mc, l1} samples, by the cycle they leave (mod depth)");
    }

    template <class F>
    void visit(const std::string& t, F&& f) {
      for (int i = 0; i < Cfg::core_sync_stages; ++i)
        f(t + "_sync" + std::to_string(i), sync[i],
          "synchronizer after the DDR input register, {fall, rise} x {mc, l1}", state_reg);
      f(t + "_slot", slot, "delay line: this cycle, mod its depth", state_reg);
      f(t + "_read_slot", read_slot, "delay line: three cycles on, mod its depth",
        RegKind{true, false, 3});
      // No reset: with a reset the memory's read port would need reset logic; the word counts
      // only with read_valid.
      f(t + "_read_word", read_word, "delay line word leaving in two cycles (the memory's read)",
        pipe_reg);
      f(t + "_written", written,
        "bit i: the memory holds a word leaving in i + 2 cycles (bit 0: read_word's)", state_reg);
      f(t + "_mem_word", mem_word, "memory word leaving next cycle, 0 if none was written",
        state_reg);
      f(t + "_late_word", late_word, "sample leaving next cycle after a delay of 2 or 3",
        pipe_reg);
      f(t + "_late_valid", late_valid, "late_word holds a sample", state_reg);
      f(t + "_sync_prev", sync_prev, "synchronizer output of last cycle", pipe_reg);
      f(t + "_late3", late3, "sync_prev came with delay 3", state_reg);
      f(t + "_out", out, "delay line output of next cycle (delays 1 to max)", state_reg);
      if (Cfg::line_stages == 1) {
        f(t + "_lines", lines, "delayed, masked lines but the rising-edge L1 (line register)",
          state_reg);
        f(t + "_starts", starts, "captures starting in this cycle's samples {fall, rise}",
          state_reg);
        f(t + "_blocked_rise", blocked_rise,
          "busy in this cycle after an earlier capture (no edge starts)", state_reg);
        f(t + "_blocked_fall", blocked_fall,
          "busy in this cycle's falling-edge sample after an earlier capture", state_reg);
      } else {
        f(t + "_l1_prev", l1_prev, "delayed L1 of the previous sample (edge detect)", state_reg);
        f(t + "_free_rise", free_rise, "not busy in this cycle (an edge in either sample starts)",
          RegKind{true, false, 1});
        f(t + "_free_fall", free_fall, "not busy in this cycle's falling-edge sample",
          RegKind{true, false, 1});
      }
      f(t + "_edge_fall", edge_fall, "the latest capture's edge was a falling-edge sample",
        state_reg);
      f(t + "_busy", busy, "busy after an accepted L1 edge", state_reg);
      f(t + "_busy_left", busy_left, "busy cycles left after the next one", pipe_reg);
      f(t + "_busy_ending", busy_ending, "this is the last busy cycle", state_reg);
      f(t + "_in_time", in_time, "the latest capture may still pair next cycle", state_reg);
      f(t + "_in_time_tail", in_time_tail,
        "the latest capture may pair next cycle with a falling-edge partner only", state_reg);
      if (Cfg::window_cycles > 2)
        f(t + "_window", window, "capture window after a rising-edge sample, one-hot",
          state_reg);
      if (Cfg::window_cycles > 1)
        f(t + "_done", done, "a capture completes in this cycle", state_reg);
      f(t + "_window_fall", window_fall, "capture window after a falling-edge sample, one-hot",
        state_reg);
      f(t + "_acc_rise", acc_rise, "rising-edge macrocell samples OR-ed so far", pipe_reg);
      f(t + "_acc_fall", acc_fall, "falling-edge macrocell samples OR-ed so far", pipe_reg);
      f(t + "_pend_valid", pend_valid, "a completed capture waits for a partner", state_reg);
      f(t + "_pend_tail", pend_tail, "it waits for a falling-edge partner only", state_reg);
      f(t + "_pend_pattern", pend_pattern, "pattern of the waiting capture", pipe_reg);
    }
  };

  // The slow-control inputs, registered once: the logic uses the controls presented one step
  // earlier (TIMING.md), so that nothing but a register hangs off the input pins.
  struct Controls {
    B<Cfg::delay_bits> m1_delay;     // MAGIC-I input delay
    B<Cfg::delay_bits> m2_delay;     // MAGIC-II input delay
    B<sel_bits> m1_delay_sel;        // ... one-hot
    B<sel_bits> m2_delay_sel;        // MAGIC-II's
    B<1> m1_far;                     // MAGIC-I input delay 4 or more: from the memory
    B<1> m2_far;                     // MAGIC-II's
    std::array<B<8>, 2> az_hi;       // pointing Az, high byte, one copy per compare (fan-out)
    B<8> az_lo;                      // pointing Az, low byte
    B<1> az_valid;                   // Az is current
    B<2> mode;                       // ModeCode
    B<mc_lines> m1_mask;             // MAGIC-I macrocells left out
    B<mc_lines> m2_mask;             // MAGIC-II macrocells left out
    B<1> az_strobe;                  // the Az was written
    B<Cfg::az_age_bits> az_timeout;  // Az age limit, ms

    template <class F>
    void visit(F&& f) {
      // No reset: in the step after a reset the synchronizer and the delay line hold only
      // zeros, so whatever delay is in force then inserts and shows zeros, as delay 0 would
      // (TIMING.md step 1). A reset would have synthesis fold the decoder into the flip-flops'
      // reset pins, behind the reset's long net.
      f("ctrl_m1_delay", m1_delay, "MAGIC-I input delay, previous cycle", pipe_reg);
      f("ctrl_m2_delay", m2_delay, "MAGIC-II input delay, previous cycle", pipe_reg);
      f("ctrl_m1_delay_sel", m1_delay_sel, "MAGIC-I input delay (one-hot), previous cycle",
        pipe_reg);
      f("ctrl_m2_delay_sel", m2_delay_sel, "MAGIC-II input delay (one-hot), previous cycle",
        pipe_reg);
      // Its own flip-flop, so that the memory's write enable comes straight from a register.
      f("ctrl_m1_far", m1_far, "MAGIC-I input delay 4 or more, previous cycle", pipe_reg);
      f("ctrl_m2_far", m2_far, "MAGIC-II input delay 4 or more, previous cycle", pipe_reg);
      for (int i = 0; i < 2; ++i)
        f("ctrl_az_hi" + std::to_string(i), az_hi[i],
          "pointing Az of the previous cycle, high byte, copy " + std::to_string(i), copy_reg);
      f("ctrl_az_lo", az_lo, "pointing Az of the previous cycle, low byte", state_reg);
      f("ctrl_az_valid", az_valid, "Az valid flag of the previous cycle", state_reg);
      f("ctrl_mode", mode, "mode of the previous cycle", state_reg);
      f("ctrl_m1_mask", m1_mask, "MAGIC-I macrocell mask of the previous cycle", state_reg);
      f("ctrl_m2_mask", m2_mask, "MAGIC-II macrocell mask of the previous cycle", state_reg);
      f("ctrl_az_strobe", az_strobe, "Az write strobe of the previous cycle", state_reg);
      f("ctrl_az_timeout", az_timeout, "Az age limit of the previous cycle, ms", state_reg);
    }
  };

  // The decision's slow control in register stages after Controls (TIMING.md step 2): the Az
  // against every bin edge, the whole compare, the bin one-hot, the table index, the table
  // rows. The flag that the controls let the tables decide travels beside them, so that both
  // apply from the same step; it is 0 after a reset, so the board fails open until controls
  // have come through.
  //
  // Stages 1 and 2, loaded every step: the Az against every bin edge (byte by byte, then whole)
  // and the mode's verdicts.
  struct TableCompare {
    B<rom::n_az_bins> hi_above;                // Az high byte above each edge's
    B<rom::n_az_bins> hi_equal;                // Az high byte equal to each edge's
    B<rom::n_az_bins> lo_at_least;             // Az low byte at or above each edge's
    B<rom::n_az_bins> az_ge;                   // Az >= each bin's lower edge (stage 2)
    B<1> decides;                              // the tables decide: mode 0/1 and Az valid
    B<1> ring;                                 // ring selection

    template <class F>
    void visit(F&& f) {
      f("tc_hi_above", hi_above, "Az high byte above each bin edge's", state_reg);
      f("tc_hi_equal", hi_equal, "Az high byte equal to each bin edge's", state_reg);
      f("tc_lo_at_least", lo_at_least, "Az low byte at or above each bin edge's", state_reg);
      f("tc_az_ge", az_ge, "Az at or above each bin's lower edge", state_reg);
      f("tc_decides1", decides, "controls let the tables decide (mode 0/1, Az valid), stage 1",
        state_reg);
      f("tc_ring1", ring, "ring selection, stage 1", state_reg);
    }
  };

  // Stages 3 to 5, the table: registers with an enable. They load only while TableRefresh says
  // that the controls changed a few steps ago, and hold otherwise, so that a simulator does no
  // work for slow control that has not changed. The outcome is that of loading every step:
  // while the enable is low, each stage's input equals what the stage holds. No reset: they
  // count only once `decides` (TableFlags, loaded every step) has come through beside them;
  // after a reset they load as after a change.
  struct TableControl {
    B<table_sel_bits> table_sel;               // the table, one-hot (bit t - 1: table t)
    B<table_bits> table;                       // selection table (Az bin or ring)
    std::array<B<mc_lines>, mc_lines> rows;    // its rows: accepted M2 cells per M1 cell

    template <class F>
    void visit(F&& f) {
      f("tc_table_sel", table_sel, "selection table, one-hot (bit t - 1: table t; none: 0)",
        pipe_reg);
      f("tc_table", table, "selection table in use (Az bin or ring)", pipe_reg);
      for (int i = 0; i < mc_lines; ++i)
        f("tc_row" + std::to_string(i), rows[i],
          "MAGIC-II cells accepted with MAGIC-I cell " + std::to_string(i), pipe_reg);
    }
  };
  static constexpr int gated_stages = 3;  // TableControl: stages 3 to 5
  static_assert(Cfg::table_control_stages == 3 + gated_stages,
                "the table control: Controls, TableCompare's two stages, the gated stages");

  // The flags beside stages 2 to 5, loaded every step: the tables decide, the ring is selected.
  struct TableFlags {
    std::array<B<1>, 1 + gated_stages> decides;  // the tables decide, stages 2 to 5
    B<1> ring;                                   // ring selection, stage 2

    template <class F>
    void visit(F&& f) {
      for (int i = 0; i < 1 + gated_stages; ++i)
        f("tc_decides" + std::to_string(i + 2), decides[i],
          "controls let the tables decide (mode 0/1, Az valid), stage " + std::to_string(i + 2),
          state_reg);
      f("tc_ring2", ring, "ring selection, stage 2", state_reg);
    }
  };

  // When the gated stages load. A change of the Az, its valid flag or the mode is seen as a
  // difference between the inputs and Controls (`changed`, in three parts, then `seen`); the
  // stages then load for gated_stages steps and one more as a margin (`recent` remembers the
  // change, `later` is the enable). Each flag is one LUT from registers. A reset sets them all,
  // as if every control had just changed: the compare stages then start from the reset value
  // of Controls, and the gated stages load until that has come through.
  struct TableRefresh {
    B<3> changed;                // the Az low byte, its high byte, or the mode and Az valid
    B<1> seen;                   // some part changed
    B<gated_stages> recent;      // `seen` 1 .. gated_stages steps ago, one bit each
    B<1> later;                  // the gated stages load this step

    template <class F>
    void visit(F&& f) {
      f("tc_changed", changed, "Az low byte, high byte, mode or Az valid changed",
        RegKind{true, false, 7});
      f("tc_seen", seen, "the decision's controls changed", RegKind{true, false, 1});
      f("tc_recent", recent,
        "tc_seen of 1 .. " + std::to_string(gated_stages) + " steps ago, one bit each",
        RegKind{true, false, (std::uint64_t{1} << gated_stages) - 1});
      f("tc_later", later, "table control stages 3 to 5 load this step",
        RegKind{true, false, 1});
    }
  };

  // First decision stage: the MAGIC-II cells the MAGIC-I pattern accepts.
  struct StageA {
    B<1> valid;              // a pair is in this stage
    B<mc_lines> accepted;    // OR of the table rows of the fired MAGIC-I cells
    B<mc_lines> m1;          // the pair's MAGIC-I pattern
    B<mc_lines> m2;          // the pair's MAGIC-II pattern
    B<2> m1_any;             // the MAGIC-I pattern is not empty, in two parts
    B<2> m2_any;             // the MAGIC-II pattern is not empty, in two parts
    B<1> open;               // the controls fail open

    template <class F>
    void visit(F&& f) {
      f("a_valid", valid, "decision stage A holds a pair", state_reg);
      f("a_accepted", accepted, "MAGIC-II cells accepted by the MAGIC-I pattern", pipe_reg);
      f("a_m1", m1, "MAGIC-I pattern of the pair in stage A", pipe_reg);
      f("a_m2", m2, "MAGIC-II pattern of the pair in stage A", pipe_reg);
      f("a_m1_any", m1_any, "MAGIC-I pattern not empty (two partial ORs)", pipe_reg);
      f("a_m2_any", m2_any, "MAGIC-II pattern not empty (two partial ORs)", pipe_reg);
      f("a_open", open, "fail open by slow control or a stale Az", pipe_reg);
    }
  };

  // Second decision stage: the accepted cells met with the MAGIC-II pattern, in three parts.
  struct StageB {
    B<1> valid;              // a pair is in this stage
    B<3> hit;                // some selected pair fired, per group of MAGIC-II cells
    B<1> judged;             // the tables decide (not fail open, both patterns non-empty)
    B<mc_lines> m1;          // the pair's MAGIC-I pattern
    B<mc_lines> m2;          // the pair's MAGIC-II pattern

    template <class F>
    void visit(F&& f) {
      f("b_valid", valid, "decision stage B holds a pair", state_reg);
      f("b_hit", hit, "a selected pair fired, per group of MAGIC-II cells", pipe_reg);
      // Reset: it gates the veto, which must not rise from a pair of before a reset.
      f("b_judged", judged, "the tables decide the pair (no fail open)", state_reg);
      f("b_m1", m1, "MAGIC-I pattern of the pair in stage B", pipe_reg);
      f("b_m2", m2, "MAGIC-II pattern of the pair in stage B", pipe_reg);
    }
  };

  struct State {
    Controls ctrl;                     // slow control, registered
    TableCompare tcmp;                 // the decision's slow control, stages 1 and 2
    TableControl tc;                   // ... stages 3 to 5, with an enable
    TableFlags tflags;                 // ... the flags beside stages 2 to 5
    TableRefresh refresh;              // ... their enable
    TelescopeState m1;                 // MAGIC-I
    TelescopeState m2;                 // MAGIC-II
    B<1> pair_valid;                   // a pair formed in the previous cycle
    B<mc_lines> pair_m1;               // its MAGIC-I pattern
    B<mc_lines> pair_m2;               // its MAGIC-II pattern
    StageA a;                          // decision stage A (decision_stages == 3)
    StageB b;                          // decision stage B (decision_stages >= 2)
    B<1> dec_valid;                    // decision output register
    B<1> dec_accept;                   // verdict output register
    B<mc_lines> dec_m1;                // decided MAGIC-I pattern
    B<mc_lines> dec_m2;                // decided MAGIC-II pattern
    B<1> veto;                         // veto line register
    B<Cfg::hold_bits> veto_left;       // veto cycles left after the next one
    B<1> veto_ending;                  // the veto line falls after this cycle
    B<Cfg::tick_lo_bits> tick_lo;      // cycles into the millisecond, low part
    B<Cfg::tick_hi_bits> tick_hi;      // wraps of tick_lo in the millisecond
    B<Cfg::tick_hi_bits> tick_hi_next; // tick_hi + 1, registered
    B<1> tick_hi_last;                 // tick_hi at its last value
    B<1> tick;                         // the last cycle of a millisecond
    B<Cfg::az_age_bits> az_age;        // ms since the last Az write, saturating
    B<1> az_strobe_prev;               // the Az write strobe in force one step earlier
    B<Cfg::az_age_bits> age_inc;       // az_age + 1, registered
    B<Cfg::az_age_bits> age_next;      // the age after the next tick, registered
    B<1> age_at_max;                   // az_age at its maximum, registered
    B<1> age_full;                     // ... and not just written, registered
    B<age_chunks> age_gt;              // per 2-bit chunk: age above the limit
    B<age_chunks> age_eq;              // per 2-bit chunk: age equal to the limit
    B<1> age_ge_lo;                    // low half of the age at or above the limit's
    B<1> age_gt_hi;                    // high half of the age above the limit's
    B<1> age_eq_hi;                    // high half of the age equal to the limit's
    B<1> limit_set;                    // a non-zero limit is set
    B<1> limit_set_prev;               // ... one step earlier, beside the halves' compares
    B<1> az_stale;                     // the Az is older than its limit: fail open

    template <class F>
    void visit_memories(F&& f) {
      m1.visit_memories("m1", f);
      m2.visit_memories("m2", f);
    }

    template <class F>
    void visit(F&& f) {
      ctrl.visit(f);
      tcmp.visit(f);
      tc.visit(f);
      tflags.visit(f);
      refresh.visit(f);
      m1.visit("m1", f);
      m2.visit("m2", f);
      f("pair_valid", pair_valid, "a pair of captures formed last cycle", state_reg);
      // Kept apart from the pending patterns, which load the same way: these sit by the
      // decision's row OR, those by the pairing.
      f("pair_m1", pair_m1, "MAGIC-I pattern of the pair", RegKind{false, true});
      f("pair_m2", pair_m2, "MAGIC-II pattern of the pair", RegKind{false, true});
      if (Cfg::decision_stages >= 3) a.visit(f);
      if (Cfg::decision_stages >= 2) b.visit(f);
      f("dec_valid", dec_valid, "decision output", state_reg);
      f("dec_accept", dec_accept, "verdict output", state_reg);
      f("dec_m1", dec_m1, "decided MAGIC-I pattern", state_reg);
      f("dec_m2", dec_m2, "decided MAGIC-II pattern", state_reg);
      f("veto", veto, "veto line to the prescaler", state_reg);
      f("veto_left", veto_left, "veto cycles left after the next one", pipe_reg);
      f("veto_ending", veto_ending, "the veto line falls after this cycle", state_reg);
      f("tick_lo", tick_lo, "cycles into the millisecond of Az age, low bits", state_reg);
      f("tick_hi", tick_hi, "wraps of tick_lo in the millisecond", state_reg);
      f("tick_hi_next", tick_hi_next, "wraps of tick_lo plus one, for the next wrap", pipe_reg);
      f("tick_hi_last", tick_hi_last, "tick_hi at its last value", state_reg);
      f("tick", tick, "last cycle of a millisecond of Az age", state_reg);
      f("az_age", az_age, "ms since the last Az write (saturating)", state_reg);
      f("az_strobe_prev", az_strobe_prev, "Az write strobe in force one step earlier", state_reg);
      f("age_inc", age_inc, "Az age plus one", pipe_reg);
      f("age_next", age_next, "Az age after the next tick (1 after a write)", pipe_reg);
      f("age_at_max", age_at_max, "Az age at its maximum", pipe_reg);
      f("age_full", age_full, "Az age at its maximum and not just written", pipe_reg);
      f("age_gt", age_gt, "per 2-bit chunk: Az age above its limit", state_reg);
      f("age_eq", age_eq, "per 2-bit chunk: Az age equal to its limit", state_reg);
      f("age_ge_lo", age_ge_lo, "low byte of the Az age at or above the limit's", state_reg);
      f("age_gt_hi", age_gt_hi, "high byte of the Az age above the limit's", state_reg);
      f("age_eq_hi", age_eq_hi, "high byte of the Az age equal to the limit's", state_reg);
      f("limit_set", limit_set, "a non-zero Az age limit is set", state_reg);
      f("limit_set_prev", limit_set_prev, "a non-zero limit was set one step earlier", state_reg);
      f("az_stale", az_stale, "Az older than its limit: decisions fail open", state_reg);
    }
  };

  static_assert(Cfg::decision_stages >= 1 && Cfg::decision_stages <= 3,
                "the decision has three parts: one to three register stages");
  static_assert(Cfg::line_stages == 0 || Cfg::line_stages == 1, "at most one line register");

  // The core's output ports, from their one list (topo/board_interface.def), in port order.
  struct Outputs {
#define TOPO_OUTPUT(port, type, width, format, doc) B<width> port;
#include "topo/board_interface.def"

    template <class F>
    void visit(F&& f) {
#define TOPO_OUTPUT(port, type, width, format, doc) f(#port, port, doc);
#include "topo/board_interface.def"
    }
  };

  static Outputs outputs(const State& q) {
    Outputs o;
    o.decision_valid = q.dec_valid;
    o.accept = q.dec_accept;
    o.veto = q.veto;
    o.decision_m1 = q.dec_m1;
    o.decision_m2 = q.dec_m2;
    o.az_stale = q.az_stale;
    return o;
  }

  // Names of one telescope's labelled wires in the generated Verilog.
  struct Labels {
    const char* lines;
    const char* start;
    const char* pattern;
    const char* waits;
    const char* keeps;
    const char* rise_done;
  };
  static constexpr Labels m1_labels{"m1_lines_used", "m1_start", "m1_pattern", "m1_waits",
                                    "m1_keeps", "m1_rise_done"};
  static constexpr Labels m2_labels{"m2_lines_used", "m2_start", "m2_pattern", "m2_waits",
                                    "m2_keeps", "m2_rise_done"};

  // What one telescope's capture logic produces in a cycle.
  struct Capture {
    B<1> done;              // a capture completes this cycle
    B<mc_lines> pattern;    // its pattern
    B<1> fall;              // its edge was a falling-edge sample
  };

  // The next state d from the state q and the inputs of this cycle.
  static void step(const State& q, const Inputs& in, State& d) {
    register_controls(in, d.ctrl);
    if constexpr (Cfg::table_control_enable && native) {
      // Natively the compare stages are skipped too while their controls have not changed (they
      // would load what they hold: Controls the same this step and the last). The hardware loads
      // them every step; KernelTableEnable compares every register with a kernel that does.
      const B<1> fresh = any(q.refresh.changed) | q.refresh.seen | q.refresh.later;
      when(fresh, q.tcmp, d.tcmp, [&] { table_compare_step(q, d.tcmp); });
    } else {
      table_compare_step(q, d.tcmp);
    }
    table_refresh_step(q, in, d.refresh);
    table_flags_step(q, d.tflags);
    if constexpr (Cfg::table_control_enable)
      when(q.refresh.later, q.tc, d.tc, [&] { table_control_step(q, d.tc); });
    else
      table_control_step(q, d.tc);
    const Capture c1 =
        telescope_step(q.m1, in.m1_lines(), q.ctrl.m1_delay, q.ctrl.m1_delay_sel, q.ctrl.m1_far,
                       q.ctrl.m1_mask, m1_labels, d.m1);
    const Capture c2 =
        telescope_step(q.m2, in.m2_lines(), q.ctrl.m2_delay, q.ctrl.m2_delay_sel, q.ctrl.m2_far,
                       q.ctrl.m2_mask, m2_labels, d.m2);
    pairing_step(q, c1, c2, d);
    decision_step(q, d);
    az_age_step(q, d);
  }

  // The registers after a reset: every reset value (pipeline stages without a reset read 0).
  static State reset_state() {
    State s{};
    s.visit([](const std::string&, auto& reg, const std::string&, RegKind kind) {
      reg = std::decay_t<decltype(reg)>(kind.reset ? kind.reset_value : 0);
    });
    return s;
  }

 private:
  template <int W>
  static B<W> k(std::uint64_t value) {
    return B<W>(value);
  }

  // One-hot code of the delay: bit i set when the delay is i cycles, one compare per bit.
  // (Written as a shift, 1 << delay, synthesis made each bit a flip-flop with a constant input
  // and the decoder its set/reset pin: an SR path of 5 ns from the board's delay register.)
  static B<sel_bits> one_hot_delay(const B<Cfg::delay_bits>& delay) {
    std::array<B<1>, sel_bits> is{};
    for (int i = 0; i < sel_bits; ++i) is[i] = delay == k<Cfg::delay_bits>(i);
    return pack<sel_bits>(is.data());
  }

  // Single bits into a vector, b[0] the lowest.
  template <int N>
  static B<N> pack(const B<1>* b) {
    if constexpr (N == 1)
      return b[0];
    else
      return concat(pack<N - 1>(b + 1), b[0]);
  }
  static B<1> far_delay(const B<Cfg::delay_bits>& delay) {
    return ~(delay < k<Cfg::delay_bits>(near_delays));
  }

  static void register_controls(const Inputs& in, Controls& d) {
    d.m1_delay = in.m1_delay;
    d.m2_delay = in.m2_delay;
    d.m1_delay_sel = one_hot_delay(in.m1_delay);
    d.m2_delay_sel = one_hot_delay(in.m2_delay);
    d.m1_far = far_delay(in.m1_delay);
    d.m2_far = far_delay(in.m2_delay);
    static_assert(az_bits == 16, "the Az compare is split into two bytes");
    for (auto& copy : d.az_hi) copy = slice<8>(in.az_turn, 8);
    d.az_lo = slice<8>(in.az_turn, 0);
    d.az_valid = in.az_valid;
    d.mode = in.mode;
    d.m1_mask = in.m1_mask;
    d.m2_mask = in.m2_mask;
    d.az_strobe = in.az_strobe;
    d.az_timeout = in.az_timeout;
  }

  // The Az's bin, in stages: compare with every lower edge (ascending), the bin as one-hot
  // (an Az below the first edge is in the bin through North), then the table index and rows.
  static void table_compare_step(const State& q, TableCompare& d) {
    const Controls& ctrl = q.ctrl;
    // Az >= edge, byte by byte: high byte above, or equal with the low byte at least as high.
    const B<8>& az_hi_a = ctrl.az_hi[0];
    const B<8>& az_hi_b = ctrl.az_hi[1];
    const B<8>& az_lo = ctrl.az_lo;
    B<rom::n_az_bins> hi_above = k<rom::n_az_bins>(0);
    B<rom::n_az_bins> hi_equal = k<rom::n_az_bins>(0);
    B<rom::n_az_bins> lo_at_least = k<rom::n_az_bins>(0);
    for (int i = 0; i < rom::n_az_bins; ++i) {
      const std::uint64_t edge = rom::az_threshold[i];
      hi_above = hi_above | shifted(above_constant(az_hi_a, edge >> 8, false), i);
      hi_equal = hi_equal | shifted(az_hi_b == k<8>(edge >> 8), i);
      lo_at_least = lo_at_least | shifted(above_constant(az_lo, edge & 0xff, true), i);
    }
    d.hi_above = hi_above;
    d.hi_equal = hi_equal;
    d.lo_at_least = lo_at_least;
    d.az_ge = q.tcmp.hi_above | (q.tcmp.hi_equal & q.tcmp.lo_at_least);
    const B<1> ring = ctrl.mode == k<2>(static_cast<unsigned>(ModeCode::ring));
    const B<1> tables = ctrl.mode == k<2>(static_cast<unsigned>(ModeCode::az_tables));
    d.decides = (ring | tables) & ctrl.az_valid;
    d.ring = ring;
  }

  static void table_control_step(const State& q, TableControl& d) {
    const B<rom::n_az_bins>& az_ge = q.tcmp.az_ge;
    // The table one-hot: the ring, or the Az's bin (between two edges, or below the first: the
    // bin through North). Table 0 needs no bit of its own: it is the index with none set.
    const B<1> ring_now = q.tflags.ring;
    B<table_sel_bits> sel = table_bit(ring_now, rom::ring_table);
    sel = sel | table_bit(~bit(az_ge, 0) & ~ring_now, rom::wrap_bin);
    for (int i = 0; i < rom::n_az_bins; ++i) {
      const B<1> above = i + 1 < rom::n_az_bins ? bit(az_ge, i + 1) : k<1>(0);
      sel = sel | table_bit(bit(az_ge, i) & ~above & ~ring_now, rom::az_threshold_bin[i]);
    }
    d.table_sel = sel;
    B<table_bits> table = k<table_bits>(0);
    for (int t = 1; t < rom::n_tables; ++t)
      table = table | mux(bit(q.tc.table_sel, t - 1), k<table_bits>(t), k<table_bits>(0));
    d.table = table;
    for (int row = 0; row < mc_lines; ++row)
      d.rows[row] = rom_read(selection_rom, concat(q.tc.table, k<row_bits>(row)));
  }

  static void table_flags_step(const State& q, TableFlags& d) {
    d.decides[0] = q.tcmp.decides;
    for (std::size_t i = 1; i < d.decides.size(); ++i) d.decides[i] = q.tflags.decides[i - 1];
    d.ring = q.tcmp.ring;
  }

  // The gated stages' enable. The controls change at step i exactly when `changed` is set at
  // step i (it compares the inputs of step i - 1 with the Controls they replace); az_ge holds
  // the new compare from step i + 2, so stage s (3 .. 5) must load at step i + s - 1: `later`
  // is set at steps i + 2 .. i + gated_stages + 2.
  static void table_refresh_step(const State& q, const Inputs& in, TableRefresh& d) {
    const Controls& ctrl = q.ctrl;
    const B<1> lo_changed = slice<8>(in.az_turn, 0) != ctrl.az_lo;
    const B<1> hi_changed = slice<8>(in.az_turn, 8) != ctrl.az_hi[0];
    const B<1> mode_changed = (in.mode != ctrl.mode) | (in.az_valid != ctrl.az_valid);
    d.changed = concat(mode_changed, concat(hi_changed, lo_changed));
    d.seen = any(q.refresh.changed);
    d.recent = concat(slice<gated_stages - 1>(q.refresh.recent, 0), q.refresh.seen);
    d.later = q.refresh.seen | any(q.refresh.recent);
  }

  // Registers with an enable: the registers of d load what `update` writes into them when
  // `load` is set, and hold (d = q) otherwise. Natively the update is skipped while `load` is
  // low (the one branch on a signal in this file); recorded, every register's next state is
  // enable(load, new, q), which the Verilog writer prints inside an `if (load)`.
  template <class S, class F>
  static void when(const B<1>& load, const S& q, S& d, F&& update) {
    if constexpr (native) {
      if (load.v)
        update();
      else
        d = q;
    } else {
      update();
      d.visit([&](const std::string&, auto& reg, const std::string&, RegKind) {
        // The same member of q: at the same offset in the same type.
        using R = std::decay_t<decltype(reg)>;
        const std::ptrdiff_t at =
            reinterpret_cast<const char*>(&reg) - reinterpret_cast<const char*>(&d);
        const R& held = *reinterpret_cast<const R*>(reinterpret_cast<const char*>(&q) + at);
        reg = enable(load, reg, held);
      });
    }
  }

  // x > c (or x >= c when or_equal) for a constant c, written as gates from the top bit down
  // rather than as a subtraction: synthesis maps it to a small LUT tree instead of a carry
  // chain hanging off a register with a dozen such compares. Natively the same compare is one
  // operation (it runs every step; the lockstep run holds the two forms together).
  template <int W>
  static B<1> above_constant(const B<W>& x, std::uint64_t c, bool or_equal) {
    if constexpr (native) return B<1>(or_equal ? x.v >= c : x.v > c);
    B<1> lower = k<1>(or_equal ? 1 : 0);  // the compare of the bits below, from bit 0 up
    for (int i = 0; i < W; ++i)
      lower = ((c >> i) & 1) ? bit(x, i) & lower : bit(x, i) | lower;
    return lower;
  }

  // The OR of all terms, computed apart (OR-ed into a sum as they were computed, the native
  // build's muxes waited for each other: a chain of conditional moves that made the decision's
  // row OR a third of its step). Natively a loop; recorded, a balanced tree (the netlist, and so
  // the placement measured in rtl/synth/README.md, is that of the tree).
  template <int W, std::size_t N>
  static B<W> or_tree(std::array<B<W>, N> terms) {
    if constexpr (native) {
      B<W> all = terms[0];
      for (std::size_t i = 1; i < N; ++i) all = all | terms[i];
      return all;
    }
    for (std::size_t n = N; n > 1;) {
      const std::size_t half = n / 2;
      for (std::size_t i = 0; i < half; ++i) terms[i] = terms[2 * i] | terms[2 * i + 1];
      if (n % 2) terms[half] = terms[n - 1];
      n = half + n % 2;
    }
    return terms[0];
  }

  static B<rom::n_az_bins> shifted(const B<1>& b, int i) {
    return mux(b, k<rom::n_az_bins>(std::uint64_t{1} << i), k<rom::n_az_bins>(0));
  }
  // The one-hot bit of table t (none for table 0), set by b.
  static B<table_sel_bits> table_bit(const B<1>& b, int t) {
    if (t == 0) return k<table_sel_bits>(0);
    return mux(b, k<table_sel_bits>(std::uint64_t{1} << (t - 1)), k<table_sel_bits>(0));
  }

  // The insertion delay line (TIMING.md step 4): a step's samples leave `delay` steps later,
  // and a later sample bound for the same step replaces an earlier one; a step no sample is bound
  // for shows zeros. Delay 0 passes the synchronizer's output straight through. The rest is a
  // memory addressed by the step a word leaves, mod its depth, written with delays 4 and up,
  // read three steps ahead into a register (a block RAM's read port) and then into a flip-flop
  // beside the line's output; delays 1 to 3 come from registers. Which steps on the memory holds
  // a word for is a shift register (`written`), so the read needs no look-up by address.
  //
  // No read meets a write of its address (ram.hpp): in step n the memory is read at n + 3 and
  // written at n + d with 4 <= d <= max_delay_cycles <= slots + 2, so the slots differ.
  static B<pair_bits> delay_step(const TelescopeState& q, const B<Cfg::delay_bits>& delay,
                                 const B<sel_bits>& sel, const B<1>& far, TelescopeState& d) {
    static_assert(slot_bits == Cfg::delay_bits, "a slot is the step plus the delay");
    const B<pair_bits> z = q.sync[Cfg::core_sync_stages - 1];
    ram_write(q.delay_mem, d.delay_mem, far, q.slot + delay, z);
    d.slot = q.slot + k<slot_bits>(1);
    d.read_slot = q.read_slot + k<slot_bits>(1);
    d.read_word = ram_read(q.delay_mem, q.read_slot);
    // Bit i of `written` stands for i + 2 steps on: next step it is bit i + 1's, or set by this
    // step's write with delay i + 3 (only delays 4 and up reach the memory: bit 0 never is).
    const B<written_bits> written_now = concat(slice<written_bits - 1>(sel, near_delays), k<1>(0));
    d.written = concat(k<1>(0), slice<written_bits - 1>(q.written, 1)) | written_now;
    // The memory's word, gated by its bit, straight into a flip-flop (one gate after the block
    // RAM's slow output); beside it the sample that came with delay 2 (this step) or 3 (the last).
    d.mem_word = q.read_word & spread<pair_bits>(bit(q.written, 0));
    d.late_word = mux(bit(sel, 2), z, q.sync_prev);
    d.late_valid = bit(sel, 2) | q.late3;
    d.sync_prev = z;
    d.late3 = bit(sel, 3);
    // Next step's output: the latest sample bound for it comes first (this step's with delay 1,
    // then delay 2, delay 3, the memory's word; zeros if none).
    d.out = mux(bit(sel, 1), z, mux(q.late_valid, q.late_word, q.mem_word));
    return mux(bit(sel, 0), z, q.out);
  }

  // The synchronizer: the DDR input register's two samples, one flop per core stage.
  static void sync_step(const TelescopeState& q, const TelescopeInputs& in, TelescopeState& d) {
    d.sync[0] = concat(concat(slice<mc_lines>(in.mc, mc_lines), bit(in.l1, 1)),
                       concat(slice<mc_lines>(in.mc, 0), bit(in.l1, 0)));
    for (int i = 1; i < Cfg::core_sync_stages; ++i) d.sync[i] = q.sync[i - 1];
  }

  // Edge detection, busy and the capture window of one telescope. The stream has two samples
  // per cycle: an edge is a rise from the previous sample, in either half of the cycle, and the
  // window, the busy time and the pending slot's age count from the edge's sample (TIMING.md
  // steps 5 to 7).
  static Capture telescope_step(const TelescopeState& q, const TelescopeInputs& in,
                                const B<Cfg::delay_bits>& delay, const B<sel_bits>& sel,
                                const B<1>& far, const B<mc_lines>& mask,
                                const Labels& labels, TelescopeState& d) {
    sync_step(q, in, d);
    const B<line_bits> keep = concat(~mask, k<1>(1));
    const B<pair_bits> delayed = delay_step(q, delay, sel, far, d) & concat(keep, keep);
    // The falling-edge capture's window ends with the rising-edge sample of its last step
    // (`tail`): the falling-edge sample's macrocells of that step are left out.
    const B<1> tail = bit(q.window_fall, Cfg::window_cycles - 1);
    B<1> start_rise, start_fall, edge_rise_next, edge_fall_next;
    B<mc_lines> mc_rise, mc_fall;
    if constexpr (Cfg::line_stages == 1) {
      // The starts and the tail's mask are worked out in front of the line register, so that
      // the capture logic starts from flip-flops (a start fans out to 40 registers).
      static_assert(Cfg::window_cycles >= 2, "the tail is known a step ahead");
      const B<1> tail_next = bit(q.window_fall, Cfg::window_cycles - 2);
      // The register holds {mc fall, l1 fall, mc rise}: the rising-edge L1 is used only for the
      // starts, which are registered beside it.
      const B<pair_bits - 1> tail_mask = concat(concat(spread(~tail_next), k<1>(1)),
                                                k<mc_lines>(~std::uint64_t{0}));
      d.lines = slice<pair_bits - 1>(delayed, 1) & tail_mask;
      edge_rise_next = bit(delayed, 0) & ~bit(q.lines, mc_lines);
      edge_fall_next = bit(delayed, line_bits) & ~bit(delayed, 0);
      name(labels.lines, q.lines);
      mc_rise = slice<mc_lines>(q.lines, 0);
      mc_fall = slice<mc_lines>(q.lines, line_bits);
      start_rise = bit(q.starts, 0);
      start_fall = bit(q.starts, 1);
    } else {
      name(labels.lines, delayed);
      const B<1> l1_rise = bit(delayed, 0);
      const B<1> l1_fall = bit(delayed, line_bits);
      mc_rise = slice<mc_lines>(delayed, 1);
      mc_fall = slice<mc_lines>(delayed, line_bits + 1) & spread(~tail);
      // An edge in the rising-edge sample needs the telescope free in both halves; one in the
      // falling-edge sample, free in that half (the previous busy time may end between).
      start_rise = l1_rise & ~q.l1_prev & q.free_rise;
      start_fall = l1_fall & ~l1_rise & q.free_fall;
      d.l1_prev = l1_fall;
    }
    const B<1> start = name(labels.start, start_rise | start_fall);
    d.edge_fall = mux(start, start_fall, q.edge_fall);
    // Busy for the edge step and B - 1 more: busy_left counts down from the step after the edge.
    // After a falling-edge sample's edge the busy time ends in the next step's first half.
    d.busy = start | (q.busy & ~q.busy_ending);
    d.busy_left = mux(start, k<Cfg::busy_bits>(Cfg::busy_cycles - 2),
                      q.busy_left - k<Cfg::busy_bits>(1));
    d.busy_ending = q.busy & (q.busy_left == k<Cfg::busy_bits>(1));
    // The next step is busy in its rising-edge sample only when it ends a falling-edge
    // sample's busy time. An edge in the rising-edge sample needs the telescope free in both
    // halves; one in the falling-edge sample, free in that half.
    const B<1> busy_tail_next = q.busy & q.busy_ending & q.edge_fall;
    const B<1> free_fall_next = ~d.busy;
    const B<1> free_rise_next = ~d.busy & ~busy_tail_next;
    if constexpr (Cfg::line_stages == 1) {
      // free_fall_next and free_rise_next, with the part from earlier captures worked out a step
      // ahead (`blocked_*`), so that a start meets the next one two LUT levels later.
      d.starts = concat(edge_fall_next & ~start & ~q.blocked_fall,
                        edge_rise_next & ~start & ~q.blocked_rise);
      d.blocked_fall = d.busy & ~d.busy_ending;
      d.blocked_rise = d.blocked_fall | (d.busy & d.busy_ending & d.edge_fall);
    } else {
      d.free_fall = free_fall_next;
      d.free_rise = free_rise_next;
    }
    // The capture may pair while its age since the edge step is below pending_max_age; busy_left
    // tells the age, and this register says it one step ahead: set at the edge, it falls once
    // busy_left has counted below in_time_left. An equality, not busy_left >= in_time_left: the
    // compare's carry chain was a worst path of the board example. After a falling-edge
    // sample's edge the capture stays of use one step more, to a falling-edge partner only.
    constexpr int in_time_left = Cfg::busy_cycles - Cfg::pending_max_age + 1;
    static_assert(in_time_left >= 1 && in_time_left <= Cfg::busy_cycles - 1,
                  "busy_left passes in_time_left - 1 while busy");
    const B<1> in_time_ends = q.in_time & q.busy &
                              (q.busy_left == k<Cfg::busy_bits>(in_time_left - 1));
    d.in_time = start | (q.in_time & ~in_time_ends);
    d.in_time_tail = in_time_ends & q.edge_fall;

    // The window: the edge's own sample and the ones after it, window_samples in all. Each half
    // is OR-ed apart, so that every accumulator bit is one LUT after the start (at a
    // falling-edge start the rising-edge sample before the edge is left out).
    if constexpr (Cfg::window_cycles == 1) {
      d.window_fall = start_fall;
    } else {
      d.window_fall = concat(slice<win_fall_bits - 1>(q.window_fall, 0), start_fall);
    }
    const B<mc_lines> running =
        name(labels.pattern, q.acc_rise | q.acc_fall | mc_rise | mc_fall);
    d.acc_rise = ((q.acc_rise & spread(~start)) | mc_rise) & spread(~start_fall);
    d.acc_fall = (q.acc_fall & spread(~start)) | mc_fall;
    if constexpr (Cfg::window_cycles == 1) {
      d.window = k<win_bits>(0);
      // A rising-edge sample's window is its own cycle.
      return {start_rise | tail, mux(start_rise, mc_rise | mc_fall, running), tail};
    } else {
      // The completion one step ahead, as a register: the pairing and the pending pattern's
      // 19 bits then wait for one flip-flop.
      B<1> rise_done_next = start_rise;
      if constexpr (Cfg::window_cycles == 3) {
        d.window = start_rise;
        rise_done_next = q.window;
      } else if constexpr (Cfg::window_cycles > 3) {
        d.window = concat(slice<win_bits - 1>(q.window, 0), start_rise);
        rise_done_next = bit(q.window, win_bits - 1);
      }
      d.done = name(labels.rise_done, rise_done_next) | bit(q.window_fall, Cfg::window_cycles - 2);
      return {q.done, running, tail};
    }
  }

  // A one-bit condition spread over a pattern's width: an AND, not a choice of 0 (see
  // delay_step for why).
  template <int W = mc_lines>
  static B<W> spread(const B<1>& b) {
    return mux(b, k<W>(~std::uint64_t{0}), k<W>(0));
  }

  // The other telescope's waiting capture is of use to this one's completing capture: still in
  // time, or at its tail step with a falling-edge capture completing.
  static B<1> takes_pending(const Capture& c, const Capture& other,
                            const TelescopeState& other_q) {
    return c.done & ~other.done & other_q.pend_valid & (~other_q.pend_tail | c.fall);
  }

  // A completed capture that finds no partner waits in the pending slot until no capture of
  // the other telescope could still be within the coincidence window of it.
  static void update_pending(const TelescopeState& q, const Capture& c, const Capture& other,
                             const TelescopeState& other_q, const B<1>& pending_taken,
                             const Labels& labels, TelescopeState& d) {
    // Completes with no partner: the other telescope neither completes nor has a capture
    // waiting that it may take.
    const B<1> waits =
        name(labels.waits, c.done & ~other.done & ~takes_pending(c, other, other_q));
    const B<1> keeps = name(labels.keeps, q.pend_valid & ~pending_taken & q.in_time);
    const B<1> keeps_tail = q.pend_valid & ~pending_taken & q.in_time_tail;
    d.pend_valid = waits | keeps | keeps_tail;
    d.pend_tail = keeps_tail & ~waits;
    // The pattern loads at every completion, paired or not (a paired one is never used), so
    // that its 19 bits wait for the completion flag alone and not for the pairing decision.
    d.pend_pattern = mux(c.done, c.pattern, q.pend_pattern);
  }

  // Pairing: a capture that completes pairs with the other telescope's waiting capture, or with
  // the other telescope's capture completing in the same cycle.
  static void pairing_step(const State& q, const Capture& c1, const Capture& c2, State& d) {
    const B<1> both = c1.done & c2.done;
    const B<1> m1_takes_pending = takes_pending(c1, c2, q.m2);
    const B<1> m2_takes_pending = takes_pending(c2, c1, q.m1);
    const B<1> paired = name("paired", both | m1_takes_pending | m2_takes_pending);

    update_pending(q.m1, c1, c2, q.m2, m2_takes_pending, m1_labels, d.m1);
    update_pending(q.m2, c2, c1, q.m1, m1_takes_pending, m2_labels, d.m2);

    d.pair_valid = paired;
    d.pair_m1 = mux(c1.done, c1.pattern, q.m1.pend_pattern);
    d.pair_m2 = mux(c2.done, c2.pattern, q.m2.pend_pattern);
  }

  // Decision stage A: the table rows of the fired MAGIC-I cells OR-ed into the MAGIC-II cells
  // they accept; the emptiness of both patterns in two partial ORs each; the controls' verdict.
  static StageA stage_a(const State& q) {
    std::array<B<mc_lines>, mc_lines> selected;
    for (int row = 0; row < mc_lines; ++row)
      selected[row] = mux(bit(q.pair_m1, row), q.tc.rows[row], k<mc_lines>(0));
    const B<mc_lines> accepted = or_tree(selected);
    const auto halves = [](const B<mc_lines>& p) {
      return concat(any(slice<3>(p, 16)), any(slice<16>(p, 0)));
    };
    return {q.pair_valid, name("accepted", accepted), q.pair_m1, q.pair_m2, halves(q.pair_m1),
            halves(q.pair_m2), ~q.tflags.decides.back() | q.az_stale};
  }

  // Decision stage B: the accepted cells met with the MAGIC-II pattern, per group of cells.
  static StageB stage_b(const StageA& a) {
    const B<mc_lines> both = a.accepted & a.m2;
    const B<3> hit = concat(any(slice<3>(both, 16)),
                            concat(any(slice<8>(both, 8)), any(slice<8>(both, 0))));
    const B<1> judged = a.valid & ~a.open & any(a.m1_any) & any(a.m2_any);
    return {a.valid, name("hit_parts", hit), judged, a.m1, a.m2};
  }

  // Decision output and the veto line: a veto holds the line for H cycles, an accept clears it.
  static void stage_out(const State& q, const StageB& b, State& d) {
    const B<1> vetoes = name("vetoes", b.judged & ~any(b.hit));
    d.dec_valid = b.valid;
    d.dec_accept = b.valid & ~vetoes;
    // The patterns pass with a decision and are 0 otherwise. Written as an AND with b.valid
    // spread over the width (as in delay_step), not as a choice of 0: synthesis would make
    // ~b.valid, OR-ed with the reset, the synchronous reset of these 38 flip-flops, and
    // nextpnr promotes that net to a global buffer, whose trip to the die's edge and back was
    // the board example's critical path.
    const B<mc_lines> pass = spread(b.valid);
    d.dec_m1 = b.m1 & pass;
    d.dec_m2 = b.m2 & pass;

    // The hold counter restarts at every decision: it matters only while a veto holds the
    // line, and an accept drops the line anyway (so the verdict drives two loads, not ten).
    using Hold = B<Cfg::hold_bits>;
    d.veto = vetoes | (q.veto & ~q.veto_ending & ~b.valid);
    d.veto_left = mux(b.valid, Hold(Cfg::veto_hold_cycles - 1), q.veto_left - Hold(1));
    // The line falls after the decision's cycle only for a one-cycle hold. Gates, not a choice
    // of a constant: that would be a synchronous reset by b.valid OR-ed with the reset, one
    // more LUT in front of the flip-flop's reset pin with the reset's long net into it.
    const B<1> ends = q.veto_left == Hold(1);
    if constexpr (Cfg::veto_hold_cycles == 1) {
      d.veto_ending = b.valid | ends;
    } else {
      d.veto_ending = ends & ~b.valid;
    }
  }

  // The decision in decision_stages register stages after the pairing register.
  static void decision_step(const State& q, State& d) {
    StageA a = stage_a(q);
    if constexpr (Cfg::decision_stages >= 3) {
      d.a = a;
      a = q.a;
    }
    StageB b = stage_b(a);
    if constexpr (Cfg::decision_stages >= 2) {
      d.b = b;
      b = q.b;
    }
    stage_out(q, b, d);
  }

  // Az age: a free-running millisecond tick; the age restarts at every Az write and saturates.
  // The Az is stale (decisions fail open) once its age reaches a non-zero limit; the compare
  // (two register stages) and the flag (one) lag the age by az_stale_lag_cycles (TIMING.md
  // step 10). Every carry chain ends in a register: the tick is known one step ahead, and the age's increment and saturation are
  // registered every step, a write already taken into account (they are used only at a tick,
  // never the step after one).
  static void az_age_step(const State& q, State& d) {
    // The millisecond tick from two counters: a free-running binary counter over the largest
    // power of two dividing the millisecond, and a counter of its wraps; the tick register is
    // set one step ahead (the last wrap count is registered too: it changes only at a wrap).
    using Lo = B<Cfg::tick_lo_bits>;
    using Hi = B<Cfg::tick_hi_bits>;
    constexpr std::uint64_t lo_last = (std::uint64_t{1} << Cfg::tick_lo_bits) - 1;
    const B<1> wraps = q.tick_lo == Lo(lo_last);
    d.tick_lo = q.tick_lo + Lo(1);
    // The wrap count's increment is registered every step: it is used only at a wrap, never
    // the step after one, so its carry chain ends in a register.
    d.tick_hi_next = q.tick_hi + Hi(1);
    d.tick_hi = mux(wraps, mux(q.tick_hi_last, Hi(0), q.tick_hi_next), q.tick_hi);
    d.tick_hi_last = q.tick_hi == Hi(Cfg::tick_hi_period - 1);
    d.tick = (q.tick_lo == Lo(lo_last - 1)) & q.tick_hi_last;
    constexpr int w = Cfg::az_age_bits;
    using Age = B<w>;
    const Age age_max = Age((std::uint64_t{1} << w) - 1);
    // The age after the next tick, one step ahead: after a write (this step or the last) the
    // age is 0, so it is 1, and the age is not full. Otherwise the age has not changed since
    // the last step (it changes only at a write or at a tick, and ticks are at least three
    // steps apart), so the increment and the maximum registered then still hold. Every carry
    // chain and wide AND ends in a register, and two LUT levels at most follow each: the tick
    // register's path is the advance (tick and not full, one LUT driving the 16 bits), then
    // each bit's LUT.
    static_assert((std::uint64_t{Cfg::tick_hi_period} << Cfg::tick_lo_bits) >= 3,
                  "the age's registered increment needs ticks at least three steps apart");
    d.az_strobe_prev = q.ctrl.az_strobe;
    const B<1> written = q.ctrl.az_strobe | q.az_strobe_prev;
    d.age_inc = q.az_age + Age(1);
    d.age_at_max = q.az_age == age_max;
    d.age_next = mux(written, Age(1), q.age_inc);
    d.age_full = ~written & q.age_at_max;
    const B<1> advance = q.tick & ~q.age_full;
    const Age aged = mux(advance, q.age_next, q.az_age);
    // A write clears the age. Written as an AND with the strobe spread over the width, so that
    // synthesis keeps it in the LUT rather than making the strobe a synchronous reset (whose
    // net it would promote to a slow global buffer: the core's worst path once).
    d.az_age = aged & mux(q.ctrl.az_strobe, Age(0), age_max);
    age_compare_step(q, d);
  }

  // Age >= limit in three register stages (the lag az_stale_lag_cycles of the timing contract),
  // each at most two LUT4 levels: per 2-bit chunk above and equal; then the low byte at or
  // above, the high byte above and equal; then the whole compare with the limit set, the flag.
  static void age_compare_step(const State& q, State& d) {
    constexpr int w = Cfg::az_age_bits;
    using Age = B<w>;
    static_assert(w == 2 * age_chunks, "the age compare is split into 2-bit chunks");
    static_assert(Cfg::az_stale_lag_cycles == 3, "the age compare has three register stages");
    B<age_chunks> gt = k<age_chunks>(0), eq = k<age_chunks>(0);
    for (int i = 0; i < age_chunks; ++i) {
      const B<2> a = slice<2>(q.az_age, 2 * i), l = slice<2>(q.ctrl.az_timeout, 2 * i);
      const B<age_chunks> bit_i = k<age_chunks>(std::uint64_t{1} << i);
      gt = gt | mux(a > l, bit_i, k<age_chunks>(0));
      eq = eq | mux(a == l, bit_i, k<age_chunks>(0));
    }
    d.age_gt = gt;
    d.age_eq = eq;
    constexpr int half = age_chunks / 2;
    B<1> ge_lo = k<1>(1), gt_hi = k<1>(0), eq_hi = k<1>(1);
    for (int i = 0; i < half; ++i) ge_lo = bit(q.age_gt, i) | (bit(q.age_eq, i) & ge_lo);
    for (int i = half; i < age_chunks; ++i) {
      gt_hi = bit(q.age_gt, i) | (bit(q.age_eq, i) & gt_hi);
      eq_hi = eq_hi & bit(q.age_eq, i);
    }
    d.age_ge_lo = ge_lo;
    d.age_gt_hi = gt_hi;
    d.age_eq_hi = eq_hi;
    d.limit_set = q.ctrl.az_timeout != Age(0);
    d.limit_set_prev = q.limit_set;
    const B<1> reached = q.age_gt_hi | (q.age_eq_hi & q.age_ge_lo);
    d.az_stale = name("az_too_old", reached & q.limit_set_prev);
  }
};

}  // namespace topo::hls
