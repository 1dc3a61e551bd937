// Plain-SVG pictures of trigger-chain runs: the stereo accidental rate before and after the veto
// against the L1 rates (in the spirit of the paper's Figure 2), and the rejection per Az bin.
#pragma once

#include <string>
#include <vector>

#include "topo/chain.hpp"

namespace topo::chain {

// One run of a sweep over the L1 rates.
struct SweepPoint {
  Estimate l1_m1, l1_m2;  // measured
  Estimate stereo;        // accidental stereo rate before the veto
  Estimate az_tables;     // after the veto, mean over bins
  Estimate ring;
  Estimate formula;       // R1 * R2 * W
};

SweepPoint sweep_point(const ChainResult& r);

// Log-log: x the geometric mean sqrt(R1 * R2) of the L1 rates, y the stereo rates; the paper's
// Table 1 points drawn for comparison.
std::string sweep_svg(const std::vector<SweepPoint>& points);

// Bars: the measured rejection per bin (Az tables) with error bars; ticks: the prediction
// (361 - N) / 361 of topo-tables stats; lines: ring selection measured and (361 - 103) / 361.
std::string bins_svg(const ChainResult& r);

}  // namespace topo::chain
