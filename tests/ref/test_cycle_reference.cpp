// Hand-worked timelines of sim/TIMING.md at 200 MHz (W = 2, B = 20, C = 18, H = 20): every
// expected step number below is worked out from the spec, not taken from the reference.
//
// Raw inputs at step r reach the synchronized stream at r + 2, so an L1 raw-high from step 10
// has its edge at step 12, its capture window at 12..13, pairs at 13 and is shown after 14.
#include <gtest/gtest.h>

#include <stdexcept>

#include "ref_test_util.hpp"

using namespace topo_test;
using topo::BoardOutputs;
using topo::CycleReference;
using topo::CycleTiming;
using topo::RawInputs;

namespace {

static_assert(topo::Board200::window_cycles == 2 && topo::Board200::busy_cycles == 20 &&
                  topo::Board200::coincidence_cycles == 18 &&
                  topo::Board200::veto_hold_cycles == 20,
              "the timelines below are worked out for these figures");

constexpr int M1 = 1;
constexpr int M2 = 2;

// Pairs at 30 degrees (bin 19-49): (0,0) accepted; (0,3) vetoed by the Az table but accepted by
// the ring; (0,9) vetoed by both; (4,5) vetoed at 30, accepted at 60 degrees (bin 49-79).
const topo::Pattern c0 = cells({0});
const topo::Pattern c3 = cells({3});
const topo::Pattern c4 = cells({4});
const topo::Pattern c5 = cells({5});
const topo::Pattern c9 = cells({9});

Script coincidence(int steps, int m1_raw, int m2_raw, topo::Pattern p1, topo::Pattern p2) {
  Script s(steps);
  s.pulse(M1, m1_raw, 2, p1).pulse(M2, m2_raw, 2, p2);
  return s;
}

TEST(CycleReferenceTimeline, SingleCoincidenceIsShownWStepsAfterTheEdgeStep) {
  const auto out = run_reference(coincidence(60, 10, 10, c0, c0), timing200());
  EXPECT_EQ(decision_steps(out), std::vector<int>{14});  // 10 + 2 + W
  EXPECT_TRUE(out[14].accept);
  EXPECT_EQ(out[14].decision_m1, c0);
  EXPECT_EQ(out[14].decision_m2, c0);
  EXPECT_TRUE(veto_steps(out).empty());
  EXPECT_EQ(out[13], BoardOutputs{});
  EXPECT_EQ(out[15], BoardOutputs{});
}

TEST(CycleReferenceTimeline, VetoIsHeldForHSteps) {
  const auto out = run_reference(coincidence(60, 10, 10, c0, c9), timing200());
  EXPECT_EQ(decision_steps(out), std::vector<int>{14});
  EXPECT_FALSE(out[14].accept);
  EXPECT_EQ(veto_steps(out), range(14, 33));  // after steps k+1 .. k+H with k = 13
}

// At B = H a second pair is shown no earlier than H steps after the first, when the veto has
// just expired; a longer hold makes the clearing and reloading visible.
CycleTiming long_hold() {
  CycleTiming t = timing200();
  t.veto_hold_cycles = 30;
  return t;
}

TEST(CycleReferenceTimeline, VetoIsClearedByALaterAccept) {
  Script s = coincidence(90, 10, 10, c0, c9);
  s.pulse(M1, 30, 2, c0).pulse(M2, 30, 2, c0);  // edges at 32 = 12 + B: a new capture
  const auto out = run_reference(s, long_hold());
  EXPECT_EQ(decision_steps(out), (std::vector<int>{14, 34}));
  EXPECT_TRUE(out[34].accept);
  EXPECT_EQ(veto_steps(out), range(14, 33));  // not 14 .. 43
}

TEST(CycleReferenceTimeline, VetoIsReloadedByALaterVeto) {
  Script s = coincidence(100, 10, 10, c0, c9);
  s.pulse(M1, 31, 2, c0).pulse(M2, 31, 2, c9);
  const auto out = run_reference(s, long_hold());
  EXPECT_EQ(decision_steps(out), (std::vector<int>{14, 35}));
  EXPECT_EQ(veto_steps(out), range(14, 64));  // 35 + 30 - 1
}

TEST(CycleReferenceTimeline, VetoExpiresBeforeALaterVetoAtDefaultHold) {
  Script s = coincidence(90, 10, 10, c0, c9);
  s.pulse(M1, 31, 2, c0).pulse(M2, 31, 2, c9);
  const auto out = run_reference(s, timing200());
  std::vector<int> expected = range(14, 33);
  for (int n : range(35, 54)) expected.push_back(n);
  EXPECT_EQ(veto_steps(out), expected);  // low after step 34
}

// The window of an edge at step 12 covers synchronized steps 12..13, i.e. raw steps 10..11.
TEST(CycleReferenceTimeline, MacrocellPulseFromOneCycleBeforeTheWindowIsCaptured) {
  Script s(40);
  s.l1(M1, 10, 2).macrocells(M1, 9, 2, c0).pulse(M2, 10, 2, c0);  // raw 9..10
  const auto out = run_reference(s, timing200());
  ASSERT_EQ(decision_steps(out), std::vector<int>{14});
  EXPECT_EQ(out[14].decision_m1, c0);
}

TEST(CycleReferenceTimeline, MacrocellPulseEndingBeforeTheWindowIsNotCaptured) {
  Script s(40);
  s.l1(M1, 10, 2).macrocells(M1, 9, 1, c9).pulse(M2, 10, 2, c0);  // raw 9 only
  const auto out = run_reference(s, timing200());
  ASSERT_EQ(decision_steps(out), std::vector<int>{14});
  EXPECT_TRUE(out[14].decision_m1.none());
  EXPECT_TRUE(out[14].accept);  // empty pattern: fail open
}

TEST(CycleReferenceTimeline, MacrocellPulseOnTheLastWindowCycleIsCaptured) {
  Script s(40);
  s.l1(M1, 10, 2).macrocells(M1, 11, 2, c9).pulse(M2, 10, 2, c0);  // raw 11 = 10 + W - 1
  const auto out = run_reference(s, timing200());
  ASSERT_EQ(decision_steps(out), std::vector<int>{14});
  EXPECT_EQ(out[14].decision_m1, c9);
  EXPECT_FALSE(out[14].accept);
}

TEST(CycleReferenceTimeline, MacrocellPulseOneCycleAfterTheWindowIsNotCaptured) {
  Script s(40);
  s.l1(M1, 10, 2).macrocells(M1, 12, 2, c9).pulse(M2, 10, 2, c0);  // raw 12 = 10 + W
  const auto out = run_reference(s, timing200());
  ASSERT_EQ(decision_steps(out), std::vector<int>{14});
  EXPECT_TRUE(out[14].decision_m1.none());
  EXPECT_TRUE(out[14].accept);
}

TEST(CycleReferenceTimeline, L1EdgeDuringBusyStartsNothing) {
  // M1 edges at 12 and 31 (= 12 + B - 1, busy); the M2 edge at 33 is 21 > C from the first.
  Script s(80);
  s.pulse(M1, 10, 2, c0).pulse(M1, 29, 2, c0).pulse(M2, 31, 2, c0);
  EXPECT_TRUE(decision_steps(run_reference(s, timing200())).empty());
}

TEST(CycleReferenceTimeline, L1EdgeAtBusyEndStartsACapture) {
  // M1 edges at 12 and 32 (= 12 + B); M2 edge at 34 pairs with the second at 35.
  Script s(80);
  s.pulse(M1, 10, 2, c9).pulse(M1, 30, 2, c0).pulse(M2, 32, 2, c0);
  const auto out = run_reference(s, timing200());
  ASSERT_EQ(decision_steps(out), std::vector<int>{36});
  EXPECT_EQ(out[36].decision_m1, c0);
  EXPECT_TRUE(out[36].accept);
}

TEST(CycleReferenceTimeline, M2EdgeCStepsAfterM1Pairs) {
  const auto out = run_reference(coincidence(70, 10, 28, c0, c0), timing200());
  EXPECT_EQ(decision_steps(out), std::vector<int>{32});  // M2 edge 30, completes 31
}

TEST(CycleReferenceTimeline, M2EdgeCPlusOneStepsAfterM1DoesNotPair) {
  EXPECT_TRUE(decision_steps(run_reference(coincidence(70, 10, 29, c0, c0), timing200())).empty());
}

TEST(CycleReferenceTimeline, M1EdgeCStepsAfterM2Pairs) {
  const auto out = run_reference(coincidence(70, 28, 10, c0, c0), timing200());
  EXPECT_EQ(decision_steps(out), std::vector<int>{32});
}

TEST(CycleReferenceTimeline, M1EdgeCPlusOneStepsAfterM2DoesNotPair) {
  EXPECT_TRUE(decision_steps(run_reference(coincidence(70, 29, 10, c0, c0), timing200())).empty());
}

TEST(CycleReferenceTimeline, AzInForceAtThePairingStepCounts) {
  // (4,5) is vetoed at 30 and accepted at 60 degrees; the pair forms at step 13, so the Az
  // presented at step 12 (in force at 13: slow control is registered) decides it.
  auto az_from = [](int step) {
    Script s = coincidence(40, 10, 10, c4, c5);
    s.from(step, [](RawInputs& in) { in.az_turn = az_60deg; });
    return run_reference(s, timing200());
  };
  EXPECT_TRUE(az_from(12)[14].accept);
  EXPECT_FALSE(az_from(13)[14].accept);
  EXPECT_TRUE(az_from(11)[14].accept);
  // 60 degrees presented only at step 12: in force exactly at the pairing step.
  auto az_only_at = [](int step) {
    Script s = coincidence(40, 10, 10, c4, c5);
    s.at(step, [](RawInputs& in) { in.az_turn = az_60deg; });
    const auto out = run_reference(s, timing200());
    EXPECT_TRUE(out[14].decision_valid);
    return out[14].accept;
  };
  EXPECT_TRUE(az_only_at(12));
  EXPECT_FALSE(az_only_at(11));
  EXPECT_FALSE(az_only_at(13));
}

TEST(CycleReferenceTimeline, ResetInTheMiddleOfAnEventLeavesNoDecision) {
  for (int reset_step : {11, 12, 13, 14}) {
    Script s = coincidence(60, 10, 10, c0, c9);
    s.at(reset_step, [](RawInputs& in) { in.reset = true; });
    const auto out = run_reference(s, timing200());
    EXPECT_TRUE(decision_steps(out).empty()) << "reset at step " << reset_step;
    EXPECT_TRUE(veto_steps(out).empty()) << "reset at step " << reset_step;
  }
}

TEST(CycleReferenceTimeline, ResetBeforeTheSynchronizerKeepsTheEvent) {
  // Raw step 9 is still empty: the pulse from raw 10 arrives after the reset.
  Script s = coincidence(60, 10, 10, c0, c0);
  s.at(9, [](RawInputs& in) { in.reset = true; });
  EXPECT_EQ(decision_steps(run_reference(s, timing200())), std::vector<int>{14});
}

TEST(CycleReferenceTimeline, ResetClearsTheVetoLine) {
  Script s = coincidence(60, 10, 10, c0, c9);
  s.at(20, [](RawInputs& in) { in.reset = true; });
  const auto out = run_reference(s, timing200());
  EXPECT_EQ(veto_steps(out), range(14, 19));
}

TEST(CycleReferenceTimeline, ResetIgnoresTheOtherInputsOfItsStep) {
  // A pulse raw-high only at the reset step is lost.
  Script s(40);
  s.pulse(M1, 10, 1, c0).pulse(M2, 10, 1, c0);
  s.at(10, [](RawInputs& in) { in.reset = true; });
  EXPECT_TRUE(decision_steps(run_reference(s, timing200())).empty());
}

TEST(CycleReferenceTimeline, InputDelayShiftsTheEdge) {
  Script s = coincidence(60, 10, 10, c0, c0);
  s.from(0, [](RawInputs& in) { in.m1_delay = 3; });
  // M1 edge at 15, M2 edge at 12: pair when M1 completes at 16, shown at 17 = 10 + 2 + 3 + W.
  EXPECT_EQ(decision_steps(run_reference(s, timing200())), std::vector<int>{17});
}

TEST(CycleReferenceTimeline, InputDelayDecidesTheCoincidence) {
  // M2 raw 18 steps after M1: edges 12 and 30 pair; one more cycle of M2 delay breaks it, one
  // cycle of M1 delay brings them closer.
  auto decisions = [](unsigned d1, unsigned d2) {
    Script s = coincidence(70, 10, 28, c0, c0);
    s.from(0, [&](RawInputs& in) {
      in.m1_delay = d1;
      in.m2_delay = d2;
    });
    return decision_steps(run_reference(s, timing200()));
  };
  EXPECT_EQ(decisions(0, 0), std::vector<int>{32});
  EXPECT_TRUE(decisions(0, 1).empty());
  EXPECT_EQ(decisions(1, 0), std::vector<int>{32});
  EXPECT_EQ(decisions(15, 15), std::vector<int>{47});
}

TEST(CycleReferenceTimeline, DelayChangeTakesEffectAtTheNextStep) {
  // M1 delay 5 presented from step 11, in force from 12: v[12] = z[7] = 0, v[17] = z[12] = 1:
  // the edge moves to 17.
  auto run = [](int from) {
    Script s = coincidence(60, 10, 10, c0, c0);
    s.from(from, [](RawInputs& in) { in.m1_delay = 5; });
    CycleReference ref(project_tables(), timing200());
    std::vector<topo::DecisionTrace> shown;
    for (const auto& in : s.inputs())
      if (ref.step(in).decision_valid) shown.push_back(*ref.last_decision());
    return shown;
  };
  const auto moved = run(11);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_EQ(moved[0].m1_edge_step, 17);
  EXPECT_EQ(moved[0].m1_source_step, 10);
  EXPECT_EQ(moved[0].m2_edge_step, 12);
  EXPECT_EQ(moved[0].pair_step, 18);
  EXPECT_EQ(moved[0].shown_step, 19);
  // Presented at step 12, the delay is not yet in force there: the edge stays at 12.
  const auto kept = run(12);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].m1_edge_step, 12);
  EXPECT_EQ(kept[0].shown_step, 14);
}

TEST(CycleReferenceTimeline, EmptyPatternIsAccepted) {
  Script s(40);
  s.pulse(M1, 10, 2, c0).l1(M2, 10, 2);
  const auto out = run_reference(s, timing200());
  ASSERT_EQ(decision_steps(out), std::vector<int>{14});
  EXPECT_TRUE(out[14].accept);
  EXPECT_EQ(out[14].decision_m1, c0);
  EXPECT_TRUE(out[14].decision_m2.none());
}

TEST(CycleReferenceTimeline, BypassReservedAndInvalidAzAccept) {
  auto verdict = [](const std::function<void(RawInputs&)>& change) {
    Script s = coincidence(40, 10, 10, c0, c9);
    s.from(0, change);
    const auto out = run_reference(s, timing200());
    EXPECT_TRUE(out[14].decision_valid);
    return out[14].accept;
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

TEST(CycleReferenceTimeline, RingAndAzTablesDifferForANeighbourPair) {
  auto accept_in = [](unsigned mode) {
    Script s = coincidence(40, 10, 10, c0, c3);
    s.from(0, [=](RawInputs& in) { in.mode = mode; });
    return run_reference(s, timing200())[14].accept;
  };
  EXPECT_FALSE(accept_in(0));
  EXPECT_TRUE(accept_in(1));
}

TEST(CycleReferenceTimeline, EachCapturePairsOnce) {
  // M1 edge 12, M2 edge 27 (pair at 28); a second M1 edge at 32 is within C of the M2 edge,
  // but that capture is taken.
  Script s(90);
  s.pulse(M1, 10, 2, c0).pulse(M2, 25, 2, c0).pulse(M1, 30, 2, c9);
  const auto out = run_reference(s, timing200());
  ASSERT_EQ(decision_steps(out), std::vector<int>{29});
  EXPECT_EQ(out[29].decision_m1, c0);
}

TEST(CycleReferenceTimeline, OnlyCompletedCapturesAreCandidates) {
  // M1 edges 12 and 32, M2 edge 30: when M2 completes (31) only the first M1 capture has
  // completed (the second completes at 33), and it is exactly C away: they pair, and the
  // second M1 capture finds nothing.
  Script s(90);
  s.pulse(M1, 10, 2, c9).pulse(M1, 30, 2, c0).pulse(M2, 28, 2, c0);
  CycleReference ref(project_tables(), timing200());
  const auto out = run(ref, s);
  ASSERT_EQ(decision_steps(out), std::vector<int>{32});
  EXPECT_EQ(out[32].decision_m1, c9);
}

TEST(CycleReferenceTimeline, TraceOfTheDecision) {
  Script s = coincidence(40, 10, 11, c0, c0);
  CycleReference ref(project_tables(), timing200());
  for (int n = 0; n <= 15; ++n) ref.step(s.inputs()[static_cast<std::size_t>(n)]);
  ASSERT_TRUE(ref.last_decision());
  const topo::DecisionTrace& d = *ref.last_decision();
  EXPECT_EQ(d.shown_step, 15);
  EXPECT_EQ(d.pair_step, 14);
  EXPECT_EQ(d.m1_edge_step, 12);
  EXPECT_EQ(d.m2_edge_step, 13);
  EXPECT_EQ(d.m1_source_step, 10);
  EXPECT_EQ(d.m2_source_step, 11);
  EXPECT_EQ(ref.steps(), 16);
  ref.step(s.inputs()[16]);
  EXPECT_FALSE(ref.last_decision());
}

int latency_steps(const CycleTiming& timing) {
  Script s = coincidence(80, 10, 10, c0, c0);
  const auto out = run_reference(s, timing);
  const auto shown = decision_steps(out);
  return shown.size() == 1 ? shown[0] - 10 : -1;
}

TEST(CycleReferenceLatency, At100MHz) {
  EXPECT_EQ(latency_steps(CycleTiming::of<topo::Board100>()), 2 + topo::Board100::window_cycles);
  EXPECT_EQ(topo::Board100::window_cycles, 1);
}

TEST(CycleReferenceLatency, At200MHz) { EXPECT_EQ(latency_steps(timing200()), 4); }

TEST(CycleReferenceLatency, At400MHz) {
  EXPECT_EQ(latency_steps(CycleTiming::of<topo::Board400>()), 2 + 4);
  EXPECT_EQ(topo::Board400::window_cycles, 4);
}

TEST(CycleReferenceValidation, RejectsTimingItCannotImplement) {
  CycleTiming t = timing200();
  t.busy_cycles = t.coincidence_cycles + t.window_cycles - 1;
  EXPECT_THROW(CycleReference(project_tables(), t), std::invalid_argument);
  t = timing200();
  t.window_cycles = 0;
  t.decision_latency_cycles = 0;
  EXPECT_THROW(CycleReference(project_tables(), t), std::invalid_argument);
  t = timing200();
  t.veto_hold_cycles = 0;
  EXPECT_THROW(CycleReference(project_tables(), t), std::invalid_argument);
  t = timing200();
  t.max_delay_cycles = 16;
  EXPECT_THROW(CycleReference(project_tables(), t), std::invalid_argument);
  try {
    t = timing200();
    t.busy_cycles = 5;
    CycleReference ref(project_tables(), t);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("busy_cycles"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(CycleReference(project_tables(), timing200()));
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
