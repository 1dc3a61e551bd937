// The fast decision path (per-bin 19-bit row masks) must give topo::decide()'s verdict.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "topo/fast_decision.hpp"

namespace {

using namespace topo::chain;

const topo::Tables& tables() {
  static const topo::Tables t = topo::load_tables(topo::TableFiles::project_defaults());
  return t;
}

// Mostly one or two cells, sometimes empty or many: the cases decide() distinguishes.
Mask random_mask(std::mt19937_64& rng) {
  const int kind = std::uniform_int_distribution<int>(0, 9)(rng);
  if (kind == 0) return 0;
  if (kind == 1) return static_cast<Mask>(rng()) & all_cells_mask;
  Mask m = Mask{1} << std::uniform_int_distribution<int>(0, topo::n_macrocells - 1)(rng);
  if (kind == 2) m |= Mask{1} << std::uniform_int_distribution<int>(0, topo::n_macrocells - 1)(rng);
  return m;
}

TEST(FastDecider, EqualsDecideOnRandomEvents) {
  const FastDecider fast(tables());
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> az(-90, 450);
  const topo::Mode modes[] = {topo::Mode::az_tables, topo::Mode::ring, topo::Mode::bypass};
  int vetoes = 0;
  for (int i = 0; i < 200000; ++i) {
    const Mask m1 = random_mask(rng), m2 = random_mask(rng);
    const double a = i % 1000 == 0 ? std::numeric_limits<double>::quiet_NaN() : az(rng);
    const topo::Mode mode = modes[i % 3];
    const bool expected =
        topo::decide(tables(), pattern_of(m1), pattern_of(m2), a, mode) == topo::Verdict::accept;
    ASSERT_EQ(fast.accept(fast.table_of(mode, a), m1, m2), expected)
        << "m1 " << m1 << " m2 " << m2 << " az " << a << " mode " << topo::mode_name(mode);
    vetoes += !expected;
  }
  EXPECT_GT(vetoes, 10000);  // the comparison covered both verdicts
}

TEST(FastDecider, EveryPairOfEveryTable) {
  const FastDecider fast(tables());
  for (int b = 0; b <= fast.n_bins(); ++b) {
    const topo::SelectionTable& t =
        b == fast.ring_table() ? tables().ring : tables().az_tables[static_cast<std::size_t>(b)];
    for (int i = 0; i < topo::n_macrocells; ++i)
      for (int j = 0; j < topo::n_macrocells; ++j)
        ASSERT_EQ(fast.accept(b, Mask{1} << i, Mask{1} << j), t.selected(i, j))
            << "table " << b << " (" << i << ", " << j << ")";
  }
}

TEST(FastDecider, FailsOpen) {
  const FastDecider fast(tables());
  EXPECT_EQ(fast.table_of(topo::Mode::bypass, 10), bypass_table);
  EXPECT_EQ(fast.table_of(topo::Mode::ring, std::nan("")), bypass_table);
  EXPECT_TRUE(fast.accept(bypass_table, 1, 1u << 18));
  EXPECT_TRUE(fast.accept(0, 0, 1));
  EXPECT_TRUE(fast.accept(0, 1, 0));
  EXPECT_EQ(fast.table_of(topo::Mode::az_tables, 400), tables().az_bins.bin_of(40));
}

}  // namespace
