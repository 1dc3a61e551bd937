// The trigger-chain Monte Carlo: both MAGIC telescopes in continuous time over an observation
// time, event by event (a merge of the two telescopes' L1 streams, never a clock loop):
//
//   - accidental (NSB) L1s per telescope: a Poisson process at the given rate, each on a
//     uniformly chosen macrocell, a fraction (paper Sec. 3.3: P2M = 0.4% P1M) on two
//     neighbouring macrocells;
//   - optional gamma-like showers: a TOY, not the MAGIC Monte Carlo (see GammaModel);
//   - the L1 busy (TimingContract::busy_ps): a telescope issues nothing for 100 ns after an L1;
//   - the L3: an M1 and an M2 L1 within TimingContract::coincidence_ps (180 ns window) pair,
//     earliest unpaired first, each L1 once;
//   - the Topo veto of every pair, in both modes and every requested Az bin (the same pairs
//     decided as if the telescopes pointed into each bin in turn).
//
// Memory stays bounded however long the run: the streams are generated as they are consumed.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "topo/fast_decision.hpp"
#include "topo/tables.hpp"
#include "topo/timing_contract.hpp"
#include "topo/trigger_signals.hpp"

namespace topo::chain {

// The paper's Table 1 L1 rates (nominal and reduced discriminator thresholds).
struct PaperRates {
  static constexpr double nominal_m1_hz = 25e3;
  static constexpr double nominal_m2_hz = 39e3;
  static constexpr double reduced_m1_hz = 78e3;
  static constexpr double reduced_m2_hz = 125e3;
};

// How the toy showers choose MAGIC-II's macrocell (MAGIC-I's is uniform over the camera).
// Both telescopes trigger within TriggerSignals::gamma_max_dt_ps of each other.
//   ring:  MAGIC-II on the same macrocell with probability same_fraction, otherwise on a
//          uniformly chosen neighbour (the paper's Sec. 2.2 picture, 1 ring at most).
//   table: MAGIC-II drawn uniformly from MAGIC-I's row of the Az table of the bin being
//          simulated, except a fraction off_table_fraction drawn from the same-or-neighbour
//          cells that the row does NOT select. So the Az-table efficiency is 1 -
//          off_table_fraction by construction: the toy only checks the chain, it says nothing
//          about real showers.
enum class GammaKind { ring, table };
GammaKind parse_gamma_kind(const std::string& name);  // throws std::invalid_argument
const char* gamma_kind_name(GammaKind kind);

struct GammaModel {
  GammaKind kind = GammaKind::table;
  double same_fraction = 0.4;         // ring model
  double off_table_fraction = 0.01;   // table model
};

struct ChainConfig {
  double l1_rate_m1_hz = TriggerSignals::l1_rate_m1_hz;  // accidental candidates, before busy
  double l1_rate_m2_hz = TriggerSignals::l1_rate_m2_hz;
  double duration_s = 1.0;
  double gamma_rate_hz = 0.0;  // toy showers; 0 = none
  GammaModel gamma;
  double two_macrocell_fraction = TriggerSignals::two_macrocell_fraction;
  std::vector<int> bins;  // Az bins to decide in; empty = all
  std::uint64_t seed = 1;
  // Called after every progress_interval_s of simulated time with (done, total) seconds.
  std::function<void(double, double)> progress;
  double progress_interval_s = 1.0;
};

// A value with its statistical error (NaN value when there is nothing to estimate).
struct Estimate {
  double value = 0;
  double error = 0;
};

// Counts of one mode in one bin.
struct ModeCounts {
  std::int64_t accidental_accepted = 0;
  std::int64_t gamma_accepted = 0;
};

// Over the bins: per pair c = the number of bins that accept it; these sums give the mean
// over bins and its error (the bins share the pairs, so they are not independent samples).
struct BinSums {
  std::int64_t accidental_c = 0, accidental_c2 = 0;
  std::int64_t gamma_c = 0, gamma_c2 = 0;
};

struct BinResult {
  int bin = 0;
  std::string label;  // "19-49"
  int combinations = 0;
  ModeCounts az_tables;
  ModeCounts ring;
  // Expected rejection of accidental pairs for the pattern distribution simulated (single and
  // two-macrocell accidentals), computed exactly from the tables.
  double predicted_rejection_az = 0;
  double predicted_rejection_ring = 0;
};

struct ChainResult {
  ChainConfig config;
  std::int64_t l1_m1 = 0;  // issued L1s (after the busy), accidental and gamma
  std::int64_t l1_m2 = 0;
  std::int64_t showers = 0;          // toy showers generated
  std::int64_t accidental_pairs = 0; // L3s that are not both L1s of one shower
  std::int64_t gamma_pairs = 0;      // L3s of the two L1s of one shower
  std::vector<BinResult> bins;
  int ring_combinations = 0;
  BinSums az_tables_sums;
  BinSums ring_sums;
  double wall_seconds = 0;

  Estimate l1_rate(TelescopeId t) const;
  Estimate stereo_rate() const;  // accidental L3s per second
  // R1 * R2 * W from the measured L1 rates, W the full window 2 * coincidence_ps.
  Estimate stereo_rate_formula() const;
  // bin_index: index into bins, or -1 for the mean over the bins.
  Estimate rate_after_veto(Mode mode, int bin_index = -1) const;
  Estimate rejection(Mode mode, int bin_index = -1) const;
  Estimate gamma_efficiency(Mode mode, int bin_index = -1) const;
  double predicted_rejection(Mode mode, int bin_index = -1) const;

  nlohmann::json to_json() const;
};

// Runs the simulation; throws std::invalid_argument for nonsensical figures (rates < 0,
// duration <= 0, fractions outside [0, 1], unknown bins).
ChainResult run_chain(const Tables& tables, const ChainConfig& config);

// Probability that an accidental pair is accepted by `table` (FastDecider index) when each
// telescope fires one uniform macrocell, or with probability two_macrocell_fraction that cell
// and a uniformly chosen neighbour. With fraction 0 it is N / 361.
double predicted_acceptance(const FastDecider& decider, int table, const Geometry& geometry,
                            double two_macrocell_fraction);

// a / b with the errors propagated (relative errors in quadrature).
Estimate ratio(const Estimate& a, const Estimate& b);

// The simulation's L3 rule on given L1 times (ps, each telescope's ascending and at least
// TimingContract::busy_ps apart, as the L1 busy leaves them; all >= 0): the pairs formed, as
// (MAGIC-I time, MAGIC-II time), in the order they form. Throws std::invalid_argument for
// times closer than the busy. For comparing the rule with the prescaler model's.
std::vector<std::pair<double, double>> l3_pairs(const std::vector<double>& m1_ps,
                                                const std::vector<double>& m2_ps);

}  // namespace topo::chain
