// Drives all models of a ModelSet step by step with hand-made inputs, compares their outputs
// on every step, and offers single coincidences as one call. Used by the tests that go through
// the RTL pair by pair and edge by edge.
#pragma once

#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "topo_tb/lockstep.hpp"
#include "topo_tb/models.hpp"

namespace topo::tb {

struct Decision {
  std::int64_t step = 0;  // the step after which decision_valid was high
  bool accept = false;
  Pattern m1, m2;
};

class EventDriver {
 public:
  explicit EventDriver(ModelSet& set) : set_(set) {}

  // Steps every model with `in`; returns the reference's outputs. The first step on which any
  // model differs from the reference is kept in first_mismatch().
  BoardOutputs step(const RawInputs& in) {
    std::vector<BoardModel*> models = set_.models();
    const BoardOutputs expected = models[0]->step(in);
    for (std::size_t i = 1; i < models.size(); ++i) {
      const BoardOutputs got = models[i]->step(in);
      if (got != expected && !mismatch_) {
        std::ostringstream s;
        s << "step " << step_ << ": " << models[i]->name() << " differs in";
        for (const std::string& f : differing_fields(expected, got)) s << " " << f;
        s << "\n  inputs   " << describe(in) << "\n  expected " << describe(expected)
          << "\n  got      " << describe(got);
        mismatch_ = s.str();
      }
    }
    if (expected.decision_valid)
      decisions_.push_back({step_, expected.accept, expected.decision_m1, expected.decision_m2});
    ++step_;
    return expected;
  }

  // `count` steps of the same inputs.
  void idle(const RawInputs& in, int count) {
    for (int i = 0; i < count; ++i) step(in);
  }

  // One coincidence: the controls presented until they are in force for a decision
  // (table_control_stages steps), then MAGIC-I's lines high for one step, MAGIC-II's
  // `dt_steps` later (or earlier, when negative), then quiet until every model is idle again.
  // Returns the decision, if one was made.
  std::optional<Decision> coincidence(const RawInputs& controls, const Pattern& m1,
                                      const Pattern& m2, int dt_steps = 0) {
    const std::size_t before = decisions_.size();
    idle(quiet(controls), set_.timing.table_control_stages);
    const int m1_at = dt_steps < 0 ? -dt_steps : 0;
    const int m2_at = dt_steps < 0 ? 0 : dt_steps;
    const int span = std::max(m1_at, m2_at);
    for (int n = 0; n <= span; ++n) {
      RawInputs in = controls;
      in.m1 = n == m1_at ? TelescopeLines::held(true, m1) : TelescopeLines{};
      in.m2 = n == m2_at ? TelescopeLines::held(true, m2) : TelescopeLines{};
      step(in);
    }
    idle(quiet(controls), settle_steps());
    if (decisions_.size() == before) return std::nullopt;
    return decisions_.back();
  }

  // Steps after which an event has left every register: sync, the largest delay, busy,
  // pairing, decision and the veto hold.
  int settle_steps() const { return settle_steps(set_.timing); }
  static int settle_steps(const CycleTiming& t) {
    return t.front_latency_cycles + t.max_delay_cycles + t.busy_cycles + t.coincidence_cycles +
           t.decision_latency_cycles + t.table_control_stages + t.veto_hold_cycles + 4;
  }

  static RawInputs quiet(const RawInputs& controls) {
    RawInputs in = controls;
    in.m1 = TelescopeLines{};
    in.m2 = TelescopeLines{};
    in.reset = false;
    return in;
  }

  const std::optional<std::string>& first_mismatch() const { return mismatch_; }
  const std::vector<Decision>& decisions() const { return decisions_; }
  std::int64_t steps() const { return step_; }

 private:
  ModelSet& set_;
  std::int64_t step_ = 0;
  std::optional<std::string> mismatch_;
  std::vector<Decision> decisions_;
};

// The smallest az_turn whose angle az_turn * 360 / 65536 is at least `deg` (in [0, 360)):
// the first Az value of a bin that starts at `deg`.
inline std::uint16_t az_turn_at_least(double deg) {
  const double exact = deg * 65536.0 / 360.0;
  std::int64_t t = static_cast<std::int64_t>(exact);
  while (az_deg_of_turn(t) < deg) ++t;
  while (t > 0 && az_deg_of_turn(t - 1) >= deg) --t;
  return static_cast<std::uint16_t>(t & 0xffff);
}

}  // namespace topo::tb
