// The trigger-chain Monte Carlo (see chain.hpp). Times are doubles in picoseconds: 60 s are
// 6e13 ps, far inside the 2^53 range where doubles hold integers exactly.
#include "topo/chain.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <stdexcept>

#include "topo/chain_rng.hpp"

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
constexpr double gamma_max_dt_ps = static_cast<double>(TriggerSignals::gamma_max_dt_ps);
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

// An allocator whose resize() leaves new elements uninitialized: the time buffers are written
// right after they grow, so zero-filling them first would be a wasted pass over memory.
template <class T>
struct UninitializedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <class U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
using Times = std::vector<double, UninitializedAllocator<double>>;

// One telescope's issued L1s of a block of time, t ascending; the few that belong to a toy
// shower are listed separately by index (ascending).
struct Block {
  Times t;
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

// A telescope's issued L1s, block by block so that memory stays bounded: its accidental L1s
// merged with its shower L1s, minus those within the busy of the previous issued L1.
//
// The accidental L1s are drawn as issued ones, not as Poisson candidates thinned by the busy
// afterwards, and this is exact: after an issued L1 at s the telescope is dead until s + busy,
// a stopping time of the process, and the NSB candidates are a Poisson process, so the first
// candidate after s + busy lies at s + busy + Exp(1 / rate), independent of everything before
// (strong Markov property). The candidates inside the dead time are never issued, and the busy
// does not extend on them (it runs from the last issued L1), so they need not be drawn. The
// accidental stream alone is then the renewal process with gaps busy + Exp: one draw per
// issued L1 and no second pass. An issued shower L1 restarts the dead time: the accidental
// drawn beforehand lies after the shower L1, which is all that it told about the Poisson
// process; given that, its points after the shower L1 are again a Poisson process, so the next
// accidental is drawn afresh from the end of the new dead time.
class Telescope {
 public:
  Telescope(TelescopeId id, double rate_hz, std::uint64_t seed)
      : rng_(seed, id == TelescopeId::m1 ? stream_m1 : stream_m2),
        exponential_(ExponentialZiggurat::shared()),
        mean_gap_ps_(rate_hz > 0 ? ps_per_s / rate_hz : 0) {
    // The run starts live: the first candidate is issued.
    next_accidental_ = rate_hz > 0 ? mean_gap_ps_ * exponential_(rng_)
                                   : std::numeric_limits<double>::infinity();
  }

  // The issued L1s before t_end (continuing from the previous block); gammas sorted by time.
  // At equal times a shower L1 comes first.
  void fill(double t_end, const std::vector<L1>& gammas, Block& out) {
    out.clear();
    for (const L1& g : gammas) {
      issue_accidentals_before(g.t, out.t);
      if (g.t - last_issued_ >= busy_ps) issue_shower_l1(g, out);
    }
    issue_accidentals_before(t_end, out.t);
  }

 private:
  // The hot loop of the simulation: the generator's state and the times are kept in locals
  // (in registers, not reloaded after every store) and written chunk by chunk.
  void issue_accidentals_before(double t_end, Times& out) {
    double next = next_accidental_;
    if (!(next < t_end)) return;
    constexpr std::size_t chunk = 1024;
    Rng rng = rng_;
    const ExponentialZiggurat& exponential = exponential_;
    const double mean_gap = mean_gap_ps_;
    std::size_t n = out.size();
    while (next < t_end) {
      out.resize(n + chunk);
      double* p = out.data() + n;
      double* const end = p + chunk;
      for (; p != end && next < t_end; ++p) {
        *p = next;
        next += busy_ps + mean_gap * exponential(rng);
      }
      n = static_cast<std::size_t>(p - out.data());
    }
    out.resize(n);
    rng_ = rng;
    last_issued_ = out.back();
    next_accidental_ = next;
  }

  void issue_shower_l1(const L1& g, Block& out) {
    out.gammas.push_back({out.t.size(), g.shower});
    out.t.push_back(g.t);
    last_issued_ = g.t;
    if (mean_gap_ps_ > 0) next_accidental_ = g.t + busy_ps + mean_gap_ps_ * exponential_(rng_);
  }

  Rng rng_;
  const ExponentialZiggurat& exponential_;
  double mean_gap_ps_;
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

  // Call once result.bins is complete. More bins than verdict bits (other tables than the
  // project's 12 bins) are decided bin by bin.
  void prepare_verdicts() {
    verdict_bits_ = result_.bins.size() < 32;
    if (!verdict_bits_) return;
    for (int a = 0; a < n_macrocells; ++a)
      for (int b = 0; b < n_macrocells; ++b) {
        const Mask m1 = Mask{1} << a, m2 = Mask{1} << b;
        std::uint32_t v = decider_.accept(decider_.ring_table(), m1, m2) ? ring_bit : 0;
        for (std::size_t j = 0; j < result_.bins.size(); ++j)
          v |= std::uint32_t{decider_.accept(result_.bins[j].bin, m1, m2)} << j;
        verdicts_[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = v;
      }
  }

  // a, b: the showers of the MAGIC-I and MAGIC-II L1, nullptr for accidental ones (the pair's
  // times do not matter here).
  void judge(const Shower* a, const Shower* b, double, double) {
    const bool gamma = a && b && a->id == b->id;
    (gamma ? result_.gamma_pairs : result_.accidental_pairs)++;
    const Mask p1 = a ? Mask{1} << a->m1_cell : accidental_mask();
    const Mask p2 = b ? 0 : accidental_mask();
    if (!b && verdict_bits_) judge_in_every_bin(p1, p2);
    else judge_bin_by_bin(p1, b, p2, gamma);
  }

  const FastDecider& decider() const { return decider_; }

 private:
  static constexpr std::uint32_t ring_bit = 1u << 31;  // below it, one bit per result bin

  // MAGIC-II accidental: its pattern, and so every verdict, is one for all bins, read from
  // the per-cell-pair verdict bits: a pattern pair is accepted when one of its cell pairs is,
  // as in FastDecider::accept() (the patterns are never empty here).
  void judge_in_every_bin(Mask p1, Mask p2) {
    std::uint32_t v = 0;
    for (Mask r1 = p1; r1 != 0; r1 &= r1 - 1)
      for (Mask r2 = p2; r2 != 0; r2 &= r2 - 1)
        v |= verdicts_[static_cast<std::size_t>(__builtin_ctz(r1))]
                      [static_cast<std::size_t>(__builtin_ctz(r2))];
    const bool ring = v & ring_bit;
    for (std::size_t j = 0; j < result_.bins.size(); ++j) {
      result_.bins[j].az_tables.accidental_accepted += (v >> j) & 1;
      result_.bins[j].ring.accidental_accepted += ring;
    }
    add(result_.az_tables_sums, false, __builtin_popcount(v & ~ring_bit));
    add(result_.ring_sums, false, ring ? static_cast<std::int64_t>(result_.bins.size()) : 0);
  }

  // MAGIC-II from a shower b, whose cell depends on the bin (the table model), or else
  // accidental with the pattern p2.
  void judge_bin_by_bin(Mask p1, const Shower* b, Mask p2_accidental, bool gamma) {
    int c_az = 0, c_ring = 0;
    for (BinResult& bin : result_.bins) {
      const Mask p2 = b ? Mask{1} << m2_cell(*b, bin.bin) : p2_accidental;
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
  // Per MAGIC-I and MAGIC-II cell: bit j = result bin j accepts, ring_bit = the ring does.
  std::array<std::array<std::uint32_t, n_macrocells>, n_macrocells> verdicts_{};
  bool verdict_bits_ = false;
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
// any L1 of the other telescope within the coincidence changes nothing: it pairs with nothing,
// and the unpaired L1 of its telescope that it replaces could not have paired any more. So
// only the few L1s that have one ("candidates") go through the arrival-order logic, and any
// superset of them gives the same pairs. The testbench's prescaler model forms its L3s by the
// same rule, plainly (tb/, form_l3); a test compares the two pair for pair on the same L1
// streams (tests/chain/test_l3_rule.cpp). Judge::judge(shower1, shower2, t1, t2) takes each
// pair: the MAGIC-I and MAGIC-II L1s' showers (nullptr for accidentals) and times.
template <class Judge>
class L3Former {
 public:
  explicit L3Former(Judge& judge) : judge_(judge) {}

  // Both blocks cover [t0, t1); L1s within the coincidence of the block edges are candidates
  // too, since their partners may lie in the neighbouring block.
  void pair(const Block& b1, const Block& b2, double t0, double t1) {
    mark_cells(b2, t0, t1);
    collect_m1(b1, t0, t1);
    collect_m2(b1, b2, t0, t1);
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

  // The block in cells a hair wider than the coincidence, so that an L1 in cell k has its
  // partners in cells k - 1 .. k + 1 despite rounding (t - t0 is exact: t0 <= t < 2 t0 or t0 = 0;
  // the product is off by far less than the 1e-9 margin). Each cell holds at most one L1 of a
  // telescope (busy > width). A multiplication instead of a division per L1.
  static constexpr double per_cell = 1.0 / (coincidence_ps * (1 + 1e-9));
  static std::size_t cell_of(double t, double t0) {
    // (Through the signed conversion: the unsigned one costs a branch on x86-64.)
    return static_cast<std::size_t>(static_cast<std::int64_t>((t - t0) * per_cell)) + 1;
  }

  // MAGIC-II's occupied cells as a bitmap, and per word of it the index of its first L1, so
  // that the L1 in an occupied cell is found by counting the bits below it. Filled backwards:
  // the last write to a word is then its first L1. Words without L1s keep stale indices,
  // never read.
  void mark_cells(const Block& b2, double t0, double t1) {
    const std::size_t words = static_cast<std::size_t>((t1 - t0) * per_cell) / 64 + 3;
    bits2_.assign(words, 0);
    if (first2_.size() < words) first2_.resize(words);
    std::uint64_t* bits = bits2_.data();
    std::uint32_t* first = first2_.data();
    for (std::size_t i = b2.t.size(); i-- > 0;) {
      const std::size_t k = cell_of(b2.t[i], t0);
      bits[k >> 6] |= std::uint64_t{1} << (k & 63);
      first[k >> 6] = static_cast<std::uint32_t>(i);
    }
  }
  // The index of MAGIC-II's L1 in cell k, or -1 when the cell is empty.
  std::ptrdiff_t m2_in_cell(std::size_t k) const {
    const std::uint64_t word = bits2_[k >> 6];
    const std::uint64_t bit = std::uint64_t{1} << (k & 63);
    if (!(word & bit)) return -1;
    return first2_[k >> 6] + __builtin_popcountll(word & (bit - 1));
  }
  // Whether MAGIC-II occupies cell k - 1, k or k + 1: the three bits from one unaligned load
  // (the bitmap's words are little-endian, so bit k is bit k % 8 of byte k / 8).
  bool m2_near(std::size_t k) const {
    static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "bit k is in byte k / 8");
    std::uint64_t window;
    std::memcpy(&window, reinterpret_cast<const unsigned char*>(bits2_.data()) + ((k - 1) >> 3),
                sizeof window);
    return (window >> ((k - 1) & 7)) & 7;
  }

  // The MAGIC-I candidates: the L1s with a MAGIC-II L1 in a neighbouring cell (a superset of
  // those with one within the coincidence), and those near the block edges. Written without a
  // branch per L1: every index is stored, and kept only when it qualifies.
  void collect_m1(const Block& b1, double t0, double t1) {
    const Times& t = b1.t;
    const std::size_t n = t.size();
    c1_.resize(n);
    std::size_t* out = c1_.data();
    std::size_t kept = 0, lo = 0, hi = n;
    while (lo < n && t[lo] - t0 <= coincidence_ps) out[kept++] = lo++;
    while (hi > lo && t1 - t[hi - 1] <= coincidence_ps) --hi;
    for (std::size_t i = lo; i < hi; ++i) {
      out[kept] = i;
      kept += m2_near(cell_of(t[i], t0));
    }
    for (std::size_t i = hi; i < n; ++i) out[kept++] = i;
    c1_.resize(kept);
  }

  // The MAGIC-II candidates: those in the cells next to a MAGIC-I candidate's (every MAGIC-II
  // L1 with a partner in this block is one, since its partner is a candidate), and those near
  // the block edges; ascending and each once.
  void collect_m2(const Block& b1, const Block& b2, double t0, double t1) {
    const Times& t = b2.t;
    c2_.clear();
    std::size_t listed = 0;  // the indices below are done: listed, or out of every reach
    auto list = [&](std::size_t k) {
      if (k >= listed) c2_.push_back(k);
      listed = std::max(listed, k + 1);
    };
    for (std::size_t k = 0; k < t.size() && t[k] - t0 <= coincidence_ps; ++k) list(k);
    for (std::size_t i : c1_) {
      const std::size_t cell = cell_of(b1.t[i], t0);
      for (std::size_t c = cell - 1; c <= cell + 1; ++c) {
        const std::ptrdiff_t k = m2_in_cell(c);
        if (k >= 0) list(static_cast<std::size_t>(k));
      }
    }
    std::size_t edge = t.size();
    while (edge > listed && t1 - t[edge - 1] <= coincidence_ps) --edge;
    for (std::size_t k = edge; k < t.size(); ++k) list(k);
  }

  void arrive(int tel, const Block& b, std::size_t k) {
    const Shower* s = b.gammas.empty() ? nullptr : b.shower_at(k);
    Open x{true, b.t[k], s != nullptr, s ? *s : Shower{}};
    Open& other = open_[1 - tel];
    if (other.valid && x.t - other.t <= coincidence_ps) {
      other.valid = false;
      const Open& a = tel == 0 ? x : other;
      const Open& c = tel == 0 ? other : x;
      judge_.judge(a.gamma ? &a.shower : nullptr, c.gamma ? &c.shower : nullptr, a.t, c.t);
    } else {
      open_[tel] = x;
    }
  }

  Judge& judge_;
  Open open_[2];
  std::vector<std::size_t> c1_, c2_;  // candidate indices into the blocks, ascending
  std::vector<std::uint64_t> bits2_;
  std::vector<std::uint32_t> first2_;
};

// Simulated time per block: ~2000 L1s per telescope at the reduced-threshold rates.
constexpr double block_ps = 10e9;

void simulate(const ChainConfig& config, PairJudge& judge, ChainResult& r,
              ShowerSource& showers) {
  Telescope m1(TelescopeId::m1, config.l1_rate_m1_hz, config.seed);
  Telescope m2(TelescopeId::m2, config.l1_rate_m2_hz, config.seed);
  L3Former<PairJudge> l3(judge);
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

// Keeps the times of every pair (for l3_pairs).
struct PairRecorder {
  std::vector<std::pair<double, double>> pairs;
  void judge(const Shower*, const Shower*, double t1, double t2) { pairs.emplace_back(t1, t2); }
};

// The L1s of one sorted list in [t0, t1), as a block.
void fill_block(const std::vector<double>& times, double t0, double t1, Block& out) {
  out.clear();
  const auto first = std::lower_bound(times.begin(), times.end(), t0);
  const auto end = std::lower_bound(first, times.end(), t1);
  out.t.assign(first, end);
}

}  // namespace

std::vector<std::pair<double, double>> l3_pairs(const std::vector<double>& m1_ps,
                                                const std::vector<double>& m2_ps) {
  for (const std::vector<double>* times : {&m1_ps, &m2_ps})
    for (std::size_t i = 1; i < times->size(); ++i)
      require((*times)[i] - (*times)[i - 1] >= busy_ps,
              "l3_pairs: the L1s of a telescope must be ascending and at least the busy apart");
  PairRecorder recorder;
  L3Former<PairRecorder> l3(recorder);
  const double last = std::max(m1_ps.empty() ? 0.0 : m1_ps.back(),
                               m2_ps.empty() ? 0.0 : m2_ps.back());
  Block b1, b2;
  for (double t0 = 0; t0 <= last; t0 += block_ps) {
    fill_block(m1_ps, t0, t0 + block_ps, b1);
    fill_block(m2_ps, t0, t0 + block_ps, b2);
    l3.pair(b1, b2, t0, t0 + block_ps);
  }
  return recorder.pairs;
}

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
  judge.prepare_verdicts();
  const double end_ps = config.duration_s * ps_per_s;
  ShowerSource showers(config.gamma_rate_hz, config.seed, end_ps);
  simulate(r.config, judge, r, showers);
  // The source may have drawn a few showers beyond the end: they are not counted.
  r.showers = showers.generated_before_end();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace topo::chain
