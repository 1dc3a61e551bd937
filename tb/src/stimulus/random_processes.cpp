// The random processes of the stimulus: accidental L1s, toy showers and the L1 busy, the
// slow-control events of "mixed", and the redraw of showers onto the tables; and the small
// random draws that every generator shares.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "stimulus_parts.hpp"
#include "topo/decision.hpp"

namespace topo::stimulus_parts {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

Rng stream(std::uint64_t seed, RngStream process) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(process)};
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

namespace {

std::size_t slot(TelescopeId t) { return static_cast<std::size_t>(t); }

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
  Rng rng = stream(seed, tel == TelescopeId::m1 ? RngStream::m1_accidentals
                                            : RngStream::m2_accidentals);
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
  Rng rng = stream(seed, RngStream::showers);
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

// The control state in force at time t (controls sorted by time, as finalize() leaves them).
ControlState control_at(const Stimulus& s, std::int64_t t_ps) {
  ControlState state = s.initial;
  for (const ControlChange& c : s.controls) {
    if (c.t_ps > t_ps) break;
    state = c.state;
  }
  return state;
}

}  // namespace

std::int64_t last_trigger_ps(const Stimulus& s) {
  std::int64_t last = StimulusDefaults::start_ps;
  for (const auto& per_telescope : s.triggers) {
    if (!per_telescope.empty()) last = std::max(last, per_telescope.back().t_ps);
  }
  return last;
}

ControlState base_control(const ScenarioConfig& cfg) {
  ControlState s;
  s.az_turn = az_turn_of_deg(cfg.az_deg.value_or(StimulusDefaults::default_az_deg));
  s.az_valid = true;
  s.mode = static_cast<unsigned>(ModeCode::az_tables);
  return s;
}

Stimulus traffic(const ScenarioConfig& cfg, const Geometry& g, const TrafficPlan& t) {
  ProcessPlan plan;
  plan.rate_m1_hz = cfg.l1_rate_m1_hz.value_or(t.pileup ? StimulusDefaults::pileup_rate_hz
                                                         : StimulusDefaults::l1_rate_m1_hz);
  plan.rate_m2_hz = cfg.l1_rate_m2_hz.value_or(t.pileup ? StimulusDefaults::pileup_rate_hz
                                                         : StimulusDefaults::l1_rate_m2_hz);
  plan.l1_busy = !t.pileup;
  if (t.count_gammas) {
    plan.rate_m1_hz = plan.rate_m2_hz = 0;
    plan.gamma_gap_ps = static_cast<double>(StimulusDefaults::gamma_min_gap_ps +
                                            StimulusDefaults::gamma_mean_extra_gap_ps);
    plan.count_gammas = true;
  } else if (t.showers) {
    require(cfg.gamma_rate_hz > 0, "gamma rate must be positive");
    plan.gamma_gap_ps = 1e12 / cfg.gamma_rate_hz;
  }
  Stimulus s = from_processes(plan, cfg, g);
  s.initial = base_control(cfg);
  s.end_ps = last_trigger_ps(s) + StimulusDefaults::drain_ps;
  return s;
}

// "mixed": now and then the Az moves (unless fixed by the user), az_valid drops for a while or
// the mode leaves az_tables for a while.
void add_control_events(Stimulus& s, const ScenarioConfig& cfg, std::int64_t until_ps) {
  Rng rng = stream(cfg.seed, RngStream::control_events);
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
// See ScenarioConfig::shower_tables.
void follow_tables(Stimulus& s, const Tables& tables, std::uint64_t seed) {
  Rng rng = stream(seed, RngStream::shower_redraw);
  for (const GammaEvent& g : s.gammas) {
    L1Trigger& t1 = s.triggers[0][*s.index_of(TelescopeId::m1, g.m1_id)];
    L1Trigger& t2 = s.triggers[1][*s.index_of(TelescopeId::m2, g.m2_id)];
    const double az_deg = az_deg_of_turn(control_at(s, t1.t_ps).az_turn);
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
}  // namespace topo::stimulus_parts
