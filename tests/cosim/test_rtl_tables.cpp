// The generated RTL, pair by pair, against the table library and the event-level decision:
// every single (bin, MAGIC-I, MAGIC-II) macrocell pair, the ring selection, the Az bin edges and
// random multi-macrocell patterns. All three models run in lockstep on every step; the RTL's
// verdict is also checked directly against the specification.
#include <gtest/gtest.h>

#include <random>

#include "topo/decision.hpp"
#include "cosim_test_util.hpp"
#include "topo_tb/event_driver.hpp"

namespace topo::tb {
namespace {

RawInputs controls(std::uint16_t az_turn, ModeCode mode, bool az_valid = true) {
  RawInputs in;
  in.az_turn = az_turn;
  in.az_valid = az_valid;
  in.mode = static_cast<unsigned>(mode);
  return in;
}

// The Az in the middle of a bin, as az_turn.
std::uint16_t bin_centre(const AzBin& bin) {
  const int width = (bin.to_deg - bin.from_deg + 360) % 360;
  return az_turn_at_least(std::fmod(bin.from_deg + width / 2.0, 360.0));
}

class RtlTables : public ::testing::TestWithParam<int> {};

TEST_P(RtlTables, EverySinglePairOfEveryAzBinMatchesTheTable) {
  const Tables& tables = project_tables();
  ModelSet set = make_models(GetParam(), tables);
  EventDriver driver(set);
  int checked = 0;
  for (std::size_t b = 0; b < tables.az_bins.bins.size(); ++b) {
    const RawInputs c = controls(bin_centre(tables.az_bins.bins[b]), ModeCode::az_tables);
    for (int m1 = 0; m1 < n_macrocells; ++m1)
      for (int m2 = 0; m2 < n_macrocells; ++m2) {
        const std::optional<Decision> d = driver.coincidence(c, one(m1), one(m2));
        ASSERT_TRUE(d) << "no decision for bin " << b << " M1 " << m1 << " M2 " << m2;
        ASSERT_EQ(d->accept, tables.az_tables[b].selected(m1, m2))
            << "bin " << tables.az_bins.bins[b].label() << " M1 " << m1 << " M2 " << m2;
        ++checked;
      }
  }
  EXPECT_EQ(checked, 4332);
  EXPECT_FALSE(driver.first_mismatch()) << *driver.first_mismatch();
}

TEST_P(RtlTables, RingModeAcceptsExactlySameOrNeighbouringMacrocells) {
  const Tables& tables = project_tables();
  ModelSet set = make_models(GetParam(), tables);
  EventDriver driver(set);
  int accepted = 0;
  for (int m1 = 0; m1 < n_macrocells; ++m1)
    for (int m2 = 0; m2 < n_macrocells; ++m2) {
      const auto d = driver.coincidence(controls(0, ModeCode::ring), one(m1), one(m2));
      ASSERT_TRUE(d);
      const bool near = m1 == m2 || tables.geometry.are_neighbours(m1, m2);
      ASSERT_EQ(d->accept, near) << "M1 " << m1 << " M2 " << m2;
      accepted += d->accept;
    }
  EXPECT_EQ(accepted, 103);
  EXPECT_FALSE(driver.first_mismatch()) << *driver.first_mismatch();
}

// At each bin's lower edge the board must switch tables exactly where the degrees do: the
// first az_turn of the bin uses it, the one below uses the previous bin.
TEST_P(RtlTables, AzBinEdgesSwitchTablesAtTheExactFixedPointValue) {
  const Tables& tables = project_tables();
  ModelSet set = make_models(GetParam(), tables);
  EventDriver driver(set);
  for (std::size_t b = 0; b < tables.az_bins.bins.size(); ++b) {
    const std::uint16_t first = az_turn_at_least(tables.az_bins.bins[b].from_deg);
    const std::uint16_t below = static_cast<std::uint16_t>(first - 1);
    const int inside = tables.az_bins.bin_of(first * 360.0 / 65536.0);
    const int outside = tables.az_bins.bin_of(below * 360.0 / 65536.0);
    ASSERT_EQ(inside, static_cast<int>(b));
    ASSERT_NE(outside, inside);
    // A pair on which the two bins disagree shows which table the board used.
    bool found = false;
    for (int m1 = 0; m1 < n_macrocells && !found; ++m1)
      for (int m2 = 0; m2 < n_macrocells && !found; ++m2) {
        const bool in_b = tables.az_tables[inside].selected(m1, m2);
        if (in_b == tables.az_tables[outside].selected(m1, m2)) continue;
        found = true;
        const auto at_edge = driver.coincidence(controls(first, ModeCode::az_tables), one(m1), one(m2));
        const auto below_edge = driver.coincidence(controls(below, ModeCode::az_tables), one(m1), one(m2));
        ASSERT_TRUE(at_edge && below_edge);
        EXPECT_EQ(at_edge->accept, in_b) << "bin " << tables.az_bins.bins[b].label();
        EXPECT_EQ(below_edge->accept, !in_b) << "below bin " << tables.az_bins.bins[b].label();
      }
    EXPECT_TRUE(found) << "bins " << inside << " and " << outside << " select the same pairs";
  }
  EXPECT_FALSE(driver.first_mismatch()) << *driver.first_mismatch();
}

// Random patterns of one to five macrocells per camera, random Az, mode and Az validity; the
// RTL's verdict must be the event-level decision's (with the board's fail-open rules).
TEST_P(RtlTables, RandomMultiMacrocellPatternsFollowTheEventLevelDecision) {
  const Tables& tables = project_tables();
  ModelSet set = make_models(GetParam(), tables);
  EventDriver driver(set);
  std::mt19937_64 rng(20261214);
  std::uniform_int_distribution<int> cell(0, n_macrocells - 1), count(1, 5), mode(0, 3);
  std::uniform_int_distribution<unsigned> az(0, 65535);
  int vetoes = 0, accepts = 0;
  for (int event = 0; event < 3000; ++event) {
    Pattern p1, p2;
    for (int i = count(rng); i > 0; --i) p1.set(cell(rng));
    for (int i = count(rng); i > 0; --i) p2.set(cell(rng));
    const auto code = static_cast<ModeCode>(mode(rng));
    const bool valid = (event % 10) != 0;
    const std::uint16_t turn = static_cast<std::uint16_t>(az(rng));
    const auto d = driver.coincidence(controls(turn, code, valid), p1, p2);
    ASSERT_TRUE(d);
    bool expected = true;  // bypass, reserved and an invalid Az fail open
    if (valid && (code == ModeCode::az_tables || code == ModeCode::ring))
      expected = decide(tables, p1, p2, turn * 360.0 / 65536.0,
                        code == ModeCode::ring ? Mode::ring : Mode::az_tables) == Verdict::accept;
    ASSERT_EQ(d->accept, expected) << "event " << event << " M1 " << p1 << " M2 " << p2
                                   << " az_turn " << turn << " mode " << static_cast<int>(code);
    EXPECT_EQ(d->m1, p1);
    EXPECT_EQ(d->m2, p2);
    (d->accept ? accepts : vetoes)++;
  }
  EXPECT_GT(vetoes, 100);  // the sample exercises both verdicts
  EXPECT_GT(accepts, 100);
  EXPECT_FALSE(driver.first_mismatch()) << *driver.first_mismatch();
}

INSTANTIATE_TEST_SUITE_P(Clocks, RtlTables, ::testing::ValuesIn(supported_clocks_mhz),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return std::to_string(p.param) + "MHz";
                         });

}  // namespace
}  // namespace topo::tb
