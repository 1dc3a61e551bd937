// The trigger-chain Monte Carlo (see chain.hpp). Times are doubles in picoseconds: 60 s are
// 6e13 ps, far inside the 2^53 range where doubles hold integers exactly.
#include "topo/chain.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

#include "rng.hpp"

namespace topo::chain {

GammaKind parse_gamma_kind(const std::string& name) {
  if (name == "ring") return GammaKind::ring;
  if (name == "table") return GammaKind::table;
  throw std::invalid_argument("unknown gamma model '" + name + "' (expected ring or table)");
}

const char* gamma_kind_name(GammaKind kind) { return kind == GammaKind::ring ? "ring" : "table"; }

double bin_centre_deg(const AzBin& bin) {
  const int width = ((bin.to_deg - bin.from_deg) % 360 + 360) % 360;
  return wrap_az_deg(bin.from_deg + width / 2.0);
}

Estimate ratio(const Estimate& a, const Estimate& b) {
  const double r = a.value / b.value;
  const double rel = std::hypot(a.error / a.value, b.error / b.value);
  return {r, std::abs(r) * rel};
}

namespace {

constexpr double ps_per_s = 1e12;
constexpr double never = -std::numeric_limits<double>::infinity();
constexpr double busy_ps = static_cast<double>(TimingContract::busy_ps);
constexpr double coincidence_ps = static_cast<double>(TimingContract::coincidence_ps);
constexpr double gamma_max_dt_ps = static_cast<double>(StimulusDefaults::gamma_max_dt_ps);

// Stream numbers of the random processes.
enum : std::uint64_t { stream_m1 = 1, stream_m2 = 2, stream_showers = 3, stream_patterns = 4 };

// A toy shower: MAGIC-I's macrocell and the two draws that choose MAGIC-II's in each bin.
struct Shower {
  std::int64_t id = -1;
  int m1_cell = 0;
  double pick = 0;   // which cell among the candidates
  double which = 0;  // same / neighbour, or on / off the table
};

struct L1 {
  double t = 0;
  Shower shower;  // id -1: accidental
};

// The k-th set bit (k < popcount).
int nth_cell(Mask m, int k) {
  for (; k > 0; --k) m &= m - 1;
  return __builtin_ctz(m);
}

int pick_cell(Mask candidates, double u) {
  return nth_cell(candidates, static_cast<int>(u * __builtin_popcount(candidates)));
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

void validate(const ChainConfig& c, const Tables& tables) {
  auto fraction = [](double f) { return f >= 0 && f <= 1; };
  require(std::isfinite(c.l1_rate_m1_hz) && c.l1_rate_m1_hz >= 0,
          "MAGIC-I L1 rate must be a finite rate >= 0 Hz");
  require(std::isfinite(c.l1_rate_m2_hz) && c.l1_rate_m2_hz >= 0,
          "MAGIC-II L1 rate must be a finite rate >= 0 Hz");
  require(std::isfinite(c.gamma_rate_hz) && c.gamma_rate_hz >= 0,
          "gamma rate must be a finite rate >= 0 Hz");
  require(std::isfinite(c.duration_s) && c.duration_s > 0 && c.duration_s * ps_per_s < 9e15,
          "duration must be positive and below 9000 s");
  require(fraction(c.gamma.same_fraction), "gamma same-cell fraction must be in [0, 1]");
  require(fraction(c.gamma.off_table_fraction), "gamma off-table fraction must be in [0, 1]");
  require(fraction(c.two_macrocell_fraction), "two-macrocell fraction must be in [0, 1]");
  for (int b : c.bins)
    require(b >= 0 && static_cast<std::size_t>(b) < tables.az_tables.size(),
            "Az bin " + std::to_string(b) + " does not exist");
}

// Generates the toy showers in time order and hands each telescope its L1 of every shower.
class ShowerSource {
 public:
  ShowerSource(double rate_hz, std::uint64_t seed, double end_ps)
      : rng_(seed, stream_showers), mean_gap_ps_(rate_hz > 0 ? ps_per_s / rate_hz : 0),
        end_ps_(end_ps) {
    if (rate_hz > 0) next_ps_ = rng_.exponential(mean_gap_ps_);
  }
  // Makes sure the queue holds every shower L1 that could come before t_accidental or before
  // the queue's first entry (a later-drawn shower's MAGIC-II L1 may precede an earlier one's).
  void fill_for(std::deque<L1>& q, double t_accidental) {
    while (mean_gap_ps_ > 0) {
      const double limit = q.empty() ? t_accidental : std::min(t_accidental, q.front().t);
      if (next_ps_ - gamma_max_dt_ps > limit) break;
      emit();
    }
  }
  std::deque<L1>& queue(TelescopeId t) { return queues_[static_cast<std::size_t>(t)]; }
  std::int64_t generated_before_end() const { return before_end_; }

 private:
  void emit() {
    before_end_ += next_ps_ < end_ps_;
    Shower s{next_id_++, rng_.below(n_macrocells), rng_.uniform(), rng_.uniform()};
    const double t2 = next_ps_ + (2 * rng_.uniform() - 1) * gamma_max_dt_ps;
    queue(TelescopeId::m1).push_back({next_ps_, s});
    insert_sorted(queue(TelescopeId::m2), {t2, s});
    next_ps_ += rng_.exponential(mean_gap_ps_);
  }
  static void insert_sorted(std::deque<L1>& q, const L1& x) {
    auto it = q.end();
    while (it != q.begin() && (it - 1)->t > x.t) --it;
    q.insert(it, x);
  }

  Rng rng_;
  double mean_gap_ps_;
  double end_ps_;
  double next_ps_ = std::numeric_limits<double>::infinity();
  std::int64_t next_id_ = 0;
  std::int64_t before_end_ = 0;
  std::array<std::deque<L1>, 2> queues_;
};

// One telescope's issued L1s in time order: its accidental candidates merged with its shower
// L1s, minus those that fall into the busy of the previous issued L1.
class Telescope {
 public:
  Telescope(TelescopeId id, double rate_hz, std::uint64_t seed, ShowerSource& showers)
      : id_(id), rng_(seed, id == TelescopeId::m1 ? stream_m1 : stream_m2),
        mean_gap_ps_(rate_hz > 0 ? ps_per_s / rate_hz : 0), showers_(showers) {
    next_accidental_ = rate_hz > 0 ? rng_.exponential(mean_gap_ps_)
                                   : std::numeric_limits<double>::infinity();
  }

  L1 next() {
    for (;;) {
      const L1 c = next_candidate();
      if (c.t - last_issued_ >= busy_ps) {
        last_issued_ = c.t;
        return c;
      }
    }
  }

 private:
  L1 next_candidate() {
    std::deque<L1>& q = showers_.queue(id_);
    showers_.fill_for(q, next_accidental_);
    if (!q.empty() && q.front().t <= next_accidental_) {
      const L1 g = q.front();
      q.pop_front();
      return g;
    }
    const L1 a{next_accidental_, Shower{}};
    next_accidental_ += rng_.exponential(mean_gap_ps_);
    return a;
  }

  TelescopeId id_;
  Rng rng_;
  double mean_gap_ps_;
  ShowerSource& showers_;
  double next_accidental_;
  double last_issued_ = never;
};

// Decides every pair in every requested bin and mode and keeps the counts.
class PairJudge {
 public:
  PairJudge(const Tables& tables, const ChainConfig& config, ChainResult& result)
      : geometry_(tables.geometry), decider_(tables), config_(config), result_(result),
        rng_(config.seed, stream_patterns) {
    for (int c = 0; c < n_macrocells; ++c) neighbourhood_[c] = mask_of(geometry_.neighbourhood(c));
  }

  void judge(const L1& a, const L1& b) {
    const bool gamma = a.shower.id >= 0 && a.shower.id == b.shower.id;
    (gamma ? result_.gamma_pairs : result_.accidental_pairs)++;
    const Mask p1 = a.shower.id >= 0 ? Mask{1} << a.shower.m1_cell : accidental_mask();
    const Mask p2_acc = b.shower.id >= 0 ? 0 : accidental_mask();
    int c_az = 0, c_ring = 0;
    for (BinResult& bin : result_.bins) {
      const Mask p2 = b.shower.id >= 0 ? Mask{1} << m2_cell(b.shower, bin.bin) : p2_acc;
      const bool az = decider_.accept(bin.bin, p1, p2);
      const bool ring = decider_.accept(decider_.ring_table(), p1, p2);
      count(bin.az_tables, gamma, az);
      count(bin.ring, gamma, ring);
      c_az += az;
      c_ring += ring;
    }
    add(result_.az_tables_sums, gamma, c_az);
    add(result_.ring_sums, gamma, c_ring);
  }

  const FastDecider& decider() const { return decider_; }

 private:
  static void count(ModeCounts& m, bool gamma, bool accept) {
    (gamma ? m.gamma_accepted : m.accidental_accepted) += accept;
  }
  static void add(BinSums& s, bool gamma, std::int64_t c) {
    (gamma ? s.gamma_c : s.accidental_c) += c;
    (gamma ? s.gamma_c2 : s.accidental_c2) += c * c;
  }

  // Drawn only for L1s that pair: the cells of the others never matter.
  Mask accidental_mask() {
    const int cell = rng_.below(n_macrocells);
    Mask m = Mask{1} << cell;
    if (rng_.chance(config_.two_macrocell_fraction)) {
      const std::vector<int>& n = geometry_.cells[static_cast<std::size_t>(cell)].neighbours;
      m |= Mask{1} << n[static_cast<std::size_t>(rng_.below(static_cast<int>(n.size())))];
    }
    return m;
  }

  int m2_cell(const Shower& s, int bin) const {
    const Mask around = neighbourhood_[s.m1_cell];
    if (config_.gamma.kind == GammaKind::ring) {
      if (s.which < config_.gamma.same_fraction) return s.m1_cell;
      return pick_cell(around & ~(Mask{1} << s.m1_cell), s.pick);
    }
    const Mask row = decider_.row(bin, s.m1_cell);
    const Mask off = around & ~row;
    const bool go_off = s.which < config_.gamma.off_table_fraction && off != 0;
    return pick_cell(go_off ? off : (row != 0 ? row : around), s.pick);
  }

  const Geometry& geometry_;
  FastDecider decider_;
  const ChainConfig& config_;
  ChainResult& result_;
  Rng rng_;
  std::array<Mask, n_macrocells> neighbourhood_{};
};

void init_bins(ChainResult& r, const Tables& tables, const FastDecider& d) {
  std::vector<int> bins = r.config.bins;
  if (bins.empty())
    for (std::size_t b = 0; b < tables.az_tables.size(); ++b) bins.push_back(static_cast<int>(b));
  const double f2 = r.config.two_macrocell_fraction;
  r.ring_combinations = tables.ring.combinations();
  const double ring_pred = 1 - predicted_acceptance(d, d.ring_table(), tables.geometry, f2);
  for (int b : bins) {
    BinResult br;
    br.bin = b;
    br.label = tables.az_bins.bins[static_cast<std::size_t>(b)].label();
    br.combinations = tables.az_tables[static_cast<std::size_t>(b)].combinations();
    br.predicted_rejection_az = 1 - predicted_acceptance(d, b, tables.geometry, f2);
    br.predicted_rejection_ring = ring_pred;
    r.bins.push_back(br);
  }
}

// The L3: L1s in time order (M1 first at equal times); each pairs on arrival with the other
// telescope's unpaired L1 if that is within the coincidence. The busy (100 ns) exceeds the
// coincidence (90 ns), so at most one unpaired L1 of the other telescope can still qualify,
// and an older unpaired L1 of the same telescope can never pair again.
void merge_and_pair(Telescope& m1, Telescope& m2, double end_ps, PairJudge& judge,
                    ChainResult& r) {
  L1 a = m1.next(), b = m2.next();
  L1 open[2];
  bool has_open[2] = {false, false};
  const double step_ps = r.config.progress_interval_s * ps_per_s;
  double next_progress = step_ps;
  while (std::min(a.t, b.t) < end_ps) {
    const int t = a.t <= b.t ? 0 : 1;
    const L1 x = t == 0 ? a : b;
    if (t == 0) {
      ++r.l1_m1;
      a = m1.next();
    } else {
      ++r.l1_m2;
      b = m2.next();
    }
    const int o = 1 - t;
    if (has_open[o] && x.t - open[o].t <= coincidence_ps) {
      has_open[o] = false;
      if (t == 0) judge.judge(x, open[o]); else judge.judge(open[o], x);
    } else {
      open[t] = x;
      has_open[t] = true;
    }
    if (r.config.progress && x.t >= next_progress) {
      r.config.progress(x.t / ps_per_s, r.config.duration_s);
      next_progress += step_ps;
    }
  }
}

}  // namespace

double predicted_acceptance(const FastDecider& d, int table, const Geometry& g, double f2) {
  // Every pattern with its probability: a single cell, or a cell plus one of its neighbours.
  std::vector<std::pair<Mask, double>> patterns;
  for (int c = 0; c < n_macrocells; ++c) {
    patterns.push_back({Mask{1} << c, (1 - f2) / n_macrocells});
    const std::vector<int>& n = g.cells[static_cast<std::size_t>(c)].neighbours;
    for (int k : n)
      patterns.push_back({(Mask{1} << c) | (Mask{1} << k),
                          f2 / n_macrocells / static_cast<double>(n.size())});
  }
  double p = 0;
  for (const auto& [m1, w1] : patterns)
    for (const auto& [m2, w2] : patterns)
      if (d.accept(table, m1, m2)) p += w1 * w2;
  return p;
}

ChainResult run_chain(const Tables& tables, const ChainConfig& config) {
  validate(config, tables);
  const auto start = std::chrono::steady_clock::now();
  ChainResult r;
  r.config = config;
  PairJudge judge(tables, r.config, r);
  init_bins(r, tables, judge.decider());
  const double end_ps = config.duration_s * ps_per_s;
  ShowerSource showers(config.gamma_rate_hz, config.seed, end_ps);
  Telescope m1(TelescopeId::m1, config.l1_rate_m1_hz, config.seed, showers);
  Telescope m2(TelescopeId::m2, config.l1_rate_m2_hz, config.seed, showers);
  merge_and_pair(m1, m2, end_ps, judge, r);
  // The source may have drawn a few showers beyond the end: they are not counted.
  r.showers = showers.generated_before_end();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace topo::chain
