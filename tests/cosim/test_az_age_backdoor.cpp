// The Az age's high bits and its saturation, through a backdoor (issue 24, part 3; TIMING.md
// step 10). From a write, bit k of the age first rises after 2^k ms (bit 15 after 32.8 s, the
// saturation at 65,535 ms after 65.5 s: 10^10 cycles at 180 MHz), beyond any simulation of the
// suite. So the test loads the age register of the Verilated core directly (the model's root,
// Verilator's rootp) just below each bit's carry, 2^k - 1, and lets the core's own logic make
// the carry at the next millisecond tick; then 65,534 and two ticks into saturation; an Az
// write clears the age each time. The core's millisecond counter is moved to the last wrap of
// its millisecond the same way, so that the tick comes within 2^ms_cycle_count_bits steps
// instead of a millisecond. The core's outputs must equal a model of step 10 after each load,
// tick and write (once the write strobe's register and az_stale's lag have passed) and at every
// step while the age waits for its tick: the age counts one per tick, saturates at 65,535 and
// is 0 after a write; az_stale is "limit != 0 and age >= limit". Every limit at a bit's boundary is
// tried, so a wrong compare of any chunk or byte of the age, or a wrong saturation, fails.
//
// The coverage build counts toggles (tests/coverage): Verilator 5 counts every change of a bit
// as a toggle, the loaded ones too. The loads are arranged so that each bit's counted rise and
// fall both come from the logic: in the walk of bit k the age is 0 (a write) when 2^k - 1 is
// loaded, which raises the bits below k only; the tick then raises bit k by the core's
// increment (and drops the bits below), and the next write drops it. Without the loads every
// bit of az_age_q would still be counted twice, by its own walk. The other registers of the
// age (az_age_plus1_q, az_age_next_q, az_age_at_max_q, az_age_full_q, the compare's stages,
// az_stale_q) are never loaded: each of their changes is the core's logic acting on the age.
// The millisecond counter's loaded bits are not the point here (every run past a millisecond
// toggles them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "Vage_high_stuck.h"
#include "Vage_high_stuck___024root.h"
#include "Vage_no_saturate.h"
#include "Vage_no_saturate___024root.h"
#include "az_age_backdoor_models.hpp"  // generated: TOPO_AGE_BACKDOOR_CORES, the cores' headers
#include "topo/supported_clocks.hpp"
#include "topo_hls/config.hpp"
#include "topo_tb/rtl_model.hpp"

namespace topo::tb {
namespace {

// The registers the test reads and loads, by their members in the Verilated root
// (<module>__DOT__<register>); the next-state wire (_d) is loaded with its register, since the
// model takes it at the next clock edge as it was computed before the load.
template <class V>
struct AgeRegs;
#define TOPO_AGE_REGS(V, module)                                                           \
  template <>                                                                              \
  struct AgeRegs<V> {                                                                      \
    static auto& age_q(V& m) { return m.rootp->module##__DOT__az_age_q; }                  \
    static auto& age_d(V& m) { return m.rootp->module##__DOT__az_age_d; }                  \
    static auto& cycle_count_q(V& m) { return m.rootp->module##__DOT__ms_cycle_count_q; }  \
    static auto& wrap_count_q(V& m) { return m.rootp->module##__DOT__ms_wrap_count_q; }    \
    static auto& wrap_count_d(V& m) { return m.rootp->module##__DOT__ms_wrap_count_d; }    \
    static auto& tick_q(V& m) { return m.rootp->module##__DOT__ms_tick_q; }                \
  };
#define TOPO_AGE_REGS_OF_CORE(mhz, V, module) TOPO_AGE_REGS(V, module)
TOPO_AGE_BACKDOOR_CORES(TOPO_AGE_REGS_OF_CORE)
TOPO_AGE_REGS(Vage_high_stuck, topo_veto_core_200mhz)
TOPO_AGE_REGS(Vage_no_saturate, topo_veto_core_200mhz)

constexpr std::uint32_t age_max = (std::uint32_t{1} << BoardTiming<200>::az_age_bits) - 1;

// The core at MHz (Verilated as V) with its age registers open to the test.
template <int MHz, class V>
class AgeWalk {
 public:
  using Cfg = BoardConfig<MHz>;
  using Regs = AgeRegs<V>;
  static_assert(Cfg::az_age_bits == BoardTiming<200>::az_age_bits, "one age width");

  // The failures seen, each naming the clock, the limit and the age (at most max_failures).
  const std::vector<std::string>& failures() const { return failures_; }

  // Every bit's carry and the saturation at `limit`.
  void walk(std::uint16_t limit) {
    in_.az_timeout_ms = limit;
    in_.az_valid = true;
    write_az();
    for (int k = 0; k < Cfg::az_age_bits; ++k) {
      carry_at_tick((std::uint32_t{1} << k) - 1, "the carry into bit " + std::to_string(k));
      write_az();
    }
    carry_at_tick(age_max - 1, "the age reaching its maximum");
    tick("the age saturated", age_max);
    write_az();
  }

 private:
  // Steps for a change of the age to reach every output: the control inputs' register (the
  // write strobe, the limit), the age, then az_stale's lag; a step more for margin.
  static constexpr int settle_steps = 1 + 1 + Cfg::az_stale_lag_cycles + 1;
  static constexpr int cycles_per_wrap = 1 << Cfg::ms_cycle_count_bits;
  static_assert(2 * settle_steps + 2 < cycles_per_wrap,
                "the age is loaded and settles within the millisecond's last wrap");
  static constexpr std::size_t max_failures = 8;

  // The model of step 10 (the limit is in force since before the last settle).
  bool stale(std::uint32_t age) const { return in_.az_timeout_ms != 0 && age >= in_.az_timeout_ms; }

  void step(int n = 1) {
    for (int i = 0; i < n; ++i) {
      out_ = model_.step(in_);
      in_.az_strobe = false;
    }
  }

  void expect(std::uint32_t age, const std::string& what) {
    if (out_.az_age == age && out_.az_stale == stale(age)) return;
    if (failures_.size() >= max_failures) return;
    std::ostringstream m;
    m << MHz << " MHz, limit " << in_.az_timeout_ms << " ms, " << what << ": az_age "
      << out_.az_age << " az_stale " << out_.az_stale << ", the model's az_age " << age
      << " az_stale " << stale(age);
    failures_.push_back(m.str());
  }

  void write_az() {
    in_.az_strobe = true;
    step(settle_steps);
    expect(0, "after an Az write");
  }

  // From age 0: the millisecond counter moved to its last wrap and `age` loaded, at the start
  // of a wrap (so that no tick falls within the settle), then the core's own tick.
  void carry_at_tick(std::uint32_t age, const std::string& what) {
    V& top = model_.top();
    for (int i = 0; i <= cycles_per_wrap && Regs::cycle_count_q(top) != 1; ++i) step();
    if (Regs::cycle_count_q(top) != 1) {
      fail(what + ": the millisecond counter never wrapped");
      return;
    }
    last_wrap(top);
    if (age != 0) Regs::age_q(top) = Regs::age_d(top) = static_cast<std::uint16_t>(age);
    step(settle_steps);
    expect(age, what + ", loaded");
    tick(what, std::min(age + 1, age_max));
  }

  // Steps up to the core's next millisecond tick (within the wrap), the age held until then;
  // then the age after it.
  void tick(const std::string& what, std::uint32_t after) {
    V& top = model_.top();
    const std::uint32_t before = out_.az_age;
    if (Regs::wrap_count_q(top) != Cfg::ms_wraps - 1) {
      last_wrap(top);
      step(settle_steps);
    }
    int steps = 0;
    for (; steps <= cycles_per_wrap && !Regs::tick_q(top); ++steps) {
      step();
      expect(before, what + ", before the tick");
    }
    if (!Regs::tick_q(top)) {
      fail(what + ": no millisecond tick within the last wrap");
      return;
    }
    step(settle_steps);
    expect(after, what + ", after the tick");
  }

  // The millisecond counter at the last wrap of its millisecond (its flag and increment follow
  // by the core's logic within two steps).
  static void last_wrap(V& top) {
    using Wraps = std::remove_reference_t<decltype(Regs::wrap_count_q(top))>;
    Regs::wrap_count_q(top) = Regs::wrap_count_d(top) = static_cast<Wraps>(Cfg::ms_wraps - 1);
  }

  void fail(const std::string& what) {
    if (failures_.size() < max_failures)
      failures_.push_back(std::to_string(MHz) + " MHz, limit " +
                          std::to_string(in_.az_timeout_ms) + " ms: " + what);
  }

  class Model : public RtlModel<Cfg, V> {
   public:
    using RtlModel<Cfg, V>::top;
  };
  Model model_;
  RawInputs in_;
  BoardOutputs out_;
  std::vector<std::string> failures_;
};

// The limits: unset (0: never stale; every chunk of the age above the limit's), each power of
// two and its neighbours (the age's 2^k - 1 and 2^k on either side: every chunk's and byte's
// compare at its boundary), the board's reset value 1,000 and the maximum.
std::vector<std::uint16_t> limits() {
  std::vector<std::uint16_t> l = {0, 1000, static_cast<std::uint16_t>(age_max)};
  for (int k = 0; k < BoardTiming<200>::az_age_bits; ++k) {
    const std::uint32_t p = std::uint32_t{1} << k;
    for (std::uint32_t v : {p - 1, p, p + 1})
      if (v != 0 && v < age_max) l.push_back(static_cast<std::uint16_t>(v));
  }
  std::sort(l.begin(), l.end());
  l.erase(std::unique(l.begin(), l.end()), l.end());
  return l;
}

template <int MHz, class V>
std::vector<std::string> walk_every_limit() {
  AgeWalk<MHz, V> w;
  for (std::uint16_t limit : limits()) w.walk(limit);
  return w.failures();
}

std::vector<std::string> walk_core(int mhz) {
#define TOPO_WALK_CORE(mhz_, V, module) \
  if (mhz == mhz_) return walk_every_limit<mhz_, V>();
  TOPO_AGE_BACKDOOR_CORES(TOPO_WALK_CORE)
  return {"no Verilated core at " + std::to_string(mhz) + " MHz"};
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

class AzAgeBackdoor : public ::testing::TestWithParam<int> {};

TEST_P(AzAgeBackdoor, EveryBitsCarryAndTheSaturationMatchTheModelAtEveryLimit) {
  const std::vector<std::string> failures = walk_core(GetParam());
  EXPECT_TRUE(failures.empty()) << joined(failures);
}

INSTANTIATE_TEST_SUITE_P(Clocks, AzAgeBackdoor, ::testing::ValuesIn(supported_clocks_mhz),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::to_string(i.param) + "MHz";
                         });

// The walk can fail: the broken copies of the 200 MHz core (topo-rtlgen --mutate).
TEST(AzAgeBackdoorDetects, AgeHighStuck) {
  const std::vector<std::string> failures = walk_every_limit<200, Vage_high_stuck>();
  ASSERT_FALSE(failures.empty()) << "the high byte's compare stuck at 0 went unnoticed";
  // An age of 256 ms or more over a limit whose high byte is below the age's: not stale.
  EXPECT_NE(failures.front().find("az_stale 0"), std::string::npos) << joined(failures);
}

TEST(AzAgeBackdoorDetects, AgeNoSaturate) {
  const std::vector<std::string> failures = walk_every_limit<200, Vage_no_saturate>();
  ASSERT_FALSE(failures.empty()) << "the age wrapping to 0 went unnoticed";
  EXPECT_NE(failures.front().find("the age saturated, after the tick: az_age 0 "),
            std::string::npos)
      << joined(failures);
}

}  // namespace
}  // namespace topo::tb
