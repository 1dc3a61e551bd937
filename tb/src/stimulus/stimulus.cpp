// The Stimulus record: adding triggers, and finalize()'s sorting and checks.
#include "topo_tb/stimulus.hpp"

#include <algorithm>
#include <unordered_set>

#include "stimulus_parts.hpp"

namespace topo {

namespace {

using stimulus_parts::require;

std::size_t slot(TelescopeId t) { return static_cast<std::size_t>(t); }

}  // namespace

std::int64_t Stimulus::add(TelescopeId t, L1Trigger trigger) {
  trigger.id = next_id_++;
  triggers[slot(t)].push_back(trigger);
  return trigger.id;
}

void Stimulus::finalize() {
  auto by_time = [](const auto& a, const auto& b) { return a.t_ps < b.t_ps; };
  std::unordered_set<std::int64_t> ids;
  std::int64_t last_start = 0;
  for (std::size_t t = 0; t < 2; ++t) {
    std::stable_sort(triggers[t].begin(), triggers[t].end(), by_time);
    index_[t].clear();
    for (std::size_t i = 0; i < triggers[t].size(); ++i) {
      const L1Trigger& trig = triggers[t][i];
      require(trig.width_ps > 0, "stimulus: trigger " + std::to_string(trig.id) +
                                     " has a non-positive width " + std::to_string(trig.width_ps));
      require(ids.insert(trig.id).second,
              "stimulus: trigger id " + std::to_string(trig.id) + " is used twice");
      index_[t][trig.id] = i;
      last_start = std::max({last_start, trig.t_ps, trig.t_ps + trig.mc_offset_ps});
      next_id_ = std::max(next_id_, trig.id + 1);
    }
  }
  std::stable_sort(controls.begin(), controls.end(), by_time);
  std::stable_sort(resets.begin(), resets.end(), by_time);
  std::vector<ControlState> states{initial};
  for (const ControlChange& c : controls) {
    states.push_back(c.state);
    last_start = std::max(last_start, c.t_ps);
  }
  for (const ControlState& s : states) {
    const unsigned max_delay = TimingContract::max_input_delay_cycles;
    require(s.mode <= 3, "stimulus: mode " + std::to_string(s.mode) + " does not fit 2 bits");
    require(s.m1_delay <= max_delay && s.m2_delay <= max_delay,
            "stimulus: input delay above " + std::to_string(max_delay) + " cycles");
  }
  for (const ResetPulse& r : resets) {
    require(r.width_ps > 0, "stimulus: reset pulse with a non-positive width");
    last_start = std::max(last_start, r.t_ps);
  }
  std::sort(az_writes.begin(), az_writes.end());
  if (!az_writes.empty()) last_start = std::max(last_start, az_writes.back());
  std::stable_sort(faults.begin(), faults.end(),
                   [](const LineFault& a, const LineFault& b) { return a.from_ps < b.from_ps; });
  for (const LineFault& f : faults) {
    require(f.line >= LineFault::l1_line && f.line < n_macrocells,
            "stimulus: fault on line " + std::to_string(f.line) + " (L1 is -1, macrocells 0.." +
                std::to_string(n_macrocells - 1) + ")");
    require(f.to_ps > f.from_ps, "stimulus: fault that ends before it starts");
    last_start = std::max(last_start, f.from_ps);
  }
  for (const GammaEvent& g : gammas) {
    require(index_of(TelescopeId::m1, g.m1_id) && index_of(TelescopeId::m2, g.m2_id),
            "stimulus: gamma event refers to an unknown trigger id");
  }
  require(end_ps > last_start, "stimulus: end_ps " + std::to_string(end_ps) +
                                   " does not lie after the last pulse or change at " +
                                   std::to_string(last_start) + " ps");
}

std::optional<std::size_t> Stimulus::index_of(TelescopeId t, std::int64_t id) const {
  const auto& index = index_[slot(t)];
  auto it = index.find(id);
  if (it == index.end()) return std::nullopt;
  return it->second;
}
unsigned largest_delay(const Stimulus& stimulus, TelescopeId telescope) {
  const auto of = [&](const ControlState& s) {
    return telescope == TelescopeId::m1 ? s.m1_delay : s.m2_delay;
  };
  unsigned largest = of(stimulus.initial);
  for (const ControlChange& c : stimulus.controls) largest = std::max(largest, of(c.state));
  return largest;
}

unsigned largest_delay(const Stimulus& stimulus) {
  return std::max(largest_delay(stimulus, TelescopeId::m1),
                  largest_delay(stimulus, TelescopeId::m2));
}

void fix_delay(Stimulus& stimulus, TelescopeId telescope, unsigned delay) {
  const auto set = [&](ControlState& s) {
    (telescope == TelescopeId::m1 ? s.m1_delay : s.m2_delay) = delay;
  };
  set(stimulus.initial);
  for (ControlChange& c : stimulus.controls) set(c.state);
}

std::optional<std::string> delay_contract_warning(const std::string& subject, unsigned delay,
                                                  const CycleTiming& timing) {
  const auto limit = static_cast<unsigned>(timing.max_contract_delay_cycles);
  if (delay <= limit) return std::nullopt;
  return subject + " is out of contract at " + std::to_string(timing.clock_mhz) +
         " MHz: above " + std::to_string(limit) +
         " cycles, the largest input delay whose decisions meet the prescaler's latch " +
         std::to_string(timing.prescaler_latch_ps / 1000) +
         " ns after the later L1 (sim/TIMING.md); legal for the DELAY register, but the board "
         "raises delay_out_of_contract and does not veto while such a delay is in force";
}

std::vector<std::string> stimulus_delay_warnings(const Stimulus& stimulus,
                                                 const CycleTiming& timing,
                                                 std::vector<TelescopeId> fixed) {
  std::vector<std::string> warnings;
  for (TelescopeId t : {TelescopeId::m1, TelescopeId::m2}) {
    if (std::find(fixed.begin(), fixed.end(), t) != fixed.end()) continue;
    const unsigned delay = largest_delay(stimulus, t);
    const std::string subject = "scenario " + stimulus.scenario + ": a " +
                                (t == TelescopeId::m1 ? "MAGIC-I" : "MAGIC-II") +
                                " input delay of " + std::to_string(delay) + " cycles";
    if (auto w = delay_contract_warning(subject, delay, timing)) warnings.push_back(*w);
  }
  return warnings;
}

}  // namespace topo
