#include "topo/stimulus.hpp"

#include "topo/decision.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <unordered_set>

namespace topo {

namespace {

using Rng = std::mt19937_64;

std::size_t slot(TelescopeId t) { return static_cast<std::size_t>(t); }

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Stimulus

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

std::uint16_t az_turn_of_deg(double az_deg) {
  require(std::isfinite(az_deg), "az must be a finite number of degrees");
  const long long turn = std::llround(az_deg / 360.0 * 65536.0);
  return static_cast<std::uint16_t>(((turn % 65536) + 65536) % 65536);
}

const std::vector<std::string>& scenario_names() {
  static const std::vector<std::string> names{
      "accidental",      "gamma",     "edges",     "pileup",   "mixed",       "trigger-chain",
      "stuck-macrocell", "l1-faults", "az-outage", "glitches", "edge-aligned"};
  return names;
}

std::string scenario_list() {
  std::string list;
  for (const std::string& n : scenario_names()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

// ---------------------------------------------------------------------------------------------
// Random building blocks

namespace {

// One independent stream per random process, so that a longer run extends a shorter one.
Rng stream(std::uint64_t seed, std::uint32_t process) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    process};
  return Rng(seq);
}

std::int64_t exponential_ps(Rng& rng, double mean_ps) {
  std::exponential_distribution<double> gap(1.0 / mean_ps);
  return std::max<std::int64_t>(1, std::llround(gap(rng)));
}

bool chance(Rng& rng, double p) { return std::bernoulli_distribution(p)(rng); }

int uniform_cell(Rng& rng) { return std::uniform_int_distribution<int>(0, n_macrocells - 1)(rng); }

int random_neighbour(Rng& rng, const Geometry& g, int cell) {
  const std::vector<int>& n = g.cells.at(static_cast<std::size_t>(cell)).neighbours;
  if (n.empty()) throw std::invalid_argument("geometry: macrocell without neighbours");
  return n[std::uniform_int_distribution<std::size_t>(0, n.size() - 1)(rng)];
}

Pattern cell_pattern(int cell) { return Pattern{}.set(static_cast<std::size_t>(cell)); }

// One macrocell, now and then two neighbouring ones (paper Sec. 3.3: P2M = 0.4% P1M).
Pattern accidental_pattern(Rng& rng, const Geometry& g) {
  const int cell = uniform_cell(rng);
  Pattern p = cell_pattern(cell);
  if (chance(rng, StimulusDefaults::two_macrocell_fraction)) p.set(random_neighbour(rng, g, cell));
  return p;
}

// A candidate L1 before the L1 system's own busy is applied.
struct Candidate {
  std::int64_t t_ps = 0;
  Pattern mc;
  std::int64_t gamma = -1;  // index of the shower it belongs to, -1 for accidentals
};

using Candidates = std::array<std::vector<Candidate>, 2>;

void add_accidentals(Candidates& out, TelescopeId tel, double rate_hz, std::uint64_t seed,
                     std::int64_t until_ps, const Geometry& g) {
  Rng rng = stream(seed, 1 + static_cast<std::uint32_t>(tel));
  const double mean_gap_ps = 1e12 / rate_hz;
  for (std::int64_t t = StimulusDefaults::start_ps + exponential_ps(rng, mean_gap_ps); t < until_ps;
       t += exponential_ps(rng, mean_gap_ps)) {
    out[slot(tel)].push_back({t, accidental_pattern(rng, g), -1});
  }
}

// Showers: M2 within a few ns of M1, on the same or a neighbouring macrocell, sometimes on two
// adjacent ones; never closer than gamma_min_gap_ps to the previous shower.
void add_gammas(Candidates& out, double mean_gap_ps, std::uint64_t seed, std::int64_t until_ps,
                const Geometry& g) {
  Rng rng = stream(seed, 3);
  const std::int64_t min_gap = StimulusDefaults::gamma_min_gap_ps;
  const double extra_mean = std::max(1.0, mean_gap_ps - static_cast<double>(min_gap));
  const std::int64_t max_dt = StimulusDefaults::gamma_max_dt_ps;
  std::int64_t index = 0;
  for (std::int64_t t = StimulusDefaults::start_ps + min_gap + exponential_ps(rng, extra_mean);
       t < until_ps; t += min_gap + exponential_ps(rng, extra_mean), ++index) {
    const std::int64_t dt = std::uniform_int_distribution<std::int64_t>(-max_dt, max_dt)(rng);
    const int c1 = uniform_cell(rng);
    const int c2 = chance(rng, 0.5) ? c1 : random_neighbour(rng, g, c1);
    Pattern p1 = cell_pattern(c1);
    Pattern p2 = cell_pattern(c2);
    const double two = StimulusDefaults::gamma_second_cell_fraction;
    if (chance(rng, two)) p1.set(random_neighbour(rng, g, c1));
    if (chance(rng, two)) p2.set(random_neighbour(rng, g, c2));
    out[0].push_back({t, p1, index});
    out[1].push_back({t + dt, p2, index});
  }
}

// The L1 system issues nothing for busy_ps after each L1 it issued (paper Sec. 2.2).
void apply_l1_busy(std::vector<Candidate>& c) {
  std::stable_sort(c.begin(), c.end(),
                   [](const Candidate& a, const Candidate& b) { return a.t_ps < b.t_ps; });
  std::vector<Candidate> kept;
  for (const Candidate& x : c) {
    if (kept.empty() || x.t_ps - kept.back().t_ps >= TimingContract::busy_ps) kept.push_back(x);
  }
  c = std::move(kept);
}

struct ProcessPlan {
  double rate_m1_hz = 0;  // accidentals; 0 = none
  double rate_m2_hz = 0;
  double gamma_gap_ps = 0;    // mean gap between showers; 0 = none
  bool l1_busy = true;        // false in pile-up
  bool count_gammas = false;  // events counts showers, else MAGIC-I L1 triggers
};

double effective_rate(double rate_hz, bool busy) {
  return busy ? rate_hz / (1.0 + rate_hz * TimingContract::busy_ps * 1e-12) : rate_hz;
}

Candidates candidates_until(const ProcessPlan& plan, std::uint64_t seed, std::int64_t until_ps,
                            const Geometry& g) {
  Candidates c;
  if (plan.rate_m1_hz > 0) add_accidentals(c, TelescopeId::m1, plan.rate_m1_hz, seed, until_ps, g);
  if (plan.rate_m2_hz > 0) add_accidentals(c, TelescopeId::m2, plan.rate_m2_hz, seed, until_ps, g);
  if (plan.gamma_gap_ps > 0) add_gammas(c, plan.gamma_gap_ps, seed, until_ps, g);
  for (auto& per_telescope : c) {
    if (plan.l1_busy) {
      apply_l1_busy(per_telescope);
    } else {
      std::stable_sort(per_telescope.begin(), per_telescope.end(),
                       [](const Candidate& a, const Candidate& b) { return a.t_ps < b.t_ps; });
    }
  }
  return c;
}

// Showers whose two L1s both survived, in time order of their M1 L1.
std::vector<std::int64_t> complete_gammas(const Candidates& c) {
  std::unordered_set<std::int64_t> in_m2;
  for (const Candidate& x : c[1]) {
    if (x.gamma >= 0) in_m2.insert(x.gamma);
  }
  std::vector<std::int64_t> complete;
  for (const Candidate& x : c[0]) {
    if (x.gamma >= 0 && in_m2.count(x.gamma)) complete.push_back(x.gamma);
  }
  return complete;
}

// Time up to which triggers are kept once `events` of the counted kind exist; nullopt if the
// candidates do not hold that many yet.
std::optional<std::int64_t> cut_time(const Candidates& c, const ProcessPlan& plan,
                                     std::int64_t events) {
  const auto n = static_cast<std::size_t>(events);
  if (!plan.count_gammas) {
    if (c[0].size() < n) return std::nullopt;
    return c[0][n - 1].t_ps;
  }
  const std::vector<std::int64_t> complete = complete_gammas(c);
  if (complete.size() < n) return std::nullopt;
  std::int64_t cut = 0;
  for (const auto& per_telescope : c) {
    for (const Candidate& x : per_telescope) {
      if (x.gamma == complete[n - 1]) cut = std::max(cut, x.t_ps);
    }
  }
  return cut;
}

Stimulus assemble(const Candidates& c, std::int64_t cut_m1_ps, std::int64_t cut_m2_ps,
                  std::int64_t max_gammas, std::int64_t pulse_width_ps) {
  Stimulus s;
  std::unordered_map<std::int64_t, GammaEvent> showers;
  std::unordered_map<std::int64_t, int> parts;
  const std::int64_t cuts[2] = {cut_m1_ps, cut_m2_ps};
  for (std::size_t t = 0; t < 2; ++t) {
    for (const Candidate& x : c[t]) {
      if (x.t_ps > cuts[t]) break;
      L1Trigger trig;
      trig.t_ps = x.t_ps;
      trig.mc = x.mc;
      trig.width_ps = pulse_width_ps;
      const std::int64_t id = s.add(static_cast<TelescopeId>(t), trig);
      if (x.gamma < 0) continue;
      (t == 0 ? showers[x.gamma].m1_id : showers[x.gamma].m2_id) = id;
      ++parts[x.gamma];
    }
  }
  for (std::int64_t shower : complete_gammas(c)) {
    if (static_cast<std::int64_t>(s.gammas.size()) >= max_gammas) break;
    if (parts[shower] == 2) s.gammas.push_back(showers[shower]);
  }
  return s;
}

std::int64_t last_trigger_ps(const Stimulus& s) {
  std::int64_t last = StimulusDefaults::start_ps;
  for (const auto& per_telescope : s.triggers) {
    if (!per_telescope.empty()) last = std::max(last, per_telescope.back().t_ps);
  }
  return last;
}

// Generates for a guessed duration and doubles it until enough events exist; each process has
// its own random stream, so the result does not depend on the guess.
Stimulus from_processes(const ProcessPlan& plan, const ScenarioConfig& cfg, const Geometry& g) {
  double per_event_ps = plan.count_gammas ? plan.gamma_gap_ps : 0.0;
  if (!plan.count_gammas) {
    double rate = plan.rate_m1_hz;
    if (plan.gamma_gap_ps > 0) rate += 1e12 / plan.gamma_gap_ps;
    per_event_ps = 1e12 / effective_rate(rate, plan.l1_busy);
  }
  double duration_ps = 1.2 * per_event_ps * static_cast<double>(cfg.events) + 1e6;
  for (;;) {
    const auto until = StimulusDefaults::start_ps + static_cast<std::int64_t>(duration_ps);
    const Candidates c = candidates_until(plan, cfg.seed, until, g);
    if (const auto cut = cut_time(c, plan, cfg.events)) {
      // MAGIC-I ends with its last counted L1; MAGIC-II may still see that shower's partner.
      const std::int64_t cut_m2 =
          plan.count_gammas ? *cut : *cut + StimulusDefaults::gamma_max_dt_ps;
      const std::int64_t max_gammas =
          plan.count_gammas ? cfg.events : std::numeric_limits<std::int64_t>::max();
      return assemble(c, *cut, cut_m2, max_gammas, cfg.pulse_width_ps);
    }
    duration_ps *= 2;
  }
}

ControlState base_control(const ScenarioConfig& cfg) {
  ControlState s;
  s.az_turn = az_turn_of_deg(cfg.az_deg.value_or(StimulusDefaults::default_az_deg));
  s.az_valid = true;
  s.mode = static_cast<unsigned>(ModeCode::az_tables);
  return s;
}

// "mixed": now and then the Az moves (unless fixed by the user), az_valid drops for a while or
// the mode leaves az_tables for a while.
void add_control_events(Stimulus& s, const ScenarioConfig& cfg, std::int64_t until_ps) {
  Rng rng = stream(cfg.seed, 4);
  ControlState base = s.initial;
  const unsigned temporary_modes[] = {static_cast<unsigned>(ModeCode::ring),
                                      static_cast<unsigned>(ModeCode::bypass),
                                      static_cast<unsigned>(ModeCode::reserved)};
  const double mean = StimulusDefaults::control_mean_interval_ps;
  for (std::int64_t t = StimulusDefaults::start_ps + exponential_ps(rng, mean); t < until_ps;
       t += exponential_ps(rng, mean)) {
    const int kinds = cfg.az_deg ? 2 : 3;
    const int kind = std::uniform_int_distribution<int>(0, kinds - 1)(rng);
    ControlState changed = base;
    std::int64_t lasts = 0;
    if (kind == 0) {
      changed.az_valid = false;
      lasts = StimulusDefaults::valid_drop_ps;
    } else if (kind == 1) {
      changed.mode = temporary_modes[std::uniform_int_distribution<int>(0, 2)(rng)];
      lasts = StimulusDefaults::mode_change_ps;
    } else {
      changed.az_turn = static_cast<std::uint16_t>(rng() & 0xffff);
      base = changed;
    }
    s.controls.push_back({t, changed});
    if (lasts > 0) {
      s.controls.push_back({t + lasts, base});
      t += lasts;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// "edges": a deterministic sweep of the timing edges, one case per slot of the clock grid.

// Clock periods a pulse of this width spans, rounded up: a macrocell pulse that starts this many
// periods before its L1 has ended before the L1's first sample, whatever the phase.
std::int64_t pulse_cycles(std::int64_t width_ps, const CycleTiming& tm) {
  return (width_ps + tm.period_ps - 1) / tm.period_ps;
}

// Quiet steps before a case's reference time: room for an L1 up to C + 1 cycles early or a
// macrocell pulse pulse_cycles early, and for the delay line.
std::int64_t edge_lead_cycles(const CycleTiming& tm, std::int64_t width_ps) {
  return std::max<std::int64_t>(tm.coincidence_cycles + 1, pulse_cycles(width_ps, tm)) +
         tm.max_delay_cycles + 7;
}

struct EdgeContext {
  Stimulus& s;
  Rng& rng;
  const Geometry& g;
  const CycleTiming& timing;
  std::int64_t t0;  // reference time of the case, on the clock grid (step t0 / T)
  ControlState base;
  std::int64_t width_ps;  // the scenario's pulse width
  int m1_cell = 0;

  std::int64_t T() const { return timing.period_ps; }

  // An L1 with its macrocell pulse, both of the scenario's width.
  std::int64_t l1(TelescopeId tel, std::int64_t rel_ps) { return l1(tel, rel_ps, width_ps, 0); }
  std::int64_t l1(TelescopeId tel, std::int64_t rel_ps, std::int64_t width,
                  std::int64_t mc_offset) {
    // MAGIC-II on MAGIC-I's macrocell or a neighbour half of the time, so verdicts vary.
    int cell = uniform_cell(rng);
    if (tel == TelescopeId::m1) m1_cell = cell;
    if (tel == TelescopeId::m2 && chance(rng, 0.5)) cell = random_neighbour(rng, g, m1_cell);
    L1Trigger trig;
    trig.t_ps = t0 + rel_ps;
    trig.mc = cell_pattern(cell);
    trig.mc_offset_ps = mc_offset;
    trig.width_ps = width;
    return s.add(tel, trig);
  }
  void coincidence(std::int64_t dt_ps) {
    l1(TelescopeId::m1, 0);
    l1(TelescopeId::m2, dt_ps);
  }
  void control_at(std::int64_t rel_ps, const std::function<void(ControlState&)>& change) {
    ControlState state = base;
    change(state);
    s.controls.push_back({t0 + rel_ps, state});
  }
  void slot_control(const std::function<void(ControlState&)>& change) {
    change(base);
    s.controls.push_back({t0 - lead_cycles() * T(), base});
  }
  void reset_step(std::int64_t rel_steps) { s.resets.push_back({t0 + rel_steps * T(), T()}); }
  std::int64_t lead_cycles() const { return edge_lead_cycles(timing, width_ps); }
  // Steps from the reference step to the pairing step of two L1s at phase 0 and zero delay.
  std::int64_t pair_rel() const { return timing.front_latency_cycles + timing.window_cycles - 1; }
};

using EdgeCase = std::function<void(EdgeContext&)>;

void add_time_difference_cases(std::vector<EdgeCase>& cases, const CycleTiming& tm) {
  const std::int64_t T = tm.period_ps;
  const int C = tm.coincidence_cycles;
  for (std::int64_t phase : {std::int64_t{0}, std::int64_t{1}, T / 2, T - 1}) {
    for (int dc : {-(C + 1), -C, -(C - 1), -1, 0, 1, C - 1, C, C + 1}) {
      for (std::int64_t extra : {std::int64_t{-1}, std::int64_t{0}, std::int64_t{1}}) {
        cases.push_back([=](EdgeContext& c) {
          c.l1(TelescopeId::m1, phase);
          c.l1(TelescopeId::m2, phase + dc * T + extra);
        });
      }
    }
  }
}

// The macrocell pulse starts `off` periods from its L1: early enough (-n, n = pulse_cycles) to
// have ended before the window opens, one period later (its last sample may fall into the
// window, depending on the phase), just before or with the L1, and around the window's end.
void add_window_cases(std::vector<EdgeCase>& cases, const CycleTiming& tm,
                      std::int64_t width_ps) {
  const std::int64_t T = tm.period_ps;
  const std::int64_t W = tm.window_cycles;
  const std::int64_t n = pulse_cycles(width_ps, tm);
  std::vector<std::int64_t> offsets{-n, -(n - 1), -1, 0, W - 2, W - 1, W, W + 1};
  std::sort(offsets.begin(), offsets.end());
  offsets.erase(std::unique(offsets.begin(), offsets.end()), offsets.end());
  for (std::int64_t phase : {std::int64_t{0}, T / 2, T - 1}) {
    for (std::int64_t off : offsets) {
      cases.push_back([=](EdgeContext& c) {
        c.l1(TelescopeId::m1, phase, c.width_ps, off * T);
        c.l1(TelescopeId::m2, 0);
      });
    }
  }
}

void add_busy_cases(std::vector<EdgeCase>& cases, const CycleTiming& tm) {
  const std::int64_t T = tm.period_ps;
  const int B = tm.busy_cycles;
  for (std::int64_t phase : {std::int64_t{0}, T / 2}) {
    for (int k : {B - 1, B, B + 1}) {
      cases.push_back([=](EdgeContext& c) {
        c.l1(TelescopeId::m1, phase);
        c.l1(TelescopeId::m1, phase + k * T);  // during busy / at e+B / after it
        c.l1(TelescopeId::m2, phase + (k + 2) * T);
      });
    }
  }
}

// MAGIC-I pulses from 1 ps to just over a period, whatever the scenario's width: what the
// sampling of a short pulse gives depends on the clock alone.
void add_short_pulse_cases(std::vector<EdgeCase>& cases, const CycleTiming& tm) {
  const std::int64_t T = tm.period_ps;
  for (std::int64_t width : {std::int64_t{1}, T / 4, T / 2, T - 1, T, T + 1}) {
    for (std::int64_t phase : {std::int64_t{0}, std::int64_t{1}, T / 2, T - 1}) {
      cases.push_back([=](EdgeContext& c) {
        c.l1(TelescopeId::m1, phase, width, 0);
        c.l1(TelescopeId::m2, 0);
      });
    }
  }
}

void add_control_cases(std::vector<EdgeCase>& cases, const CycleTiming& tm) {
  const std::int64_t T = tm.period_ps;
  for (int j : {-1, 0, 1}) {
    cases.push_back([=](EdgeContext& c) {  // Az flips to the opposite side near pairing
      c.coincidence(0);
      c.control_at((c.pair_rel() + j) * T, [](ControlState& s) {
        s.az_turn = static_cast<std::uint16_t>(s.az_turn + 32768);
      });
    });
    for (unsigned mode : {1u, 2u, 3u}) {
      cases.push_back([=](EdgeContext& c) {
        c.coincidence(0);
        c.control_at((c.pair_rel() + j) * T, [=](ControlState& s) { s.mode = mode; });
      });
    }
    cases.push_back([=](EdgeContext& c) {
      c.coincidence(0);
      c.control_at((c.pair_rel() + j) * T, [](ControlState& s) { s.az_valid = false; });
    });
  }
}

// Resets before the L1 reaches the synchronizer, in it, on the edge, window, pairing and
// decision steps, and on the last step of a veto: that one comes after the prescaler's latch
// (2 + W + H - 1 steps are at least 107 ns), so it tests the veto counter's reset without
// taking a latched decision off the line.
void add_reset_cases(std::vector<EdgeCase>& cases, const CycleTiming& tm) {
  const int W = tm.window_cycles;
  const int last_veto_step = 2 + W + tm.veto_hold_cycles - 1;
  for (int j : {-2, -1, 0, 1, 2, 3, W, W + 1, W + 2, last_veto_step}) {
    cases.push_back([=](EdgeContext& c) {
      c.coincidence(0);
      c.reset_step(j);
    });
  }
}

void add_delay_cases(std::vector<EdgeCase>& cases, const CycleTiming& tm) {
  const std::int64_t T = tm.period_ps;
  const int C = tm.coincidence_cycles;
  const auto D = static_cast<unsigned>(tm.max_delay_cycles);
  const std::pair<unsigned, unsigned> settings[] = {{1, 0}, {0, 1}, {3, 7}, {D, 0}, {0, D}, {D, D}};
  for (auto [d1, d2] : settings) {
    for (int dc : {0, C, -C, C + 1}) {
      cases.push_back([=](EdgeContext& c) {
        c.slot_control([=](ControlState& s) {
          s.m1_delay = d1;
          s.m2_delay = d2;
        });
        c.coincidence(dc * T);
      });
    }
  }
  const unsigned step_delay = std::min(5u, D);
  for (int j = 0; j <= 4; ++j) {  // the M1 delay changes while the pulse is in the pipeline
    for (bool up : {true, false}) {
      cases.push_back([=](EdgeContext& c) {
        c.slot_control([=](ControlState& s) { s.m1_delay = up ? 0 : step_delay; });
        c.coincidence(0);
        c.control_at(j * T, [=](ControlState& s) { s.m1_delay = up ? step_delay : 0; });
      });
    }
  }
}

std::vector<EdgeCase> edge_cases(const CycleTiming& tm, std::int64_t width_ps) {
  std::vector<EdgeCase> cases;
  add_time_difference_cases(cases, tm);
  add_window_cases(cases, tm, width_ps);
  add_busy_cases(cases, tm);
  add_short_pulse_cases(cases, tm);
  add_control_cases(cases, tm);
  add_reset_cases(cases, tm);
  add_delay_cases(cases, tm);
  return cases;
}

Stimulus edges(const ScenarioConfig& cfg, const Geometry& g, const CycleTiming& tm) {
  const std::int64_t width = cfg.pulse_width_ps;
  const std::vector<EdgeCase> cases = edge_cases(tm, width);
  const std::int64_t T = tm.period_ps;
  const std::int64_t lead = edge_lead_cycles(tm, width);
  // The decisions, the prescaler's latch (with margin) and the end of the last pulse.
  const std::int64_t body = 2 * tm.busy_cycles + tm.coincidence_cycles + tm.veto_hold_cycles +
                            tm.max_delay_cycles + tm.window_cycles + 24 +
                            cycles_of(200'000, T) + pulse_cycles(width, tm);
  const std::int64_t slot_ps = (lead + body) * T;
  const std::int64_t first_ps = (StimulusDefaults::start_ps / T + 1) * T;

  Stimulus s;
  s.initial = base_control(cfg);
  Rng rng = stream(cfg.seed, 5);
  for (std::int64_t i = 0; i < cfg.events; ++i) {
    EdgeContext c{s, rng, g, tm, first_ps + i * slot_ps + lead * T, s.initial, width, 0};
    c.slot_control([](ControlState&) {});  // every slot starts from the base settings
    cases[static_cast<std::size_t>(i) % cases.size()](c);
  }
  s.end_ps = first_ps + cfg.events * slot_ps + StimulusDefaults::drain_ps;
  return s;
}

// ---------------------------------------------------------------------------------------------
// Faults on top of "mixed" traffic (issue: robustness)

constexpr int stuck_macrocell = 9;  // an outer-ring macrocell

void add_stuck_macrocell(Stimulus& s, const ScenarioConfig&, const CycleTiming&) {
  s.faults.push_back({TelescopeId::m1, stuck_macrocell, true, 0, s.end_ps});
  ControlState masked = s.initial;
  masked.m1_mask.set(stuck_macrocell);
  s.controls.push_back({s.end_ps / 2, masked});
}

void add_l1_faults(Stimulus& s, const ScenarioConfig&, const CycleTiming&) {
  const std::int64_t quarter = s.end_ps / 4;
  s.faults.push_back({TelescopeId::m2, LineFault::l1_line, true, quarter, 2 * quarter});
  s.faults.push_back({TelescopeId::m1, LineFault::l1_line, false, 2 * quarter, 3 * quarter});
}

void add_az_outage(Stimulus& s, const ScenarioConfig&, const CycleTiming&) {
  constexpr std::int64_t write_interval_ps = 500'000'000;  // 0.5 ms
  s.initial.az_timeout_ms = 2;
  const std::int64_t third = s.end_ps / 3;
  for (std::int64_t t = 0; t < s.end_ps; t += write_interval_ps) {
    if (t < third || t >= 2 * third) s.az_writes.push_back(t);
  }
}

void add_glitches(Stimulus& s, const ScenarioConfig& cfg, const CycleTiming& tm) {
  constexpr double glitch_rate_hz = 1e6;  // per camera, over all 20 lines
  Rng rng = stream(cfg.seed, 7);
  std::uniform_int_distribution<int> line(LineFault::l1_line, n_macrocells - 1);
  std::uniform_int_distribution<std::int64_t> width(1, tm.period_ps - 1);
  for (TelescopeId tel : {TelescopeId::m1, TelescopeId::m2}) {
    for (std::int64_t t = exponential_ps(rng, 1e12 / glitch_rate_hz); t < s.end_ps;
         t += exponential_ps(rng, 1e12 / glitch_rate_hz)) {
      s.faults.push_back({tel, line(rng), true, t, t + width(rng)});
    }
  }
}

// Every pulse edge on a clock edge: trigger times, offsets and widths in whole periods.
void align_edges(Stimulus& s, const ScenarioConfig& cfg, const CycleTiming& tm) {
  const std::int64_t T = tm.period_ps;
  auto round_to_period = [T](std::int64_t t) { return (t + T / 2) / T * T; };
  for (auto& list : s.triggers) {
    for (L1Trigger& trig : list) {
      trig.t_ps = round_to_period(trig.t_ps);
      trig.mc_offset_ps = round_to_period(trig.mc_offset_ps);
      trig.width_ps = std::max(T, round_to_period(trig.width_ps));
    }
  }
  s.edge_resolution_seed = cfg.seed;
}

// The fault scenarios and what each puts on top of the mixed traffic.
struct FaultScenario {
  const char* name;
  void (*add)(Stimulus&, const ScenarioConfig&, const CycleTiming&);
};
constexpr FaultScenario fault_scenarios[] = {{"stuck-macrocell", add_stuck_macrocell},
                                             {"l1-faults", add_l1_faults},
                                             {"az-outage", add_az_outage},
                                             {"glitches", add_glitches},
                                             {"edge-aligned", align_edges}};

const FaultScenario* fault_scenario(const std::string& name) {
  for (const FaultScenario& f : fault_scenarios)
    if (name == f.name) return &f;
  return nullptr;
}

// The control state in force at time t (controls sorted by time, as finalize() leaves them).
ControlState control_at(const Stimulus& s, std::int64_t t_ps) {
  ControlState state = s.initial;
  for (const ControlChange& c : s.controls) {
    if (c.t_ps > t_ps) break;
    state = c.state;
  }
  return state;
}

// See ScenarioConfig::shower_tables.
void follow_tables(Stimulus& s, const Tables& tables, std::uint64_t seed) {
  Rng rng = stream(seed, 5);
  for (const GammaEvent& g : s.gammas) {
    L1Trigger& t1 = s.triggers[0][*s.index_of(TelescopeId::m1, g.m1_id)];
    L1Trigger& t2 = s.triggers[1][*s.index_of(TelescopeId::m2, g.m2_id)];
    const double az_deg = control_at(s, t1.t_ps).az_turn * 360.0 / 65536.0;
    if (decide(tables, t1.mc, t2.mc, az_deg, Mode::az_tables) == Verdict::accept) continue;
    const int bin = tables.az_bins.bin_of(az_deg);
    std::vector<int> cells;
    for (int m = 0; m < n_macrocells; ++m)
      if (t1.mc.test(m)) cells.push_back(m);
    const int m1 = cells[std::uniform_int_distribution<std::size_t>(0, cells.size() - 1)(rng)];
    std::vector<int> accepted;
    for (int m = 0; m < n_macrocells; ++m)
      if (tables.az_tables[bin].selected(m1, m)) accepted.push_back(m);
    if (accepted.empty()) continue;  // a row that accepts nothing: leave the shower as it is
    t2.mc = cell_pattern(accepted[std::uniform_int_distribution<std::size_t>(0, accepted.size() - 1)(rng)]);
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------

Stimulus generate_stimulus(const ScenarioConfig& cfg, const Geometry& g, const CycleTiming& tm) {
  require(cfg.events >= 1, "events must be at least 1, got " + std::to_string(cfg.events));
  require(cfg.pulse_width_ps > 0, "pulse_width_ps must be positive, got " +
                                      std::to_string(cfg.pulse_width_ps) + " ps");
  const std::string& name = cfg.scenario;
  require(
      std::find(scenario_names().begin(), scenario_names().end(), name) != scenario_names().end(),
      "unknown scenario '" + name + "' (" + scenario_list() + ")");
  const bool pileup = name == "pileup";
  const double default_m1 =
      pileup ? StimulusDefaults::pileup_rate_hz : StimulusDefaults::l1_rate_m1_hz;
  const double default_m2 =
      pileup ? StimulusDefaults::pileup_rate_hz : StimulusDefaults::l1_rate_m2_hz;
  ProcessPlan plan;
  plan.rate_m1_hz = cfg.l1_rate_m1_hz.value_or(default_m1);
  plan.rate_m2_hz = cfg.l1_rate_m2_hz.value_or(default_m2);
  require(plan.rate_m1_hz > 0 && plan.rate_m2_hz > 0, "L1 rates must be positive");
  plan.l1_busy = !pileup;

  Stimulus s;
  if (name == "edges") {
    s = edges(cfg, g, tm);
  } else {
    if (name == "gamma") {
      plan.rate_m1_hz = plan.rate_m2_hz = 0;
      plan.gamma_gap_ps = static_cast<double>(StimulusDefaults::gamma_min_gap_ps +
                                              StimulusDefaults::gamma_mean_extra_gap_ps);
      plan.count_gammas = true;
    } else if (name == "mixed" || fault_scenario(name)) {
      require(cfg.gamma_rate_hz > 0, "gamma rate must be positive");
      plan.gamma_gap_ps = 1e12 / cfg.gamma_rate_hz;
    }
    s = from_processes(plan, cfg, g);
    s.initial = base_control(cfg);
    s.end_ps = last_trigger_ps(s) + StimulusDefaults::drain_ps;
    if (name == "mixed") add_control_events(s, cfg, last_trigger_ps(s));
    if (const FaultScenario* fault = fault_scenario(name)) fault->add(s, cfg, tm);
  }
  s.scenario = name;
  s.finalize();
  if (cfg.shower_tables) follow_tables(s, *cfg.shower_tables, cfg.seed);
  return s;
}

}  // namespace topo
