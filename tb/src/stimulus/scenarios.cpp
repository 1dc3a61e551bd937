// The scenario table: every scenario's name, what it is, and the builder that makes it.
#include <algorithm>

#include "stimulus_parts.hpp"

namespace topo {

namespace {

using namespace stimulus_parts;

Stimulus accidental(const ScenarioConfig& cfg, const Geometry& g, const CycleTiming&) {
  return traffic(cfg, g, {});
}

Stimulus pileup(const ScenarioConfig& cfg, const Geometry& g, const CycleTiming&) {
  TrafficPlan plan;
  plan.pileup = true;
  return traffic(cfg, g, plan);
}

Stimulus gamma(const ScenarioConfig& cfg, const Geometry& g, const CycleTiming&) {
  TrafficPlan plan;
  plan.count_gammas = true;
  return traffic(cfg, g, plan);
}

TrafficPlan mixed_traffic() {
  TrafficPlan plan;
  plan.showers = true;
  return plan;
}

Stimulus mixed(const ScenarioConfig& cfg, const Geometry& g, const CycleTiming&) {
  Stimulus s = traffic(cfg, g, mixed_traffic());
  add_control_events(s, cfg, last_trigger_ps(s));
  return s;
}

// Mixed traffic (without its control events) with a fault on top.
template <void (*add_fault)(Stimulus&, const ScenarioConfig&, const CycleTiming&)>
Stimulus with_fault(const ScenarioConfig& cfg, const Geometry& g, const CycleTiming& tm) {
  Stimulus s = traffic(cfg, g, mixed_traffic());
  add_fault(s, cfg, tm);
  return s;
}

const std::vector<Scenario> table = {
    {"accidental", "accidental L1s at the reduced-threshold rates; events: MAGIC-I L1s",
     accidental},
    {"gamma", "toy showers alone; events: showers", gamma},
    {"edges", "a deterministic sweep of the timing edges; events: cases", edges},
    {"pileup", "accidental L1s at 3 MHz per telescope, without the L1 busy", pileup},
    {"mixed", "accidentals, toy showers and slow-control changes (the default)", mixed},
    {"trigger-chain", "accidental L1s alone, as the trigger-chain simulation has them",
     accidental},
    {"stuck-macrocell", "mixed traffic; MAGIC-I macrocell 9 stuck on, masked from half-time",
     with_fault<add_stuck_macrocell>},
    {"l1-faults", "mixed traffic; MAGIC-II L1 stuck on in the 2nd quarter, MAGIC-I's dead in the 3rd",
     with_fault<add_l1_faults>},
    {"az-outage", "mixed traffic; the Az written every 0.5 ms (2 ms limit) but in the middle third",
     with_fault<add_az_outage>},
    {"glitches", "mixed traffic; pulses shorter than a clock period, 1 MHz per camera",
     with_fault<add_glitches>},
    {"edge-aligned", "mixed traffic; every edge on a clock edge, sampled either way at random",
     with_fault<align_edges>},
};

}  // namespace

const std::vector<Scenario>& scenarios() { return table; }

const Scenario* find_scenario(const std::string& name) {
  for (const Scenario& s : table)
    if (name == s.name) return &s;
  return nullptr;
}

const std::vector<std::string>& scenario_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> list;
    for (const Scenario& s : table) list.emplace_back(s.name);
    return list;
  }();
  return names;
}

std::string scenario_list() {
  std::string list;
  for (const std::string& n : scenario_names()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

Stimulus generate_stimulus(const ScenarioConfig& cfg, const Geometry& g, const CycleTiming& tm) {
  require(cfg.events >= 1, "events must be at least 1, got " + std::to_string(cfg.events));
  require(cfg.pulse_width_ps > 0, "pulse_width_ps must be positive, got " +
                                      std::to_string(cfg.pulse_width_ps) + " ps");
  const Scenario* scenario = find_scenario(cfg.scenario);
  require(scenario != nullptr, "unknown scenario '" + cfg.scenario + "' (" + scenario_list() + ")");
  require(cfg.l1_rate_m1_hz.value_or(1) > 0 && cfg.l1_rate_m2_hz.value_or(1) > 0,
          "L1 rates must be positive");
  Stimulus s = scenario->build(cfg, g, tm);
  s.scenario = cfg.scenario;
  s.finalize();
  if (cfg.shower_tables) follow_tables(s, *cfg.shower_tables, cfg.seed);
  return s;
}

}  // namespace topo
