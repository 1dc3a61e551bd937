// Helpers for the hand-worked timelines: a script of raw inputs per step, a run of the
// reference over it, and the steps at which an output is high.
#pragma once

#include <functional>
#include <initializer_list>
#include <vector>

#include "topo/board_io.hpp"
#include "topo/cycle_reference.hpp"
#include "topo/tables.hpp"
#include "topo/timing_contract.hpp"

namespace topo_test {

inline const topo::Tables& project_tables() {
  static const topo::Tables tables = topo::load_tables(topo::TableFiles::project_defaults());
  return tables;
}

inline topo::Pattern cells(std::initializer_list<int> ids) {
  topo::Pattern p;
  for (int id : ids) p.set(static_cast<std::size_t>(id));
  return p;
}

// Az turn values inside the 19-49 and 49-79 degree bins.
inline constexpr std::uint16_t az_30deg = 5461;   // 29.998 deg
inline constexpr std::uint16_t az_60deg = 10923;  // 60.002 deg

// Raw inputs for steps 0 .. n-1: Az valid at 30 degrees, az_tables mode, no delay.
//
// The trigger lines are written as the pins carry them: "raw step n" is the cycle of clock edge
// n, in which the DDR input register takes the samples x[n] (TIMING.md); the core's inputs of
// step n + 1 hold them. A line high at raw steps a .. b is high in both samples of each; the
// *_samples variants address single samples, 2 n + h (h = 0 rise, 1 fall). The other inputs
// (slow control, reset) are those of the step itself.
class Script {
 public:
  explicit Script(int steps) : in_(static_cast<std::size_t>(steps)) {
    for (auto& s : in_) {
      s.az_turn = az_30deg;
      s.az_valid = true;
    }
  }
  // L1 and macrocell lines of a telescope high at raw steps first .. first+length-1.
  Script& pulse(int telescope, int first, int length, topo::Pattern mc) {
    l1(telescope, first, length);
    return macrocells(telescope, first, length, mc);
  }
  Script& l1(int telescope, int first, int length) {
    return l1_samples(telescope, 2 * first, 2 * length);
  }
  Script& macrocells(int telescope, int first, int length, topo::Pattern mc) {
    return macrocell_samples(telescope, 2 * first, 2 * length, mc);
  }
  // The same for samples first .. first + length - 1 of the pins.
  Script& l1_samples(int telescope, int first, int length) {
    for (int s = first; s < first + length; ++s) sample(telescope, s).l1 = true;
    return *this;
  }
  Script& macrocell_samples(int telescope, int first, int length, topo::Pattern mc) {
    for (int s = first; s < first + length; ++s) sample(telescope, s).mc |= mc;
    return *this;
  }
  Script& pulse_samples(int telescope, int first, int length, topo::Pattern mc) {
    l1_samples(telescope, first, length);
    return macrocell_samples(telescope, first, length, mc);
  }
  // Applies a change to the inputs of steps from .. end.
  Script& from(int first, const std::function<void(topo::RawInputs&)>& change) {
    for (std::size_t n = static_cast<std::size_t>(first); n < in_.size(); ++n) change(in_[n]);
    return *this;
  }
  Script& at(int step, const std::function<void(topo::RawInputs&)>& change) {
    change(in_.at(static_cast<std::size_t>(step)));
    return *this;
  }
  // The inputs of every step: the trigger lines one step after the pins (the DDR register).
  std::vector<topo::RawInputs> inputs() const {
    std::vector<topo::RawInputs> in = in_;
    for (std::size_t n = 0; n < in.size(); ++n) {
      const bool held = n >= io_stages && n - io_stages < pins_.size();
      in[n].m1 = held ? pins_[n - io_stages].m1 : topo::TelescopeLines{};
      in[n].m2 = held ? pins_[n - io_stages].m2 : topo::TelescopeLines{};
    }
    return in;
  }

 private:
  static constexpr std::size_t io_stages = topo::BoardTiming<200>::io_register_stages;
  struct Pins {
    topo::TelescopeLines m1, m2;
  };
  topo::LineSample& sample(int telescope, int s) {
    if (pins_.size() < in_.size()) pins_.resize(in_.size());
    Pins& p = pins_.at(static_cast<std::size_t>(s / 2));
    return (telescope == 1 ? p.m1 : p.m2).sample(s % 2);
  }
  std::vector<topo::RawInputs> in_;
  std::vector<Pins> pins_;
};

inline std::vector<topo::BoardOutputs> run(topo::BoardModel& model, const Script& script) {
  std::vector<topo::BoardOutputs> out;
  for (const auto& in : script.inputs()) out.push_back(model.step(in));
  return out;
}

inline std::vector<topo::BoardOutputs> run_reference(const Script& script,
                                                     const topo::CycleTiming& timing) {
  topo::CycleReference ref(project_tables(), timing);
  return run(ref, script);
}

inline std::vector<int> steps_where(const std::vector<topo::BoardOutputs>& out,
                                    const std::function<bool(const topo::BoardOutputs&)>& pred) {
  std::vector<int> steps;
  for (std::size_t n = 0; n < out.size(); ++n) {
    if (pred(out[n])) steps.push_back(static_cast<int>(n));
  }
  return steps;
}

inline std::vector<int> decision_steps(const std::vector<topo::BoardOutputs>& out) {
  return steps_where(out, [](const topo::BoardOutputs& o) { return o.decision_valid; });
}

inline std::vector<int> veto_steps(const std::vector<topo::BoardOutputs>& out) {
  return steps_where(out, [](const topo::BoardOutputs& o) { return o.veto; });
}

inline std::vector<int> az_stale_steps(const std::vector<topo::BoardOutputs>& out) {
  return steps_where(out, [](const topo::BoardOutputs& o) { return o.az_stale; });
}

// The traces of the decisions the reference shows over the script, in order.
inline std::vector<topo::DecisionTrace> decision_traces(const Script& script,
                                                        const topo::CycleTiming& timing) {
  topo::CycleReference ref(project_tables(), timing);
  std::vector<topo::DecisionTrace> shown;
  for (const auto& in : script.inputs()) {
    if (ref.step(in).decision_valid) shown.push_back(*ref.last_decision());
  }
  return shown;
}

inline std::vector<int> range(int first, int last) {  // first .. last inclusive
  std::vector<int> r;
  for (int n = first; n <= last; ++n) r.push_back(n);
  return r;
}

inline topo::CycleTiming timing200() { return topo::CycleTiming::of<topo::BoardTiming<200>>(); }

}  // namespace topo_test
