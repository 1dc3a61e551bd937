// Pairing, decision and veto (TIMING.md steps 7 to 9): a completed capture pairs with the other
// telescope's; the pair's MAGIC-I cells select table rows, whose OR is met with its MAGIC-II
// pattern in up to three register stages; a veto holds the veto line for H cycles.
#pragma once

#include <array>
#include <cstdint>

#include "topo_hls/bits.hpp"
#include "topo_hls/kernel/capture.hpp"
#include "topo_hls/kernel/gates.hpp"
#include "topo_hls/kernel/ports.hpp"
#include "topo_hls/kernel/registers.hpp"

namespace topo::hls {

template <class Cfg, template <int> class B>
struct DecisionLogic {
  using Capture = typename CaptureLogic<Cfg, B>::Capture;
  using TelescopeState = typename CaptureLogic<Cfg, B>::TelescopeState;
  using Labels = typename CaptureLogic<Cfg, B>::Labels;
  static constexpr Labels m1_labels = CaptureLogic<Cfg, B>::m1_labels;
  static constexpr Labels m2_labels = CaptureLogic<Cfg, B>::m2_labels;
  static_assert(Cfg::decision_stages >= 1 && Cfg::decision_stages <= 3,
                "the decision has three parts: one to three register stages");

  // The pair formed in the previous cycle, "pair_" before each name. Its patterns are kept
  // apart from the waiting patterns, which load the same way: these sit by the decision's row
  // OR, those by the pairing.
#define TOPO_HLS_PAIR_REGS(REG, REG_IF, REGS)                                                   \
  REG(valid, 1, state_reg, "a pair of captures formed last cycle")                              \
  REG(m1, mc_lines, kept_pipe_reg, "MAGIC-I pattern of the pair")                               \
  REG(m2, mc_lines, kept_pipe_reg, "MAGIC-II pattern of the pair")
  struct Pair {
    TOPO_HLS_REGISTERS(TOPO_HLS_PAIR_REGS)
  };
#undef TOPO_HLS_PAIR_REGS

  // First decision stage (decision_stages 3), "accept_stage_": the MAGIC-II cells the MAGIC-I
  // pattern accepts.
#define TOPO_HLS_ACCEPT_STAGE_REGS(REG, REG_IF, REGS)                                           \
  REG(valid, 1, state_reg, "the accept stage holds a pair")                                     \
  REG(cells, mc_lines, pipe_reg, "MAGIC-II cells accepted by the MAGIC-I pattern")              \
  REG(m1, mc_lines, pipe_reg, "MAGIC-I pattern of the pair in the accept stage")                \
  REG(m2, mc_lines, pipe_reg, "MAGIC-II pattern of the pair in the accept stage")               \
  REG(m1_any, 2, pipe_reg, "MAGIC-I pattern not empty (two partial ORs)")                       \
  REG(m2_any, 2, pipe_reg, "MAGIC-II pattern not empty (two partial ORs)")                      \
  REG(fail_open, 1, pipe_reg, "fail open by slow control or a stale Az")
  struct AcceptStage {
    TOPO_HLS_REGISTERS(TOPO_HLS_ACCEPT_STAGE_REGS)
  };
#undef TOPO_HLS_ACCEPT_STAGE_REGS

  // Second decision stage (decision_stages 2 and 3), "match_stage_": the accepted cells met
  // with the MAGIC-II pattern, in three parts. tables_decide has a reset: it gates the veto,
  // which must not rise from a pair of before a reset.
#define TOPO_HLS_MATCH_STAGE_REGS(REG, REG_IF, REGS)                                            \
  REG(valid, 1, state_reg, "the match stage holds a pair")                                      \
  REG(hit, 3, pipe_reg, "a selected pair fired, per group of MAGIC-II cells")                   \
  REG(tables_decide, 1, state_reg,                                                              \
      "the tables decide the pair (no fail open, both patterns non-empty)")                     \
  REG(m1, mc_lines, pipe_reg, "MAGIC-I pattern of the pair in the match stage")                 \
  REG(m2, mc_lines, pipe_reg, "MAGIC-II pattern of the pair in the match stage")
  struct MatchStage {
    TOPO_HLS_REGISTERS(TOPO_HLS_MATCH_STAGE_REGS)
  };
#undef TOPO_HLS_MATCH_STAGE_REGS

  // The decision's output registers and the veto line.
#define TOPO_HLS_DECISION_OUTPUT_REGS(REG, REG_IF, REGS)                                        \
  REG(decision_valid, 1, state_reg, "a pair is decided (output register)")                      \
  REG(accept, 1, state_reg, "verdict of the decided pair, 1 = keep (output register)")          \
  REG(decision_m1, mc_lines, state_reg, "decided MAGIC-I pattern")                              \
  REG(decision_m2, mc_lines, state_reg, "decided MAGIC-II pattern")                             \
  REG(veto, 1, state_reg, "veto line to the prescaler")                                         \
  REG(veto_left, Cfg::hold_bits, pipe_reg, "veto cycles left after the next one")               \
  REG(veto_ending, 1, state_reg, "the veto line falls after this cycle")
  struct DecisionOutput {
    TOPO_HLS_REGISTERS(TOPO_HLS_DECISION_OUTPUT_REGS)
  };
#undef TOPO_HLS_DECISION_OUTPUT_REGS

  // Pairing: a capture that completes pairs with the other telescope's waiting capture, or with
  // the other telescope's capture completing in the same cycle.
  static void pairing_next(const TelescopeState& m1, const TelescopeState& m2, const Capture& c1,
                           const Capture& c2, TelescopeState& d_m1, TelescopeState& d_m2,
                           Pair& d) {
    const B<1> both = c1.done & c2.done;
    const B<1> m1_takes_waiting = takes_waiting(c1, c2, m2);
    const B<1> m2_takes_waiting = takes_waiting(c2, c1, m1);
    const B<1> paired = name("paired", both | m1_takes_waiting | m2_takes_waiting);

    update_waiting(m1, c1, c2, m2, m2_takes_waiting, m1_labels, d_m1);
    update_waiting(m2, c2, c1, m1, m1_takes_waiting, m2_labels, d_m2);

    d.valid = paired;
    d.m1 = mux(c1.done, c1.pattern, m1.waiting_pattern);
    d.m2 = mux(c2.done, c2.pattern, m2.waiting_pattern);
  }

  // The decision in decision_stages register stages after the pair register. `rows` are the
  // selection table's rows; the tables decide unless `tables_decide` is low or `fails_open` is
  // high (the Az stale, a delay out of contract).
  static void next(const Pair& pair, const std::array<B<mc_lines>, mc_lines>& rows,
                   const B<1>& tables_decide, const B<1>& fails_open, const AcceptStage& q_accept,
                   const MatchStage& q_match, const DecisionOutput& q, AcceptStage& d_accept,
                   MatchStage& d_match, DecisionOutput& d) {
    AcceptStage accepted = accept_stage(pair, rows, tables_decide, fails_open);
    if constexpr (Cfg::decision_stages >= 3) {
      d_accept = accepted;
      accepted = q_accept;
    }
    MatchStage matched = match_stage(accepted);
    if constexpr (Cfg::decision_stages >= 2) {
      d_match = matched;
      matched = q_match;
    }
    output_next(q, matched, d);
  }

 private:
  // The other telescope's waiting capture is of use to this one's completing capture: still in
  // time, or at its tail step with a falling-edge capture completing.
  static B<1> takes_waiting(const Capture& c, const Capture& other, const TelescopeState& other_q) {
    return c.done & ~other.done & other_q.waiting & (~other_q.waiting_fall_only | c.fall);
  }

  // A completed capture that finds no partner waits until no capture of the other telescope
  // could still be within the coincidence window of it.
  static void update_waiting(const TelescopeState& q, const Capture& c, const Capture& other,
                             const TelescopeState& other_q, const B<1>& waiting_taken,
                             const Labels& labels, TelescopeState& d) {
    // Completes with no partner: the other telescope neither completes nor has a capture
    // waiting that it may take.
    const B<1> waits =
        name(labels.waits, c.done & ~other.done & ~takes_waiting(c, other, other_q));
    const B<1> keeps = name(labels.keeps, q.waiting & ~waiting_taken & q.may_pair);
    const B<1> keeps_tail = q.waiting & ~waiting_taken & q.may_pair_fall_only;
    d.waiting = waits | keeps | keeps_tail;
    d.waiting_fall_only = keeps_tail & ~waits;
    // The pattern loads at every completion, paired or not (a paired one is never used), so
    // that its 19 bits wait for the completion flag alone and not for the pairing decision.
    d.waiting_pattern = mux(c.done, c.pattern, q.waiting_pattern);
  }

  // The accept stage: the table rows of the fired MAGIC-I cells OR-ed into the MAGIC-II cells
  // they accept; the emptiness of both patterns in two partial ORs each; the controls' verdict.
  static AcceptStage accept_stage(const Pair& pair, const std::array<B<mc_lines>, mc_lines>& rows,
                                  const B<1>& tables_decide, const B<1>& fails_open) {
    std::array<B<mc_lines>, mc_lines> selected;
    for (int row = 0; row < mc_lines; ++row)
      selected[row] = mux(bit(pair.m1, row), rows[row], B<mc_lines>(0));
    const B<mc_lines> cells = or_tree<B>(selected);
    const auto halves = [](const B<mc_lines>& p) {
      return concat(any(slice<3>(p, 16)), any(slice<16>(p, 0)));
    };
    return {pair.valid, name("accepted", cells), pair.m1, pair.m2, halves(pair.m1),
            halves(pair.m2), ~tables_decide | fails_open};
  }

  // The match stage: the accepted cells met with the MAGIC-II pattern, per group of cells.
  static MatchStage match_stage(const AcceptStage& a) {
    const B<mc_lines> both = a.cells & a.m2;
    const B<3> hit = concat(any(slice<3>(both, 16)),
                            concat(any(slice<8>(both, 8)), any(slice<8>(both, 0))));
    const B<1> tables_decide = a.valid & ~a.fail_open & any(a.m1_any) & any(a.m2_any);
    return {a.valid, name("hit_parts", hit), tables_decide, a.m1, a.m2};
  }

  // Decision output and the veto line: a veto holds the line for H cycles, an accept clears it.
  static void output_next(const DecisionOutput& q, const MatchStage& b, DecisionOutput& d) {
    const B<1> vetoes = name("vetoes", b.tables_decide & ~any(b.hit));
    d.decision_valid = b.valid;
    d.accept = b.valid & ~vetoes;
    // The patterns pass with a decision and are 0 otherwise. Written as an AND with b.valid
    // spread over the width, not as a choice of 0: synthesis would make ~b.valid, OR-ed with
    // the reset, the synchronous reset of these 38 flip-flops, and nextpnr promotes that net to
    // a global buffer, whose trip to the die's edge and back was the board example's critical
    // path.
    const B<mc_lines> pass = spread<mc_lines>(b.valid);
    d.decision_m1 = b.m1 & pass;
    d.decision_m2 = b.m2 & pass;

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
};

}  // namespace topo::hls
