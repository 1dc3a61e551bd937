// Helpers for the hand-worked timelines: a script of raw inputs per step, a run of the
// reference over it, and the steps at which an output is high.
#pragma once

#include <functional>
#include <initializer_list>
#include <vector>

#include "topo/board_io.hpp"
#include "topo/cycle_reference.hpp"
#include "topo/tables.hpp"
#include "topo_hls/config.hpp"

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
    for (int n = first; n < first + length; ++n) lines(telescope, n).l1 = true;
    return *this;
  }
  Script& macrocells(int telescope, int first, int length, topo::Pattern mc) {
    for (int n = first; n < first + length; ++n) lines(telescope, n).mc |= mc;
    return *this;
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
  const std::vector<topo::RawInputs>& inputs() const { return in_; }

 private:
  topo::TelescopeLines& lines(int telescope, int n) {
    auto& s = in_.at(static_cast<std::size_t>(n));
    return telescope == 1 ? s.m1 : s.m2;
  }
  std::vector<topo::RawInputs> in_;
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

inline topo::CycleTiming timing200() { return topo::CycleTiming::of<topo::Board200>(); }

}  // namespace topo_test
