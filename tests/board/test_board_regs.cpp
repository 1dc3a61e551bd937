// The board top through its register bus and its trigger pins (board_bench.hpp), addresses and
// fields from the generated slow-control header (board/topo_veto_board_regs.hpp):
//   - every register after reset, written and read back, and its access (ro ignores writes,
//     wo reads 0, bits no field holds read 0), the read latency exactly;
//   - each control taking effect on the trigger path (delays, masks, Az, mode, Az timeout),
//     with the golden reference in lockstep on the veto line all along;
//   - the counters (the L1 counters too) and captures against the reference's counts of the
//     same stimulus, their clear and the 16-bit counters' saturation; AZ_AGE against the
//     reference's age.
// Built twice: against the board (test_board_regs) and against a board whose register map has
// two addresses swapped (test_board_regs_swap_decode, which must fail; see CMakeLists.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include TOPO_BOARD_MODEL_HEADER
#include TOPO_BOARD_MODEL_ROOT_HEADER  // the counters' state, preloaded by one test
#include "board_bench.hpp"
#include "topo_tb/sampler.hpp"
#include "topo_tb/stimulus.hpp"

namespace topo::board_test {
namespace {

using Bench = BoardBench<TOPO_BOARD_MODEL>;

const Tables& tables() {
  static const Tables t = load_tables(TableFiles::project_defaults());
  return t;
}

// The middle of an Az bin as az_turn.
std::uint16_t az_turn_of_bin(int bin) {
  const AzBin& b = tables().az_bins.bins.at(bin);
  const int to = b.to_deg < b.from_deg ? b.to_deg + 360 : b.to_deg;
  return az_turn_of_deg((b.from_deg + to) / 2.0);
}

// Lines that hold these levels through a cycle.
TelescopeLines lines(bool l1, const Pattern& mc = {}) { return TelescopeLines::held(l1, mc); }

// One coincidence: MAGIC-I's L1 and macrocells high for two cycles, MAGIC-II's the same
// `m2_lag` cycles later, then quiet for `quiet` cycles (every decision and its veto are over).
// Returns whether veto_o rose.
bool coincidence(Bench& b, const Pattern& m1, const Pattern& m2, int m2_lag = 0,
                 int quiet = 90) {
  const std::int64_t start = b.cycles();
  const int span = std::max(2, m2_lag + 2);
  for (int c = 0; c < span; ++c) {
    const bool on1 = c < 2;
    const bool on2 = c >= m2_lag && c < m2_lag + 2;
    b.cycle(on1 ? lines(true, m1) : lines(false), on2 ? lines(true, m2) : lines(false));
  }
  b.idle(quiet);
  return !b.veto_rises(start).empty();
}

Pattern cell(int i) { return Pattern().set(i); }

// A pair (m1, m2) and two Az bins: selected in `keep`, not in `veto`.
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
  return {};
}
// Neighbours (ring accepts) that bin `bin`'s table does not select.
std::pair<int, int> ring_only_pair(int bin) {
  const Tables& t = tables();
  for (int m1 = 0; m1 < n_macrocells; ++m1)
    for (int m2 = 0; m2 < n_macrocells; ++m2)
      if (t.ring.selected(m1, m2) && !t.az_tables[bin].selected(m1, m2)) return {m1, m2};
  return {-1, -1};
}
// Not neighbours (every table vetoes them).
std::pair<int, int> far_pair() {
  for (int m1 = 0; m1 < n_macrocells; ++m1)
    for (int m2 = 0; m2 < n_macrocells; ++m2)
      if (!tables().ring.selected(m1, m2)) return {m1, m2};
  return {-1, -1};
}

// A write, then quiet until it is in force everywhere on the trigger path (a write lands in
// the register write_latency edges on; a pulse already in the core's front end meets the old
// value, exactly as the reference says).
void set(Bench& b, std::uint32_t addr, std::uint32_t value) {
  b.write(addr, value);
  b.idle(8);
}

void expect_lockstep(const Bench& b) {
  EXPECT_FALSE(b.mismatch()) << *b.mismatch();
}

// The Az valid in bin `bin`, Az tables.
void point(Bench& b, int bin) {
  b.write(regs::az::addr, regs::az::encode(az_turn_of_bin(bin), 1));
  b.write(regs::mode::addr, regs::mode::encode(regs::mode::mode_values::az_tables));
  b.idle(8);
}

// --- The register map ------------------------------------------------------------------------

TEST(BoardRegs, TheHeaderAgreesWithTheKernel) {
  // MODE's values are written from the one list of the codes (topo/mode_codes.def), as is
  // ModeCode: the committed header must give the same.
  EXPECT_EQ(regs::mode::mode_values::az_tables, static_cast<unsigned>(ModeCode::az_tables));
  EXPECT_EQ(regs::mode::mode_values::ring, static_cast<unsigned>(ModeCode::ring));
  EXPECT_EQ(regs::mode::mode_values::bypass, static_cast<unsigned>(ModeCode::bypass));
  EXPECT_EQ(regs::mode::mode_values::reserved, static_cast<unsigned>(ModeCode::reserved));
  EXPECT_EQ(regs::delay::m1_delay.width, 4u);
  EXPECT_EQ((1u << regs::delay::m1_delay.width) - 1, BoardAtBoardClock::max_delay_cycles);
  EXPECT_EQ(regs::mc_m1::size, static_cast<std::uint32_t>(n_macrocells));
  EXPECT_EQ(regs::mask_m1::mask.width, static_cast<unsigned>(n_macrocells));
  EXPECT_EQ(regs::last_m2::pattern.width, static_cast<unsigned>(n_macrocells));
  EXPECT_THROW(regs::delay::encode(16, 0), std::out_of_range);
  EXPECT_EQ(regs::delay::encode(3, 5), 0x53u);
  EXPECT_EQ(regs::az::az_valid.decode(regs::az::encode(0x1234, 1)), 1u);
  EXPECT_EQ(regs::mc_m2::addr_of(18), regs::mc_m2::addr + 18);
  EXPECT_THROW(regs::mc_m2::addr_of(19), std::out_of_range);
}

TEST(BoardRegs, ResetValues) {
  Bench b(tables());
  for (const regs::Register& r : regs::registers)
    for (std::uint32_t i = 0; i < r.count; ++i) {
      const std::uint32_t want = r.access == regs::Access::wo ? 0 : r.reset;
      EXPECT_EQ(b.read(r.addr + i), want) << r.name << " + " << i;
    }
  EXPECT_EQ(regs::az_timeout::timeout_ms.decode(b.read(regs::az_timeout::addr)), 1000u);
  EXPECT_EQ(regs::az::az_valid.decode(b.read(regs::az::addr)), 0u);
  expect_lockstep(b);
}

// STATUS with the Az fresh and the DELAY register holding `delay`: delay_out_of_contract set
// when either delay is above the largest one in contract at the board's clock.
std::uint32_t status_of_delays(std::uint32_t delay) {
  const auto limit = static_cast<std::uint32_t>(BoardAtBoardClock::max_contract_delay_cycles);
  const bool out = regs::delay::m1_delay.decode(delay) > limit ||
                   regs::delay::m2_delay.decode(delay) > limit;
  return regs::status::reset | regs::status::delay_out_of_contract.encode(out ? 1 : 0);
}

TEST(BoardRegs, EveryRegisterWrittenAndReadBack) {
  Bench b(tables());
  std::mt19937 rng(13);
  for (int round = 0; round < 4; ++round) {
    // Distinct values in every register at once, then all read back: a decode that hits
    // two addresses, or misses one, shows.
    std::vector<std::pair<const regs::Register*, std::uint32_t>> written;
    for (const regs::Register& r : regs::registers) {
      const std::uint32_t v = round == 0 ? 0xffffffffu : round == 1 ? 0u : rng();
      b.write(r.addr, v);
      written.push_back({&r, v});
    }
    std::uint32_t written_delay = 0;
    for (const auto& [r, v] : written)
      if (r->addr == regs::delay::addr) written_delay = v;
    for (const auto& [r, v] : written) {
      const std::uint32_t got = b.read(r->addr);
      if (r->access == regs::Access::rw)
        EXPECT_EQ(got, v & r->bits) << r->name << " (rw) round " << round;
      else if (r->access == regs::Access::wo)
        EXPECT_EQ(got, 0u) << r->name << " (wo) reads 0";
      else if (r->addr == regs::status::addr)  // ignores writes; shows the delays written
        EXPECT_EQ(got, status_of_delays(written_delay)) << r->name << " round " << round;
      else
        EXPECT_EQ(got, r->reset) << r->name << " (ro) ignores writes";
      EXPECT_EQ(got & ~r->bits, 0u) << r->name << ": bits no field holds read 0";
    }
  }
  // Every array element ignores writes too; the addresses between the registers read 0 and
  // take no write.
  for (const regs::Register& r : regs::registers)
    for (std::uint32_t i = 0; i < r.count; ++i) b.write(r.addr + i, 0xffffffffu);
  b.write(regs::az_timeout::addr, 1234);
  std::vector<bool> mapped(1u << regs::addr_bits, false);
  for (const regs::Register& r : regs::registers)
    for (std::uint32_t i = 0; i < r.count; ++i) mapped[r.addr + i] = true;
  for (std::uint32_t a = 0; a < mapped.size(); ++a)
    if (!mapped[a]) b.write(a, 0xffffffffu);
  for (std::uint32_t a = 0; a < mapped.size(); ++a) {
    if (!mapped[a]) {
      EXPECT_EQ(b.read(a), 0u) << "unmapped address " << a;
    }
  }
  EXPECT_EQ(b.read(regs::az_timeout::addr), 1234u);
  for (std::uint32_t i = 0; i < regs::mc_m1::size; ++i) {
    EXPECT_EQ(b.read(regs::mc_m1::addr_of(i)), 0u) << "MC_M1 " << i;
    EXPECT_EQ(b.read(regs::mc_m2::addr_of(i)), 0u) << "MC_M2 " << i;
  }
  expect_lockstep(b);
}

TEST(BoardRegs, ReadLatencyAndReadAfterWrite) {
  Bench b(tables());
  // Distinct values, then one read started every cycle: the data of the address presented
  // read_latency cycles earlier, never the neighbour's.
  const std::vector<std::uint32_t> addrs = {regs::az::addr,       regs::mode::addr,
                                            regs::delay::addr,    regs::mask_m1::addr,
                                            regs::mask_m2::addr,  regs::az_timeout::addr};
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
    EXPECT_EQ(got[i + regs::read_latency - 1], values[i]) << "read " << i;
  // A read presented in the cycle after a write returns the written value.
  b.write(regs::mask_m1::addr, 0x7);
  EXPECT_EQ(b.read(regs::mask_m1::addr), 0x7u);
  b.write(regs::mask_m1::addr, 0x0);
  EXPECT_EQ(b.read(regs::mask_m1::addr), 0x0u);
}

// --- The controls on the trigger path ----------------------------------------------------------

TEST(BoardTriggerPath, FailsOpenUntilTheAzIsWritten) {
  const AzCase c = az_case();
  ASSERT_GE(c.m1, 0);
  Bench b(tables());
  EXPECT_FALSE(coincidence(b, cell(c.m1), cell(c.m2))) << "vetoed with az_valid 0";
  point(b, c.veto);
  EXPECT_TRUE(coincidence(b, cell(c.m1), cell(c.m2)));
  b.write(regs::az::addr, regs::az::encode(az_turn_of_bin(c.veto), 0));  // valid cleared
  b.idle(8);
  EXPECT_FALSE(coincidence(b, cell(c.m1), cell(c.m2)));
  expect_lockstep(b);
}

TEST(BoardTriggerPath, AzSelectsTheTable) {
  const AzCase c = az_case();
  ASSERT_GE(c.m1, 0);
  Bench b(tables());
  point(b, c.keep);
  EXPECT_FALSE(coincidence(b, cell(c.m1), cell(c.m2))) << "bin " << c.keep << " selects it";
  point(b, c.veto);
  EXPECT_TRUE(coincidence(b, cell(c.m1), cell(c.m2))) << "bin " << c.veto << " does not";
  expect_lockstep(b);
}

TEST(BoardTriggerPath, ModeTakesEffect) {
  const int bin = 0;
  const auto [r1, r2] = ring_only_pair(bin);
  const auto [f1, f2] = far_pair();
  ASSERT_GE(r1, 0);
  ASSERT_GE(f1, 0);
  Bench b(tables());
  point(b, bin);
  namespace mv = regs::mode::mode_values;
  struct Case {
    std::uint32_t mode;
    bool ring_pair_vetoed;
    bool far_pair_vetoed;
  };
  for (const Case& m : {Case{mv::az_tables, true, true}, Case{mv::ring, false, true},
                        Case{mv::bypass, false, false}, Case{mv::reserved, false, false},
                        Case{mv::az_tables, true, true}}) {
    b.write(regs::mode::addr, regs::mode::encode(m.mode));
    b.idle(8);
    EXPECT_EQ(coincidence(b, cell(r1), cell(r2)), m.ring_pair_vetoed) << "mode " << m.mode;
    EXPECT_EQ(coincidence(b, cell(f1), cell(f2)), m.far_pair_vetoed) << "mode " << m.mode;
  }
  expect_lockstep(b);
}

TEST(BoardTriggerPath, MasksTakeEffect) {
  const auto [f1, f2] = far_pair();
  ASSERT_GE(f1, 0);
  const int other = (std::max(f1, f2) + 1) % n_macrocells;  // neither f1 nor f2
  Bench b(tables());
  point(b, 0);
  EXPECT_TRUE(coincidence(b, cell(f1), cell(f2)));
  // MAGIC-I's macrocell masked: an empty MAGIC-I pattern, never vetoed (fail open); masking
  // that macrocell number in MAGIC-II, or another one in MAGIC-I, changes nothing.
  set(b, regs::mask_m1::addr, regs::mask_m1::encode(1u << f1));
  EXPECT_FALSE(coincidence(b, cell(f1), cell(f2))) << "MASK_M1 bit " << f1;
  set(b, regs::mask_m1::addr, regs::mask_m1::encode(1u << other));
  EXPECT_TRUE(coincidence(b, cell(f1), cell(f2))) << "MASK_M1 bit " << other;
  set(b, regs::mask_m1::addr, 0);
  set(b, regs::mask_m2::addr, regs::mask_m2::encode(1u << f1));
  EXPECT_TRUE(coincidence(b, cell(f1), cell(f2))) << "MASK_M2 bit " << f1;
  set(b, regs::mask_m2::addr, regs::mask_m2::encode(1u << f2));
  EXPECT_FALSE(coincidence(b, cell(f1), cell(f2))) << "MASK_M2 bit " << f2;
  set(b, regs::mask_m2::addr, 0);
  EXPECT_TRUE(coincidence(b, cell(f1), cell(f2)));
  // A two-macrocell MAGIC-I pattern: the vetoing pair with an accepted one is accepted (the
  // OR over the pairs); its accepted macrocell masked, it is vetoed.
  const AzCase c = az_case();
  ASSERT_GE(c.m1, 0);
  int x = -1;  // a MAGIC-I macrocell that bin c.veto's table does not pair with c.m2 either
  for (int m = 0; m < n_macrocells && x < 0; ++m)
    if (m != c.m1 && tables().az_tables[c.veto].selected(m, c.m2) == false) x = m;
  int y = -1;  // one it does pair with c.m2
  for (int m = 0; m < n_macrocells && y < 0; ++m)
    if (tables().az_tables[c.veto].selected(m, c.m2)) y = m;
  ASSERT_GE(x, 0);
  ASSERT_GE(y, 0);
  point(b, c.veto);
  EXPECT_FALSE(coincidence(b, cell(x) | cell(y), cell(c.m2)));
  set(b, regs::mask_m1::addr, regs::mask_m1::encode(1u << y));
  EXPECT_TRUE(coincidence(b, cell(x) | cell(y), cell(c.m2))) << "MASK_M1 bit " << y;
  expect_lockstep(b);
}

TEST(BoardTriggerPath, DelaysTakeEffect) {
  const auto [f1, f2] = far_pair();
  ASSERT_GE(f1, 0);
  Bench b(tables());
  point(b, 0);
  // Simultaneous L1s: the decision comes later by the delay of the later line.
  // Up to the largest delay in contract at the board's clock (11 cycles at 180 MHz).
  const auto limit = static_cast<unsigned>(BoardAtBoardClock::max_contract_delay_cycles);
  std::vector<std::int64_t> decided_after;  // cycles from the first L1 to the veto
  for (const auto& [d1, d2] :
       {std::pair<unsigned, unsigned>{0, 0}, {7, 7}, {limit, 0}, {0, 11}}) {
    set(b, regs::delay::addr, regs::delay::encode(d1, d2));
    const std::int64_t start = b.cycles();
    EXPECT_TRUE(coincidence(b, cell(f1), cell(f2))) << "delays " << d1 << ", " << d2;
    const auto rises = b.veto_rises(start);
    decided_after.push_back(rises.empty() ? -1 : rises.front() - start);
  }
  EXPECT_EQ(decided_after[1], decided_after[0] + 7);
  EXPECT_EQ(decided_after[2], decided_after[0] + limit);
  EXPECT_EQ(decided_after[3], decided_after[0] + 11);
  // MAGIC-II's L1 16 cycles (80 ns) after MAGIC-I's, within the +-90 ns coincidence: MAGIC-I
  // delayed by the limit still pairs (2 cycles apart), MAGIC-II delayed by it does not
  // (150 ns).
  const int lag = 16;
  for (const auto& [d1, d2] : {std::pair<unsigned, unsigned>{0, 0}, {limit, 0}, {0, limit}}) {
    set(b, regs::delay::addr, regs::delay::encode(d1, d2));
    EXPECT_EQ(coincidence(b, cell(f1), cell(f2), lag), d2 != limit)
        << "delays " << d1 << ", " << d2 << ", MAGIC-II " << lag << " cycles later";
  }
  expect_lockstep(b);
}

// A DELAY above the largest delay in contract at the board's clock (legal for the register):
// STATUS bit delay_out_of_contract follows the reference's status on every cycle, the board
// does not veto while it is set, and a DELAY back in contract clears it and vetoes again.
TEST(BoardTriggerPath, DelayOutOfContractFailsOpenAndRaisesStatus) {
  const auto [f1, f2] = far_pair();
  ASSERT_GE(f1, 0);
  const auto limit = static_cast<unsigned>(BoardAtBoardClock::max_contract_delay_cycles);
  ASSERT_LT(limit, static_cast<unsigned>(BoardAtBoardClock::max_delay_cycles));
  Bench b(tables());
  point(b, 0);
  EXPECT_EQ(regs::status::delay_out_of_contract.decode(b.read(regs::status::addr)), 0u);
  for (const auto& [d1, d2] : {std::pair<unsigned, unsigned>{limit + 1, 0}, {0, limit + 1},
                               {limit, limit}, {15, 15}, {0, 0}}) {
    const bool out = d1 > limit || d2 > limit;
    b.write(regs::delay::addr, regs::delay::encode(d1, d2));
    // STATUS read every cycle: it follows the reference, read_latency - 1 cycles late (the
    // first read_latency cycles still carry the read data of the DELAY write's address).
    bool last = false;  // STATUS once the write has come through
    for (int i = 0; i < 24; ++i) {
      b.present(regs::status::addr);
      b.cycle();
      if (i < static_cast<int>(regs::read_latency)) continue;
      const std::int64_t k = b.cycles() - 1;
      const bool flag = regs::status::delay_out_of_contract.decode(b.rdata());
      ASSERT_EQ(flag, b.reference_out_of_contract(k - (regs::read_latency - 2)))
          << "STATUS at cycle " << k << ", delays " << d1 << ", " << d2;
      last = flag;
    }
    EXPECT_EQ(last, out) << "delays " << d1 << ", " << d2;
    EXPECT_EQ(regs::status::az_stale.decode(b.read(regs::status::addr)), 0u);
    EXPECT_EQ(coincidence(b, cell(f1), cell(f2)), !out) << "delays " << d1 << ", " << d2;
  }
  expect_lockstep(b);
}

TEST(BoardTriggerPath, AzTimeoutFailsOpenAndRaisesStatus) {
  const auto [f1, f2] = far_pair();
  ASSERT_GE(f1, 0);
  const std::int64_t cycles_per_ms = BoardAtBoardClock::cycles_per_age_unit;  // the Az age counts ms
  Bench b(tables());
  b.write(regs::az_timeout::addr, regs::az_timeout::encode(1));  // 1 ms
  point(b, 0);
  EXPECT_EQ(regs::status::az_stale.decode(b.read(regs::status::addr)), 0u);
  // STATUS read every cycle from here on: it follows the reference's az_stale, read_latency - 1
  // cycles late (the read table samples it one edge after the address is registered).
  const std::int64_t written = b.cycles();
  std::int64_t stale_from = -1;
  for (std::int64_t i = 0; i < cycles_per_ms * 11 / 10; ++i) {
    b.present(regs::status::addr);
    b.cycle();
    const std::int64_t k = b.cycles() - 1;
    const bool stale = regs::status::az_stale.decode(b.rdata());
    ASSERT_EQ(stale, b.reference_stale(k - (regs::read_latency - 2)))
        << "STATUS at cycle " << k;
    if (stale && stale_from < 0) stale_from = k;
  }
  ASSERT_GE(stale_from, 0) << "az_stale never rose";
  EXPECT_GT(stale_from - written, cycles_per_ms * 9 / 10);
  EXPECT_FALSE(coincidence(b, cell(f1), cell(f2))) << "vetoed with a stale Az";
  // A write of AZ restarts the age: vetoes again, STATUS clear.
  b.write(regs::az::addr, regs::az::encode(az_turn_of_bin(0), 1));
  b.idle(8);
  EXPECT_EQ(regs::status::az_stale.decode(b.read(regs::status::addr)), 0u);
  EXPECT_TRUE(coincidence(b, cell(f1), cell(f2)));
  // No limit (0): never stale.
  b.write(regs::az_timeout::addr, 0);
  b.idle(cycles_per_ms * 3 / 2);
  EXPECT_EQ(regs::status::az_stale.decode(b.read(regs::status::addr)), 0u);
  EXPECT_TRUE(coincidence(b, cell(f1), cell(f2)));
  expect_lockstep(b);
}

// AZ_AGE is the core's age: read every cycle for 2.5 ms without an AZ write, it follows the
// reference's az_age (read_latency - 2 cycles late, as STATUS) and counts 0, 1, 2 ms; right
// after the next AZ write it reads 0 again.
TEST(BoardTriggerPath, AzAgeReadsTheCoresAge) {
  const std::int64_t cycles_per_ms = BoardAtBoardClock::cycles_per_age_unit;
  Bench b(tables());
  point(b, 0);
  // AZ_AGE presented every cycle; the reads checked from the first that returns it on.
  const auto read_every_cycle = [&](std::int64_t cycles) {
    std::uint32_t age = 0;
    for (std::int64_t i = 0; i < cycles; ++i) {
      b.present(regs::az_age::addr);
      b.cycle();
      if (i + 1 < regs::read_latency) continue;
      const std::int64_t k = b.cycles() - 1;
      age = regs::az_age::age_ms.decode(b.rdata());
      EXPECT_EQ(age, b.reference_age(k - (regs::read_latency - 2))) << "AZ_AGE at cycle " << k;
      if (age != b.reference_age(k - (regs::read_latency - 2))) break;
    }
    return age;
  };
  EXPECT_EQ(read_every_cycle(cycles_per_ms * 5 / 2), 2u) << "2.5 ms after the AZ write";
  b.write(regs::az::addr, regs::az::encode(az_turn_of_bin(0), 1));
  EXPECT_EQ(read_every_cycle(regs::write_latency + regs::read_latency + 2), 0u)
      << "right after an AZ write";
  expect_lockstep(b);
}

// The Az timeout at its reset value (1000 ms, past 255 ms: the high byte of the age compare
// takes part), on every cycle of 1.1 s without an AZ write (every clock edge run: the age counts
// the board's own millisecond ticks): a far pair every millisecond is vetoed until the limit,
// STATUS (read every cycle) follows the reference's az_stale and rises between limit - 1 and
// limit ms after the write (plus the write latency, the compare's lag and the read's), then stays
// up to the end (past 1024 ms, where the age's high byte passes the limit's) with no veto at all;
// the next AZ write clears it and the pair is vetoed again.
TEST(BoardTriggerPath, AzTimeoutAtItsResetValueOver1100MsWithoutAWrite) {
  const auto [f1, f2] = far_pair();
  ASSERT_GE(f1, 0);
  const std::int64_t cycles_per_ms = BoardAtBoardClock::cycles_per_age_unit;
  const std::int64_t limit_ms = regs::az_timeout::timeout_ms.decode(regs::az_timeout::reset);
  ASSERT_GT(limit_ms, 255) << "the reset value must exercise the age compare's high byte";
  const std::int64_t run_ms = limit_ms * 11 / 10;
  ASSERT_GE(run_ms, 1025) << "the run must pass 1024 ms, where the age's high byte grows";
  Bench b(tables());
  ASSERT_EQ(b.read(regs::az_timeout::addr), static_cast<std::uint32_t>(limit_ms));
  const std::int64_t written = b.cycles();
  point(b, 0);  // AZ written (valid) in cycle `written`, MODE az_tables
  // Latest cycle whose STATUS read may still show the age of before the write, and the latest
  // at which the stale flag may rise: write latency, the compare's lag, the read's.
  const std::int64_t slack = regs::write_latency + BoardAtBoardClock::az_stale_lag_cycles +
                             regs::read_latency;
  std::int64_t stale_from = -1;
  std::int64_t vetoed = 0, passed = 0, vetoed_after = 0;
  auto status_cycle = [&](const TelescopeLines& m1, const TelescopeLines& m2) {
    b.present(regs::status::addr);
    b.cycle(m1, m2);
    const std::int64_t k = b.cycles() - 1;
    const bool stale = regs::status::az_stale.decode(b.rdata());
    if (stale != b.reference_stale(k - (regs::read_latency - 2))) {
      ADD_FAILURE() << "STATUS at cycle " << k << " (" << (k - written) / cycles_per_ms
                    << " ms after the AZ write) reads az_stale " << stale << ", reference "
                    << !stale;
      return false;
    }
    if (stale && stale_from < 0) stale_from = k;
    if (!stale && stale_from >= 0) {
      ADD_FAILURE() << "az_stale fell at cycle " << k << " ("
                    << (k - written) / cycles_per_ms << " ms) without an AZ write";
      return false;
    }
    return true;
  };
  // One far pair in the middle of every millisecond after the write.
  const std::int64_t end = written + run_ms * cycles_per_ms;
  bool ok = true;
  while (ok && b.cycles() < end) {
    const std::int64_t ms = (b.cycles() - written) / cycles_per_ms;
    const std::int64_t pair_at = written + ms * cycles_per_ms + cycles_per_ms / 2;
    while (ok && b.cycles() < pair_at) ok = status_cycle({}, {});
    if (!ok) break;
    const std::int64_t start = b.cycles();
    const bool stale_before = stale_from >= 0;
    for (int c = 0; ok && c < 90; ++c)
      ok = c < 2 ? status_cycle(lines(true, cell(f1)), lines(true, cell(f2))) : status_cycle({}, {});
    const bool veto = !b.veto_rises(start).empty();
    ++(veto ? vetoed : passed);
    if (veto && stale_before) ++vetoed_after;
    // Clearly before the limit: vetoed.
    if (ms + 1 < limit_ms && !veto) {
      ADD_FAILURE() << "the far pair " << ms << " ms after the AZ write was not vetoed";
      ok = false;
    }
    while (ok && b.cycles() < written + (ms + 1) * cycles_per_ms) ok = status_cycle({}, {});
  }
  ASSERT_TRUE(ok);
  ASSERT_GE(stale_from, 0) << "az_stale never rose";
  EXPECT_GT(stale_from - written, (limit_ms - 1) * cycles_per_ms) << "az_stale rose early";
  EXPECT_LE(stale_from - written, limit_ms * cycles_per_ms + slack) << "az_stale rose late";
  EXPECT_EQ(vetoed_after, 0) << "pairs vetoed with a stale Az";
  EXPECT_TRUE(b.veto_rises(stale_from).empty()) << "veto_o rose with a stale Az";
  EXPECT_GE(vetoed, limit_ms - 1);
  EXPECT_GE(passed, run_ms - limit_ms - 1);
  // The next write: STATUS clear within the lag, and the far pair vetoed again.
  b.write(regs::az::addr, regs::az::encode(az_turn_of_bin(0), 1));
  const std::int64_t rewritten = b.cycles() - 1;
  std::int64_t clear_at = -1;
  for (int i = 0; i < 4 * slack && clear_at < 0; ++i) {
    b.present(regs::status::addr);
    b.cycle();
    if (!regs::status::az_stale.decode(b.rdata())) clear_at = b.cycles() - 1;
  }
  ASSERT_GE(clear_at, 0) << "az_stale not cleared by the AZ write";
  EXPECT_LE(clear_at - rewritten, slack + 1);
  EXPECT_TRUE(coincidence(b, cell(f1), cell(f2))) << "not vetoed after the AZ write";
  EXPECT_EQ(regs::status::az_stale.decode(b.read(regs::status::addr)), 0u);
  expect_lockstep(b);
}

// Controls rewritten every few hundred cycles under dense traffic: the reference, told each
// write write_latency edges later, agrees on every cycle of the veto line.
TEST(BoardTriggerPath, ControlsChangedUnderTrafficStayInLockstep) {
  ScenarioConfig sc;
  sc.scenario = "pileup";
  sc.events = 3000;
  sc.seed = 13;
  const Stimulus stim = generate_stimulus(sc, tables().geometry, CycleTiming::of<BoardAtBoardClock>());
  Sampler sampler(stim, topo::CycleTiming::of<BoardAtBoardClock>());
  Bench b(tables());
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
  }
  b.idle(100);
  EXPECT_GT(b.reference_counts().pairs, 100u);
  EXPECT_GT(b.reference_counts().vetoed, 10u);
  expect_lockstep(b);
}

// --- Counters ------------------------------------------------------------------------------

void expect_counters(Bench& b, const char* what) {
  const ReferenceCounts& want = b.reference_counts();
  EXPECT_EQ(b.read(regs::pairs::addr), want.pairs) << what;
  EXPECT_EQ(b.read(regs::accepted::addr), want.accepted) << what;
  EXPECT_EQ(b.read(regs::vetoed::addr), want.vetoed) << what;
  EXPECT_EQ(b.read(regs::l1_m1::addr), want.l1_m1) << what;
  EXPECT_EQ(b.read(regs::l1_m2::addr), want.l1_m2) << what;
  EXPECT_EQ(b.read(regs::last_m1::addr), want.last_m1.to_ulong()) << what;
  EXPECT_EQ(b.read(regs::last_m2::addr), want.last_m2.to_ulong()) << what;
  for (std::uint32_t i = 0; i < regs::mc_m1::size; ++i) {
    EXPECT_EQ(b.read(regs::mc_m1::addr_of(i)), std::min<std::uint64_t>(want.m1[i], 0xffff))
        << what << ": MC_M1 " << i;
    EXPECT_EQ(b.read(regs::mc_m2::addr_of(i)), std::min<std::uint64_t>(want.m2[i], 0xffff))
        << what << ": MC_M2 " << i;
  }
}

TEST(BoardCounters, EqualTheReferencesCountsAndClear) {
  // Gamma-like coincidences (same or neighbouring macrocells, the "gamma" scenario), Az
  // tables at a fixed pointing.
  ScenarioConfig sc;
  sc.scenario = "gamma";
  sc.events = 2000;
  sc.seed = 5;
  const Stimulus stim = generate_stimulus(sc, tables().geometry, CycleTiming::of<BoardAtBoardClock>());
  Sampler sampler(stim, topo::CycleTiming::of<BoardAtBoardClock>());
  Bench b(tables());
  point(b, 2);
  while (sampler.step() < sampler.end_step()) {
    const RawInputs in = sampler.next();
    b.cycle(in.m1, in.m2);
  }
  b.idle(100);
  const ReferenceCounts& want = b.reference_counts();
  ASSERT_GT(want.pairs, 1000u);
  ASSERT_GT(want.accepted, 10u);
  ASSERT_GT(want.vetoed, 10u);
  // Every L1 of the gamma scenario is paired. Then three lone MAGIC-I L1s, each followed by a
  // second edge while MAGIC-I is busy (no capture, not counted): the two telescopes' counts
  // differ, so that a counter fed from the other telescope shows.
  EXPECT_EQ(want.l1_m1, want.pairs);
  EXPECT_EQ(want.l1_m2, want.pairs);
  for (int i = 0; i < 3; ++i) {
    b.cycle(lines(true, cell(i)), lines(false));
    b.cycle(lines(false), lines(false));
    b.cycle(lines(true, cell(i)), lines(false));
    b.idle(60);
  }
  EXPECT_EQ(want.l1_m1, want.pairs + 3);
  EXPECT_EQ(want.l1_m2, want.pairs);
  int cells = 0;
  for (int i = 0; i < n_macrocells; ++i) cells += want.m1[i] > 0 && want.m2[i] > 0;
  EXPECT_GT(cells, 10) << "the stimulus reaches most macrocells";
  expect_counters(b, "after the run");
  // CLEAR (bit 0) clears every counter and capture; a write of 0 does not.
  b.write(regs::clear::addr, regs::clear::encode(0));
  b.idle(10);
  EXPECT_EQ(b.read(regs::pairs::addr), want.pairs);
  b.write(regs::clear::addr, regs::clear::encode(1));
  b.idle(10);
  b.clear_reference_counts();
  expect_counters(b, "after CLEAR");
  expect_lockstep(b);
}

TEST(BoardCounters, MacrocellCountersSaturateAt16Bits) {
  // 65535 + 40 pairs with MAGIC-I macrocell a and MAGIC-II macrocell b: their counters stop at
  // 65535, PAIRS counts on.
  const auto [f1, f2] = far_pair();
  ASSERT_GE(f1, 0);
  Bench b(tables());
  point(b, 0);
  const std::uint64_t n = 0xffff + 40;
  const int period = 25;  // cycles per coincidence: past the busy time (20 cycles)
  for (std::uint64_t e = 0; e < n; ++e) {
    b.cycle(lines(true, cell(f1)), lines(true, cell(f2)));
    b.idle(period - 1);
    if (e + 1 == 0xffff - 2) {  // just below saturation
      b.idle(40);
      EXPECT_EQ(b.read(regs::mc_m1::addr_of(f1)), 0xffffu - 2);
    }
  }
  b.idle(100);
  ASSERT_EQ(b.reference_counts().pairs, n);
  EXPECT_EQ(b.read(regs::pairs::addr), n);
  EXPECT_EQ(b.read(regs::vetoed::addr), n);
  EXPECT_EQ(b.read(regs::mc_m1::addr_of(f1)), 0xffffu);
  EXPECT_EQ(b.read(regs::mc_m2::addr_of(f2)), 0xffffu);
  expect_counters(b, "saturated");
  expect_lockstep(b);
}

TEST(BoardCounters, EveryMacrocellCounterSaturatesAndClears) {
  // Every macrocell of both cameras in each capture: all 38 macrocell counters count every
  // pair and stop at 65535, LAST_M1 / LAST_M2 hold all ones; CLEAR takes all of them to 0. So
  // every bit of every macrocell counter, of the captures and of the read data below 16 is
  // seen rising and falling (the coverage build's toggle points, docs/verification.md).
  const Pattern all = Pattern().set();
  Bench b(tables());
  point(b, 0);
  const std::uint64_t n = 0xffff + 8;
  const int period = 25;  // cycles per coincidence: past the busy time (20 cycles)
  for (std::uint64_t e = 0; e < n; ++e) {
    b.cycle(lines(true, all), lines(true, all));
    b.idle(period - 1);
  }
  b.idle(100);
  ASSERT_EQ(b.reference_counts().pairs, n);
  for (int i = 0; i < n_macrocells; ++i) {
    ASSERT_EQ(b.reference_counts().m1[i], n) << i;
    ASSERT_EQ(b.reference_counts().m2[i], n) << i;
  }
  EXPECT_EQ(b.read(regs::last_m1::addr), all.to_ulong());
  EXPECT_EQ(b.read(regs::last_m2::addr), all.to_ulong());
  expect_counters(b, "every macrocell saturated");  // MC_M1 / MC_M2 all 0xffff
  b.write(regs::clear::addr, regs::clear::encode(1));
  b.idle(10);
  b.clear_reference_counts();
  EXPECT_EQ(b.read(regs::mc_m1::addr_of(n_macrocells - 1)), 0u);
  expect_counters(b, "after CLEAR");
  expect_lockstep(b);
}

// CLEAR written while pairs are decided: a CLEAR presented in cycle t clears every decision up to
// and including the one of cycle t's rising edge (the clear wins over a simultaneous count), the
// decisions from cycle t + 1 on count (the bench's model, board_bench.hpp). Pairs every 25
// cycles; CLEAR at every offset from 12 cycles before to 12 after the second pair's decision,
// with a third pair after it or not (then LAST_M1 / LAST_M2 must read 0 or the second pair).
// `only_offset`: run that offset alone, with no pair after it.
void clear_during_traffic(std::optional<int> only_offset = {}) {
  const auto [f1, f2] = far_pair();
  const AzCase a = az_case();
  ASSERT_GE(f1, 0);
  ASSERT_GE(a.m1, 0);
  Bench b(tables());
  point(b, a.keep);  // (a.m1, a.m2) accepted, (f1, f2) vetoed
  // The decision latency from the first L1 cycle.
  const std::int64_t s = b.cycles();
  coincidence(b, cell(f1), cell(f2), 0, 40);
  ASSERT_EQ(b.decisions().size(), 1u);
  const std::int64_t latency = b.decisions().back() - s;
  const int period = 25;
  std::mt19937 rng(23);
  int rounds = 0;
  std::uint64_t accepted = 0, vetoed = 0;  // counted after the CLEAR, over the rounds
  for (int later_pairs = 0; later_pairs <= (only_offset ? 0 : 1); ++later_pairs) {
    for (int offset = only_offset.value_or(-12); offset <= only_offset.value_or(12); ++offset) {
      const int n_pairs = 2 + later_pairs;
      const std::int64_t start = b.cycles();
      const std::int64_t clear_at = start + period + latency + offset;
      const std::size_t decided_before = b.decisions().size();
      std::vector<std::pair<Pattern, Pattern>> pairs;
      for (int p = 0; p < n_pairs; ++p) {
        // A vetoed or an accepted pair, one or two macrocells per camera.
        const bool veto = rng() % 2;
        Pattern m1 = veto ? cell(f1) : cell(a.m1);
        const Pattern m2 = veto ? cell(f2) : cell(a.m2);
        if (rng() % 3 == 0) m1.set(rng() % n_macrocells);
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
      ASSERT_EQ(b.decisions().size(), decided_before + n_pairs) << "offset " << offset;
      ASSERT_EQ(b.decisions()[decided_before + 1], clear_at - offset) << "offset " << offset;
      const std::string what = "CLEAR " + std::to_string(offset) + " cycles after the decision, " +
                               std::to_string(later_pairs) + " pair(s) after it";
      // The first pair is always cleared, the second counts when the CLEAR came before its
      // decision's cycle, the third always counts.
      const std::uint64_t want_pairs = static_cast<std::uint64_t>(later_pairs + (offset < 0));
      EXPECT_EQ(b.reference_counts().pairs, want_pairs) << what;
      expect_counters(b, what.c_str());
      accepted += b.reference_counts().accepted;
      vetoed += b.reference_counts().vetoed;
      ++rounds;
    }
  }
  EXPECT_EQ(rounds, only_offset ? 1 : 50);
  if (!only_offset) {
    EXPECT_GT(accepted, 5u) << "accepted pairs counted after a CLEAR";
    EXPECT_GT(vetoed, 5u) << "vetoed pairs counted after a CLEAR";
  }
  expect_lockstep(b);
}

// Every offset, the counters and the captures alike.
TEST(BoardCounters, ClearDuringTrafficWinsOverASimultaneousCount) { clear_during_traffic(); }

// The offset that found the captures' clear aligned one cycle before the counters' (they kept
// the patterns of a pair the counters dropped): CLEAR in the very cycle of the decision.
TEST(BoardCounters, ClearWinsOverASimultaneousCapture) { clear_during_traffic(0); }

// rst_ni asserted at seeded random cycles during traffic (the lines keep moving through the
// reset), for 1 to 6 cycles, with the reference reset as the board's synchronizer releases it:
// the veto line in lockstep on every cycle; afterwards every register reads its reset value (the
// counters and captures: the decisions since the reset, 0 when the traffic stopped with the
// reset), and the board fails open until AZ is written again.
TEST(BoardReset, ResetDuringTrafficInLockstep) {
  ScenarioConfig sc;
  sc.scenario = "gamma";
  sc.events = 6000;
  sc.seed = 24;
  sc.l1_rate_m1_hz = 2e6;  // a pair every 100 cycles or so
  sc.l1_rate_m2_hz = 2e6;
  const Stimulus stim = generate_stimulus(sc, tables().geometry, CycleTiming::of<BoardAtBoardClock>());
  Sampler sampler(stim, topo::CycleTiming::of<BoardAtBoardClock>());
  const auto quiet = [](const TelescopeLines& t) {
    return !t.rise.l1 && !t.fall.l1 && t.rise.mc.none() && t.fall.mc.none();
  };
  // The next cycle of traffic; false once the stimulus is over.
  const auto traffic = [&](Bench& b) {
    if (sampler.step() >= sampler.end_step()) return false;
    const RawInputs in = sampler.next();
    b.cycle(in.m1, in.m2);
    return true;
  };
  // Traffic until both telescopes' lines are low (a pause cuts no pulse).
  const auto to_quiet = [&](Bench& b) {
    while (sampler.step() < sampler.end_step()) {
      const RawInputs in = sampler.next();
      b.cycle(in.m1, in.m2);
      if (quiet(in.m1) && quiet(in.m2)) return;
    }
  };
  const auto [f1, f2] = far_pair();
  ASSERT_GE(f1, 0);
  Bench b(tables());
  std::mt19937 rng(24);
  int resets = 0;
  int counted_before = 0;  // resets with pairs counted before them
  std::uint64_t decided_fail_open = 0;
  for (int round = 0; round < 16 && sampler.step() < sampler.end_step(); ++round) {
    // Controls away from their reset values, then traffic for a while.
    point(b, 1 + round % 3);
    b.write(regs::delay::addr, regs::delay::encode(rng() % 4, rng() % 4));
    b.write(regs::mask_m1::addr, regs::mask_m1::encode(1u << (rng() % n_macrocells)));
    b.write(regs::az_timeout::addr, regs::az_timeout::encode(500 + rng() % 1000));
    b.idle(8);
    const int before = 200 + static_cast<int>(rng() % 1500);
    for (int i = 0; i < before; ++i) traffic(b);
    // The reset, the lines moving on; traffic after the release or not.
    counted_before += b.reference_counts().pairs > 0;
    b.hold_reset(true);
    const int low = 1 + static_cast<int>(rng() % 6);
    for (int i = 0; i < low; ++i) {
      if (!traffic(b)) b.cycle();
    }
    b.hold_reset(false);
    const std::int64_t released = b.cycles();
    ++resets;
    const bool traffic_after = round % 2 == 1;
    if (traffic_after) {
      for (int i = 0; i < 2000 + static_cast<int>(rng() % 2000); ++i) traffic(b);
      to_quiet(b);
    }
    b.idle(60);
    // Fail open: no veto since the reset, though the reference decided pairs (when traffic ran).
    EXPECT_TRUE(b.veto_rises(released).empty()) << "round " << round << ": vetoed after reset";
    EXPECT_EQ(b.reference_counts().vetoed, 0u) << "round " << round;
    decided_fail_open += b.reference_counts().pairs;
    if (!traffic_after) {
      EXPECT_EQ(b.reference_counts().pairs, 0u) << "round " << round;
    }
    // Every register at its reset value, the counters and captures the reference's.
    const std::string what = "round " + std::to_string(round) + ", after the reset";
    for (const regs::Register& r : regs::registers) {
      if (r.access == regs::Access::ro) continue;  // counters, captures, STATUS: below
      const std::uint32_t want = r.access == regs::Access::wo ? 0 : r.reset;
      EXPECT_EQ(b.read(r.addr), want) << what << ": " << r.name;
    }
    EXPECT_EQ(b.read(regs::status::addr), 0u) << what << ": STATUS";
    expect_counters(b, what.c_str());
    EXPECT_FALSE(coincidence(b, cell(f1), cell(f2))) << what << ": vetoed before AZ is written";
    b.write(regs::az::addr, regs::az::encode(az_turn_of_bin(0), 1));
    b.idle(8);
    EXPECT_TRUE(coincidence(b, cell(f1), cell(f2))) << what << ": AZ written, no veto";
    to_quiet(b);
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GE(resets, 12);
  EXPECT_GE(counted_before, 12) << "resets that had counts to clear";
  EXPECT_GT(decided_fail_open, 50u) << "pairs decided while failing open after a reset";
  expect_lockstep(b);
}

// The 32-bit counters past 2^19, read through the bus while counting: pairs as densely as the
// busy time allows (one per busy_cycles), accepted and vetoed ones alternating, PAIRS, ACCEPTED
// and VETOED read during every pair (each within one pair of the reference's count, never
// going back) and exactly at the end: bits 0..19 of the read data seen both 0 and 1. Bits 20..31
// are driven by the 32-bit counters only (no other field reaches past bit 18): seen 1 after the
// counters' state is preloaded near 2^32, counting on into saturation.
TEST(BoardCounters, CountersPast2To19AndIntoSaturationThroughTheBus) {
  const AzCase c = az_case();
  const auto [f1, f2] = far_pair();
  ASSERT_GE(c.m1, 0);
  ASSERT_GE(f1, 0);
  Bench b(tables());
  point(b, c.keep);  // (c.m1, c.m2) accepted, (f1, f2) vetoed
  const int period = BoardAtBoardClock::busy_cycles;
  const std::uint64_t n = (1u << 19) + (1u << 16);
  std::uint32_t seen_one = 0, seen_zero = 0;
  const std::uint32_t addrs[3] = {regs::pairs::addr, regs::accepted::addr, regs::vetoed::addr};
  std::uint32_t last[3] = {0, 0, 0};
  std::uint64_t reads = 0, far_reads = 0;
  for (std::uint64_t e = 0; e < n; ++e) {
    const bool accept = e % 2 == 0;
    const Pattern m1 = accept ? cell(c.m1) : cell(f1);
    const Pattern m2 = accept ? cell(c.m2) : cell(f2);
    for (int k = 0; k < period; ++k) {
      if (k < 3) b.present(addrs[k]);
      b.cycle(k == 0 ? lines(true, m1) : lines(false), k == 0 ? lines(true, m2) : lines(false));
      const int r = k - static_cast<int>(regs::read_latency - 1);  // the read that returns now
      if (r >= 0 && r < 3) {
        const std::uint32_t v = b.rdata();
        const ReferenceCounts& want = b.reference_counts();
        const std::uint64_t ref = r == 0 ? want.pairs : r == 1 ? want.accepted : want.vetoed;
        seen_one |= v;
        seen_zero |= ~v;
        ++reads;
        if (v > ref || ref - v > 1 || v < last[r]) {
          ++far_reads;
          if (far_reads < 5)
            ADD_FAILURE() << "pair " << e << ": " << (r == 0 ? "PAIRS" : r == 1 ? "ACCEPTED" : "VETOED")
                          << " read " << v << ", after " << last[r] << ", reference " << ref;
        }
        last[r] = v;
      }
    }
  }
  b.idle(100);
  const ReferenceCounts& want = b.reference_counts();
  ASSERT_EQ(want.pairs, n);
  ASSERT_EQ(want.accepted, n / 2);
  EXPECT_EQ(b.read(regs::pairs::addr), n);
  EXPECT_EQ(b.read(regs::accepted::addr), n / 2);
  EXPECT_EQ(b.read(regs::vetoed::addr), n / 2);
  EXPECT_EQ(far_reads, 0u) << "of " << reads << " reads during the run";
  // Bits 0..19 seen both ways; 20..31 only 0.
  EXPECT_EQ(seen_one, (1u << 20) - 1);
  EXPECT_EQ(seen_zero, 0xffffffffu);
  expect_counters(b, "past 2^19");

  // Bits 20..31 and the saturation at 2^32 - 1 through the bus: the three counters' segments,
  // and those of the two L1 counters (L1_M1, L1_M2: every pair here has an L1 on each side),
  // preloaded near the top while idle (4 billion pairs are out of reach; the counter settles
  // its carry flags and output alignment from its segments within a few idle cycles), then
  // pairs on until all five saturate.
  constexpr int n_sat = 5;
  const std::uint32_t sat_addrs[n_sat] = {regs::pairs::addr, regs::accepted::addr,
                                          regs::vetoed::addr, regs::l1_m1::addr,
                                          regs::l1_m2::addr};
  const std::uint32_t preload[n_sat] = {0xffffff00u, 0xffffff80u, 0xffffff80u, 0xffffff00u,
                                        0xffffff00u};
  // (seg_d too: the model computed the next segments before this write, and idle they hold.)
  auto& root = *b.top().rootp;
  root.topo_veto_board__DOT__u_pairs__DOT__seg_q = preload[0];
  root.topo_veto_board__DOT__u_pairs__DOT__seg_d = preload[0];
  root.topo_veto_board__DOT__u_accepted__DOT__seg_q = preload[1];
  root.topo_veto_board__DOT__u_accepted__DOT__seg_d = preload[1];
  root.topo_veto_board__DOT__u_vetoed__DOT__seg_q = preload[2];
  root.topo_veto_board__DOT__u_vetoed__DOT__seg_d = preload[2];
  root.topo_veto_board__DOT__u_l1_m1__DOT__seg_q = preload[3];
  root.topo_veto_board__DOT__u_l1_m1__DOT__seg_d = preload[3];
  root.topo_veto_board__DOT__u_l1_m2__DOT__seg_q = preload[4];
  root.topo_veto_board__DOT__u_l1_m2__DOT__seg_d = preload[4];
  b.idle(20);
  const ReferenceCounts at_preload = b.reference_counts();
  const auto board_count = [&](int r) {
    const ReferenceCounts& w = b.reference_counts();
    const std::uint64_t since = r == 0   ? w.pairs - at_preload.pairs
                                : r == 1 ? w.accepted - at_preload.accepted
                                : r == 2 ? w.vetoed - at_preload.vetoed
                                : r == 3 ? w.l1_m1 - at_preload.l1_m1
                                         : w.l1_m2 - at_preload.l1_m2;
    return std::min<std::uint64_t>(preload[r] + since, 0xffffffffu);
  };
  for (int r = 0; r < n_sat; ++r) EXPECT_EQ(b.read(sat_addrs[r]), preload[r]) << "preloaded " << r;
  for (std::uint64_t e = 0; e < 400; ++e) {
    const bool accept = e % 2 == 0;
    b.cycle(lines(true, accept ? cell(c.m1) : cell(f1)), lines(true, accept ? cell(c.m2) : cell(f2)));
    b.idle(period - 1);
    if (e % 8 == 0) {
      b.idle(20);
      for (int r = 0; r < n_sat; ++r) {
        const std::uint32_t v = b.read(sat_addrs[r]);
        seen_one |= v;
        seen_zero |= ~v;
        EXPECT_EQ(v, board_count(r)) << "register " << r << " after " << e + 1 << " pairs";
      }
    }
  }
  b.idle(100);
  for (int r = 0; r < n_sat; ++r)
    EXPECT_EQ(b.read(sat_addrs[r]), 0xffffffffu) << "saturated " << r;
  EXPECT_EQ(seen_one, 0xffffffffu) << "every read-data bit seen 1";
  // CLEAR from saturation: every bit of the five counters and of the read data falls too.
  b.write(regs::clear::addr, regs::clear::encode(1));
  b.idle(10);
  for (int r = 0; r < n_sat; ++r) EXPECT_EQ(b.read(sat_addrs[r]), 0u) << "cleared " << r;
  expect_lockstep(b);
}

}  // namespace
}  // namespace topo::board_test
