// The table control's enable (kernel/table.hpp, LookupEnable) must not change anything: with
// it, the lookup stages load only after a change of the Az, its valid flag or the mode; without
// it (table_control_enable = false) they load every step. Both kernels run natively on the same
// inputs, with control changes at every spacing, and must hold the same value in every
// register after every step.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "topo_hls/bits.hpp"
#include "topo_hls/kernel.hpp"

namespace {

using topo::hls::bits;

template <int MHz>
struct Ungated : topo::BoardConfig<MHz> {
  static constexpr bool table_control_enable = false;
};

// Every register as (name, value), in visit order.
template <class State>
std::vector<std::pair<std::string, std::uint64_t>> registers(State& s) {
  std::vector<std::pair<std::string, std::uint64_t>> out;
  s.visit([&](const std::string& name, auto& reg, const std::string&, topo::hls::RegKind) {
    out.emplace_back(name, reg.v);
  });
  return out;
}

// One step's inputs, for either kernel.
struct Step {
  bool reset = false;
  unsigned m1_l1 = 0, m2_l1 = 0;  // {fall, rise} samples
  std::uint64_t m1_mc = 0, m2_mc = 0;
  unsigned m1_delay = 0, m2_delay = 0;
  std::uint16_t az = 0;
  bool az_valid = true;
  unsigned mode = 0;
  bool az_strobe = false;
};

template <class Kernel>
typename Kernel::Inputs inputs_of(const Step& s) {
  typename Kernel::Inputs in;
  in.m1_l1 = bits<2>(s.m1_l1);
  in.m2_l1 = bits<2>(s.m2_l1);
  in.m1_mc = decltype(in.m1_mc)(s.m1_mc);
  in.m2_mc = decltype(in.m2_mc)(s.m2_mc);
  in.m1_delay = decltype(in.m1_delay)(s.m1_delay);
  in.m2_delay = decltype(in.m2_delay)(s.m2_delay);
  in.az_turn = decltype(in.az_turn)(s.az);
  in.az_valid = bits<1>(s.az_valid);
  in.mode = bits<2>(s.mode);
  in.az_strobe = bits<1>(s.az_strobe);
  in.az_timeout = decltype(in.az_timeout)(0);
  return in;
}

// Random steps in which the decision's controls change at every spacing from one step to well
// beyond the table control's depth, with trigger traffic and rare resets.
class StepSource {
 public:
  explicit StepSource(std::uint64_t seed) : rng_(seed) {}

  Step next() {
    if (--hold_ <= 0) {
      const int what = pick(4);
      if (what == 0) s_.az = static_cast<std::uint16_t>(rng_());
      if (what == 1) s_.az ^= static_cast<std::uint16_t>(1u << pick(16));  // one bit
      if (what == 2) s_.az_valid = !s_.az_valid;
      if (what == 3) s_.mode = static_cast<unsigned>(pick(4));
      hold_ = pick(5) == 0 ? 1 + pick(40) : 1 + pick(9);
    }
    s_.reset = pick(3000) == 0;
    s_.m1_l1 = static_cast<unsigned>(pick(7) == 0) | (pick(7) == 0 ? 2u : 0u);
    s_.m2_l1 = static_cast<unsigned>(pick(7) == 0) | (pick(7) == 0 ? 2u : 0u);
    s_.m1_mc = rng_();
    s_.m2_mc = rng_();
    s_.m1_delay = static_cast<unsigned>(pick(4));
    s_.m2_delay = static_cast<unsigned>(pick(4));
    s_.az_strobe = pick(500) == 0;
    return s_;
  }

 private:
  int pick(int n) { return static_cast<int>(rng_() % static_cast<std::uint64_t>(n)); }
  std::mt19937_64 rng_;
  int hold_ = 0;
  Step s_;
};

template <int MHz>
void expect_same_registers(std::uint64_t seed, int steps) {
  using Gated = topo::hls::VetoKernel<topo::BoardConfig<MHz>, bits>;
  using Plain = topo::hls::VetoKernel<Ungated<MHz>, bits>;
  auto g = Gated::reset_state(), g_next = g;
  auto p = Plain::reset_state(), p_next = p;
  StepSource source(seed);
  int held = 0;
  for (int n = 0; n < steps; ++n) {
    const Step in = source.next();
    if (in.reset) {
      g = Gated::reset_state();
      p = Plain::reset_state();
    } else {
      held += g.lookup_enable.lookup_load.v == 0;
      Gated::step(g, inputs_of<Gated>(in), g_next);
      g = g_next;
      Plain::step(p, inputs_of<Plain>(in), p_next);
      p = p_next;
    }
    ASSERT_EQ(registers(g), registers(p)) << "step " << n << " at " << MHz << " MHz";
  }
  // The enable must have held the stages on most steps, or the comparison shows nothing.
  EXPECT_GT(held, steps / 3);
}

TEST(KernelTableEnable, SameRegistersAsLoadingEveryStepAt100MHz) {
  expect_same_registers<100>(11, 200'000);
}
TEST(KernelTableEnable, SameRegistersAsLoadingEveryStepAt200MHz) {
  expect_same_registers<200>(12, 200'000);
}
TEST(KernelTableEnable, SameRegistersAsLoadingEveryStepAt400MHz) {
  expect_same_registers<400>(13, 200'000);
}

// The comparison above can fail: an enable that stops one step too early leaves a stage stale.
TEST(KernelTableEnable, AnEnableThatStopsEarlyLeavesAStaleStage) {
  using Gated = topo::hls::VetoKernel<topo::BoardConfig<200>, bits>;
  using Plain = topo::hls::VetoKernel<Ungated<200>, bits>;
  auto g = Gated::reset_state(), g_next = g;
  auto p = Plain::reset_state(), p_next = p;
  Step in;
  auto run = [&](int steps, bool cut_short) {
    for (int n = 0; n < steps; ++n) {
      Gated::step(g, inputs_of<Gated>(in), g_next);
      if (cut_short && g.lookup_enable.change_seen.v != 0) {
        // The first lookup stage loads next step; the enable forgets the change right away,
        // so the later stages never load it.
        g_next.lookup_enable.change_recent = decltype(g_next.lookup_enable.change_recent)(0);
      }
      g = g_next;
      Plain::step(p, inputs_of<Plain>(in), p_next);
      p = p_next;
    }
  };
  run(20, false);
  ASSERT_EQ(registers(g), registers(p));
  in.az = 0x8000;  // Az 180 deg: another bin
  run(20, true);
  EXPECT_NE(registers(g), registers(p));
}

}  // namespace
