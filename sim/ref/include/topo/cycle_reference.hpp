// The golden cycle reference: the board of sim/TIMING.md written the plain way, one register at
// a time, as the spec reads. Every other model of the board (the HLS kernel, the Verilated RTL)
// is compared with it on every output field of every step.
//
// It is deliberately not optimized: the trigger path is walked one sample at a time (two per
// step, TIMING.md), the synchronizer as a queue, the input delay as a table of each step's
// samples by the step they leave it, a queue for the line register, a list of completed
// unpaired captures per telescope with the general "earliest unpaired within C" pairing rule, a
// queue of decisions shown decision_stages steps after pairing, a counter for the veto line and
// a history of the presented slow control for the steps at which each field takes effect.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "topo/board_io.hpp"
#include "topo/decision.hpp"
#include "topo/tables.hpp"
#include "topo/timing_contract.hpp"

namespace topo {

// Throws std::invalid_argument, naming the offending figure, unless the reference can implement
// the timing (window >= 1, busy >= coincidence + window, hold >= 1, delays 0..15, ...).
void validate_cycle_timing(const CycleTiming& timing);

// What the testbench needs to know about the decision shown after a step; not part of the
// compared outputs.
struct DecisionTrace {
  std::int64_t shown_step = 0;      // the step after which decision_valid is 1
  std::int64_t pair_step = 0;       // the step at which the two captures paired
  // Samples are numbered 2 n + h: sample h (0 rise, 1 fall) of step n's inputs or stream.
  std::int64_t m1_edge_sample = 0;    // edge sample (synchronized, delayed stream), M1 capture
  std::int64_t m2_edge_sample = 0;    // ... of the M2 capture
  std::int64_t m1_source_sample = 0;  // input sample whose L1 level produced the M1 edge
  std::int64_t m2_source_sample = 0;  // ... the M2 edge
  Pattern m1;
  Pattern m2;
  bool accept = false;
  bool fail_open = false;  // accepted without consulting a table (bypass, az invalid, empty)
  bool out_of_contract = false;  // decided while an input delay was out of contract
};

class CycleReference : public BoardModel {
 public:
  CycleReference(const Tables& tables, const CycleTiming& timing);

  const char* name() const override { return "reference"; }
  BoardOutputs step(const RawInputs& in) override;

  // The decision shown after the last step, if that step showed one.
  const std::optional<DecisionTrace>& last_decision() const { return last_decision_; }
  // Number of steps taken so far = index of the next step.
  std::int64_t steps() const { return step_; }
  const CycleTiming& timing() const { return timing_; }

 private:
  struct Capture {
    std::int64_t edge_sample = 0;
    std::int64_t source_sample = 0;
    Pattern pattern;
  };

  // The Az age (TIMING.md step 10): a millisecond tick counted from reset, the age in ms since
  // the last Az write in force, and whether it has reached the limit.
  struct AzAge {
    std::int64_t cycles_into_ms = 0;
    int age_ms = 0;
    bool stale = false;
  };

  // One step's samples of the lines and the input step they came in at.
  struct Sample {
    TelescopeLines lines;
    std::int64_t source_step = -1;  // -1: no sample (all lines low)
  };

  struct Telescope {
    std::deque<TelescopeLines> sync;     // the core's synchronizer flip-flops, oldest first
    // The delay line: slot (s mod size) holds the sample that leaves at step s (size
    // max_delay + 1), with the step it leaves, so that a stale slot reads as empty.
    std::vector<std::pair<std::int64_t, Sample>> leaving;
    std::deque<Sample> line_register;    // the delayed, masked samples of the last line_stages
    bool previous_l1 = false;            // L1 of the stream's previous sample
    std::optional<std::int64_t> busy_since;  // edge sample of the capture that made it busy
    std::optional<Capture> open;         // the capture whose window is running
    std::vector<Capture> unpaired;       // completed, not paired yet, ordered by edge sample
  };

  void clear();
  void advance_veto_and_show(BoardOutputs& out);
  // Synchronizer, delay, edge and capture of one telescope at the current step; returns the
  // capture that completed at this step, if any.
  std::optional<Capture> advance_front_end(Telescope& t, const TelescopeLines& raw,
                                           unsigned delay, const Pattern& mask);
  void advance_az_age(const RawInputs& ctrl);
  TelescopeLines synchronize(Telescope& t, const TelescopeLines& raw) const;
  Sample delay_line(Telescope& t, const TelescopeLines& z, unsigned delay) const;
  Sample line_register(Telescope& t, const Sample& delayed) const;
  // The inputs presented `lag` steps before the current one (all zero before the start or the
  // last reset).
  const RawInputs& presented(int lag) const;
  bool is_busy(const Telescope& t, std::int64_t sample) const;
  // Pairs the capture of `own` with edge sample own_edge, if it is still unpaired, with the
  // earliest unpaired capture of `other` within C; both leave their lists.
  std::optional<DecisionTrace> try_pair(Telescope& own, std::int64_t own_edge, Telescope& other,
                                        bool own_is_m1);
  void drop_stale(Telescope& t) const;
  void decide_pair(DecisionTrace& trace, const RawInputs& ctrl, bool az_stale,
                   bool delay_out_of_contract) const;

  const Tables& tables_;
  CycleTiming timing_;
  std::int64_t step_ = 0;
  std::int64_t reset_step_ = 0;  // the first step after the last reset (0 without one)
  // The inputs presented at the last steps, newest first (all zero at the start and after a
  // reset), for the slow control in force: presented(1) for delays, masks and the Az age,
  // presented(table_control_stages - 1) for the decision of a pair formed at this step.
  // Their trigger lines are not used.
  std::deque<RawInputs> presented_;
  AzAge az_age_;       // after the previous step
  // The Az age after the last steps and the limit in force at them, newest first: az_stale
  // after step n compares the age after step n - 3 with the limit in force at step n - 2
  // (az_stale_lag_cycles = 3).
  std::deque<int> age_history_;
  std::deque<unsigned> limit_history_;
  Telescope m1_;
  Telescope m2_;
  std::deque<DecisionTrace> decision_queue_;  // pairs waiting to be shown next step
  int veto_counter_ = 0;                      // steps the veto line stays high
  std::optional<DecisionTrace> last_decision_;
};

}  // namespace topo
