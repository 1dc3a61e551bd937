// The runner of the board's mutants: the board bench (tests/board/board_bench.hpp) on the mutant
// model with mutsel set before the reset, and the checks of tests/board/test_board_regs.cpp as
// a fixed set of seeded stimuli, each stopped at its first mismatch. Every check compares the
// veto line with the golden reference in lockstep all along and reads registers back against
// what was written or what the reference decided; a check throws Kill at the first difference.
#include "board_mutants.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>

#include "Vtopo_veto_board_mutants.h"
#include "Vtopo_veto_board_mutants___024root.h"
#include "board_bench.hpp"
#include "topo_tb/sampler.hpp"
#include "topo_tb/stimulus.hpp"

namespace topo::board_mutants {

const std::vector<BoardMutant>& board_mutants() {
  static const std::vector<BoardMutant> list = {
#include "board_mutants.inc"
  };
  return list;
}

const char* to_string(EquivResult::Verdict v) {
  switch (v) {
    case EquivResult::Verdict::equivalent: return "equivalent";
    case EquivResult::Verdict::undetected: return "undetected";
    default: return "unknown";
  }
}

namespace {

using board_test::BoardBench;
using board_test::ReferenceCounts;
namespace regs = topo::board_regs;
using Model = Vtopo_veto_board_mutants;
using Bench = BoardBench<Model>;

struct Kill {
  std::string detail;
};

const Tables& tables() {
  static const Tables t = load_tables(TableFiles::project_defaults());
  return t;
}

// One check's bench and its verdicts.
class Run {
 public:
  explicit Run(int id) : bench_(tables(), [id](Model& m) { m.mutsel = static_cast<std::uint16_t>(id); }) {}
  Bench& b() { return bench_; }
  void expect(bool ok, const std::string& what) {
    if (!ok) throw Kill{what};
  }
  template <class T, class U>
  void expect_eq(const T& got, const U& want, const std::string& what) {
    if (!(got == static_cast<T>(want))) {
      std::ostringstream m;
      m << what << ": read " << got << ", expected " << want;
      throw Kill{m.str()};
    }
  }
  // The veto line against the reference so far.
  void lockstep() {
    if (bench_.mismatch()) throw Kill{"lockstep: " + *bench_.mismatch()};
  }

 private:
  Bench bench_;
};

// --- Stimulus helpers (as in test_board_regs.cpp) --------------------------------------------

std::uint16_t az_turn_of_bin(int bin) {
  const AzBin& b = tables().az_bins.bins.at(bin);
  const int to = b.to_deg < b.from_deg ? b.to_deg + 360 : b.to_deg;
  return az_turn_of_deg((b.from_deg + to) / 2.0);
}
TelescopeLines lines(bool l1, const Pattern& mc = {}) { return TelescopeLines::held(l1, mc); }
Pattern cell(int i) { return Pattern().set(i); }

struct AzCase {
  int m1 = -1, m2 = -1, keep = -1, veto = -1;
};
AzCase az_case() {
  const Tables& t = tables();
  for (int m1 = 0; m1 < n_macrocells; ++m1)
    for (int m2 = 0; m2 < n_macrocells; ++m2)
      for (std::size_t k = 0; k < t.az_tables.size(); ++k)
        for (std::size_t v = 0; v < t.az_tables.size(); ++v)
          if (t.az_tables[k].selected(m1, m2) && !t.az_tables[v].selected(m1, m2))
            return {m1, m2, static_cast<int>(k), static_cast<int>(v)};
  throw std::logic_error("board mutants: no pair that one Az table selects and another not");
}
std::pair<int, int> ring_only_pair(int bin) {
  const Tables& t = tables();
  for (int m1 = 0; m1 < n_macrocells; ++m1)
    for (int m2 = 0; m2 < n_macrocells; ++m2)
      if (t.ring.selected(m1, m2) && !t.az_tables[bin].selected(m1, m2)) return {m1, m2};
  throw std::logic_error("board mutants: no ring pair outside the Az table");
}
std::pair<int, int> far_pair() {
  for (int m1 = 0; m1 < n_macrocells; ++m1)
    for (int m2 = 0; m2 < n_macrocells; ++m2)
      if (!tables().ring.selected(m1, m2)) return {m1, m2};
  throw std::logic_error("board mutants: no pair outside the ring");
}

// MAGIC-I's lines m1 for two cycles, MAGIC-II's m2 `lag` cycles later, then quiet; whether the
// veto rose.
bool coincidence(Run& r, const TelescopeLines& m1, const TelescopeLines& m2, int lag = 0,
                 int quiet = 90) {
  Bench& b = r.b();
  const std::int64_t start = b.cycles();
  const int span = std::max(2, lag + 2);
  for (int c = 0; c < span; ++c) {
    const bool on1 = c < 2;
    const bool on2 = c >= lag && c < lag + 2;
    b.cycle(on1 ? m1 : TelescopeLines{}, on2 ? m2 : TelescopeLines{});
  }
  b.idle(quiet);
  r.lockstep();
  return !b.veto_rises(start).empty();
}
bool coincidence(Run& r, const Pattern& m1, const Pattern& m2, int lag = 0, int quiet = 90) {
  return coincidence(r, lines(true, m1), lines(true, m2), lag, quiet);
}

void point(Bench& b, int bin) {
  b.write(regs::az::addr, regs::az::encode(az_turn_of_bin(bin), 1));
  b.write(regs::mode::addr, regs::mode::encode(regs::mode::mode_values::az_tables));
  b.idle(8);
}
void set(Bench& b, std::uint32_t addr, std::uint32_t value) {
  b.write(addr, value);
  b.idle(8);
}

// Every counter and capture against the reference's decisions.
void expect_counters(Run& r, const std::string& what) {
  Bench& b = r.b();
  const ReferenceCounts& want = b.reference_counts();
  r.expect_eq(b.read(regs::pairs::addr), want.pairs, what + ": PAIRS");
  r.expect_eq(b.read(regs::accepted::addr), want.accepted, what + ": ACCEPTED");
  r.expect_eq(b.read(regs::vetoed::addr), want.vetoed, what + ": VETOED");
  r.expect_eq(b.read(regs::l1_m1::addr), want.l1_m1, what + ": L1_M1");
  r.expect_eq(b.read(regs::l1_m2::addr), want.l1_m2, what + ": L1_M2");
  r.expect_eq(b.read(regs::last_m1::addr), want.last_m1.to_ulong(), what + ": LAST_M1");
  r.expect_eq(b.read(regs::last_m2::addr), want.last_m2.to_ulong(), what + ": LAST_M2");
  for (std::uint32_t i = 0; i < regs::mc_m1::size; ++i) {
    r.expect_eq(b.read(regs::mc_m1::addr_of(i)), std::min<std::uint64_t>(want.m1[i], 0xffff),
                what + ": MC_M1 " + std::to_string(i));
    r.expect_eq(b.read(regs::mc_m2::addr_of(i)), std::min<std::uint64_t>(want.m2[i], 0xffff),
                what + ": MC_M2 " + std::to_string(i));
  }
}

Stimulus scenario(const std::string& name, int events, std::uint64_t seed, double rate_hz = 0) {
  ScenarioConfig sc;
  sc.scenario = name;
  sc.events = events;
  sc.seed = seed;
  if (rate_hz > 0) {
    sc.l1_rate_m1_hz = rate_hz;
    sc.l1_rate_m2_hz = rate_hz;
  }
  return generate_stimulus(sc, tables().geometry, CycleTiming::of<BoardAtBoardClock>());
}

// --- The checks -------------------------------------------------------------------------------

// Every register after reset, written (all ones, zeros, seeded values) and read back with its
// access; unmapped addresses read 0 and take no write; reads started every cycle return the
// address presented read_latency cycles earlier.
void check_registers(Run& r) {
  Bench& b = r.b();
  for (const regs::Register& g : regs::registers)
    for (std::uint32_t i = 0; i < g.count; ++i)
      r.expect_eq(b.read(g.addr + i), g.access == regs::Access::wo ? 0 : g.reset,
                  std::string("after reset: ") + g.name + " + " + std::to_string(i));
  std::mt19937 rng(13);
  for (int round = 0; round < 6; ++round) {
    std::vector<std::pair<const regs::Register*, std::uint32_t>> written;
    for (const regs::Register& g : regs::registers) {
      const std::uint32_t v = round == 0 ? 0xffffffffu : round == 1 ? 0u : rng();
      b.write(g.addr, v);
      written.push_back({&g, v});
    }
    // STATUS shows a DELAY in force above the contract's limit (delay_out_of_contract).
    std::uint32_t delay_written = regs::delay::reset;
    for (const auto& [g, v] : written)
      if (g->addr == regs::delay::addr) delay_written = v;
    const auto limit = static_cast<std::uint32_t>(BoardAtBoardClock::max_contract_delay_cycles);
    const bool out_of_contract = regs::delay::m1_delay.decode(delay_written) > limit ||
                                 regs::delay::m2_delay.decode(delay_written) > limit;
    for (const auto& [g, v] : written) {
      const std::uint32_t want =
          g->access == regs::Access::rw   ? v & g->bits
          : g->access == regs::Access::wo ? 0
          : g->addr == regs::status::addr
              ? regs::status::delay_out_of_contract.encode(out_of_contract ? 1u : 0u)
              : g->reset;
      r.expect_eq(b.read(g->addr), want, std::string(g->name) + " round " + std::to_string(round));
    }
  }
  // Each rw register holds a value while every other address is written (all ones, then
  // zeros with the values complemented): no decode aliases another address onto it.
  for (int round = 0; round < 2; ++round) {
    std::vector<std::pair<const regs::Register*, std::uint32_t>> held;
    for (const regs::Register& g : regs::registers)
      if (g.access == regs::Access::rw) {
        const std::uint32_t v = (round == 0 ? 0x5a5a5a5au : 0xa5a5a5a5u) ^ (g.addr * 0x01010101u);
        b.write(g.addr, v);
        held.push_back({&g, v & g.bits});
      }
    for (std::uint32_t a = 0; a < (1u << regs::addr_bits); ++a) {
      bool rw = false;
      for (const auto& [g, v] : held) rw |= g->addr == a;
      if (!rw) b.write(a, round == 0 ? 0xffffffffu : 0u);
    }
    for (const auto& [g, v] : held)
      r.expect_eq(b.read(g->addr), v, std::string(g->name) + " after writes to every other address");
  }
  std::vector<bool> mapped(1u << regs::addr_bits, false);
  for (const regs::Register& g : regs::registers)
    for (std::uint32_t i = 0; i < g.count; ++i) mapped[g.addr + i] = true;
  for (const regs::Register& g : regs::registers)
    for (std::uint32_t i = 0; i < g.count; ++i) b.write(g.addr + i, 0xffffffffu);
  b.write(regs::az_timeout::addr, 1234);
  for (std::uint32_t a = 0; a < mapped.size(); ++a)
    if (!mapped[a]) b.write(a, 0xffffffffu);
  for (std::uint32_t a = 0; a < mapped.size(); ++a)
    if (!mapped[a]) r.expect_eq(b.read(a), 0u, "unmapped address " + std::to_string(a));
  r.expect_eq(b.read(regs::az_timeout::addr), 1234u, "AZ_TIMEOUT after writes elsewhere");
  for (std::uint32_t i = 0; i < regs::mc_m1::size; ++i) {
    r.expect_eq(b.read(regs::mc_m1::addr_of(i)), 0u, "MC_M1 ignores writes");
    r.expect_eq(b.read(regs::mc_m2::addr_of(i)), 0u, "MC_M2 ignores writes");
  }
  // Pipelined reads.
  const std::vector<std::uint32_t> addrs = {regs::az::addr,      regs::mode::addr,
                                            regs::delay::addr,   regs::mask_m1::addr,
                                            regs::mask_m2::addr, regs::az_timeout::addr};
  const std::vector<std::uint32_t> values = {regs::az::encode(0x1357, 0), 2, 0x4b, 0x12345,
                                             0x54321, 777};
  for (std::size_t i = 0; i < addrs.size(); ++i) b.write(addrs[i], values[i]);
  std::vector<std::uint32_t> got;
  for (std::size_t i = 0; i < addrs.size() + regs::read_latency; ++i) {
    b.present(addrs[i % addrs.size()]);
    b.cycle();
    got.push_back(b.rdata());
  }
  for (std::size_t i = 0; i < addrs.size(); ++i)
    r.expect_eq(got[i + regs::read_latency - 1], values[i], "pipelined read " + std::to_string(i));
  b.write(regs::mask_m1::addr, 0x7);
  r.expect_eq(b.read(regs::mask_m1::addr), 0x7u, "read right after a write");
  r.lockstep();
}

// Each control on the trigger path: fail open until AZ, the Az table, the mode, the masks, the
// delays.
void check_trigger_path(Run& r) {
  Bench& b = r.b();
  const AzCase c = az_case();
  const auto [f1, f2] = far_pair();
  r.expect(!coincidence(r, cell(c.m1), cell(c.m2)), "vetoed with az_valid 0");
  point(b, c.keep);
  r.expect(!coincidence(r, cell(c.m1), cell(c.m2)), "Az table: bin that selects the pair");
  point(b, c.veto);
  r.expect(coincidence(r, cell(c.m1), cell(c.m2)), "Az table: bin that does not select it");
  b.write(regs::az::addr, regs::az::encode(az_turn_of_bin(c.veto), 0));
  b.idle(8);
  r.expect(!coincidence(r, cell(c.m1), cell(c.m2)), "vetoed after az_valid cleared");
  // Modes.
  const auto [r1, r2] = ring_only_pair(0);
  point(b, 0);
  namespace mv = regs::mode::mode_values;
  struct Mode {
    std::uint32_t mode;
    bool ring_vetoed, far_vetoed;
  };
  for (const Mode& m : {Mode{mv::ring, false, true}, Mode{mv::bypass, false, false},
                        Mode{mv::reserved, false, false}, Mode{mv::az_tables, true, true}}) {
    set(b, regs::mode::addr, regs::mode::encode(m.mode));
    r.expect(coincidence(r, cell(r1), cell(r2)) == m.ring_vetoed, "mode " + std::to_string(m.mode));
    r.expect(coincidence(r, cell(f1), cell(f2)) == m.far_vetoed, "mode " + std::to_string(m.mode));
  }
  // Masks: each macrocell of each camera masked alone (never vetoed: an empty pattern) and all
  // others masked (vetoed), on a far pair through it.
  for (int cam = 1; cam <= 2; ++cam) {
    const std::uint32_t addr = cam == 1 ? regs::mask_m1::addr : regs::mask_m2::addr;
    for (int i = 0; i < n_macrocells; ++i) {
      int j = -1;  // a partner of macrocell i outside the ring
      for (int m = 0; m < n_macrocells && j < 0; ++m)
        if (!(cam == 1 ? tables().ring.selected(i, m) : tables().ring.selected(m, i))) j = m;
      if (j < 0) continue;
      const Pattern p1 = cell(cam == 1 ? i : j), p2 = cell(cam == 1 ? j : i);
      const std::string what = "MASK_M" + std::to_string(cam) + " bit " + std::to_string(i);
      set(b, addr, 1u << i);
      r.expect(!coincidence(r, p1, p2, 0, 40), what + " alone");
      set(b, addr, 0x7ffffu & ~(1u << i));
      r.expect(coincidence(r, p1, p2, 0, 40), what + ": all but it");
      set(b, addr, 0);
    }
  }
  // Delays: the veto later by the later line's delay; every delay bit of both cameras, within
  // the contract (a larger delay fails open: the largest is the contract's limit).
  std::vector<std::int64_t> after;
  const auto limit = static_cast<unsigned>(BoardAtBoardClock::max_contract_delay_cycles);
  for (const auto& [d1, d2] : {std::pair<unsigned, unsigned>{0, 0}, {7, 7}, {limit, 0}, {0, 11},
                               {8, 0}, {0, 4}, {1, 0}, {0, 2}}) {
    set(b, regs::delay::addr, regs::delay::encode(d1, d2));
    const std::int64_t start = b.cycles();
    r.expect(coincidence(r, cell(f1), cell(f2)), "delays " + std::to_string(d1) + "," +
                                                     std::to_string(d2));
    const auto rises = b.veto_rises(start);
    after.push_back(rises.empty() ? -1 : rises.front() - start - std::max(d1, d2));
  }
  for (std::size_t i = 1; i < after.size(); ++i)
    r.expect_eq(after[i], after[0], "veto time with delays, case " + std::to_string(i));
  for (const auto& [d1, d2] : {std::pair<unsigned, unsigned>{limit, 0}, {0, limit}}) {
    set(b, regs::delay::addr, regs::delay::encode(d1, d2));
    r.expect(coincidence(r, cell(f1), cell(f2), 16) == (d2 != limit), "MAGIC-II 16 cycles later");
  }
  r.lockstep();
}

// The DDR samples: every line of both cameras high in one half of a cycle only (the rising- or
// the falling-edge sample), the captures (LAST_M1, LAST_M2) and the veto against the reference.
void check_ddr_edges(Run& r) {
  Bench& b = r.b();
  point(b, 0);
  const auto [f1, f2] = far_pair();
  for (int half = 0; half < 2; ++half) {
    for (int i = 0; i < n_macrocells; ++i) {
      // MAGIC-I: macrocell i in this half only, with f1 held; MAGIC-II: f2 held, and its
      // macrocell i in the other half.
      TelescopeLines m1 = lines(true, cell(f1));
      m1.sample(half).mc.set(i);
      TelescopeLines m2 = lines(true, cell(f2));
      m2.sample(1 - half).mc.set(i);
      coincidence(r, m1, m2, 0, 40);
      const ReferenceCounts& want = b.reference_counts();
      r.expect_eq(b.read(regs::last_m1::addr), want.last_m1.to_ulong(),
                  "LAST_M1, macrocell " + std::to_string(i) + " in half " + std::to_string(half));
      r.expect_eq(b.read(regs::last_m2::addr), want.last_m2.to_ulong(),
                  "LAST_M2, macrocell " + std::to_string(i) + " in half " + std::to_string(1 - half));
    }
    // The L1 lines in one half only.
    TelescopeLines m1 = lines(false, cell(f1));
    m1.sample(half).l1 = true;
    TelescopeLines m2 = lines(false, cell(f2));
    m2.sample(1 - half).l1 = true;
    coincidence(r, m1, m2, 0, 40);
    coincidence(r, m1, lines(true, cell(f2)), 0, 40);
    coincidence(r, lines(true, cell(f1)), m2, 0, 40);
  }
  expect_counters(r, "after the DDR cases");
  r.lockstep();
}

// Dense traffic with the controls rewritten every 97 cycles; the counters at the end.
void check_controls_under_traffic(Run& r) {
  Bench& b = r.b();
  const Stimulus stim = scenario("pileup", 800, 13);
  Sampler sampler(stim, topo::CycleTiming::of<BoardAtBoardClock>());
  point(b, 3);
  std::mt19937 rng(2026);
  std::int64_t n = 0;
  while (sampler.step() < sampler.end_step()) {
    const RawInputs in = sampler.next();
    if (++n % 97 == 0) {
      switch (rng() % 6) {
        case 0: b.present_write(regs::mode::addr, rng() % 4); break;
        case 1: b.present_write(regs::delay::addr, regs::delay::encode(rng() % 16, rng() % 16)); break;
        case 2: b.present_write(regs::mask_m1::addr, rng() & rng() & 0x7ffff); break;
        case 3: b.present_write(regs::mask_m2::addr, rng() & rng() & 0x7ffff); break;
        case 4: b.present_write(regs::az::addr, regs::az::encode(rng() & 0xffff, rng() % 8 != 0)); break;
        default: b.present_write(regs::mode::addr, regs::mode::mode_values::az_tables); break;
      }
    }
    b.cycle(in.m1, in.m2);
    if (n % 1024 == 0) r.lockstep();
  }
  b.idle(100);
  r.lockstep();
  r.expect(b.reference_counts().pairs > 50, "the stimulus decides pairs");
  expect_counters(r, "after the traffic");
}

// Gamma-like traffic: every counter and capture equals the reference's; CLEAR 0 changes
// nothing, CLEAR 1 clears.
void check_counters(Run& r) {
  Bench& b = r.b();
  const Stimulus stim = scenario("gamma", 250, 5);
  Sampler sampler(stim, topo::CycleTiming::of<BoardAtBoardClock>());
  point(b, 2);
  while (sampler.step() < sampler.end_step()) {
    const RawInputs in = sampler.next();
    b.cycle(in.m1, in.m2);
  }
  b.idle(100);
  r.lockstep();
  expect_counters(r, "after the run");
  const std::uint64_t pairs = b.reference_counts().pairs;
  b.write(regs::clear::addr, regs::clear::encode(0));
  b.idle(10);
  r.expect_eq(b.read(regs::pairs::addr), pairs, "PAIRS after writing CLEAR 0");
  b.write(regs::clear::addr, regs::clear::encode(1));
  b.idle(10);
  b.clear_reference_counts();
  expect_counters(r, "after CLEAR");
}

// CLEAR presented at every offset from 12 cycles before to 12 after a decision, with a pair
// after it or not (the clear wins over a simultaneous count and capture); then once more with
// every cell in both patterns: a fault in one bit of LAST's load (its enable stuck at 1 on
// that bit) shows only when a CLEAR meets a decision whose pattern holds that cell.
void check_clear_during_traffic(Run& r) {
  Bench& b = r.b();
  const auto [f1, f2] = far_pair();
  const AzCase a = az_case();
  point(b, a.keep);
  const std::int64_t s = b.cycles();
  coincidence(r, cell(f1), cell(f2), 0, 40);
  r.expect(!b.decisions().empty(), "a decision");
  const std::int64_t latency = b.decisions().back() - s;
  const int period = 25;
  std::mt19937 rng(23);
  for (int later = 0; later <= 2; ++later) {
    const bool every_cell = later == 2;
    for (int offset = -12; offset <= 12; ++offset) {
      const int n_pairs = every_cell ? 2 : 2 + later;
      const std::int64_t start = b.cycles();
      const std::int64_t clear_at = start + period + latency + offset;
      std::vector<std::pair<Pattern, Pattern>> pairs;
      for (int p = 0; p < n_pairs; ++p) {
        const bool veto = rng() % 2;
        Pattern m1 = veto ? cell(f1) : cell(a.m1);
        Pattern m2 = veto ? cell(f2) : cell(a.m2);
        if (rng() % 3 == 0) m1.set(rng() % n_macrocells);
        if (every_cell) m1.set(), m2.set();
        pairs.push_back({m1, m2});
      }
      for (std::int64_t c = start; c < start + n_pairs * period + latency + 20; ++c) {
        const std::int64_t k = c - start;
        const int p = static_cast<int>(k / period);
        const bool on = p < n_pairs && k % period < 2;
        if (c == clear_at) b.present_write(regs::clear::addr, regs::clear::encode(1));
        b.cycle(on ? lines(true, pairs[p].first) : lines(false),
                on ? lines(true, pairs[p].second) : lines(false));
      }
      r.lockstep();
      expect_counters(r, "CLEAR " + std::to_string(offset) + " cycles after a decision, " +
                             std::to_string(n_pairs - 2) + " pair(s) after it" +
                             (every_cell ? ", every cell" : ""));
    }
  }
}

// rst_ni asserted for 1 to 6 cycles at seeded cycles during traffic: the veto in lockstep, every
// register at its reset value afterwards, the counters the reference's, failing open until AZ.
void check_reset_mid_traffic(Run& r) {
  Bench& b = r.b();
  const Stimulus stim = scenario("gamma", 1500, 24, 2e6);
  Sampler sampler(stim, topo::CycleTiming::of<BoardAtBoardClock>());
  const auto traffic = [&]() {
    if (sampler.step() >= sampler.end_step()) return false;
    const RawInputs in = sampler.next();
    b.cycle(in.m1, in.m2);
    return true;
  };
  const auto quiet = [](const TelescopeLines& t) {
    return !t.rise.l1 && !t.fall.l1 && t.rise.mc.none() && t.fall.mc.none();
  };
  const auto to_quiet = [&]() {
    while (sampler.step() < sampler.end_step()) {
      const RawInputs in = sampler.next();
      b.cycle(in.m1, in.m2);
      if (quiet(in.m1) && quiet(in.m2)) return;
    }
  };
  const auto [f1, f2] = far_pair();
  std::mt19937 rng(24);
  for (int round = 0; round < 6 && sampler.step() < sampler.end_step(); ++round) {
    point(b, 1 + round % 3);
    b.write(regs::delay::addr, regs::delay::encode(rng() % 4, rng() % 4));
    b.write(regs::mask_m1::addr, 1u << (rng() % n_macrocells));
    b.write(regs::mask_m2::addr, 1u << (rng() % n_macrocells));
    b.write(regs::az_timeout::addr, 500 + rng() % 1000);
    b.idle(8);
    const int before = 200 + static_cast<int>(rng() % 1000);
    for (int i = 0; i < before; ++i) traffic();
    b.hold_reset(true);
    const int low = 1 + static_cast<int>(rng() % 6);
    for (int i = 0; i < low; ++i)
      if (!traffic()) b.cycle();
    b.hold_reset(false);
    const std::int64_t released = b.cycles();
    if (round % 2 == 1) {
      for (int i = 0; i < 1500; ++i) traffic();
      to_quiet();
    }
    b.idle(60);
    r.lockstep();
    const std::string what = "round " + std::to_string(round) + " after the reset";
    r.expect(b.veto_rises(released).empty(), what + ": vetoed before AZ is written");
    for (const regs::Register& g : regs::registers) {
      if (g.access == regs::Access::ro) continue;
      r.expect_eq(b.read(g.addr), g.access == regs::Access::wo ? 0 : g.reset, what + ": " + g.name);
    }
    r.expect_eq(b.read(regs::status::addr), 0u, what + ": STATUS");
    expect_counters(r, what);
    r.expect(!coincidence(r, cell(f1), cell(f2)), what + ": vetoed before AZ is written");
    b.write(regs::az::addr, regs::az::encode(az_turn_of_bin(0), 1));
    b.idle(8);
    r.expect(coincidence(r, cell(f1), cell(f2)), what + ": AZ written, no veto");
    to_quiet();
  }
  r.lockstep();
}

// STATUS.az_stale against the reference's, read every cycle over 1.1 ms with a 1 ms limit; a
// stale Az does not veto; an AZ write clears it; limit 0 never.
void check_az_timeout(Run& r) {
  Bench& b = r.b();
  const auto [f1, f2] = far_pair();
  const std::int64_t per_ms = BoardAtBoardClock::cycles_per_age_unit;
  b.write(regs::az_timeout::addr, regs::az_timeout::encode(1));
  point(b, 0);
  const std::int64_t written = b.cycles();
  std::int64_t stale_from = -1;
  for (std::int64_t i = 0; i < per_ms * 11 / 10; ++i) {
    b.present(regs::status::addr);
    b.cycle();
    const std::int64_t k = b.cycles() - 1;
    const bool stale = regs::status::az_stale.decode(b.rdata());
    if (stale != b.reference_stale(k - (regs::read_latency - 2)))
      throw Kill{"STATUS.az_stale " + std::to_string(stale) + " at cycle " + std::to_string(k) +
                 ", the reference's differs"};
    if (stale && stale_from < 0) stale_from = k;
  }
  r.expect(stale_from >= 0 && stale_from - written > per_ms * 9 / 10, "az_stale rose at 1 ms");
  // AZ_AGE, the core's age (1 ms here), read as STATUS is (read_latency - 2 cycles late).
  const auto expect_age = [&](const std::string& what) {
    const std::uint32_t age = regs::az_age::age_ms.decode(b.read(regs::az_age::addr));
    r.expect_eq(age, b.reference_age(b.cycles() - 1 - (regs::read_latency - 2)), what);
  };
  expect_age("AZ_AGE while stale");
  // STATUS and AZ_AGE are the registers whose bit 0 is 1 here: no read-multiplexer path carries
  // it to another address (the counters and captures read the reference's, the rest 0).
  r.expect_eq(b.read(regs::status::addr), 1u, "STATUS while stale");
  expect_counters(r, "while stale");
  {
    std::vector<bool> mapped(1u << regs::addr_bits, false);
    for (const regs::Register& g : regs::registers)
      for (std::uint32_t i = 0; i < g.count; ++i) mapped[g.addr + i] = true;
    for (std::uint32_t a = 0; a < mapped.size(); ++a)
      if (!mapped[a]) r.expect_eq(b.read(a), 0u, "unmapped address " + std::to_string(a) + " while stale");
  }
  r.expect(!coincidence(r, cell(f1), cell(f2)), "vetoed with a stale Az");
  b.write(regs::az::addr, regs::az::encode(az_turn_of_bin(0), 1));
  b.idle(8);
  r.expect_eq(regs::status::az_stale.decode(b.read(regs::status::addr)), 0u, "STATUS after AZ");
  expect_age("AZ_AGE after AZ");
  r.expect(coincidence(r, cell(f1), cell(f2)), "veto after AZ");
  r.lockstep();
}

// The counters' segments, preloaded while idle (forced seg_d for two edges, board_mutants.vlt):
// the counts that take too many events to reach.
// Verilator computes the forced value when seg_d is computed, which (seg_d is in a loop of the
// netlist's nets) it may do only when seg_d changes: seg_d is written too.
struct Force32 {
  IData* en;
  IData* val;
  IData* net;
};
Force32 force_of(Model& m, int which) {
  auto& root = *m.rootp;
  switch (which) {
    case 0: return {&root.topo_veto_board__DOT__u_board__DOT__u_pairs__DOT__seg_d__VforceEn,
                    &root.topo_veto_board__DOT__u_board__DOT__u_pairs__DOT__seg_d__VforceVal,
                    &root.topo_veto_board__DOT__u_board__DOT__u_pairs__DOT__seg_d};
    case 1: return {&root.topo_veto_board__DOT__u_board__DOT__u_accepted__DOT__seg_d__VforceEn,
                    &root.topo_veto_board__DOT__u_board__DOT__u_accepted__DOT__seg_d__VforceVal,
                    &root.topo_veto_board__DOT__u_board__DOT__u_accepted__DOT__seg_d};
    case 2: return {&root.topo_veto_board__DOT__u_board__DOT__u_vetoed__DOT__seg_d__VforceEn,
                    &root.topo_veto_board__DOT__u_board__DOT__u_vetoed__DOT__seg_d__VforceVal,
                    &root.topo_veto_board__DOT__u_board__DOT__u_vetoed__DOT__seg_d};
    case 3: return {&root.topo_veto_board__DOT__u_board__DOT__u_l1_m1__DOT__seg_d__VforceEn,
                    &root.topo_veto_board__DOT__u_board__DOT__u_l1_m1__DOT__seg_d__VforceVal,
                    &root.topo_veto_board__DOT__u_board__DOT__u_l1_m1__DOT__seg_d};
    default: return {&root.topo_veto_board__DOT__u_board__DOT__u_l1_m2__DOT__seg_d__VforceEn,
                     &root.topo_veto_board__DOT__u_board__DOT__u_l1_m2__DOT__seg_d__VforceVal,
                     &root.topo_veto_board__DOT__u_board__DOT__u_l1_m2__DOT__seg_d};
  }
}
struct Force16 {
  SData* en;
  SData* val;
  SData* net;
};
#define TOPO_MC_FORCE(i)                                                                     \
  case i:                                                                                    \
    return camera == 1                                                                       \
               ? Force16{&root.topo_veto_board__DOT__u_board__DOT__g_mc_count__05b##i##__05d__02eu_m1__DOT__seg_d__VforceEn, \
                         &root.topo_veto_board__DOT__u_board__DOT__g_mc_count__05b##i##__05d__02eu_m1__DOT__seg_d__VforceVal, \
                         &root.topo_veto_board__DOT__u_board__DOT__g_mc_count__05b##i##__05d__02eu_m1__DOT__seg_d} \
               : Force16{&root.topo_veto_board__DOT__u_board__DOT__g_mc_count__05b##i##__05d__02eu_m2__DOT__seg_d__VforceEn, \
                         &root.topo_veto_board__DOT__u_board__DOT__g_mc_count__05b##i##__05d__02eu_m2__DOT__seg_d__VforceVal, \
                         &root.topo_veto_board__DOT__u_board__DOT__g_mc_count__05b##i##__05d__02eu_m2__DOT__seg_d};
Force16 force16_of(Model& m, int camera, int mc) {
  auto& root = *m.rootp;
  switch (mc) {
    TOPO_MC_FORCE(0) TOPO_MC_FORCE(1) TOPO_MC_FORCE(2) TOPO_MC_FORCE(3) TOPO_MC_FORCE(4)
    TOPO_MC_FORCE(5) TOPO_MC_FORCE(6) TOPO_MC_FORCE(7) TOPO_MC_FORCE(8) TOPO_MC_FORCE(9)
    TOPO_MC_FORCE(10) TOPO_MC_FORCE(11) TOPO_MC_FORCE(12) TOPO_MC_FORCE(13) TOPO_MC_FORCE(14)
    TOPO_MC_FORCE(15) TOPO_MC_FORCE(16) TOPO_MC_FORCE(17) TOPO_MC_FORCE(18)
    default: throw std::out_of_range("macrocell " + std::to_string(mc));
  }
}
#undef TOPO_MC_FORCE

// The five 32-bit counters (PAIRS, ACCEPTED, VETOED, L1_M1, L1_M2) preloaded near segment boundaries, 2^20 and 2^32 - 1, counted on
// through the boundaries into saturation with reads during every pair (never torn, never going
// back); every read-data bit seen 0 and 1. The macrocell counters of one pair preloaded below
// 2^16 - 1, into their saturation, PAIRS counting on.
void check_counters_wide(Run& r) {
  Bench& b = r.b();
  const AzCase c = az_case();
  const auto [f1, f2] = far_pair();
  point(b, c.keep);
  const int period = BoardAtBoardClock::busy_cycles;
  constexpr int wide = 5;
  const std::uint32_t addrs[wide] = {regs::pairs::addr, regs::accepted::addr, regs::vetoed::addr,
                                     regs::l1_m1::addr, regs::l1_m2::addr};
  std::uint32_t seen_one = 0, seen_zero = 0;
  struct Preload {
    std::uint32_t v[wide];
    int pairs;
  };
  const Preload preloads[] = {
      {{0x000000f0u, 0x0000fff8u, 0x00fffff8u, 0x00ffffe8u, 0x0000ffe8u}, 40},
      {{0x000ffff0u, 0x7ffffff8u, 0x55aaaaf8u, 0xaa5555e8u, 0x7fffffe8u}, 40},
      {{0xaa5555f0u, 0xfffffff0u, 0xffffffe8u, 0x55aaaaf0u, 0xffffffd8u}, 64}};
  for (const Preload& p : preloads) {
    b.idle(20);
    for (int k = 0; k < wide; ++k) {
      const Force32 f = force_of(b.top(), k);
      *f.val = p.v[k];
      *f.en = 0xffffffffu;
      *f.net = p.v[k];
    }
    b.idle(2);
    for (int k = 0; k < wide; ++k) *force_of(b.top(), k).en = 0;
    b.idle(20);
    const ReferenceCounts at = b.reference_counts();
    const auto count = [&](int k) {
      const ReferenceCounts& w = b.reference_counts();
      const std::uint64_t since = k == 0   ? w.pairs - at.pairs
                                  : k == 1 ? w.accepted - at.accepted
                                  : k == 2 ? w.vetoed - at.vetoed
                                  : k == 3 ? w.l1_m1 - at.l1_m1
                                           : w.l1_m2 - at.l1_m2;
      return static_cast<std::uint32_t>(std::min<std::uint64_t>(p.v[k] + since, 0xffffffffu));
    };
    for (int k = 0; k < wide; ++k) r.expect_eq(b.read(addrs[k]), p.v[k], "preloaded");
    std::uint32_t last[wide];
    for (int k = 0; k < wide; ++k) last[k] = p.v[k];
    for (int e = 0; e < p.pairs; ++e) {
      const bool accept = e % 2 == 0;
      const Pattern m1 = accept ? cell(c.m1) : cell(f1);
      const Pattern m2 = accept ? cell(c.m2) : cell(f2);
      for (int k = 0; k < period; ++k) {
        if (k < wide) b.present(addrs[k]);
        b.cycle(k == 0 ? lines(true, m1) : lines(false), k == 0 ? lines(true, m2) : lines(false));
        const int q = k - static_cast<int>(regs::read_latency - 1);
        if (q >= 0 && q < wide) {
          const std::uint32_t v = b.rdata();
          const std::uint32_t want = count(q);
          seen_one |= v;
          seen_zero |= ~v;
          if (v > want || want - v > 1 || v < last[q])
            throw Kill{"counter " + std::to_string(q) + " read " + std::to_string(v) + " after " +
                       std::to_string(last[q]) + ", reference " + std::to_string(want)};
          last[q] = v;
        }
      }
    }
    b.idle(40);
    for (int k = 0; k < wide; ++k) {
      const std::uint32_t v = b.read(addrs[k]);
      seen_one |= v;
      seen_zero |= ~v;
      r.expect_eq(v, count(k), "counter " + std::to_string(k) + " after the preload's pairs");
    }
  }
  r.expect_eq(seen_one, 0xffffffffu, "read-data bits seen 1");
  r.expect_eq(seen_zero, 0xffffffffu, "read-data bits seen 0");
  // With the 32-bit counters non-zero: the addresses that hold nothing read 0 (no group decode
  // aliases them onto one; L1_M2 shares its group of four with three unmapped addresses).
  {
    std::vector<bool> mapped(1u << regs::addr_bits, false);
    for (const regs::Register& g : regs::registers)
      for (std::uint32_t i = 0; i < g.count; ++i) mapped[g.addr + i] = true;
    for (std::uint32_t a = 0; a < mapped.size(); ++a)
      if (!mapped[a])
        r.expect_eq(b.read(a), 0u, "unmapped address " + std::to_string(a) + ", 32-bit counters preloaded");
  }
  // The 16-bit counters of one vetoed pair's macrocells into saturation.
  b.idle(20);
  const std::uint16_t near = 0xffff - 20;
  Force16 g1 = force16_of(b.top(), 1, f1), g2 = force16_of(b.top(), 2, f2);
  *g1.val = near;
  *g2.val = near - 0x100;  // a carry into the top segment on the way
  *g1.en = 0xffff;
  *g2.en = 0xffff;
  *g1.net = *g1.val;
  *g2.net = *g2.val;
  b.idle(2);
  *g1.en = 0;
  *g2.en = 0;
  b.idle(20);
  r.expect_eq(b.read(regs::mc_m1::addr_of(f1)), near, "MC_M1 preloaded");
  const std::uint64_t pairs0 = b.read(regs::pairs::addr);
  const int n = 0x100 + 40;
  for (int e = 0; e < n; ++e) {
    b.cycle(lines(true, cell(f1)), lines(true, cell(f2)));
    b.idle(period - 1);
  }
  b.idle(40);
  r.expect_eq(b.read(regs::mc_m1::addr_of(f1)), 0xffffu, "MC_M1 saturated");
  r.expect_eq(b.read(regs::mc_m2::addr_of(f2)), 0xffffu, "MC_M2 saturated");
  r.expect_eq(b.read(regs::pairs::addr), std::min<std::uint64_t>(pairs0 + n, 0xffffffffu),
              "PAIRS counts on");
  // Every macrocell counter preloaded with a pattern and then its complement, read back through
  // the bus: each bit of each (and of the read multiplexer's every path) seen 0 and 1.
  // (CLEAR first: the saturated ones stay saturated, whatever their segments hold.)
  b.write(regs::clear::addr, regs::clear::encode(1));
  b.clear_reference_counts();
  for (int round = 0; round < 2; ++round) {
    b.idle(20);
    const auto value = [&](int cam, int mc) {
      const std::uint16_t v = static_cast<std::uint16_t>(0x5a3cu ^ (0x0f0fu * cam) ^ (mc * 0x1357u));
      return static_cast<std::uint16_t>(round == 0 ? v : ~v);
    };
    for (int cam = 1; cam <= 2; ++cam)
      for (int mc = 0; mc < n_macrocells; ++mc) {
        const Force16 f = force16_of(b.top(), cam, mc);
        *f.val = value(cam, mc);
        *f.en = 0xffff;
        *f.net = *f.val;
      }
    b.idle(2);
    for (int cam = 1; cam <= 2; ++cam)
      for (int mc = 0; mc < n_macrocells; ++mc) *force16_of(b.top(), cam, mc).en = 0;
    b.idle(20);
    for (int cam = 1; cam <= 2; ++cam)
      for (int mc = 0; mc < n_macrocells; ++mc)
        r.expect_eq(b.read(cam == 1 ? regs::mc_m1::addr_of(mc) : regs::mc_m2::addr_of(mc)),
                    value(cam, mc),
                    "MC_M" + std::to_string(cam) + " " + std::to_string(mc) + " preloaded");
  }
  // With every counter non-zero: the addresses that hold nothing read 0 (no group decode
  // aliases them onto a register).
  std::vector<bool> mapped(1u << regs::addr_bits, false);
  for (const regs::Register& g : regs::registers)
    for (std::uint32_t i = 0; i < g.count; ++i) mapped[g.addr + i] = true;
  for (std::uint32_t a = 0; a < mapped.size(); ++a)
    if (!mapped[a]) r.expect_eq(b.read(a), 0u, "unmapped address " + std::to_string(a));
  // A carry into the top segment below its top value: no saturation there.
  b.idle(20);
  Force16 h1 = force16_of(b.top(), 1, f1), h2 = force16_of(b.top(), 2, f2);
  *h1.val = 0x01f8;
  *h2.val = 0x7ef8;
  *h1.en = *h2.en = 0xffff;
  *h1.net = *h1.val;
  *h2.net = *h2.val;
  b.idle(2);
  *h1.en = *h2.en = 0;
  b.idle(20);
  for (int e = 0; e < 20; ++e) {
    b.cycle(lines(true, cell(f1)), lines(true, cell(f2)));
    b.idle(period - 1);
  }
  b.idle(40);
  r.expect_eq(b.read(regs::mc_m1::addr_of(f1)), 0x01f8u + 20, "MC_M1 past a segment");
  r.expect_eq(b.read(regs::mc_m2::addr_of(f2)), 0x7ef8u + 20, "MC_M2 past a segment");
  r.lockstep();
}

// Every counter read on each cycle after a CLEAR, from zero: count_o is 0 one cycle after a
// clear (topo_veto_board_counter.v), so no read may show a bit that a register of the
// counter's pipeline (a segment, its re-alignment delay, the output) loads at the clear.
void check_counters_after_clear(Run& r) {
  Bench& b = r.b();
  b.idle(20);
  for (std::uint32_t addr : {regs::pairs::addr, regs::accepted::addr, regs::vetoed::addr,
                             regs::mc_m1::addr_of(0), regs::mc_m2::addr_of(n_macrocells - 1)}) {
    b.write(regs::clear::addr, regs::clear::encode(1));
    b.present(addr);
    for (int k = 0; k < 16; ++k) {
      b.cycle();
      r.expect_eq(b.rdata(), 0u, "register " + std::to_string(addr) + " read " +
                                     std::to_string(k + 1) + " cycles after CLEAR");
    }
  }
}

struct Check {
  const char* name;
  void (*run)(Run&);
};
// Cheap and broad first: most mutants die in the first check.
const Check checks[] = {
    {"registers", check_registers},
    {"counters_after_clear", check_counters_after_clear},
    {"trigger_path", check_trigger_path},
    {"ddr_edges", check_ddr_edges},
    {"counters_wide", check_counters_wide},
    {"clear_during_traffic", check_clear_during_traffic},
    {"reset_mid_traffic", check_reset_mid_traffic},
    {"controls_under_traffic", check_controls_under_traffic},
    {"counters", check_counters},
    {"az_timeout", check_az_timeout},
};
}  // namespace

const std::vector<std::string>& board_checks() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Check& c : checks) n.push_back(c.name);
    return n;
  }();
  return names;
}

MutantResult run_board_mutant(int id, const std::string& only_check) {
  if (id < 0 || id > static_cast<int>(board_mutants().size()))
    throw std::out_of_range("board mutant " + std::to_string(id) + ": ids are 0.." +
                            std::to_string(board_mutants().size()));
  bool found = only_check.empty();
  MutantResult res;
  for (const Check& c : checks) {
    if (!only_check.empty() && only_check != c.name) continue;
    found = true;
    Run run(id);
    try {
      c.run(run);
    } catch (const Kill& k) {
      res.killed = true;
      res.check = c.name;
      res.detail = k.detail;
    }
    res.cycles += run.b().cycles();
    if (res.killed) break;
  }
  if (!found) throw std::invalid_argument("board mutants: no check named " + only_check);
  return res;
}

}  // namespace topo::board_mutants
