// Through the real firmware: a trigger-chain stimulus (accidental L1s only) drives the golden
// reference, the native kernel and the Verilated RTL in lockstep, Az tables mode. The run must
// show zero mismatches, and the firmware's vetoed fraction of the pairs must agree with what
// topo_chain predicts and measures for the same bin and rates.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "topo/chain.hpp"
#include "topo_tb/lockstep.hpp"
#include "topo_tb/models.hpp"

namespace {

using namespace topo::chain;

TEST(Firmware, AccidentalRejectionMatchesTheChainSimulation) {
  const topo::Tables tables = topo::load_tables(topo::TableFiles::project_defaults());
  topo::tb::ModelSet set = topo::tb::make_models(200, tables);
  // Higher rates than the paper's reduced thresholds: more pairs per simulated cycle, so a
  // few seconds of lockstep give a rejection with a ~2% error.
  topo::ScenarioConfig scenario;
  scenario.scenario = "trigger-chain";
  scenario.events = 12000;
  scenario.seed = 11;
  scenario.l1_rate_m1_hz = 200e3;
  scenario.l1_rate_m2_hz = 200e3;
  const double az = topo::StimulusDefaults::default_az_deg;
  scenario.az_deg = az;
  const topo::Stimulus stimulus = topo::generate_stimulus(scenario, tables.geometry, set.timing);
  ASSERT_EQ(stimulus.initial.mode, static_cast<unsigned>(topo::ModeCode::az_tables));
  const topo::Summary s = topo::run_lockstep(set.models(), stimulus, set.timing);
  EXPECT_EQ(s.mismatches, 0);
  EXPECT_EQ(s.timing_violations, 0);
  ASSERT_GT(s.pairs, 300);

  const double n = static_cast<double>(s.pairs);
  const double rejection = static_cast<double>(s.vetoed) / n;
  const double err = std::sqrt(rejection * (1 - rejection) / n);

  ChainConfig c;
  c.l1_rate_m1_hz = *scenario.l1_rate_m1_hz;
  c.l1_rate_m2_hz = *scenario.l1_rate_m2_hz;
  c.duration_s = 0.5;
  c.bins = {tables.az_bins.bin_of(az)};
  const ChainResult chain = run_chain(tables, c);
  const double predicted = chain.predicted_rejection(topo::Mode::az_tables);
  const Estimate simulated = chain.rejection(topo::Mode::az_tables);
  std::cout << "firmware: " << s.vetoed << " vetoed of " << s.pairs << " pairs = " << rejection
            << " ± " << err << "; topo_chain: predicted " << predicted << ", simulated "
            << simulated.value << " ± " << simulated.error << "\n";
  EXPECT_LE(std::abs(rejection - predicted), 4 * err);
  EXPECT_LE(std::abs(rejection - simulated.value), 4 * std::hypot(err, simulated.error));
}

}  // namespace
