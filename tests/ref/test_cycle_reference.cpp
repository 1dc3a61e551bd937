// Hand-worked timelines of sim/TIMING.md at every supported clock: every expected step number
// below is worked out from the spec's figures (F, W, D, S, B, C, H of the clock), not taken
// from the reference. The comments quote the numbers at 200 MHz (W = 2, B = 20, C = 18,
// H = 20, F = 3, D = 3, S = 6); 100 MHz (F = 2, W = 1, D = 2: no line register, the one-cycle
// window) and 400 MHz (W = 4, B = 40, C = 36, H = 40) run the same timelines.
//
// Raw inputs at step r reach the capture logic at r + F (two synchronizer flops, then the line
// register after the delay line where the clock has one), so at 200 MHz an L1 raw-high from
// step 10 has its edge at step 13, its capture window at 13..14, pairs at 14 (= 13 + W - 1) and
// is shown after step 17 (= 14 + D); the pair is decided with the Az, Az valid and mode
// presented at step 14 + 1 - S = 9.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "ref_test_util.hpp"
#include "topo/supported_clocks.hpp"

using namespace topo_test;
using topo::BoardOutputs;
using topo::CycleReference;
using topo::CycleTiming;
using topo::RawInputs;

namespace {

constexpr int M1 = 1;
constexpr int M2 = 2;

// Pairs at 30 degrees (bin 19-49): (0,0) accepted; (0,3) vetoed by the Az table but accepted by
// the ring; (0,9) vetoed by both; (4,5) vetoed at 30, accepted at 60 degrees (bin 49-79).
const topo::Pattern c0 = cells({0});
const topo::Pattern c3 = cells({3});
const topo::Pattern c4 = cells({4});
const topo::Pattern c5 = cells({5});
const topo::Pattern c9 = cells({9});

// The timelines at the clock of the test's parameter.
class ClockTimeline : public ::testing::TestWithParam<int> {
 protected:
  const CycleTiming t_ = topo::cycle_timing_of(GetParam());
  const int F = t_.front_latency_cycles;  // raw input -> capture logic, at delay 0
  const int W = t_.window_cycles;
  const int D = t_.decision_stages;       // pairing step -> shown
  const int S = t_.table_control_stages;  // decision controls presented S - 1 before pairing
  const int B = t_.busy_cycles;
  const int C = t_.coincidence_cycles;
  const int H = t_.veto_hold_cycles;

  void SetUp() override {
    // Assumptions of the timelines below, true at every supported clock.
    ASSERT_EQ(t_.sync_stages, 2);
    ASSERT_EQ(t_.samples_per_cycle, 2);
    ASSERT_EQ(H, B) << "the veto-hold timelines take the hold equal to the busy time";
    ASSERT_GT(B, C) << "an edge just after the busy time is out of reach of the first";
    ASSERT_GE(C, 4);
  }

  CycleTiming timing() const { return t_; }
  // The steps of an event whose L1 lines are raw-high from step `raw` on, at delay 0.
  int edge_of(int raw) const { return raw + F; }              // 10 -> 13
  int pair_of(int raw) const { return edge_of(raw) + W - 1; }  // 10 -> 14
  int shown_of(int raw) const { return pair_of(raw) + D; }     // 10 -> 17
  // The core's input sample (DecisionTrace::m1_source_sample) holding the pins' sample h of
  // raw step `raw`: the DDR input register passes it on one step later.
  int input_sample_of(int raw, int half = 0) const {
    return 2 * (raw + t_.sync_stages - t_.core_sync_stages) + half;
  }
  // The step whose Az, Az valid and mode decide a pair formed at step k (TIMING.md step 2).
  int decision_controls_of(int k) const { return k + 1 - S; }  // 14 -> 9

  // A script of n steps at 200 MHz, longer where the busy time and the hold are.
  int len(int n) const { return n + 2 * std::max(0, B - 20); }
  Script script(int n) const { return Script(len(n)); }
  Script coincidence(int steps, int m1_raw, int m2_raw, topo::Pattern p1,
                     topo::Pattern p2) const {
    Script s(steps);
    s.pulse(M1, m1_raw, 2, p1).pulse(M2, m2_raw, 2, p2);
    return s;
  }
};

std::string clock_name(const ::testing::TestParamInfo<int>& info) {
  return std::to_string(info.param) + "MHz";
}

using CycleReferenceTimeline = ClockTimeline;
INSTANTIATE_TEST_SUITE_P(Clocks, CycleReferenceTimeline,
                         ::testing::ValuesIn(topo::supported_clocks_mhz), clock_name);

// The 200 MHz numbers the comments quote.
TEST(CycleReferenceTimelineComments, QuoteThe200MHzFigures) {
  using Cfg = topo::BoardTiming<200>;
  EXPECT_EQ(Cfg::front_latency_cycles, 3);
  EXPECT_EQ(Cfg::window_cycles, 2);
  EXPECT_EQ(Cfg::decision_stages, 3);
  EXPECT_EQ(Cfg::table_control_stages, 6);
  EXPECT_EQ(Cfg::busy_cycles, 20);
  EXPECT_EQ(Cfg::coincidence_cycles, 18);
  EXPECT_EQ(Cfg::veto_hold_cycles, 20);
}

TEST_P(CycleReferenceTimeline, SingleCoincidenceIsShownWMinusOnePlusDStepsAfterTheEdgeStep) {
  const auto out = run_reference(coincidence(len(60), 10, 10, c0, c0), timing());
  const int shown = shown_of(10);  // 17 = 10 + F + W - 1 + D
  EXPECT_EQ(decision_steps(out), std::vector<int>{shown});
  EXPECT_EQ(shown - edge_of(10), t_.decision_latency_cycles);
  EXPECT_TRUE(out[shown].accept);
  EXPECT_EQ(out[shown].decision_m1, c0);
  EXPECT_EQ(out[shown].decision_m2, c0);
  EXPECT_TRUE(veto_steps(out).empty());
  EXPECT_EQ(out[shown - 1], BoardOutputs{});
  EXPECT_EQ(out[shown + 1], BoardOutputs{});
}

TEST_P(CycleReferenceTimeline, VetoIsHeldForHSteps) {
  const auto out = run_reference(coincidence(len(60), 10, 10, c0, c9), timing());
  const int shown = shown_of(10);  // 17
  EXPECT_EQ(decision_steps(out), std::vector<int>{shown});
  EXPECT_FALSE(out[shown].accept);
  EXPECT_EQ(veto_steps(out), range(shown, shown + H - 1));  // after steps s .. s+H-1: 17 .. 36
}

// At B = H a second pair is shown no earlier than H steps after the first, when the veto has
// just expired; a longer hold (B + 10, 30 at 200 MHz) makes the clearing and reloading visible.
class CycleReferenceVetoHold : public ClockTimeline {
 protected:
  const int long_hold_cycles = B + 10;
  CycleTiming long_hold() const {
    CycleTiming t = timing();
    t.veto_hold_cycles = long_hold_cycles;
    return t;
  }
  const int after_busy = 10 + B + 1;  // raw step of a second event just after the busy time: 31
};
INSTANTIATE_TEST_SUITE_P(Clocks, CycleReferenceVetoHold,
                         ::testing::ValuesIn(topo::supported_clocks_mhz), clock_name);

TEST_P(CycleReferenceVetoHold, ClearedByALaterAccept) {
  Script s = coincidence(len(90), 10, 10, c0, c9);
  s.pulse(M1, 10 + B, 2, c0).pulse(M2, 10 + B, 2, c0);  // edges at 33 = 13 + B: a new capture
  const auto out = run_reference(s, long_hold());
  EXPECT_EQ(decision_steps(out), (std::vector<int>{shown_of(10), shown_of(10 + B)}));  // 17, 37
  EXPECT_TRUE(out[shown_of(10 + B)].accept);
  EXPECT_EQ(veto_steps(out), range(shown_of(10), shown_of(10 + B) - 1));  // 17 .. 36, not .. 46
}

TEST_P(CycleReferenceVetoHold, ReloadedByALaterVeto) {
  Script s = coincidence(len(100), 10, 10, c0, c9);
  s.pulse(M1, after_busy, 2, c0).pulse(M2, after_busy, 2, c9);
  const auto out = run_reference(s, long_hold());
  EXPECT_EQ(decision_steps(out), (std::vector<int>{shown_of(10), shown_of(after_busy)}));  // 17, 38
  EXPECT_EQ(veto_steps(out),
            range(shown_of(10), shown_of(after_busy) + long_hold_cycles - 1));  // 17 .. 67
}

TEST_P(CycleReferenceVetoHold, ExpiresBeforeALaterVetoAtDefaultHold) {
  Script s = coincidence(len(90), 10, 10, c0, c9);
  s.pulse(M1, after_busy, 2, c0).pulse(M2, after_busy, 2, c9);
  const auto out = run_reference(s, timing());
  std::vector<int> expected = range(shown_of(10), shown_of(10) + H - 1);  // 17 .. 36
  for (int n : range(shown_of(after_busy), shown_of(after_busy) + H - 1))
    expected.push_back(n);  // 38 .. 57
  EXPECT_EQ(veto_steps(out), expected);  // low after step 37
}

// The window of an edge at step 13 covers capture-logic steps 13..14, i.e. raw steps 10..11.
TEST_P(CycleReferenceTimeline, MacrocellPulseFromOneCycleBeforeTheWindowIsCaptured) {
  Script s = script(40);
  s.l1(M1, 10, 2).macrocells(M1, 9, 2, c0).pulse(M2, 10, 2, c0);  // raw 9..10
  const auto out = run_reference(s, timing());
  ASSERT_EQ(decision_steps(out), std::vector<int>{shown_of(10)});
  EXPECT_EQ(out[shown_of(10)].decision_m1, c0);
}

TEST_P(CycleReferenceTimeline, MacrocellPulseEndingBeforeTheWindowIsNotCaptured) {
  Script s = script(40);
  s.l1(M1, 10, 2).macrocells(M1, 9, 1, c9).pulse(M2, 10, 2, c0);  // raw 9 only
  const auto out = run_reference(s, timing());
  ASSERT_EQ(decision_steps(out), std::vector<int>{shown_of(10)});
  EXPECT_TRUE(out[shown_of(10)].decision_m1.none());
  EXPECT_TRUE(out[shown_of(10)].accept);  // empty pattern: fail open
}

TEST_P(CycleReferenceTimeline, MacrocellPulseOnTheLastWindowCycleIsCaptured) {
  Script s = script(40);
  s.l1(M1, 10, 2).macrocells(M1, 10 + W - 1, 2, c9).pulse(M2, 10, 2, c0);  // raw 11
  const auto out = run_reference(s, timing());
  ASSERT_EQ(decision_steps(out), std::vector<int>{shown_of(10)});
  EXPECT_EQ(out[shown_of(10)].decision_m1, c9);
  EXPECT_FALSE(out[shown_of(10)].accept);
}

TEST_P(CycleReferenceTimeline, MacrocellPulseOneCycleAfterTheWindowIsNotCaptured) {
  Script s = script(40);
  s.l1(M1, 10, 2).macrocells(M1, 10 + W, 2, c9).pulse(M2, 10, 2, c0);  // raw 12
  const auto out = run_reference(s, timing());
  ASSERT_EQ(decision_steps(out), std::vector<int>{shown_of(10)});
  EXPECT_TRUE(out[shown_of(10)].decision_m1.none());
  EXPECT_TRUE(out[shown_of(10)].accept);
}

TEST_P(CycleReferenceTimeline, L1EdgeDuringBusyStartsNothing) {
  // M1 edges at 13 and 32 (= 13 + B - 1, busy); the M2 edge at 34 is 21 > C from the first.
  Script s = script(80);
  s.pulse(M1, 10, 2, c0).pulse(M1, 10 + B - 1, 2, c0).pulse(M2, 10 + B + 1, 2, c0);
  ASSERT_GT(edge_of(10 + B + 1) - edge_of(10), C) << "the M2 edge is out of reach of the first";
  EXPECT_TRUE(decision_steps(run_reference(s, timing())).empty());
}

TEST_P(CycleReferenceTimeline, L1EdgeAtBusyEndStartsACapture) {
  // M1 edges at 13 and 33 (= 13 + B); the M2 edge at 35 pairs with the second at 36.
  Script s = script(80);
  const int m2_raw = 10 + B + 2;  // 32
  s.pulse(M1, 10, 2, c9).pulse(M1, 10 + B, 2, c0).pulse(M2, m2_raw, 2, c0);
  const auto out = run_reference(s, timing());
  ASSERT_EQ(decision_steps(out), std::vector<int>{shown_of(m2_raw)});  // 39
  EXPECT_EQ(out[shown_of(m2_raw)].decision_m1, c0);
  EXPECT_TRUE(out[shown_of(m2_raw)].accept);
}

TEST_P(CycleReferenceTimeline, M2EdgeCStepsAfterM1Pairs) {
  const auto out = run_reference(coincidence(len(70), 10, 10 + C, c0, c0), timing());
  EXPECT_EQ(decision_steps(out), std::vector<int>{shown_of(10 + C)});  // M2 edge 31, pairs 32: 35
}

TEST_P(CycleReferenceTimeline, M2EdgeCPlusOneStepsAfterM1DoesNotPair) {
  EXPECT_TRUE(
      decision_steps(run_reference(coincidence(len(70), 10, 10 + C + 1, c0, c0), timing())).empty());
}

TEST_P(CycleReferenceTimeline, M1EdgeCStepsAfterM2Pairs) {
  const auto out = run_reference(coincidence(len(70), 10 + C, 10, c0, c0), timing());
  EXPECT_EQ(decision_steps(out), std::vector<int>{shown_of(10 + C)});  // 35
}

TEST_P(CycleReferenceTimeline, M1EdgeCPlusOneStepsAfterM2DoesNotPair) {
  EXPECT_TRUE(
      decision_steps(run_reference(coincidence(len(70), 10 + C + 1, 10, c0, c0), timing())).empty());
}

TEST_P(CycleReferenceTimeline, AzPresentedSMinusOneStepsBeforeThePairingStepDecides) {
  // (4,5) is vetoed at 30 and accepted at 60 degrees; the pair forms at step 14, so the Az
  // presented at step 14 + 1 - S = 9 decides it (the table-control stages).
  const int taken = decision_controls_of(pair_of(10));  // 9
  auto az_from = [&](int step) {
    Script s = coincidence(len(40), 10, 10, c4, c5);
    s.from(step, [](RawInputs& in) { in.az_turn = az_60deg; });
    const auto out = run_reference(s, timing());
    EXPECT_TRUE(out[shown_of(10)].decision_valid);
    return out[shown_of(10)].accept;
  };
  EXPECT_TRUE(az_from(taken));
  EXPECT_FALSE(az_from(taken + 1));  // 10: still 30 degrees at step 9
  EXPECT_TRUE(az_from(taken - 1));
  EXPECT_FALSE(az_from(pair_of(10) - 1));  // 13: in force at the pairing step, but too late
  // 60 degrees presented only at step 9: that one step decides.
  auto az_only_at = [&](int step) {
    Script s = coincidence(len(40), 10, 10, c4, c5);
    s.at(step, [](RawInputs& in) { in.az_turn = az_60deg; });
    const auto out = run_reference(s, timing());
    EXPECT_TRUE(out[shown_of(10)].decision_valid);
    return out[shown_of(10)].accept;
  };
  EXPECT_TRUE(az_only_at(taken));
  EXPECT_FALSE(az_only_at(taken - 1));
  EXPECT_FALSE(az_only_at(taken + 1));
}

TEST_P(CycleReferenceTimeline, ModeAndAzValidAreTakenWithTheAz) {
  // The vetoed pair (0,9), formed at 14: bypass or an invalid Az presented only at step 9
  // makes it fail open; one step earlier or later they are not the decision's.
  const int taken = decision_controls_of(pair_of(10));  // 9
  auto accept_with = [&](int step, const std::function<void(RawInputs&)>& change) {
    Script s = coincidence(len(40), 10, 10, c0, c9);
    s.at(step, change);
    const auto out = run_reference(s, timing());
    EXPECT_TRUE(out[shown_of(10)].decision_valid);
    return out[shown_of(10)].accept;
  };
  const auto bypass = [](RawInputs& in) { in.mode = 2; };
  const auto invalid = [](RawInputs& in) { in.az_valid = false; };
  EXPECT_TRUE(accept_with(taken, bypass));
  EXPECT_FALSE(accept_with(taken - 1, bypass));
  EXPECT_FALSE(accept_with(taken + 1, bypass));
  EXPECT_TRUE(accept_with(taken, invalid));
  EXPECT_FALSE(accept_with(taken - 1, invalid));
  EXPECT_FALSE(accept_with(taken + 1, invalid));
}

TEST_P(CycleReferenceTimeline, ResetInTheMiddleOfAnEventLeavesNoDecision) {
  // From step 12 (raw 10's samples are in the core's synchronizer, raw 11's, in the DDR input
  // register, reach the core at the reset step and are ignored) to the shown step 17 (the
  // outputs after a reset step are all 0).
  for (int reset_step : range(12, shown_of(10))) {
    Script s = coincidence(len(60), 10, 10, c0, c9);
    s.at(reset_step, [](RawInputs& in) { in.reset = true; });
    const auto out = run_reference(s, timing());
    EXPECT_TRUE(decision_steps(out).empty()) << "reset at step " << reset_step;
    EXPECT_TRUE(veto_steps(out).empty()) << "reset at step " << reset_step;
  }
  // One step after the shown step, the decision has been shown and its veto lasts one step.
  Script s = coincidence(len(60), 10, 10, c0, c9);
  s.at(shown_of(10) + 1, [](RawInputs& in) { in.reset = true; });
  const auto out = run_reference(s, timing());
  EXPECT_EQ(decision_steps(out), std::vector<int>{shown_of(10)});
  EXPECT_EQ(veto_steps(out), std::vector<int>{shown_of(10)});
}

TEST_P(CycleReferenceTimeline, ResetBeforeTheSynchronizerKeepsTheEvent) {
  // Reset at raw step 9 or 10: the pulse's samples of raw 10 are in the DDR input register,
  // which has no reset, and reach the core after the reset step.
  for (int reset_step : {9, 10}) {
    Script s = coincidence(len(60), 10, 10, c0, c0);
    s.at(reset_step, [](RawInputs& in) { in.reset = true; });
    EXPECT_EQ(decision_steps(run_reference(s, timing())), std::vector<int>{shown_of(10)})
        << "reset at step " << reset_step;
  }
}

TEST_P(CycleReferenceTimeline, ResetAsTheFirstSamplesArriveKeepsTheSecond) {
  // Reset at step 11, when raw 10's samples reach the core: they are ignored, raw 11's make
  // the edge (14), the pair (15) and the decision (18). The pair's controls would be those
  // presented at 15 + 1 - S = 10, before the reset: all zero, so the (0,9) pair fails open.
  Script s = coincidence(len(60), 10, 10, c0, c9);
  // At 400 MHz they are presented after the reset (step 12): the pair is vetoed.
  const bool controls_cleared = decision_controls_of(pair_of(11)) <= 11;
  s.at(11, [](RawInputs& in) { in.reset = true; });
  const auto shown = decision_traces(s, timing());
  ASSERT_EQ(shown.size(), 1u);
  EXPECT_EQ(shown[0].m1_source_sample, input_sample_of(11));
  EXPECT_EQ(shown[0].m1_edge_sample, 2 * (edge_of(11)));
  EXPECT_EQ(shown[0].pair_step, pair_of(11));
  EXPECT_EQ(shown[0].shown_step, shown_of(11));
  EXPECT_EQ(shown[0].accept, controls_cleared);
  EXPECT_EQ(shown[0].fail_open, controls_cleared);
}

TEST_P(CycleReferenceTimeline, FailsOpenAfterAResetUntilTheControlsHaveComeThrough) {
  // The (0,9) pair formed at 14 is decided with the controls presented at step 9. A reset at
  // step r clears the slow control: the presentations up to r read as all zero (Az invalid).
  // A reset after raw step 10 would lose the event's first samples, so the resets end there;
  // at 400 MHz the controls that decide come after that (step 11): every reset keeps them.
  const int taken = decision_controls_of(pair_of(10));  // 9
  for (int reset_step : range(0, std::min(taken, 10))) {
    Script s = coincidence(len(60), 10, 10, c0, c9);
    s.at(reset_step, [](RawInputs& in) { in.reset = true; });
    const auto out = run_reference(s, timing());
    ASSERT_EQ(decision_steps(out), std::vector<int>{shown_of(10)}) << "reset at " << reset_step;
    // Fail open exactly when the reset is at or after the step whose controls decide.
    EXPECT_EQ(out[shown_of(10)].accept, reset_step >= taken) << "reset at " << reset_step;
  }
}

TEST_P(CycleReferenceTimeline, FailsOpenBeforeTheControlsOfTheStartHaveComeThrough) {
  // A pair formed at step k < S - 1 is decided with controls "presented" before step 0: all
  // zero. At 200 MHz raw 0: pair at 4, controls of step -1; raw 1: pair at 5, controls of
  // step 0. At 400 MHz the earliest pair (raw 0) already has the controls of step 1.
  const int first_presented = S - 1 - F - W + 1;  // raw step whose pair takes step 0's: 1
  ASSERT_EQ(decision_controls_of(pair_of(first_presented)), 0);
  if (first_presented >= 1) {
    const int r = first_presented - 1;
    const auto before = run_reference(coincidence(len(40), r, r, c0, c9), timing());
    ASSERT_EQ(decision_steps(before), std::vector<int>{shown_of(r)});
    EXPECT_TRUE(before[shown_of(r)].accept);
  }
  const int r = std::max(first_presented, 0);
  const auto after = run_reference(coincidence(len(40), r, r, c0, c9), timing());
  ASSERT_EQ(decision_steps(after), std::vector<int>{shown_of(r)});
  EXPECT_FALSE(after[shown_of(r)].accept);
}

TEST_P(CycleReferenceTimeline, ResetClearsTheVetoLine) {
  Script s = coincidence(len(60), 10, 10, c0, c9);
  const int reset_step = shown_of(10) + 3;  // 20
  s.at(reset_step, [](RawInputs& in) { in.reset = true; });
  const auto out = run_reference(s, timing());
  EXPECT_EQ(veto_steps(out), range(shown_of(10), reset_step - 1));  // 17 .. 19
}

TEST_P(CycleReferenceTimeline, ResetIgnoresTheOtherInputsOfItsStep) {
  // A pulse raw-high only at raw step 10 reaches the core at step 11: lost to a reset there,
  // kept with the reset one step earlier (the DDR input register has no reset).
  auto decisions = [&](int reset_step) {
    Script s = script(40);
    s.pulse(M1, 10, 1, c0).pulse(M2, 10, 1, c0);
    s.at(reset_step, [](RawInputs& in) { in.reset = true; });
    return decision_steps(run_reference(s, timing()));
  };
  EXPECT_TRUE(decisions(11).empty());
  EXPECT_EQ(decisions(10), std::vector<int>{shown_of(10)});
}

TEST_P(CycleReferenceTimeline, InputDelayShiftsTheEdge) {
  Script s = coincidence(len(60), 10, 10, c0, c0);
  s.from(0, [](RawInputs& in) { in.m1_delay = 3; });
  // M1 edge at 16 = 13 + 3, M2 edge at 13: pair when M1 completes at 17, shown at 20.
  EXPECT_EQ(decision_steps(run_reference(s, timing())), std::vector<int>{shown_of(10) + 3});
}

TEST_P(CycleReferenceTimeline, InputDelayDecidesTheCoincidence) {
  // M2 raw C steps after M1: edges 13 and 31 pair; one more cycle of M2 delay breaks it, one
  // cycle of M1 delay brings them closer.
  auto decisions = [&](unsigned d1, unsigned d2) {
    Script s = coincidence(len(70), 10, 10 + C, c0, c0);
    s.from(0, [&](RawInputs& in) {
      in.m1_delay = d1;
      in.m2_delay = d2;
    });
    return decision_steps(run_reference(s, timing()));
  };
  EXPECT_EQ(decisions(0, 0), std::vector<int>{shown_of(10 + C)});  // 35
  EXPECT_TRUE(decisions(0, 1).empty());
  EXPECT_EQ(decisions(1, 0), std::vector<int>{shown_of(10 + C)});
  EXPECT_EQ(decisions(15, 15), std::vector<int>{shown_of(10 + C) + 15});  // 50
}

TEST_P(CycleReferenceTimeline, DelayChangeTakesEffectAtTheNextStep) {
  // M1 delay 5 presented from step 11, in force from 12: the sample z[12] (raw 10) enters the
  // line at 12 and leaves it at 17, the line register shows it at 18: the edge moves to 18,
  // pairs at 19 and is shown at 22. (z[11] left at 11; no sample leaves at 12 .. 16.)
  auto run = [&](int from) {
    Script s = coincidence(len(60), 10, 10, c0, c0);
    s.from(from, [](RawInputs& in) { in.m1_delay = 5; });
    return decision_traces(s, timing());
  };
  const auto moved = run(11);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_EQ(moved[0].m1_edge_sample, 2 * (edge_of(10) + 5));  // 18
  EXPECT_EQ(moved[0].m1_source_sample, input_sample_of(10));
  EXPECT_EQ(moved[0].m2_edge_sample, 2 * (edge_of(10)));  // 13
  EXPECT_EQ(moved[0].pair_step, pair_of(10) + 5);  // 19
  EXPECT_EQ(moved[0].shown_step, shown_of(10) + 5);  // 22
  EXPECT_EQ(moved[0].m1, c0);
  // Presented at step 12, the delay is not yet in force there: z[12] leaves at 12 and the edge
  // stays at 13. z[13] (raw 11) is delayed to 18: the window 13..14 sees a gap at 14, and the
  // L1 rising again at 19 is within the busy time.
  const auto kept = run(12);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].m1_edge_sample, 2 * (edge_of(10)));
  EXPECT_EQ(kept[0].shown_step, shown_of(10));
  EXPECT_EQ(kept[0].m1, c0);
}

TEST_P(CycleReferenceTimeline, LoweringTheDelayDropsTheOvertakenSample) {
  // M1 L1 raw 10..11 with c0 at raw 10 and c9 at raw 11, delay 5 from the start: z[12] and
  // z[13] leave at 17 and 18 (edge 18, window 18..19, pattern c0 + c9). The delay lowered to 4
  // in force at 14: z[14] (all low) also leaves at 18 and, the later sample, is kept: z[13] is
  // dropped and the pattern is c0 alone. In force at 15 instead, z[15] overtakes z[14]: no loss.
  // Lowered to 3 in force at 14, z[14] and z[15] overtake z[12] and z[13]: no M1 edge at all.
  auto traces = [&](int lowered_from, unsigned to) {
    Script s = script(60);
    s.l1(M1, 10, 2).macrocells(M1, 10, 1, c0).macrocells(M1, 11, 1, c9).pulse(M2, 10, 2, c0);
    s.from(0, [](RawInputs& in) { in.m1_delay = 5; });
    if (lowered_from >= 0) s.from(lowered_from, [=](RawInputs& in) { in.m1_delay = to; });
    return decision_traces(s, timing());
  };
  // The window sees raw 11 (c9) where it is two or more cycles long; at 100 MHz (W = 1) only
  // raw 10, so the dropped sample is not visible there.
  const topo::Pattern both = W >= 2 ? c0 | c9 : c0;
  const auto unchanged = traces(-1, 0);
  ASSERT_EQ(unchanged.size(), 1u);
  EXPECT_EQ(unchanged[0].m1_edge_sample, 2 * (edge_of(10) + 5));  // 18
  EXPECT_EQ(unchanged[0].m1, both);

  const auto dropped = traces(13, 4);  // presented at 13, in force at 14
  ASSERT_EQ(dropped.size(), 1u);
  EXPECT_EQ(dropped[0].m1_edge_sample, 2 * (edge_of(10) + 5));  // z[12] still leaves at 17
  EXPECT_EQ(dropped[0].m1_source_sample, input_sample_of(10));
  EXPECT_EQ(dropped[0].m1, c0);
  EXPECT_EQ(dropped[0].shown_step, shown_of(10) + 5);  // 22

  const auto later = traces(14, 4);  // in force at 15
  ASSERT_EQ(later.size(), 1u);
  EXPECT_EQ(later[0].m1, both);

  EXPECT_TRUE(traces(13, 3).empty());
}

TEST_P(CycleReferenceTimeline, RaisingTheDelayLeavesAGap) {
  // M1 L1 raw-high from 10 to 40: edge 13, busy 13..32. The delay raised from 0 to 1 in force
  // at 31 (presented at 30): z[30] leaves at 30, z[31] at 32, none at 31. The line register
  // shows the gap at 32 and the L1 rising again at 33 = 13 + B: a new capture, with its source
  // z[31] = raw 29. M2 pulses at raw 10 and 30 (edges 13 and 33) pair with both captures.
  auto traces = [&](bool raise) {
    Script s = script(80);
    s.pulse(M1, 10, B + 11, c0).pulse(M2, 10, 2, c0).pulse(M2, 10 + B, 2, c0);
    if (raise) s.from(10 + B, [](RawInputs& in) { in.m1_delay = 1; });
    return decision_traces(s, timing());
  };
  const auto raised = traces(true);
  ASSERT_EQ(raised.size(), 2u);
  EXPECT_EQ(raised[0].shown_step, shown_of(10));  // 17
  EXPECT_EQ(raised[1].m1_edge_sample, 2 * (edge_of(10) + B));  // 33
  EXPECT_EQ(raised[1].m1_source_sample, input_sample_of(10 + B - 1));  // raw 29
  EXPECT_EQ(raised[1].m2_edge_sample, 2 * (edge_of(10 + B)));  // 33
  EXPECT_EQ(raised[1].shown_step, shown_of(10 + B));  // 37
  // Without the raise the L1 stays high: one edge, and the second M2 capture finds no partner.
  const auto steady = traces(false);
  ASSERT_EQ(steady.size(), 1u);
  EXPECT_EQ(steady[0].shown_step, shown_of(10));
}

TEST_P(CycleReferenceTimeline, RaisingTheDelayNeverRepeatsAnEdge) {
  // M1 pulse A at raw 10..11 (edge 13, busy 13..32) and pulse B at raw 28..29 (z[30], z[31],
  // edge 31: busy, starts nothing). The delay raised to 5 in force at 32 (presented at 31):
  // z[30] and z[31] have left; no sample leaves at 32 .. 36, so B is not seen again after the
  // busy time. M2 raw 33 (edge 36) would pair with a repeated B at 36; it is 23 > C from A.
  const int pulse_b = 10 + B - 2;  // 28
  const int m2_raw = 10 + B + 3;   // 33
  auto decisions = [&](int raised_from) {
    Script s = script(90);
    s.pulse(M1, 10, 2, c0).pulse(M1, pulse_b, 2, c0).pulse(M2, m2_raw, 2, c0);
    s.from(raised_from, [](RawInputs& in) { in.m1_delay = 5; });
    return decision_steps(run_reference(s, timing()));
  };
  ASSERT_LT(edge_of(pulse_b), edge_of(10) + B);
  ASSERT_GT(edge_of(m2_raw) - edge_of(10), C);
  EXPECT_TRUE(decisions(pulse_b + 3).empty());
  // Raised in force at 26 (presented at 25) instead, B itself is delayed: z[30] leaves at 35,
  // edge 36 after the busy time, pairs with M2 at 37, shown at 40.
  EXPECT_EQ(decisions(pulse_b - 3), std::vector<int>{shown_of(m2_raw)});
}

TEST_P(CycleReferenceTimeline, MaskInForceWhenTheSampleLeavesTheLineCounts) {
  // M1 L1 raw 10..11 with c0 at raw 10, c9 at raw 11: window 13..14 sees the line outputs of
  // steps 12 and 13 (z[12], z[13]), each AND-ed with the mask in force at its step.
  auto pattern = [&](int mask_from, topo::Pattern mask, unsigned delay) {
    Script s = script(60);
    s.l1(M1, 10, 2).macrocells(M1, 10, 1, c0).macrocells(M1, 11, 1, c9).pulse(M2, 10, 2, c0);
    s.from(0, [=](RawInputs& in) { in.m1_delay = delay; });
    s.from(mask_from, [=](RawInputs& in) { in.m1_mask = mask; });
    const auto shown = decision_traces(s, timing());
    EXPECT_EQ(shown.size(), 1u);  // the L1 line is never masked
    return shown.empty() ? topo::Pattern{} : shown[0].m1;
  };
  // z[13] (raw 11, c9) is in the window where it is two or more cycles long; at 100 MHz
  // (W = 1) the window is z[12] alone.
  const topo::Pattern late = W >= 2 ? c9 : topo::Pattern{};
  const topo::Pattern both = c0 | late;
  EXPECT_EQ(pattern(11, c0, 0), late);  // in force at 12: masks z[12]
  EXPECT_EQ(pattern(12, c0, 0), both);  // in force at 13: too late for z[12]
  EXPECT_EQ(pattern(12, c9, 0), c0);    // in force at 13: masks z[13]
  EXPECT_EQ(pattern(13, c9, 0), both);
  // With delay 3, z[12] leaves at 15: the mask in force there counts, not the one at 12.
  EXPECT_EQ(pattern(14, c0, 3), late);
  EXPECT_EQ(pattern(15, c0, 3), both);
  EXPECT_EQ(pattern(11, c0, 3), late);
  // Every macrocell masked: the L1 still pairs, the empty pattern fails open.
  EXPECT_TRUE(pattern(0, ~topo::Pattern{}, 0).none());
}

TEST_P(CycleReferenceTimeline, EmptyPatternIsAccepted) {
  Script s = script(40);
  s.pulse(M1, 10, 2, c0).l1(M2, 10, 2);
  const auto out = run_reference(s, timing());
  ASSERT_EQ(decision_steps(out), std::vector<int>{shown_of(10)});
  EXPECT_TRUE(out[shown_of(10)].accept);
  EXPECT_EQ(out[shown_of(10)].decision_m1, c0);
  EXPECT_TRUE(out[shown_of(10)].decision_m2.none());
}

TEST_P(CycleReferenceTimeline, BypassReservedAndInvalidAzAccept) {
  auto verdict = [&](const std::function<void(RawInputs&)>& change) {
    Script s = coincidence(len(40), 10, 10, c0, c9);
    s.from(0, change);
    const auto out = run_reference(s, timing());
    EXPECT_TRUE(out[shown_of(10)].decision_valid);
    return out[shown_of(10)].accept;
  };
  EXPECT_FALSE(verdict([](RawInputs&) {}));  // the pair itself is vetoed
  EXPECT_FALSE(verdict([](RawInputs& in) { in.mode = 1; }));
  EXPECT_TRUE(verdict([](RawInputs& in) { in.mode = 2; }));
  EXPECT_TRUE(verdict([](RawInputs& in) { in.mode = 3; }));
  EXPECT_TRUE(verdict([](RawInputs& in) { in.az_valid = false; }));
  EXPECT_TRUE(verdict([](RawInputs& in) {
    in.az_valid = false;
    in.mode = 1;
  }));
}

TEST_P(CycleReferenceTimeline, RingAndAzTablesDifferForANeighbourPair) {
  auto accept_in = [&](unsigned mode) {
    Script s = coincidence(len(40), 10, 10, c0, c3);
    s.from(0, [=](RawInputs& in) { in.mode = mode; });
    return run_reference(s, timing())[shown_of(10)].accept;
  };
  EXPECT_FALSE(accept_in(0));
  EXPECT_TRUE(accept_in(1));
}

TEST_P(CycleReferenceTimeline, EachCapturePairsOnce) {
  // M1 edge 13, M2 edge 28 (pair at 29); a second M1 edge at 33 is within C of the M2 edge,
  // but that capture is taken.
  Script s = script(90);
  const int m2_raw = 10 + C - 3;  // 25
  s.pulse(M1, 10, 2, c0).pulse(M2, m2_raw, 2, c0).pulse(M1, 10 + B, 2, c9);
  ASSERT_LE(edge_of(10 + B) - edge_of(m2_raw), C);
  const auto out = run_reference(s, timing());
  ASSERT_EQ(decision_steps(out), std::vector<int>{shown_of(m2_raw)});  // 32
  EXPECT_EQ(out[shown_of(m2_raw)].decision_m1, c0);
}

TEST_P(CycleReferenceTimeline, OnlyCompletedCapturesAreCandidates) {
  // M1 edges 13 and 33, M2 edge 31: when M2 completes (32) only the first M1 capture has
  // completed (the second completes at 34), and it is exactly C away: they pair, and the
  // second M1 capture finds nothing.
  Script s = script(90);
  s.pulse(M1, 10, 2, c9).pulse(M1, 10 + B, 2, c0).pulse(M2, 10 + C, 2, c0);
  CycleReference ref(project_tables(), timing());
  const auto out = run(ref, s);
  ASSERT_EQ(decision_steps(out), std::vector<int>{shown_of(10 + C)});  // 35
  EXPECT_EQ(out[shown_of(10 + C)].decision_m1, c9);
}

TEST_P(CycleReferenceTimeline, TraceOfTheDecision) {
  // M1 raw 10 (edge 13), M2 raw 11 (edge 14): the pair forms when M2 completes at 15 and is
  // shown after step 18.
  Script s = coincidence(len(40), 10, 11, c0, c0);
  CycleReference ref(project_tables(), timing());
  const int shown = shown_of(11);  // 18
  for (int n = 0; n <= shown; ++n) ref.step(s.inputs()[static_cast<std::size_t>(n)]);
  ASSERT_TRUE(ref.last_decision());
  const topo::DecisionTrace& d = *ref.last_decision();
  EXPECT_EQ(d.shown_step, shown);
  EXPECT_EQ(d.pair_step, pair_of(11));  // 15
  EXPECT_EQ(d.m1_edge_sample, 2 * (edge_of(10)));  // 13
  EXPECT_EQ(d.m2_edge_sample, 2 * (edge_of(11)));  // 14
  EXPECT_EQ(d.m1_source_sample, input_sample_of(10));
  EXPECT_EQ(d.m2_source_sample, input_sample_of(11));
  EXPECT_FALSE(d.fail_open);
  EXPECT_EQ(ref.steps(), shown + 1);
  ref.step(s.inputs()[static_cast<std::size_t>(shown + 1)]);
  EXPECT_FALSE(ref.last_decision());
}

// The Az age with a 4-cycle "millisecond" (TIMING.md step 10): ticks at steps 3, 7, 11, ...
// (P - 1 steps after the start, then every P). az_stale after step n compares the age after
// step n - 3 with the limit in force at step n - 2 (presented at n - 3).
class CycleReferenceAzAge : public ClockTimeline {
 protected:
  static constexpr int short_ms = 4;
  const int lag = t_.az_stale_lag_cycles;  // the age compare and the flag: n - 3, n - 2
  void SetUp() override {
    ClockTimeline::SetUp();
    ASSERT_EQ(lag, 3) << "TIMING.md step 10";
  }
  CycleTiming short_age_unit() const {
    CycleTiming t = timing();
    t.cycles_per_age_unit = short_ms;
    return t;
  }
};
INSTANTIATE_TEST_SUITE_P(Clocks, CycleReferenceAzAge,
                         ::testing::ValuesIn(topo::supported_clocks_mhz), clock_name);

TEST_P(CycleReferenceAzAge, StaleThreeStepsAfterTheAgeReachesTheLimit) {
  // Limit 2 ms from the start, no write: the age is 2 after step 7 (ticks at 3 and 7), the flag
  // rises after step 10 and stays.
  Script s(60);
  s.from(0, [](RawInputs& in) { in.az_timeout_ms = 2; });
  const auto out = run_reference(s, short_age_unit());
  EXPECT_EQ(az_stale_steps(out), range(2 * short_ms - 1 + lag, 59));  // 10 .. 59
}

TEST_P(CycleReferenceAzAge, AWriteClearsTheFlagThreeStepsAfterItIsInForce) {
  // As above, and the Az written at step 20 (strobe in force at 21): the age is 0 after steps
  // 21 and 22, 1 after the tick at 23, 2 after the tick at 27. The flag is high after 10 .. 23
  // (ages after 7 .. 20), low after 24 .. 29, high again from 30 (age after 27).
  Script s(60);
  s.from(0, [](RawInputs& in) { in.az_timeout_ms = 2; });
  s.at(20, [](RawInputs& in) { in.az_strobe = true; });
  const auto out = run_reference(s, short_age_unit());
  std::vector<int> expected = range(2 * short_ms - 1 + lag, 20 + lag);  // 10 .. 23
  for (int n : range(27 + lag, 59)) expected.push_back(n);             // 30 .. 59
  EXPECT_EQ(az_stale_steps(out), expected);
}

TEST_P(CycleReferenceAzAge, TheLimitCountsTwoStepsAfterItIsInForce) {
  // No limit until the limit 1 is presented at 20 (in force at 21): high after 23; the limit
  // removed at 40 (in force at 41): low after 43. The age is long past 1 by then.
  Script s(60);
  s.from(20, [](RawInputs& in) { in.az_timeout_ms = 1; });
  s.from(40, [](RawInputs& in) { in.az_timeout_ms = 0; });
  const auto out = run_reference(s, short_age_unit());
  EXPECT_EQ(az_stale_steps(out), range(20 + lag, 40 + lag - 1));  // 23 .. 42
}

TEST_P(CycleReferenceAzAge, AResetRestartsTheAgeAndItsTick) {
  // Limit 1 from the start: high after 6 (age 1 after the tick at 3). A reset at step 20 clears
  // the age, the limit and the tick: the state after the reset is that before step 0, so the
  // first tick after it is at 20 + P = 24 and the flag rises again after 27 (the limit is back
  // in force from 22).
  Script s(60);
  s.from(0, [](RawInputs& in) { in.az_timeout_ms = 1; });
  s.at(20, [](RawInputs& in) { in.reset = true; });
  const auto out = run_reference(s, short_age_unit());
  std::vector<int> expected = range(short_ms - 1 + lag, 19);  // 6 .. 19
  for (int n : range(20 + short_ms + lag, 59)) expected.push_back(n);  // 27 .. 59
  EXPECT_EQ(az_stale_steps(out), expected);
}

TEST_P(CycleReferenceAzAge, TheAgeSaturatesAtItsMaximumUntilAWrite) {
  // A one-step "millisecond": a tick at every step from step 0, so the age is n + 1 after step
  // n up to its 16-bit maximum, 65,535 after step 65,534, where it stays (the saturation that
  // 65.5 s of real time would take). The limit 65,535 is reached there: the flag after step
  // 65,534 + lag. The Az written at step W (in force at W + 1): the age is 0 after W + 1, 1
  // after W + 2; the flag low after W + 1 + lag.
  constexpr int age_max = 0xffff;
  const int write_at = age_max + 20;
  Script s(write_at + 10);
  s.from(0, [](RawInputs& in) { in.az_timeout_ms = age_max; });
  s.at(write_at, [](RawInputs& in) { in.az_strobe = true; });
  CycleTiming t = timing();
  t.cycles_per_age_unit = 1;
  const auto out = run_reference(s, t);
  int wrong = 0;
  for (int n = 0; n <= write_at; ++n)
    if (out[static_cast<std::size_t>(n)].az_age != std::min(n + 1, age_max) && ++wrong < 5)
      ADD_FAILURE() << "az_age " << out[static_cast<std::size_t>(n)].az_age << " after step " << n;
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(out[write_at + 1].az_age, 0);
  EXPECT_EQ(out[write_at + 2].az_age, 1);
  EXPECT_EQ(az_stale_steps(out), range(age_max - 1 + lag, write_at + lag));
}

TEST_P(CycleReferenceAzAge, StaleAtThePairingStepFailsOpen) {
  // The vetoed (0,9) pair forms at 14 and is decided with az_stale shown after step 14. The
  // limit 1 presented from step 11 raises the flag after 14 (the age is 3 after step 11): the
  // pair fails open. Presented from 12, the flag rises after 15: too late, the pair is vetoed,
  // although the flag is high when the decision is shown (after 17).
  auto decided = [&](int limit_from) {
    Script s = coincidence(len(60), 10, 10, c0, c9);
    s.from(limit_from, [](RawInputs& in) { in.az_timeout_ms = 1; });
    const auto out = run_reference(s, short_age_unit());
    EXPECT_EQ(az_stale_steps(out).front(), limit_from + lag);
    EXPECT_TRUE(out[shown_of(10)].decision_valid);
    EXPECT_TRUE(out[shown_of(10)].az_stale);
    return out[shown_of(10)].accept;
  };
  EXPECT_TRUE(decided(pair_of(10) - lag));       // 11
  EXPECT_FALSE(decided(pair_of(10) - lag + 1));  // 12
}

// Steps from the first raw step of the later L1 to the decision, at delay 0.
int latency_steps(const CycleTiming& timing) {
  Script s(80);
  s.pulse(M1, 10, 2, c0).pulse(M2, 10, 2, c0);
  const auto out = run_reference(s, timing);
  const auto shown = decision_steps(out);
  return shown.size() == 1 ? shown[0] - 10 : -1;
}

TEST_P(CycleReferenceTimeline, LatencyIsFPlusWMinusOnePlusD) {
  EXPECT_EQ(latency_steps(timing()), F + W - 1 + D);
  EXPECT_EQ(latency_steps(timing()), t_.front_latency_cycles + t_.decision_latency_cycles);
}

// TIMING.md's table: raw_decision_cycles = F + W - 1 + D is 2 + 1 - 1 + 2 = 4 at 100 MHz,
// 3 + 2 - 1 + 3 = 7 at 200 MHz and 3 + 4 - 1 + 3 = 9 at 400 MHz.
TEST(CycleReferenceLatency, At100MHz) {
  using C100 = topo::BoardTiming<100>;
  static_assert(C100::front_latency_cycles == 2 && C100::window_cycles == 1 &&
                C100::decision_stages == 2);
  EXPECT_EQ(latency_steps(CycleTiming::of<C100>()), 4);
  EXPECT_EQ(C100::raw_decision_cycles, 4);
}

TEST(CycleReferenceLatency, At200MHz) {
  EXPECT_EQ(latency_steps(timing200()), 7);
  EXPECT_EQ(topo::BoardTiming<200>::raw_decision_cycles, 7);
}

TEST(CycleReferenceLatency, At400MHz) {
  using C400 = topo::BoardTiming<400>;
  static_assert(C400::front_latency_cycles == 3 && C400::window_cycles == 4 &&
                C400::decision_stages == 3);
  EXPECT_EQ(latency_steps(CycleTiming::of<C400>()), 9);
  EXPECT_EQ(C400::raw_decision_cycles, 9);
}

// The contract at a clock whose period is not a whole number of ps: 201 MHz (the iCE40 board's
// PLL, 12 MHz * 67 / 4), T = 4975.124... ps. Every count is the nearest whole number of
// periods (samples: half periods) to its figure in ns, worked out here by hand:
// 10 ns / 2.48756 ns = 4.02, 100 ns -> 40.2, 90 ns -> 36.18 samples; 100 ns / 4.975 ns = 20.1
// cycles; 1 ms = 201000 cycles exactly; the latency bound 8 T = 39.80 ns; the latch 110 ns =
// 22.11 T, so floor(110 ns / T) - 8 = 14 cycles of delay.
TEST(TimingContract, CountsAt201MHzFollowTheFiguresInNs) {
  using C = topo::BoardTiming<201>;
  EXPECT_EQ(C::window_samples, 4);
  EXPECT_EQ(C::busy_samples, 40);
  EXPECT_EQ(C::coincidence_samples, 36);
  EXPECT_EQ(C::window_cycles, 2);
  EXPECT_EQ(C::busy_cycles, 20);
  EXPECT_EQ(C::coincidence_cycles, 18);
  EXPECT_EQ(C::veto_hold_cycles, 20);
  EXPECT_EQ(C::cycles_per_age_unit, 201'000);
  EXPECT_TRUE(C::deep_pipeline);
  EXPECT_EQ(C::raw_decision_cycles, 7);
  EXPECT_EQ(C::worst_latency_ps, 39'801);  // 8 * 10^6 / 201 = 39800.99 ps, rounded up
  EXPECT_EQ(C::max_contract_delay_cycles, 14);
  EXPECT_EQ(latency_steps(CycleTiming::of<C>()), 7);
}

// At every clock the project can build, each count is within half a period (sample) of its
// figure: |count * 10^6 - duration * f| <= 10^6 / 2, in units of 10^-6 periods (exact).
void expect_nearest(std::int64_t count, std::int64_t duration_ps, std::int64_t f_mhz,
                    const char* what) {
  const std::int64_t error = count * topo::ps_per_us - duration_ps * f_mhz;
  EXPECT_LE(2 * error, topo::ps_per_us) << what << " at " << f_mhz << " MHz";
  EXPECT_GT(2 * error, -topo::ps_per_us) << what << " at " << f_mhz << " MHz";
}

void expect_counts_follow_the_contract(const CycleTiming& t) {
  using K = topo::TimingContract;
  const std::int64_t f = t.clock_mhz, samples = t.sample_rate_mhz();
  expect_nearest(t.window_samples, K::capture_window_ps, samples, "window_samples");
  expect_nearest(t.busy_samples, K::busy_ps, samples, "busy_samples");
  expect_nearest(t.coincidence_samples, K::coincidence_ps, samples, "coincidence_samples");
  expect_nearest(t.veto_hold_cycles, K::veto_hold_ps, f, "veto_hold_cycles");
  EXPECT_EQ(t.cycles_per_age_unit * topo::ps_per_us, K::az_age_unit_ps * f) << f;
  // The decision comes at most raw_decision_cycles + 1 periods after its raw L1: by the
  // deadline; a delay in contract still meets the latch, one more would not.
  const std::int64_t worst = t.front_latency_cycles + t.decision_latency_cycles + 1;
  EXPECT_LE(worst * topo::ps_per_us, K::decision_deadline_ps * f) << f;
  const std::int64_t d = t.max_contract_delay_cycles;
  EXPECT_LE((worst + d) * topo::ps_per_us, K::prescaler_latch_ps * f) << f;
  if (d < t.max_delay_cycles) {
    EXPECT_GT((worst + d + 1) * topo::ps_per_us, K::prescaler_latch_ps * f) << f;
  }
}

TEST(TimingContract, CountsAreTheNearestToTheFiguresAtEveryClock) {
  for (int mhz : topo::supported_clocks_mhz)
    expect_counts_follow_the_contract(topo::cycle_timing_of(mhz));
  // And at two clocks whose period is not a whole number of ps (3333.33 ps at 300 MHz).
  expect_counts_follow_the_contract(CycleTiming::of<topo::BoardTiming<201>>());
  expect_counts_follow_the_contract(CycleTiming::of<topo::BoardTiming<300>>());
}

// The conversions between ps and clock edges, exact for negative times too.
TEST(TimingContract, EdgeConversionsAreExact) {
  EXPECT_EQ(topo::floor_div(-1, 5), -1);
  EXPECT_EQ(topo::ceil_div(-1, 5), 0);
  EXPECT_EQ(topo::floor_div(10, 5), 2);
  EXPECT_EQ(topo::ceil_div(11, 5), 3);
  // Edge 1 of 201 MHz at 4975.12 ps, edge 201 at 1 us exactly.
  EXPECT_EQ(topo::edge_ps_floor(1, 201), 4975);
  EXPECT_EQ(topo::edge_ps_ceil(1, 201), 4976);
  EXPECT_EQ(topo::edge_ps_floor(201, 201), 1'000'000);
  EXPECT_EQ(topo::edge_ps_ceil(201, 201), 1'000'000);
  EXPECT_EQ(topo::edge_at_or_before(4975, 201), 0);
  EXPECT_EQ(topo::edge_at_or_before(4976, 201), 1);
  EXPECT_EQ(topo::edge_at_or_after(4975, 201), 1);
  EXPECT_EQ(topo::edge_at_or_after(1'000'000, 201), 201);
  EXPECT_EQ(topo::edge_at_or_before(-1, 201), -1);
  EXPECT_EQ(topo::periods_of(2'487, 201), 0);  // 0.4999 periods
  EXPECT_EQ(topo::periods_of(2'488, 201), 1);  // 0.5001 periods
  EXPECT_EQ(topo::periods_of(2'500, 200), 1);  // a tie: up
}

// The message of the std::invalid_argument the reference's constructor throws, "" if none.
std::string rejection(const CycleTiming& t) {
  try {
    CycleReference ref(project_tables(), t);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(CycleReferenceValidation, RejectsTimingItCannotImplement) {
  CycleTiming t = timing200();
  t.busy_samples = t.coincidence_samples + t.window_samples - 1;
  EXPECT_THROW(CycleReference(project_tables(), t), std::invalid_argument);
  t = timing200();
  t.window_samples = 1;
  EXPECT_NE(rejection(t).find("window_samples"), std::string::npos) << rejection(t);
  t = timing200();
  t.samples_per_cycle = 1;
  EXPECT_NE(rejection(t).find("samples_per_cycle"), std::string::npos) << rejection(t);
  t = timing200();
  t.veto_hold_cycles = 0;
  EXPECT_THROW(CycleReference(project_tables(), t), std::invalid_argument);
  t = timing200();
  t.max_delay_cycles = 16;
  EXPECT_THROW(CycleReference(project_tables(), t), std::invalid_argument);
  try {
    t = timing200();
    t.busy_samples = 5;
    CycleReference ref(project_tables(), t);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("busy_samples"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(CycleReference(project_tables(), timing200()));
}

TEST(CycleReferenceValidation, RejectsCycleFiguresThatDisagreeWithTheSamples) {
  // The figures in cycles are those in samples over samples_per_cycle.
  CycleTiming t = timing200();
  t.window_cycles = 1;
  t.decision_latency_cycles = t.window_cycles - 1 + t.decision_stages;
  EXPECT_NE(rejection(t).find("window_cycles"), std::string::npos) << rejection(t);
  t = timing200();
  t.busy_cycles += 1;
  EXPECT_NE(rejection(t).find("busy_cycles"), std::string::npos) << rejection(t);
  t = timing200();
  t.coincidence_cycles -= 1;
  EXPECT_NE(rejection(t).find("coincidence_cycles"), std::string::npos) << rejection(t);
}

TEST(CycleReferenceValidation, RejectsAnInconsistentPipeline) {
  // The decision latency must be W - 1 + D: the pre-pipeline figure (W) is refused.
  CycleTiming t = timing200();
  t.decision_latency_cycles = t.window_cycles;
  EXPECT_NE(rejection(t).find("decision_latency_cycles"), std::string::npos) << rejection(t);
  // The front latency must be the synchronizer plus the line register.
  t = timing200();
  t.front_latency_cycles = t.sync_stages;
  EXPECT_NE(rejection(t).find("front_latency_cycles"), std::string::npos) << rejection(t);
  t = timing200();
  t.decision_stages = 0;
  t.decision_latency_cycles = t.window_cycles - 1;
  EXPECT_NE(rejection(t).find("decision_stages"), std::string::npos) << rejection(t);
  t = timing200();
  t.table_control_stages = 1;
  EXPECT_NE(rejection(t).find("table_control_stages"), std::string::npos) << rejection(t);
  t = timing200();
  t.line_stages = -1;
  t.front_latency_cycles = t.sync_stages - 1;
  EXPECT_NE(rejection(t).find("line_stages"), std::string::npos) << rejection(t);
  t = timing200();
  t.sync_stages = 0;
  t.front_latency_cycles = t.line_stages;
  EXPECT_NE(rejection(t).find("sync_stages"), std::string::npos) << rejection(t);
  t = timing200();
  t.az_stale_lag_cycles = 1;
  EXPECT_NE(rejection(t).find("az_stale_lag_cycles"), std::string::npos) << rejection(t);
}

TEST(CycleReferenceValidation, RejectsAContractDelayOrSynchronizerOutOfRange) {
  CycleTiming t = timing200();
  t.max_contract_delay_cycles = t.max_delay_cycles + 1;
  EXPECT_NE(rejection(t).find("max_contract_delay_cycles must be within 0..max_delay_cycles"),
            std::string::npos)
      << rejection(t);
  t.max_contract_delay_cycles = -1;
  EXPECT_NE(rejection(t).find("max_contract_delay_cycles"), std::string::npos) << rejection(t);
  t = timing200();
  t.core_sync_stages = t.sync_stages;
  EXPECT_NE(rejection(t).find("core_sync_stages must be within 1..sync_stages - 1"),
            std::string::npos)
      << rejection(t);
  t.core_sync_stages = 0;
  EXPECT_NE(rejection(t).find("core_sync_stages"), std::string::npos) << rejection(t);
}

TEST(TimingContract, AnUnbuiltClockIsRefusedNamingTheSupportedOnes) {
  std::string supported;
  for (int mhz : topo::supported_clocks_mhz)
    supported += (supported.empty() ? "" : ", ") + std::to_string(mhz);
  try {
    topo::cycle_timing_of(123);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "clock 123 MHz is not built; supported: " + supported + " MHz");
  }
  EXPECT_EQ(topo::supported_clock_list(), supported);
}

// delay_out_of_contract after ten steps with these delays in force.
bool out_of_contract(const CycleTiming& t, unsigned m1_delay, unsigned m2_delay) {
  CycleReference ref(project_tables(), t);
  RawInputs in;
  in.m1_delay = m1_delay;
  in.m2_delay = m2_delay;
  BoardOutputs out;
  for (int i = 0; i < 10; ++i) out = ref.step(in);
  return out.delay_out_of_contract;
}

TEST(CycleReferenceDelayContract, EitherTelescopeAboveTheLimitRaisesTheFlag) {
  for (int mhz : topo::supported_clocks_mhz) {
    const CycleTiming t = topo::cycle_timing_of(mhz);
    if (t.max_contract_delay_cycles >= t.max_delay_cycles) continue;  // every delay in contract
    const auto limit = static_cast<unsigned>(t.max_contract_delay_cycles);
    EXPECT_FALSE(out_of_contract(t, limit, limit)) << mhz << " MHz";
    EXPECT_TRUE(out_of_contract(t, limit + 1, 0)) << mhz << " MHz";
    EXPECT_TRUE(out_of_contract(t, 0, limit + 1)) << mhz << " MHz";
  }
}

TEST(BoardIo, DescribeNamesTheMacrocellsOfAPatternAndTheDifferingOutputs) {
  BoardOutputs a;
  a.decision_m1 = cells({0, 2});
  const std::string text = topo::describe(a);
  EXPECT_NE(text.find("0x00005 {0,2}"), std::string::npos) << text;
  EXPECT_NE(text.find("0x00000 {}"), std::string::npos) << text;  // decision_m2
  BoardOutputs b = a;
  EXPECT_TRUE(topo::differing_outputs(a, b).empty());
  EXPECT_TRUE(a == b);
  b.decision_m2 = cells({18});
  b.az_stale = true;
  EXPECT_EQ(topo::differing_outputs(a, b), (std::vector<std::string>{"decision_m2", "az_stale"}));
  EXPECT_TRUE(a != b);
}

// Each output on its own: a difference in it alone is found by == and named, for every output of
// the port list.
TEST(BoardIo, EachOutputAloneMakesTheOutputsDifferAndIsNamed) {
  using topo::Pattern;  // the list's type names
  int outputs = 0;
#define TOPO_OUTPUT(port, type, width, format, doc)                                         \
  {                                                                                         \
    const BoardOutputs a;                                                                   \
    BoardOutputs b;                                                                         \
    b.port = type(1);                                                                       \
    EXPECT_FALSE(a == b) << #port;                                                          \
    EXPECT_FALSE(b == a) << #port;                                                          \
    EXPECT_EQ(topo::differing_outputs(a, b), (std::vector<std::string>{#port})) << #port;   \
    ++outputs;                                                                              \
  }
#include "topo/board_interface.def"
  EXPECT_EQ(outputs, 10);
}

TEST(BoardIo, DescribeShowsEveryInputInItsFormat) {
  RawInputs in;
  in.m1 = topo::TelescopeLines::held(true, cells({1, 18}));
  in.m2_delay = 3;
  in.az_turn = 16384;
  in.az_timeout_ms = 1000;
  in.m2_mask = cells({4});
  in.az_strobe = true;
  const std::string text = topo::describe(in);
  for (const char* line : {"m1.rise.l1 = 1\n", "m1.fall.mc = 0x40002 {1,18}\n",
                           "m2.rise.l1 = 0\n", "m2.fall.mc = 0x00000 {}\n"})
    EXPECT_NE(text.find(line), std::string::npos) << line << " in\n" << text;
  // The controls' names padded to the longest, then the value in the field's format.
  for (const char* value : {"= 3\n", "= 16384 (90 deg)\n", "= 1000 ms\n", "= 0x00010 {4}\n"})
    EXPECT_NE(text.find(value), std::string::npos) << value << " in\n" << text;
  EXPECT_NE(text.find("m2_delay"), std::string::npos) << text;
  EXPECT_NE(text.find("az_strobe"), std::string::npos) << text;
  const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  EXPECT_EQ(last.rfind("reset ", 0), 0u) << last;  // the reset last
  EXPECT_EQ(last.substr(last.size() - 5), " = 0\n") << last;
}

TEST(CycleReferenceValidation, AcceptsEverySupportedClock) {
  for (int mhz : topo::supported_clocks_mhz)
    EXPECT_EQ(rejection(topo::cycle_timing_of(mhz)), "") << mhz << " MHz";
}

TEST(CycleReferenceValidation, RejectsInputsOutOfRange) {
  CycleReference ref(project_tables(), timing200());
  RawInputs in;
  in.mode = 4;
  EXPECT_THROW(ref.step(in), std::invalid_argument);
  in.mode = 0;
  in.m2_delay = 16;
  EXPECT_THROW(ref.step(in), std::invalid_argument);
}

}  // namespace
