// One L3 rule: the trigger-chain simulation's L3 former (optimized: candidates only, in time
// blocks) and the prescaler model of the testbench (plain: every L1 in arrival order) form the
// same pairs, in the same order, from the same L1 streams.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "topo/chain.hpp"
#include "topo_tb/prescaler.hpp"
#include "topo_tb/stimulus.hpp"

namespace {

using Pairs = std::vector<std::pair<double, double>>;

const topo::Tables& tables() {
  static const topo::Tables t = topo::load_tables(topo::TableFiles::project_defaults());
  return t;
}

std::vector<double> times_of(const topo::Stimulus& s, topo::TelescopeId t) {
  std::vector<double> times;
  for (const topo::L1Trigger& trig : s.of(t)) times.push_back(static_cast<double>(trig.t_ps));
  return times;
}

Pairs prescaler_pairs(const topo::Stimulus& s) {
  Pairs pairs;
  for (const topo::L3Trigger& l3 : topo::form_l3(s, topo::PrescalerConfig{}))
    pairs.emplace_back(static_cast<double>(l3.t_m1_ps), static_cast<double>(l3.t_m2_ps));
  return pairs;
}

Pairs chain_pairs(const topo::Stimulus& s) {
  return topo::chain::l3_pairs(times_of(s, topo::TelescopeId::m1),
                               times_of(s, topo::TelescopeId::m2));
}

// Mixed traffic (accidentals with the L1 busy, and showers) at rates that give many
// coincidences, over several of the simulation's 10 ms blocks.
topo::Stimulus busy_traffic(std::uint64_t seed) {
  topo::ScenarioConfig cfg;
  cfg.scenario = "mixed";
  cfg.events = 40'000;
  cfg.seed = seed;
  cfg.l1_rate_m1_hz = 1.5e6;
  cfg.l1_rate_m2_hz = 2.5e6;
  return topo::generate_stimulus(cfg, tables().geometry,
                                 topo::CycleTiming::of<topo::BoardTiming<200>>());
}

TEST(L3Rule, TheSimulationAndThePrescalerFormTheSamePairs) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const topo::Stimulus s = busy_traffic(seed);
    ASSERT_GT(s.of(topo::TelescopeId::m1).back().t_ps, 20'000'000'000) << "three blocks at least";
    const Pairs expected = prescaler_pairs(s);
    EXPECT_GT(expected.size(), 5'000u) << seed;
    EXPECT_EQ(chain_pairs(s), expected) << "seed " << seed;
  }
}

// Hand-placed L1s: at exactly the coincidence, 1 ps beyond it, at equal times, one too late
// for a first L1 that pairs the next, and across a block edge of the simulation (10 ms).
TEST(L3Rule, EdgesOfTheRuleAgree) {
  constexpr std::int64_t C = topo::TimingContract::coincidence_ps;
  constexpr std::int64_t B = topo::TimingContract::busy_ps;
  constexpr std::int64_t block = 10'000'000'000;
  topo::Stimulus s;
  auto l1 = [&](topo::TelescopeId t, std::int64_t at) {
    topo::L1Trigger trig;
    trig.t_ps = at;
    s.add(t, trig);
  };
  const std::int64_t starts[] = {1'000'000, 2'000'000, 3'000'000, 4'000'000, block - C / 2};
  l1(topo::TelescopeId::m1, starts[0]);
  l1(topo::TelescopeId::m2, starts[0] + C);  // pairs
  l1(topo::TelescopeId::m1, starts[1]);
  l1(topo::TelescopeId::m2, starts[1] + C + 1);  // does not
  l1(topo::TelescopeId::m1, starts[2]);
  l1(topo::TelescopeId::m2, starts[2]);  // equal times pair
  l1(topo::TelescopeId::m1, starts[3]);
  l1(topo::TelescopeId::m1, starts[3] + B);
  l1(topo::TelescopeId::m2, starts[3] + B - 1);  // too late for the first, pairs the second
  l1(topo::TelescopeId::m1, starts[4]);
  l1(topo::TelescopeId::m2, starts[4] + C);  // across the block edge
  s.end_ps = block + 1'000'000;
  s.finalize();
  const Pairs expected = prescaler_pairs(s);
  ASSERT_EQ(expected.size(), 4u);
  EXPECT_EQ(chain_pairs(s), expected);
}

TEST(L3Rule, TheSimulationRefusesL1sCloserThanTheBusy) {
  EXPECT_THROW(topo::chain::l3_pairs({0.0, 1000.0}, {}), std::invalid_argument);
}

}  // namespace
