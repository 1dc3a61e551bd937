// The long soak: at least 10^8 cycles of mixed traffic (accidentals at the reduced-threshold L1
// rates, showers, Az moves, az_valid drops and mode changes) through the Verilated RTL, the
// native kernel and the reference at the default clock, with no mismatch on any cycle and no
// shower lost. The same run as `topo-cosim --scenario mixed --events 45000 --seed 2026`.
#include <gtest/gtest.h>

#include "cosim_test_util.hpp"
#include "topo_tb/lockstep.hpp"
#include "topo_tb/models.hpp"

namespace topo::tb {
namespace {

TEST(Soak, HundredMillionCyclesOfMixedTrafficWithoutAMismatch) {
  ModelSet set = make_models(200, project_tables());
  ScenarioConfig config;
  config.scenario = "mixed";
  config.events = 45000;
  config.seed = 2026;
  config.shower_tables = &project_tables();
  const Stimulus st = generate_stimulus(config, project_tables().geometry, set.timing);
  const Summary s = run_lockstep(set.models(), st, set.timing);
  EXPECT_GE(s.cycles, 100'000'000);
  EXPECT_EQ(s.mismatches, 0) << (s.first_mismatch ? s.first_mismatch->text() : "");
  EXPECT_EQ(s.timing_violations, 0);
  EXPECT_EQ(s.gammas_lost, 0);
  EXPECT_GT(s.gamma_total, 1000);
  EXPECT_GT(s.vetoed, 100);
}

}  // namespace
}  // namespace topo::tb
