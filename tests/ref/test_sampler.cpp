// The sampler: a pulse [s, s + w) is high at every step with s <= t_n < s + w.
#include <gtest/gtest.h>

#include <stdexcept>

#include "ref_test_util.hpp"
#include "topo/sampler.hpp"

using namespace topo_test;
using topo::L1Trigger;
using topo::RawInputs;
using topo::Sampler;
using topo::Stimulus;
using topo::TelescopeId;

namespace {

constexpr std::int64_t T = 5000;  // 200 MHz

L1Trigger pulse(std::int64_t t, std::int64_t width, topo::Pattern mc = cells({0}),
                std::int64_t mc_offset = 0) {
  L1Trigger trig;
  trig.t_ps = t;
  trig.width_ps = width;
  trig.mc = mc;
  trig.mc_offset_ps = mc_offset;
  return trig;
}

std::vector<RawInputs> sample(Stimulus& s, std::int64_t steps) {
  s.end_ps = steps * T;
  s.finalize();
  Sampler sampler(s, T);
  std::vector<RawInputs> in;
  while (sampler.step() < steps) in.push_back(sampler.next());
  return in;
}

std::vector<int> m1_high(const std::vector<RawInputs>& in) {
  std::vector<int> steps;
  for (std::size_t n = 0; n < in.size(); ++n) {
    if (in[n].m1.l1) steps.push_back(static_cast<int>(n));
  }
  return steps;
}

std::vector<int> m1_high_for(std::int64_t t, std::int64_t width) {
  Stimulus s;
  s.add(TelescopeId::m1, pulse(t, width));
  return m1_high(sample(s, 20));
}

TEST(Sampler, PulseStartIsInclusive) { EXPECT_EQ(m1_high_for(10 * T, T), std::vector<int>{10}); }

TEST(Sampler, PulseEndIsExclusive) {
  EXPECT_EQ(m1_high_for(10 * T, T + 1), (std::vector<int>{10, 11}));
  EXPECT_EQ(m1_high_for(10 * T - 1, T), std::vector<int>{10});
  EXPECT_EQ(m1_high_for(10 * T - 1, 1), std::vector<int>{});
}

TEST(Sampler, ShortPulseSeenOnlyIfItCoversAClockEdge) {
  EXPECT_EQ(m1_high_for(10 * T, 1), std::vector<int>{10});
  EXPECT_TRUE(m1_high_for(10 * T + 1, T - 1).empty());
  EXPECT_EQ(m1_high_for(10 * T + 1, T), std::vector<int>{11});
}

TEST(Sampler, FiveAndAHalfNanosecondPulseCoversOneOrTwoEdges) {
  EXPECT_EQ(m1_high_for(10 * T, 5500), (std::vector<int>{10, 11}));
  EXPECT_EQ(m1_high_for(10 * T + 600, 5500), std::vector<int>{11});
}

TEST(Sampler, MacrocellPulseFollowsItsOffset) {
  Stimulus s;
  s.add(TelescopeId::m2, pulse(10 * T, T, cells({4, 5}), -2 * T));
  const auto in = sample(s, 20);
  for (int n = 0; n < 20; ++n) {
    EXPECT_EQ(in[static_cast<std::size_t>(n)].m2.l1, n == 10) << n;
    EXPECT_EQ(in[static_cast<std::size_t>(n)].m2.mc, n == 8 ? cells({4, 5}) : topo::Pattern{}) << n;
    EXPECT_FALSE(in[static_cast<std::size_t>(n)].m1.l1);
  }
}

TEST(Sampler, OverlappingPulsesAreOred) {
  Stimulus s;
  const std::int64_t a = s.add(TelescopeId::m1, pulse(10 * T, 3 * T, cells({1})));
  const std::int64_t b = s.add(TelescopeId::m1, pulse(11 * T, 3 * T, cells({2})));
  const auto in = sample(s, 20);
  EXPECT_EQ(m1_high(in), range(10, 13));
  EXPECT_EQ(in[10].m1.mc, cells({1}));
  EXPECT_EQ(in[11].m1.mc, cells({1, 2}));
  EXPECT_EQ(in[13].m1.mc, cells({2}));
  (void)a;
  (void)b;
}

TEST(Sampler, TracesStepsBackToTriggers) {
  Stimulus s;
  s.add(TelescopeId::m1, pulse(10 * T, 3 * T));
  s.add(TelescopeId::m1, pulse(11 * T, 3 * T));
  s.add(TelescopeId::m1, pulse(15 * T + 1, 1));  // never seen
  s.end_ps = 30 * T;
  s.finalize();
  Sampler sampler(s, T);
  while (sampler.step() < 30) sampler.next();
  EXPECT_EQ(sampler.trigger_at(TelescopeId::m1, 10), std::optional<std::size_t>{0});
  EXPECT_EQ(sampler.trigger_at(TelescopeId::m1, 11), std::optional<std::size_t>{1});
  EXPECT_EQ(sampler.trigger_at(TelescopeId::m1, 12), std::optional<std::size_t>{1});
  EXPECT_EQ(sampler.trigger_at(TelescopeId::m1, 14), std::nullopt);
  EXPECT_EQ(sampler.trigger_at(TelescopeId::m2, 10), std::nullopt);
  EXPECT_EQ(sampler.first_seen(TelescopeId::m1, 1), std::optional<std::int64_t>{11});
  EXPECT_EQ(sampler.first_seen(TelescopeId::m1, 2), std::nullopt);
  EXPECT_EQ(sampler.seen_count(TelescopeId::m1), 2);
  EXPECT_EQ(sampler.seen_count(TelescopeId::m2), 0);
}

TEST(Sampler, ControlChangesAndResetsAtClockEdges) {
  Stimulus s;
  topo::ControlState late;
  late.mode = 2;
  late.m1_delay = 7;
  s.controls.push_back({5 * T, late});
  topo::ControlState later = late;
  later.az_turn = 123;
  s.controls.push_back({8 * T + 1, later});
  s.resets.push_back({12 * T, 1});
  const auto in = sample(s, 20);
  EXPECT_EQ(in[4].mode, 0u);
  EXPECT_EQ(in[5].mode, 2u);
  EXPECT_EQ(in[5].m1_delay, 7u);
  EXPECT_EQ(in[8].az_turn, 0u);
  EXPECT_EQ(in[9].az_turn, 123u);
  for (int n = 0; n < 20; ++n) EXPECT_EQ(in[static_cast<std::size_t>(n)].reset, n == 12) << n;
}

TEST(Sampler, EndStepCoversTheStimulus) {
  Stimulus s;
  s.end_ps = 10 * T + 1;
  s.finalize();
  EXPECT_EQ(Sampler(s, T).end_step(), 11);
  EXPECT_THROW(Sampler(s, 0), std::invalid_argument);
}

}  // namespace
