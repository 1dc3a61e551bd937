// The trigger-chain simulation's exponential draws (sim/chain/include/topo/chain_rng.hpp): the ziggurat must
// give exactly the exponential distribution, since every L1 gap is one of its draws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "topo/chain_rng.hpp"

namespace {

using topo::chain::ExponentialZiggurat;
using topo::chain::Rng;

std::vector<double> draws(int n, std::uint64_t stream) {
  const ExponentialZiggurat& exponential = ExponentialZiggurat::shared();
  Rng rng(1, stream);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (double& v : x) v = exponential(rng);
  return x;
}

// The layers built down from r close at x = 0: the top layer has the area of the others.
TEST(Ziggurat, LayersHaveEqualAreas) {
  const ExponentialZiggurat& z = ExponentialZiggurat::shared();
  const double v = ExponentialZiggurat::area();
  const double top = z.edge(1) * (1 - std::exp(-z.edge(1)));
  EXPECT_NEAR(top / v, 1.0, 1e-11);
  for (int i = 2; i < ExponentialZiggurat::layers; ++i) {
    const double layer = z.edge(i) * (std::exp(-z.edge(i - 1)) - std::exp(-z.edge(i)));
    ASSERT_NEAR(layer / v, 1.0, 1e-11) << "layer " << i;
  }
}

// The wedge test's chord and tangent shortcuts decide as e^-x does, over every layer.
TEST(Ziggurat, WedgeShortcutsAgreeWithTheExactTest) {
  const ExponentialZiggurat& z = ExponentialZiggurat::shared();
  Rng rng(2, 7);
  long disagreements = 0;
  for (int n = 0; n < 2000000; ++n) {
    const std::size_t i = 1 + static_cast<std::size_t>(rng.below(ExponentialZiggurat::layers - 1));
    const double left = i == 1 ? 0 : z.edge(static_cast<int>(i) - 1), right = z.edge(static_cast<int>(i));
    const double x = left + rng.uniform() * (right - left);
    const double h = rng.uniform();
    const double bottom = std::exp(-right), top = std::exp(-left);
    const bool exact = bottom + h * (top - bottom) < std::exp(-x);
    disagreements += exact != z.in_wedge(i, x, h);
  }
  EXPECT_EQ(disagreements, 0);
}

// Kolmogorov-Smirnov distance of a million draws from 1 - e^-x: 1.95 / sqrt(n) is the 0.1%
// critical value, and a single wrong layer of 256 would shift the CDF by ~1e-3 or more.
TEST(Ziggurat, DistributionIsExponential) {
  std::vector<double> x = draws(1000000, 3);
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double d = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double cdf = 1 - std::exp(-x[k]);
    d = std::max({d, std::abs(cdf - static_cast<double>(k) / n),
                  std::abs(cdf - static_cast<double>(k + 1) / n)});
  }
  EXPECT_LT(d, 1.95 / std::sqrt(n));
  double sum = 0, sum2 = 0;
  for (double v : x) {
    sum += v;
    sum2 += v * v;
  }
  EXPECT_NEAR(sum / n, 1.0, 4e-3);          // mean 1, standard error 1e-3
  EXPECT_NEAR(sum2 / n, 2.0, 4 * 4.5e-3);   // E[x^2] = 2, standard error sqrt(20 / n)
  EXPECT_GE(x.front(), 0.0);
}

// The tail beyond r = 7.697 (drawn as r + Exp(1)) has its weight e^-r and an exponential
// shape: P(x > r + 1 | x > r) = 1/e.
TEST(Ziggurat, TailBeyondTheBaseLayer) {
  const std::vector<double> x = draws(20000000, 4);
  const double r = ExponentialZiggurat::tail_start;
  double beyond = 0, beyond_1 = 0;
  for (double v : x) {
    beyond += v > r;
    beyond_1 += v > r + 1;
  }
  const double expected = static_cast<double>(x.size()) * std::exp(-r);  // ~9100
  EXPECT_NEAR(beyond, expected, 4 * std::sqrt(expected));
  const double p = std::exp(-1.0);
  EXPECT_NEAR(beyond_1 / beyond, p, 4 * std::sqrt(p * (1 - p) / beyond));
}

}  // namespace
