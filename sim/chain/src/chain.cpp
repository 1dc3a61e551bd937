// The trigger-chain Monte Carlo (see chain.hpp). Times are doubles in picoseconds: 60 s are
// 6e13 ps, far inside the 2^53 range where doubles hold integers exactly.
#include "topo/chain.hpp"

#include <algorithm>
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
// The L3 logic below keeps one unpaired L1 per telescope and the candidate search one L1 per
// telescope and cell of the coincidence width: both need the busy to exceed the coincidence.
static_assert(TimingContract::busy_ps > TimingContract::coincidence_ps,
              "the trigger-chain simulation assumes busy > coincidence");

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

// Generates the toy showers in time order and queues each telescope's L1 of every shower.
class ShowerSource {
 public:
  ShowerSource(double rate_hz, std::uint64_t seed, double end_ps)
      : rng_(seed, stream_showers), mean_gap_ps_(rate_hz > 0 ? ps_per_s / rate_hz : 0),
        end_ps_(end_ps) {
    if (rate_hz > 0) next_ps_ = rng_.exponential(mean_gap_ps_);
  }
  // Queues every shower whose L1s could come before t: a MAGIC-II L1 precedes its shower's
  // MAGIC-I time by at most gamma_max_dt_ps.
  void generate_until(double t) {
    while (mean_gap_ps_ > 0 && next_ps_ < t + gamma_max_dt_ps) emit();
  }
  // Moves the queued L1s of a telescope before t into `out` (sorted).
  void take_before(TelescopeId tel, double t, std::vector<L1>& out) {
    std::deque<L1>& q = queues_[static_cast<std::size_t>(tel)];
    out.clear();
    while (!q.empty() && q.front().t < t) {
      out.push_back(q.front());
      q.pop_front();
    }
  }
  std::int64_t generated_before_end() const { return before_end_; }

 private:
  void emit() {
    before_end_ += next_ps_ < end_ps_;
    Shower s{next_id_++, rng_.below(n_macrocells), rng_.uniform(), rng_.uniform()};
    const double t2 = next_ps_ + (2 * rng_.uniform() - 1) * gamma_max_dt_ps;
    queues_[0].push_back({next_ps_, s});
    insert_sorted(queues_[1], {t2, s});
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

// One telescope's issued L1s of a block of time, t ascending; the few that belong to a toy
// shower are listed separately by index (ascending).
struct Block {
  std::vector<double> t;
  std::vector<std::pair<std::size_t, Shower>> gammas;
  void clear() {
    t.clear();
    gammas.clear();
  }
  const Shower* shower_at(std::size_t k) const {
    auto it = std::lower_bound(gammas.begin(), gammas.end(), k,
                               [](const auto& g, std::size_t i) { return g.first < i; });
    return it != gammas.end() && it->first == k ? &it->second : nullptr;
  }
};

// A telescope's accidental candidates merged with its shower L1s, minus those that fall into
// the busy of the previous issued L1. Generated block by block so that memory stays bounded.
// The candidates are drawn first (independent draws, which the CPU overlaps) and the busy is
// applied in a second, branch-free pass: this is what makes the simulation fast.
class Telescope {
 public:
  Telescope(TelescopeId id, double rate_hz, std::uint64_t seed)
      : rng_(seed, id == TelescopeId::m1 ? stream_m1 : stream_m2),
        mean_gap_ps_(rate_hz > 0 ? ps_per_s / rate_hz : 0) {
    next_accidental_ = rate_hz > 0 ? rng_.exponential(mean_gap_ps_)
                                   : std::numeric_limits<double>::infinity();
  }

  // The issued L1s before t_end (continuing from the previous block); gammas sorted by time.
  void fill(double t_end, const std::vector<L1>& gammas, Block& out) {
    raw_.clear();
    while (next_accidental_ < t_end) {
      raw_.push_back(next_accidental_);
      next_accidental_ += rng_.exponential(mean_gap_ps_);
    }
    out.clear();
    if (gammas.empty()) apply_busy(out);
    else merge_with_gammas(gammas, out);
  }

 private:
  // An L1 is issued when it comes at least busy_ps after the last issued one. When it comes
  // that long after the previous candidate (nearly always), this holds whatever that one's
  // fate: so the loop compares with the last issued L1 only in the rare other case, and has
  // no long chain of dependent operations.
  void apply_busy(Block& out) {
    out.t.resize(raw_.size());
    double* o = out.t.data();
    std::size_t n = 0;
    double prev = last_candidate_, last = last_issued_;
    bool prev_issued = prev == last;
    for (double t : raw_) {
      const bool issued = t - prev >= busy_ps || (!prev_issued && t - last >= busy_ps);
      if (issued) {
        o[n++] = t;
        last = t;
      }
      prev_issued = issued;
      prev = t;
    }
    out.t.resize(n);
    last_issued_ = last;
    last_candidate_ = prev;
  }

  void merge_with_gammas(const std::vector<L1>& gammas, Block& out) {
    std::size_t a = 0, g = 0;
    while (a < raw_.size() || g < gammas.size()) {
      const bool gamma = g < gammas.size() && (a == raw_.size() || gammas[g].t <= raw_[a]);
      const double t = gamma ? gammas[g].t : raw_[a];
      if (t - last_issued_ >= busy_ps) {
        last_issued_ = t;
        if (gamma) out.gammas.push_back({out.t.size(), gammas[g].shower});
        out.t.push_back(t);
      }
      last_candidate_ = t;
      (gamma ? g : a)++;
    }
  }

  Rng rng_;
  double mean_gap_ps_;
  double next_accidental_;
  double last_issued_ = never;
  double last_candidate_ = never;  // equal to last_issued_ when that candidate was issued
  std::vector<double> raw_;
};

// Decides every pair in every requested bin and mode and keeps the counts.
class PairJudge {
 public:
  PairJudge(const Tables& tables, const ChainConfig& config, ChainResult& result)
      : geometry_(tables.geometry), decider_(tables), config_(config), result_(result),
        rng_(config.seed, stream_patterns) {
    for (int c = 0; c < n_macrocells; ++c) neighbourhood_[c] = mask_of(geometry_.neighbourhood(c));
  }

  // a, b: the showers of the MAGIC-I and MAGIC-II L1, nullptr for accidental ones.
  void judge(const Shower* a, const Shower* b) {
    const bool gamma = a && b && a->id == b->id;
    (gamma ? result_.gamma_pairs : result_.accidental_pairs)++;
    const Mask p1 = a ? Mask{1} << a->m1_cell : accidental_mask();
    const Mask p2_acc = b ? 0 : accidental_mask();
    int c_az = 0, c_ring = 0;
    for (BinResult& bin : result_.bins) {
      const Mask p2 = b ? Mask{1} << m2_cell(*b, bin.bin) : p2_acc;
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
// and an older unpaired L1 of the same telescope can never pair again. Hence an L1 without
// any L1 of the other telescope within the coincidence changes nothing: only the few L1s that
// have one ("candidates", found with a bitmap of time cells) go through the arrival-order
// logic.
class L3Former {
 public:
  explicit L3Former(PairJudge& judge) : judge_(judge) {}

  // Both blocks cover [t0, t1); L1s within the coincidence of the block edges are candidates
  // too, since their partners may lie in the neighbouring block.
  void pair(const Block& b1, const Block& b2, double t0, double t1) {
    mark_candidates(b1, b2, t0, t1);
    std::size_t i = 0, j = 0;
    while (i < c1_.size() || j < c2_.size()) {
      const bool m1_next =
          j == c2_.size() || (i < c1_.size() && b1.t[c1_[i]] <= b2.t[c2_[j]]);
      if (m1_next) arrive(0, b1, c1_[i++]);
      else arrive(1, b2, c2_[j++]);
    }
  }

 private:
  struct Open {
    bool valid = false;
    double t = 0;
    bool gamma = false;
    Shower shower;
  };

  // Cells of the coincidence width over the block: an L1 in cell k can only have partners in
  // cells k - 1 .. k + 1, and each cell holds at most one L1 of a telescope (busy > width).
  // Checking three bits per L1 is nearly free of branches, unlike a two-pointer walk; it may
  // flag L1s whose partner is up to 270 ns away, which is harmless (see above).
  // Cells a hair wider than the coincidence, so that t - C and t + C always fall into the
  // neighbouring cells despite rounding; a multiplication instead of a division per L1.
  static constexpr double per_cell = 1.0 / (coincidence_ps * (1 + 1e-9));
  static void cells_of(const Block& b, double t0, std::vector<std::uint32_t>& cells,
                       std::vector<std::uint64_t>& bits) {
    cells.resize(b.t.size());
    for (std::size_t i = 0; i < b.t.size(); ++i) {
      const auto k = static_cast<std::uint32_t>((b.t[i] - t0) * per_cell) + 1;  // room for k-1
      cells[i] = k;
      bits[k >> 6] |= std::uint64_t{1} << (k & 63);
    }
  }
  // Bit k set when cell k - 1, k or k + 1 is occupied.
  static void dilate(const std::vector<std::uint64_t>& bits, std::vector<std::uint64_t>& out) {
    const std::size_t n = bits.size();
    out.resize(n);
    for (std::size_t w = 0; w < n; ++w) {
      const std::uint64_t below = w > 0 ? bits[w - 1] >> 63 : 0;
      const std::uint64_t above = w + 1 < n ? bits[w + 1] << 63 : 0;
      out[w] = bits[w] | (bits[w] << 1) | below | (bits[w] >> 1) | above;
    }
  }
  // The L1s of b with an L1 of the other telescope in reach, and those near the block edges.
  static void collect(const Block& b, const std::vector<std::uint32_t>& cells,
                      const std::vector<std::uint64_t>& other_near, double t0, double t1,
                      std::vector<std::size_t>& out) {
    out.clear();
    const std::size_t n = cells.size();
    std::size_t lo = 0, hi = n;
    while (lo < n && b.t[lo] - t0 <= coincidence_ps) out.push_back(lo++);
    while (hi > lo && t1 - b.t[hi - 1] <= coincidence_ps) --hi;
    for (std::size_t i = lo; i < hi; ++i)
      if ((other_near[cells[i] >> 6] >> (cells[i] & 63)) & 1) out.push_back(i);
    for (std::size_t i = hi; i < n; ++i) out.push_back(i);
  }

  void mark_candidates(const Block& b1, const Block& b2, double t0, double t1) {
    const std::size_t words = static_cast<std::size_t>((t1 - t0) * per_cell) / 64 + 2;
    bits1_.assign(words, 0);
    bits2_.assign(words, 0);
    cells_of(b1, t0, cells1_, bits1_);
    cells_of(b2, t0, cells2_, bits2_);
    dilate(bits1_, near1_);
    dilate(bits2_, near2_);
    collect(b1, cells1_, near2_, t0, t1, c1_);
    collect(b2, cells2_, near1_, t0, t1, c2_);
  }

  void arrive(int tel, const Block& b, std::size_t k) {
    const Shower* s = b.gammas.empty() ? nullptr : b.shower_at(k);
    Open x{true, b.t[k], s != nullptr, s ? *s : Shower{}};
    Open& other = open_[1 - tel];
    if (other.valid && x.t - other.t <= coincidence_ps) {
      other.valid = false;
      const Open& a = tel == 0 ? x : other;
      const Open& c = tel == 0 ? other : x;
      judge_.judge(a.gamma ? &a.shower : nullptr, c.gamma ? &c.shower : nullptr);
    } else {
      open_[tel] = x;
    }
  }

  PairJudge& judge_;
  Open open_[2];
  std::vector<std::size_t> c1_, c2_;
  std::vector<std::uint64_t> bits1_, bits2_, near1_, near2_;
  std::vector<std::uint32_t> cells1_, cells2_;
};

// Simulated time per block: ~2000 L1s per telescope at the reduced-threshold rates.
constexpr double block_ps = 10e9;

void simulate(const ChainConfig& config, PairJudge& judge, ChainResult& r,
              ShowerSource& showers) {
  Telescope m1(TelescopeId::m1, config.l1_rate_m1_hz, config.seed);
  Telescope m2(TelescopeId::m2, config.l1_rate_m2_hz, config.seed);
  L3Former l3(judge);
  Block b1, b2;
  std::vector<L1> g1, g2;
  const double end_ps = config.duration_s * ps_per_s;
  const double step_ps = config.progress_interval_s * ps_per_s;
  double next_progress = step_ps;
  for (double t0 = 0; t0 < end_ps; t0 += block_ps) {
    const double t1 = std::min(t0 + block_ps, end_ps);
    showers.generate_until(t1);
    showers.take_before(TelescopeId::m1, t1, g1);
    showers.take_before(TelescopeId::m2, t1, g2);
    m1.fill(t1, g1, b1);
    m2.fill(t1, g2, b2);
    r.l1_m1 += static_cast<std::int64_t>(b1.t.size());
    r.l1_m2 += static_cast<std::int64_t>(b2.t.size());
    l3.pair(b1, b2, t0, t1);
    if (config.progress && t1 >= next_progress) {
      config.progress(t1 / ps_per_s, config.duration_s);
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
  simulate(r.config, judge, r, showers);
  // The source may have drawn a few showers beyond the end: they are not counted.
  r.showers = showers.generated_before_end();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace topo::chain
