// The paper's numbers from the trigger-chain Monte Carlo. Tolerances are statistical: each
// figure must lie within 4 standard errors (computed from the run's own counts) of its
// prediction; the runs are short, so the errors are a few percent.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "topo/chain.hpp"
#include "topo/chain_rng.hpp"

namespace {

using namespace topo::chain;
using topo::Mode;

constexpr double sigmas = 4.0;

const topo::Tables& tables() {
  static const topo::Tables t = topo::load_tables(topo::TableFiles::project_defaults());
  return t;
}

ChainConfig rates(double m1, double m2, double duration_s, std::uint64_t seed = 1) {
  ChainConfig c;
  c.l1_rate_m1_hz = m1;
  c.l1_rate_m2_hz = m2;
  c.duration_s = duration_s;
  c.seed = seed;
  return c;
}

// |measured - expected| within `sigmas` of the combined error.
::testing::AssertionResult within(const Estimate& m, double expected, double expected_err = 0) {
  const double err = std::hypot(m.error, expected_err);
  if (std::abs(m.value - expected) <= sigmas * err) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << m.value << " ± " << m.error << " is not within "
                                       << sigmas << " sigma of " << expected;
}

// Table 1, nominal thresholds: 25 / 39 kHz give 0.18 ± 0.04 kHz.
TEST(Table1, NominalThresholdsStereoRate) {
  const ChainResult r = run_chain(tables(), rates(PaperRates::nominal_m1_hz,
                                                  PaperRates::nominal_m2_hz, 20));
  const Estimate s = r.stereo_rate();
  std::cout << "nominal: stereo " << s.value << " ± " << s.error << " Hz, R1 R2 W "
            << r.stereo_rate_formula().value << " Hz\n";
  EXPECT_TRUE(within(s, r.stereo_rate_formula().value, r.stereo_rate_formula().error));
  EXPECT_NEAR(s.value, 180.0, 40.0);  // the paper's value and uncertainty
  EXPECT_LT(s.error, 0.05 * s.value) << "run too short to test anything";
}

// Table 1, reduced thresholds: 78 / 125 kHz give 1.8 ± 0.2 kHz.
TEST(Table1, ReducedThresholdsStereoRate) {
  const ChainResult r = run_chain(tables(), rates(PaperRates::reduced_m1_hz,
                                                  PaperRates::reduced_m2_hz, 2));
  const Estimate s = r.stereo_rate();
  std::cout << "reduced: stereo " << s.value << " ± " << s.error << " Hz, R1 R2 W "
            << r.stereo_rate_formula().value << " Hz\n";
  EXPECT_TRUE(within(s, r.stereo_rate_formula().value, r.stereo_rate_formula().error));
  EXPECT_NEAR(s.value, 1800.0, 200.0);
}

// The L1 busy removes the candidates within 100 ns of an issued L1: the issued rate is
// R / (1 + R * busy) for a Poisson input.
TEST(Chain, L1BusyReducesTheIssuedRate) {
  const ChainResult r = run_chain(tables(), rates(125e3, 125e3, 1));
  const double busy_s = static_cast<double>(topo::TimingContract::busy_ps) * 1e-12;
  const double expected = 125e3 / (1 + 125e3 * busy_s);
  EXPECT_TRUE(within(r.l1_rate(topo::TelescopeId::m1), expected));
  EXPECT_TRUE(within(r.l1_rate(topo::TelescopeId::m2), expected));
  EXPECT_LT(r.l1_rate(topo::TelescopeId::m1).value + 4 * r.l1_rate(topo::TelescopeId::m1).error,
            125e3);
}

// The busy with shower L1s merged in (they restart the dead time, after which the accidental
// stream is drawn afresh): the candidates are then a Poisson process at the sum of the rates,
// and the issued rate is again R / (1 + R * busy). At these rates ~5% of the candidates fall
// into the busy, so a wrong restart would show.
TEST(Chain, L1BusyWithShowersMergedIn) {
  ChainConfig c = rates(300e3, 300e3, 1, 12);
  c.gamma_rate_hz = 200e3;
  c.gamma.kind = GammaKind::ring;
  const ChainResult r = run_chain(tables(), c);
  const double busy_s = static_cast<double>(topo::TimingContract::busy_ps) * 1e-12;
  const double candidates = 300e3 + 200e3;
  const double expected = candidates / (1 + candidates * busy_s);
  EXPECT_TRUE(within(r.l1_rate(topo::TelescopeId::m1), expected));
  EXPECT_TRUE(within(r.l1_rate(topo::TelescopeId::m2), expected));
  EXPECT_FALSE(within(r.l1_rate(topo::TelescopeId::m1), candidates));
}

// Far above the paper's rates (a fifth of the time in the busy), where the pairing logic and
// the candidate search are stressed hardest: every L1 has several of the other telescope's in
// reach. The stereo rate of two independent stationary streams of issued L1s is R1 R2 W as
// long as pairs are rare against L1s; here they are not, so only the rejection is checked,
// which the pairing must not bias.
TEST(Rejection, UnbiasedAtVeryHighRates) {
  const ChainResult r = run_chain(tables(), rates(2e6, 3e6, 0.2, 13));
  EXPECT_GT(r.accidental_pairs, 100000);
  EXPECT_TRUE(within(r.rejection(Mode::ring), r.predicted_rejection(Mode::ring)));
  EXPECT_TRUE(within(r.rejection(Mode::az_tables), r.predicted_rejection(Mode::az_tables)));
}

ChainConfig rejection_run(double two_cell_fraction) {
  ChainConfig c = rates(400e3, 400e3, 0.5, 7);  // high rates: many pairs in a short run
  c.two_macrocell_fraction = two_cell_fraction;
  return c;
}

// Single-macrocell accidentals are uniform over the 361 combinations: rejection (361 - N)/361,
// N = 103 for the ring selection.
TEST(Rejection, RingSelectionSingleCells) {
  const ChainResult r = run_chain(tables(), rejection_run(0));
  const double naive = (361.0 - tables().ring.combinations()) / 361.0;
  EXPECT_EQ(tables().ring.combinations(), 103);
  EXPECT_DOUBLE_EQ(r.predicted_rejection(Mode::ring), naive);
  EXPECT_TRUE(within(r.rejection(Mode::ring), naive));
  EXPECT_NEAR(r.rejection(Mode::ring).value, 0.715, 0.01);
}

TEST(Rejection, AzTablesPerBinSingleCells) {
  const ChainResult r = run_chain(tables(), rejection_run(0));
  ASSERT_EQ(r.bins.size(), tables().az_tables.size());
  double mean = 0;
  for (std::size_t i = 0; i < r.bins.size(); ++i) {
    const double naive = (361.0 - r.bins[i].combinations) / 361.0;
    mean += naive / static_cast<double>(r.bins.size());
    EXPECT_DOUBLE_EQ(r.bins[i].predicted_rejection_az, naive);
    EXPECT_TRUE(within(r.rejection(Mode::az_tables, static_cast<int>(i)), naive))
        << "bin " << r.bins[i].label;
  }
  EXPECT_TRUE(within(r.rejection(Mode::az_tables), mean));
  EXPECT_NEAR(r.rejection(Mode::az_tables).value, 0.855, 0.01);
}

// With the paper's 0.4% two-macrocell accidentals the rejection drops slightly (a second
// cell can only add selected pairs); the exact prediction accounts for it and the simulation
// must agree with it, not with (361 - N) / 361.
TEST(Rejection, TwoMacrocellAccidentalsShiftThePrediction) {
  const ChainResult r = run_chain(tables(), rejection_run(topo::TriggerSignals::two_macrocell_fraction));
  for (std::size_t i = 0; i < r.bins.size(); ++i) {
    const double naive = (361.0 - r.bins[i].combinations) / 361.0;
    EXPECT_LT(r.bins[i].predicted_rejection_az, naive);
    EXPECT_GT(r.bins[i].predicted_rejection_az, naive - 0.01);
    EXPECT_TRUE(within(r.rejection(Mode::az_tables, static_cast<int>(i)),
                       r.bins[i].predicted_rejection_az));
  }
  EXPECT_TRUE(within(r.rejection(Mode::ring), r.predicted_rejection(Mode::ring)));
}

// A larger two-cell fraction must show a measurably lower rejection: the test above could
// not tell the two predictions apart otherwise.
TEST(Rejection, PredictionFollowsTheTwoCellFraction) {
  const ChainResult r = run_chain(tables(), rejection_run(0.5));
  const double naive = (361.0 - tables().ring.combinations()) / 361.0;
  EXPECT_FALSE(within(r.rejection(Mode::ring), naive));
  EXPECT_TRUE(within(r.rejection(Mode::ring), r.predicted_rejection(Mode::ring)));
}

// The paper's case for lower thresholds: the accidental rate at reduced thresholds after the
// veto, against the nominal rate without it. The ratio must be what the two runs' figures
// give, and agree with the prediction R1 R2 W (1 - rejection) / (R1' R2' W).
TEST(Rejection, ReducedWithVetoAgainstNominalWithout) {
  const ChainResult reduced = run_chain(tables(), rates(PaperRates::reduced_m1_hz,
                                                        PaperRates::reduced_m2_hz, 4, 3));
  const ChainResult nominal = run_chain(tables(), rates(PaperRates::nominal_m1_hz,
                                                        PaperRates::nominal_m2_hz, 40, 4));
  for (Mode m : {Mode::az_tables, Mode::ring}) {
    const Estimate after = reduced.rate_after_veto(m);
    const Estimate q = ratio(after, nominal.stereo_rate());
    std::cout << topo::mode_name(m) << ": reduced thresholds after the veto " << after.value
              << " Hz / nominal without " << nominal.stereo_rate().value << " Hz = " << q.value
              << " ± " << q.error << "\n";
    EXPECT_DOUBLE_EQ(q.value, after.value / nominal.stereo_rate().value);
    const double predicted = reduced.stereo_rate_formula().value *
                             (1 - reduced.predicted_rejection(m)) /
                             nominal.stereo_rate_formula().value;
    EXPECT_TRUE(within(q, predicted));
  }
}

// Toy showers, table model: MAGIC-II off the table for a fraction f of them, so the Az-table
// efficiency is 1 - f (showers that pair with an accidental L1 instead are not counted).
TEST(Gamma, TableModelEfficiency) {
  ChainConfig c = rates(78e3, 125e3, 2, 5);
  c.gamma_rate_hz = 5e3;
  c.gamma.off_table_fraction = 0.05;
  const ChainResult r = run_chain(tables(), c);
  EXPECT_GT(r.gamma_pairs, 0.95 * static_cast<double>(r.showers));
  EXPECT_TRUE(within(r.gamma_efficiency(Mode::az_tables), 0.95));
  EXPECT_DOUBLE_EQ(r.gamma_efficiency(Mode::ring).value, 1.0);  // off-table cells are in reach
}

// Ring model: every shower is on the same or a neighbouring cell, the ring selection keeps all.
TEST(Gamma, RingModelKeptByTheRingSelection) {
  ChainConfig c = rates(0, 0, 1, 6);
  c.gamma_rate_hz = 20e3;
  c.gamma.kind = GammaKind::ring;
  const ChainResult r = run_chain(tables(), c);
  EXPECT_EQ(r.accidental_pairs, 0);
  EXPECT_GT(r.gamma_pairs, 15000);
  EXPECT_DOUBLE_EQ(r.gamma_efficiency(Mode::ring).value, 1.0);
  EXPECT_LT(r.gamma_efficiency(Mode::az_tables).value, 1.0);  // the tables drop some neighbours
}

TEST(Chain, DeterministicForASeed) {
  const ChainResult a = run_chain(tables(), rates(78e3, 125e3, 0.2, 9));
  const ChainResult b = run_chain(tables(), rates(78e3, 125e3, 0.2, 9));
  const ChainResult c = run_chain(tables(), rates(78e3, 125e3, 0.2, 10));
  EXPECT_EQ(a.to_json()["bins"].dump(), b.to_json()["bins"].dump());  // NaN != NaN as json
  EXPECT_EQ(a.accidental_pairs, b.accidental_pairs);
  EXPECT_NE(a.l1_m1, c.l1_m1);
}

TEST(Chain, OneBinOnly) {
  ChainConfig c = rates(78e3, 125e3, 0.2);
  c.bins = {3};
  const ChainResult r = run_chain(tables(), c);
  ASSERT_EQ(r.bins.size(), 1u);
  EXPECT_EQ(r.bins[0].bin, 3);
  EXPECT_DOUBLE_EQ(r.rejection(Mode::az_tables).value, r.rejection(Mode::az_tables, 0).value);
}

TEST(Chain, RejectsNonsense) {
  EXPECT_THROW(run_chain(tables(), rates(-1, 1, 1)), std::invalid_argument);
  EXPECT_THROW(run_chain(tables(), rates(1, 1, 0)), std::invalid_argument);
  ChainConfig c = rates(1, 1, 1);
  c.bins = {12};
  EXPECT_THROW(run_chain(tables(), c), std::invalid_argument);
  c = rates(1, 1, 1);
  c.gamma.off_table_fraction = 1.5;
  EXPECT_THROW(run_chain(tables(), c), std::invalid_argument);
}

TEST(Chain, JsonCarriesTheNamesScriptsUse) {
  const nlohmann::json j = run_chain(tables(), rates(78e3, 125e3, 0.1)).to_json();
  for (const char* k : {"duration_s", "l1_rate_m1_hz", "l1_rate_m2_hz", "stereo_rate_hz",
                        "stereo_rate_err_hz"})
    EXPECT_TRUE(j.contains(k)) << k;
  for (const char* mode : {"az_tables", "ring"})
    for (const char* k : {"rate_after_veto_hz", "rate_after_veto_err_hz", "rejection",
                          "rejection_err", "gamma_efficiency"})
      EXPECT_TRUE(j[mode].contains(k)) << mode << "." << k;
}

}  // namespace

// The simulation's table-based logarithm (topo/chain_rng.hpp) against std::log, over the whole
// range of the uniform draws it is used on.

namespace {

TEST(FastLog, MatchesStdLog) {
  const topo::chain::FastLog fast_log;
  topo::chain::Rng rng(1, 99);
  double worst = 0;
  for (int i = 0; i < 1000000; ++i) {
    const double u = i < 64 ? std::ldexp(1.0, -i) : rng.uniform_open0();
    worst = std::max(worst, std::abs(fast_log(u) - std::log(u)));
  }
  EXPECT_LT(worst, 1e-13);
  // The exponential draws have the right mean (1, standard error 1e-3).
  double sum = 0;
  for (int i = 0; i < 1000000; ++i) sum += rng.exponential(1.0);
  EXPECT_NEAR(sum / 1e6, 1.0, 4e-3);
}

}  // namespace
