// The Topo-trigger veto kernel: the synthesizable description of the board's logic, one step()
// per clock. Written once over a bit-vector type B (bits<W> natively, sym<W> to record the
// netlist that becomes rtl/), configured by a BoardConfig (config.hpp). sim/TIMING.md is the
// contract it implements; the golden reference in sim/ref/ implements the same contract
// independently, and the co-simulation holds the two together on every cycle.
//
// Rules for this file: fixed widths, no heap, no floating point, no recursion, loops with
// compile-time bounds, no branching on signal values (mux() instead), all state in State.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "topo_hls/bits.hpp"
#include "topo_hls/config.hpp"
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

inline constexpr Rom<rom_addr_bits, mc_lines> selection_rom{
    "selection_rom", "selection tables: word {table, M1 macrocell} = accepted M2 macrocells",
    selection_rom_words.data(), &selection_word_label};

template <class Cfg, template <int> class B>
struct VetoKernel {
  static constexpr int line_bits = mc_lines + 1;  // {mc[18:0], l1} of one telescope
  static constexpr int az_bits = Cfg::az_bits;

  // One telescope's inputs, as the board receives them.
  struct TelescopeInputs {
    B<1> l1;                         // L1 trigger line (asynchronous)
    B<mc_lines> mc;                  // macrocell lines (asynchronous)
    B<Cfg::delay_bits> delay;        // slow control: input delay in cycles
    B<mc_lines> mask;                // slow control: macrocells left out of the pattern
  };

  struct Inputs {
    TelescopeInputs m1;              // MAGIC-I
    TelescopeInputs m2;              // MAGIC-II
    B<az_bits> az_turn;              // slow control: Az as a fraction of a turn
    B<1> az_valid;                   // slow control: az_turn is current
    B<2> mode;                       // slow control: ModeCode
    B<1> az_strobe;                  // slow control: the Az was written this cycle
    B<Cfg::az_age_bits> az_timeout;  // slow control: Az age limit in ms (0: no limit)

    template <class F>
    void visit(F&& f) {
      f("m1_l1", m1.l1, "MAGIC-I L1 trigger line (asynchronous)");
      f("m1_mc", m1.mc, "MAGIC-I macrocell lines (asynchronous)");
      f("m1_delay", m1.delay, "MAGIC-I input delay, clock cycles (slow control)");
      f("m2_l1", m2.l1, "MAGIC-II L1 trigger line (asynchronous)");
      f("m2_mc", m2.mc, "MAGIC-II macrocell lines (asynchronous)");
      f("m2_delay", m2.delay, "MAGIC-II input delay, clock cycles (slow control)");
      f("az_turn", az_turn, "pointing Az, fraction of a turn (slow control)");
      f("az_valid", az_valid, "az_turn is current (slow control)");
      f("mode", mode, "0 Az tables, 1 ring, 2 bypass, 3 reserved = bypass");
      f("m1_mask", m1.mask, "MAGIC-I macrocells left out of the pattern (slow control)");
      f("m2_mask", m2.mask, "MAGIC-II macrocells left out of the pattern (slow control)");
      f("az_strobe", az_strobe, "the Az was written this cycle (slow control)");
      f("az_timeout", az_timeout, "fail open once the Az is this many ms old; 0: never");
    }
  };

  // The registers of one telescope's input and capture logic.
  struct TelescopeState {
    B<line_bits> sync1;                                  // synchronizer, first flop
    B<line_bits> sync2;                                  // synchronizer, second flop
    std::array<B<line_bits>, Cfg::max_delay_cycles> delay_line;  // delayed copies of sync2
    B<1> l1_prev;                                        // delayed L1 of the previous cycle
    B<Cfg::busy_bits> busy;                              // busy cycles left
    B<Cfg::window_bits> window;                          // capture window cycles left
    B<mc_lines> acc;                                     // pattern OR-ed so far
    B<1> pend_valid;                                     // a completed capture awaits a partner
    B<Cfg::age_bits> pend_age;                           // its age since its L1 edge, cycles
    B<mc_lines> pend_pattern;                            // its pattern

    template <class F>
    void visit(const std::string& t, F&& f) {
      f(t + "_sync1", sync1, "two-flop synchronizer, first flop {mc, l1}");
      f(t + "_sync2", sync2, "two-flop synchronizer, second flop {mc, l1}");
      for (int i = 0; i < Cfg::max_delay_cycles; ++i)
        f(t + "_delay" + std::to_string(i + 1), delay_line[i],
          "input delay line, " + std::to_string(i + 1) + " cycle(s) after sync2");
      f(t + "_l1_prev", l1_prev, "delayed L1 of the previous cycle (edge detect)");
      f(t + "_busy", busy, "busy cycles left after an accepted L1 edge");
      if (Cfg::window_cycles > 1) f(t + "_window", window, "capture window cycles left");
      if (Cfg::window_cycles > 1) f(t + "_acc", acc, "macrocell pattern OR-ed so far");
      f(t + "_pend_valid", pend_valid, "a completed capture waits for a partner");
      f(t + "_pend_age", pend_age, "cycles since the waiting capture's L1 edge");
      f(t + "_pend_pattern", pend_pattern, "pattern of the waiting capture");
    }
  };

  // The slow-control inputs, registered once: the logic uses the controls presented one step
  // earlier (TIMING.md), so the tap multiplexer and the Az compare chain hang off registers,
  // not off input pins (a shorter input-to-register path on the board, and in Verilator the
  // input change of every clock no longer re-evaluates them).
  struct Controls {
    B<Cfg::delay_bits> m1_delay;     // MAGIC-I input delay
    B<Cfg::delay_bits> m2_delay;     // MAGIC-II input delay
    B<az_bits> az_turn;              // pointing Az
    B<1> az_valid;                   // Az is current
    B<2> mode;                       // ModeCode
    B<mc_lines> m1_mask;             // MAGIC-I macrocells left out
    B<mc_lines> m2_mask;             // MAGIC-II macrocells left out
    B<1> az_strobe;                  // the Az was written
    B<Cfg::az_age_bits> az_timeout;  // Az age limit, ms

    template <class F>
    void visit(F&& f) {
      f("ctrl_m1_delay", m1_delay, "MAGIC-I input delay of the previous cycle");
      f("ctrl_m2_delay", m2_delay, "MAGIC-II input delay of the previous cycle");
      f("ctrl_az_turn", az_turn, "pointing Az of the previous cycle");
      f("ctrl_az_valid", az_valid, "Az valid flag of the previous cycle");
      f("ctrl_mode", mode, "mode of the previous cycle");
      f("ctrl_m1_mask", m1_mask, "MAGIC-I macrocell mask of the previous cycle");
      f("ctrl_m2_mask", m2_mask, "MAGIC-II macrocell mask of the previous cycle");
      f("ctrl_az_strobe", az_strobe, "Az write strobe of the previous cycle");
      f("ctrl_az_timeout", az_timeout, "Az age limit of the previous cycle, ms");
    }
  };

  struct State {
    Controls ctrl;                     // slow control, registered
    TelescopeState m1;                 // MAGIC-I
    TelescopeState m2;                 // MAGIC-II
    B<1> pair_valid;                   // a pair formed in the previous cycle
    B<mc_lines> pair_m1;               // its MAGIC-I pattern
    B<mc_lines> pair_m2;               // its MAGIC-II pattern
    B<table_bits> pair_table;          // selection table to decide it with
    B<1> pair_fail_open;               // accept without looking (bypass, no Az, empty)
    B<1> dec_valid;                    // decision output register
    B<1> dec_accept;                   // verdict output register
    B<mc_lines> dec_m1;                // decided MAGIC-I pattern
    B<mc_lines> dec_m2;                // decided MAGIC-II pattern
    B<Cfg::hold_bits> veto_count;      // veto cycles left
    B<1> veto;                         // veto line register
    B<Cfg::age_tick_bits> age_tick;    // cycles into the current millisecond
    B<Cfg::az_age_bits> az_age;        // ms since the last Az write, saturating
    B<1> az_stale;                     // the Az is older than its limit: fail open

    template <class F>
    void visit(F&& f) {
      ctrl.visit(f);
      m1.visit("m1", f);
      m2.visit("m2", f);
      f("pair_valid", pair_valid, "a pair of captures formed last cycle");
      f("pair_m1", pair_m1, "MAGIC-I pattern of the pair");
      f("pair_m2", pair_m2, "MAGIC-II pattern of the pair");
      f("pair_table", pair_table, "selection table for the pair (Az bin or ring)");
      f("pair_fail_open", pair_fail_open, "pair is accepted unseen (bypass, Az invalid, empty)");
      f("dec_valid", dec_valid, "decision output");
      f("dec_accept", dec_accept, "verdict output");
      f("dec_m1", dec_m1, "decided MAGIC-I pattern");
      f("dec_m2", dec_m2, "decided MAGIC-II pattern");
      f("veto_count", veto_count, "veto cycles left");
      f("veto", veto, "veto line to the prescaler");
      f("age_tick", age_tick, "cycles into the current millisecond of Az age");
      f("az_age", az_age, "ms since the last Az write (saturating)");
      f("az_stale", az_stale, "Az older than its limit: decisions fail open");
    }
  };

  struct Outputs {
    B<1> decision_valid;      // one cycle per decided pair
    B<1> accept;              // the verdict, with decision_valid
    B<1> veto;                // veto line to the prescaler
    B<mc_lines> decision_m1;  // MAGIC-I pattern of the decided pair
    B<mc_lines> decision_m2;  // MAGIC-II pattern of the decided pair
    B<1> az_stale;            // status: the Az is too old, the board fails open

    template <class F>
    void visit(F&& f) {
      f("decision_valid", decision_valid, "a pair is decided this cycle");
      f("accept", accept, "verdict of the decided pair (1 = keep)");
      f("veto", veto, "veto line to the prescaler, held after a veto");
      f("decision_m1", decision_m1, "MAGIC-I macrocell pattern of the decided pair");
      f("decision_m2", decision_m2, "MAGIC-II macrocell pattern of the decided pair");
      f("az_stale", az_stale, "status: Az not written within its limit, no veto");
    }
  };

  static Outputs outputs(const State& q) {
    return {q.dec_valid, q.dec_accept, q.veto, q.dec_m1, q.dec_m2, q.az_stale};
  }

  // Names of one telescope's labelled wires in the generated Verilog.
  struct Labels {
    const char* lines;
    const char* start;
    const char* done;
    const char* pattern;
    const char* waits;
    const char* keeps;
  };
  static constexpr Labels m1_labels{"m1_lines", "m1_start",   "m1_done",
                                    "m1_pattern", "m1_waits", "m1_keeps"};
  static constexpr Labels m2_labels{"m2_lines", "m2_start",   "m2_done",
                                    "m2_pattern", "m2_waits", "m2_keeps"};
  // accepted_<m1>: the MAGIC-II macrocells accepted with MAGIC-I macrocell m1, if it fired.
  static constexpr const char* accepted_labels[mc_lines] = {
      "accepted_0",  "accepted_1",  "accepted_2",  "accepted_3",  "accepted_4",
      "accepted_5",  "accepted_6",  "accepted_7",  "accepted_8",  "accepted_9",
      "accepted_10", "accepted_11", "accepted_12", "accepted_13", "accepted_14",
      "accepted_15", "accepted_16", "accepted_17", "accepted_18"};

  // What one telescope's capture logic produces in a cycle.
  struct Capture {
    B<1> done;              // a capture completes this cycle
    B<mc_lines> pattern;    // its pattern
  };

  // The next state d from the state q and the inputs of this cycle.
  static void step(const State& q, const Inputs& in, State& d) {
    register_controls(in, d.ctrl);
    const Capture c1 =
        telescope_step(q.m1, in.m1, q.ctrl.m1_delay, q.ctrl.m1_mask, m1_labels, d.m1);
    const Capture c2 =
        telescope_step(q.m2, in.m2, q.ctrl.m2_delay, q.ctrl.m2_mask, m2_labels, d.m2);
    pairing_step(q, c1, c2, d);
    decision_step(q, d);
    az_age_step(q, d);
  }

 private:
  template <int W>
  static B<W> k(std::uint64_t value) {
    return B<W>(value);
  }

  // The line values after the programmable delay: sync2 delayed by `delay` cycles.
  static B<line_bits> delayed_lines(const TelescopeState& q, const B<Cfg::delay_bits>& delay) {
    B<line_bits> lines = q.sync2;
    for (int i = 1; i <= Cfg::max_delay_cycles; ++i)
      lines = mux(delay == k<Cfg::delay_bits>(i), q.delay_line[i - 1], lines);
    return lines;
  }

  static void register_controls(const Inputs& in, Controls& d) {
    d.m1_delay = in.m1.delay;
    d.m2_delay = in.m2.delay;
    d.az_turn = in.az_turn;
    d.az_valid = in.az_valid;
    d.mode = in.mode;
    d.m1_mask = in.m1.mask;
    d.m2_mask = in.m2.mask;
    d.az_strobe = in.az_strobe;
    d.az_timeout = in.az_timeout;
  }

  static void shift_lines(const TelescopeState& q, const TelescopeInputs& in, TelescopeState& d) {
    d.sync1 = concat(in.mc, in.l1);
    d.sync2 = q.sync1;
    d.delay_line[0] = q.sync2;
    for (int i = 1; i < Cfg::max_delay_cycles; ++i) d.delay_line[i] = q.delay_line[i - 1];
  }

  // Edge detection, busy and the capture window of one telescope.
  static Capture telescope_step(const TelescopeState& q, const TelescopeInputs& in,
                                const B<Cfg::delay_bits>& delay, const B<mc_lines>& mask,
                                const Labels& labels, TelescopeState& d) {
    shift_lines(q, in, d);
    const B<line_bits> lines = name(labels.lines, delayed_lines(q, delay));
    const B<1> l1 = bit(lines, 0);
    const B<mc_lines> mc = slice<mc_lines>(lines, 1) & ~mask;

    const B<1> idle = q.busy == k<Cfg::busy_bits>(0);
    const B<1> start = name(labels.start, l1 & ~q.l1_prev & idle);
    d.l1_prev = l1;
    d.busy = mux(start, k<Cfg::busy_bits>(Cfg::busy_cycles - 1),
                 mux(idle, q.busy, q.busy - k<Cfg::busy_bits>(1)));

    if constexpr (Cfg::window_cycles == 1) {
      d.window = k<Cfg::window_bits>(0);
      d.acc = k<mc_lines>(0);
      return {start, mc};
    } else {
      const B<1> capturing = q.window != k<Cfg::window_bits>(0);
      const B<1> done = name(labels.done, q.window == k<Cfg::window_bits>(1));
      const B<mc_lines> pattern = name(labels.pattern, mux(start, k<mc_lines>(0), q.acc) | mc);
      d.window = mux(start, k<Cfg::window_bits>(Cfg::window_cycles - 1),
                     mux(capturing, q.window - k<Cfg::window_bits>(1), q.window));
      d.acc = mux(start | (capturing & ~done), pattern, k<mc_lines>(0));
      return {done, pattern};
    }
  }

  // A completed capture that finds no partner waits in the pending slot until no capture of
  // the other telescope could still be within the coincidence window of it.
  static void update_pending(const TelescopeState& q, const Capture& c, const B<1>& paired,
                             const B<1>& pending_taken, const Labels& labels,
                             TelescopeState& d) {
    const B<1> waits = name(labels.waits, c.done & ~paired);
    const B<1> keeps = name(labels.keeps, q.pend_valid & ~pending_taken &
                                              (q.pend_age < k<Cfg::age_bits>(Cfg::pending_max_age)));
    d.pend_valid = waits | keeps;
    d.pend_age = mux(waits, k<Cfg::age_bits>(Cfg::window_cycles),
                     mux(keeps, q.pend_age + k<Cfg::age_bits>(1), k<Cfg::age_bits>(0)));
    d.pend_pattern = mux(waits, c.pattern, mux(keeps, q.pend_pattern, k<mc_lines>(0)));
  }

  // Selection table of the Az: the bins' lower edges, ascending, as fixed-point thresholds; an
  // Az below the first threshold is in the bin that wraps through North.
  static B<table_bits> az_table(const B<az_bits>& az_turn) {
    B<table_bits> table = k<table_bits>(rom::wrap_bin);
    for (int i = 0; i < rom::n_az_bins; ++i)
      table = mux(az_turn >= k<az_bits>(rom::az_threshold[i]),
                  k<table_bits>(rom::az_threshold_bin[i]), table);
    return table;
  }

  // Pairing: a capture that completes pairs with the other telescope's waiting capture, or with
  // the other telescope's capture completing in the same cycle.
  static void pairing_step(const State& q, const Capture& c1, const Capture& c2, State& d) {
    const B<1> both = c1.done & c2.done;
    const B<1> m1_takes_pending = c1.done & ~c2.done & q.m2.pend_valid;
    const B<1> m2_takes_pending = c2.done & ~c1.done & q.m1.pend_valid;
    const B<1> paired = name("paired", both | m1_takes_pending | m2_takes_pending);

    update_pending(q.m1, c1, paired, m2_takes_pending, m1_labels, d.m1);
    update_pending(q.m2, c2, paired, m1_takes_pending, m2_labels, d.m2);

    const B<mc_lines> p1 = mux(c1.done, c1.pattern, q.m1.pend_pattern);
    const B<mc_lines> p2 = mux(c2.done, c2.pattern, q.m2.pend_pattern);
    const B<mc_lines> none = k<mc_lines>(0);
    d.pair_valid = paired;
    d.pair_m1 = mux(paired, p1, none);
    d.pair_m2 = mux(paired, p2, none);

    const Controls& ctrl = q.ctrl;
    const B<1> ring = ctrl.mode == k<2>(static_cast<unsigned>(ModeCode::ring));
    const B<1> tables = ctrl.mode == k<2>(static_cast<unsigned>(ModeCode::az_tables));
    d.pair_table =
        mux(ring, k<table_bits>(rom::ring_table), name("az_table", az_table(ctrl.az_turn)));
    d.pair_fail_open =
        ~(ring | tables) | ~ctrl.az_valid | q.az_stale | (p1 == none) | (p2 == none);
  }

  // Decision: any selected (M1, M2) pair of the patterns accepts; the veto line follows. The
  // ROM rows of the fired MAGIC-I macrocells are OR-ed into the MAGIC-II macrocells they accept,
  // which then meet the MAGIC-II pattern once (the OR over pairs, regrouped: one AND-reduce
  // instead of one per row, which also makes the Verilated model cheaper).
  static void decision_step(const State& q, State& d) {
    B<mc_lines> accepted = k<mc_lines>(0);
    for (int row = 0; row < mc_lines; ++row) {
      const B<rom_addr_bits> addr = concat(q.pair_table, k<row_bits>(row));
      const B<mc_lines> row_m2 = rom_read(selection_rom, addr);
      accepted = accepted |
                 name(accepted_labels[row], mux(bit(q.pair_m1, row), row_m2, k<mc_lines>(0)));
    }
    const B<1> hit = name("hit", any(accepted & q.pair_m2));
    const B<1> accept = name("accept", q.pair_fail_open | hit);
    const B<1> vetoes = q.pair_valid & ~accept;

    d.dec_valid = q.pair_valid;
    d.dec_accept = q.pair_valid & accept;
    d.dec_m1 = q.pair_m1;
    d.dec_m2 = q.pair_m2;

    const B<Cfg::hold_bits> zero = k<Cfg::hold_bits>(0);
    const B<Cfg::hold_bits> counting = mux(q.veto_count == zero, zero,
                                           q.veto_count - k<Cfg::hold_bits>(1));
    d.veto_count = mux(vetoes, k<Cfg::hold_bits>(Cfg::veto_hold_cycles),
                       mux(q.pair_valid, zero, counting));
    d.veto = d.veto_count != zero;
  }

  // Az age: a free-running millisecond tick; the age restarts at every Az write and saturates.
  // The Az is stale (decisions fail open) once its age reaches a non-zero limit.
  static void az_age_step(const State& q, State& d) {
    using Age = B<Cfg::az_age_bits>;
    const B<1> tick = q.age_tick == k<Cfg::age_tick_bits>(Cfg::cycles_per_age_unit - 1);
    d.age_tick = mux(tick, k<Cfg::age_tick_bits>(0), q.age_tick + k<Cfg::age_tick_bits>(1));
    const Age age_max = k<Cfg::az_age_bits>((std::uint64_t{1} << Cfg::az_age_bits) - 1);
    const Age aged =
        mux(tick & (q.az_age != age_max), q.az_age + k<Cfg::az_age_bits>(1), q.az_age);
    d.az_age = mux(q.ctrl.az_strobe, k<Cfg::az_age_bits>(0), aged);
    d.az_stale = name("az_too_old", (q.ctrl.az_timeout != k<Cfg::az_age_bits>(0)) &
                                        (d.az_age >= q.ctrl.az_timeout));
  }
};

}  // namespace topo::hls
