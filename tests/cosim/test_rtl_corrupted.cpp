// The co-simulation must be able to fail: a copy of the generated RTL with one ROM bit flipped
// (bin 19-49, MAGIC-I 0 no longer accepts MAGIC-II 1) runs against the reference and the
// native kernel, and the lockstep comparison must catch exactly that pair.
#include <gtest/gtest.h>

#include "Vcorrupt_rom.h"
#include "topo_tb/event_driver.hpp"
#include "topo_tb/native_model.hpp"
#include "topo_tb/rtl_model.hpp"

namespace topo::tb {
namespace {

TEST(CorruptedRtl, OneFlippedRomBitIsCaughtByTheLockstepComparison) {
  const Tables tables = load_tables(TableFiles::project_defaults());
  ASSERT_TRUE(tables.az_tables[0].selected(0, 1));  // the bit the copy flips

  ModelSet set;
  set.timing = CycleTiming::of<Board200>();
  set.reference = std::make_unique<CycleReference>(tables, set.timing);
  set.native = std::make_unique<NativeKernelModel<Board200>>();
  set.rtl = std::make_unique<RtlModel<Board200, Vcorrupt_rom>>();
  EventDriver driver(set);

  RawInputs controls;
  controls.az_valid = true;
  controls.az_turn = az_turn_at_least(34);  // bin 19-49
  int events_before_mismatch = 0;
  for (int m1 = 0; m1 < n_macrocells && !driver.first_mismatch(); ++m1)
    for (int m2 = 0; m2 < n_macrocells && !driver.first_mismatch(); ++m2) {
      driver.coincidence(controls, Pattern().set(m1), Pattern().set(m2));
      ++events_before_mismatch;
    }
  ASSERT_TRUE(driver.first_mismatch()) << "the flipped ROM bit went unnoticed";
  EXPECT_EQ(events_before_mismatch, 2);  // (0, 0) agrees, (0, 1) is the flipped bit
  EXPECT_NE(driver.first_mismatch()->find("Verilated RTL"), std::string::npos);
  EXPECT_NE(driver.first_mismatch()->find("accept"), std::string::npos);
}

}  // namespace
}  // namespace topo::tb
