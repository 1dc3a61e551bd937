// A precomputed form of topo::decide() for bulk use (topo-filter, topo-sim): per selection
// table one 19-bit mask per MAGIC-I macrocell, so that a decision is a few ANDs on plain
// integers instead of bitset loops. topo::decide() stays the specification; the tests check
// that this gives the same verdict on random events.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "topo/decision.hpp"
#include "topo/tables.hpp"

namespace topo::chain {

using Mask = std::uint32_t;  // bit i = macrocell i, 19 bits used
inline constexpr Mask all_cells_mask = (Mask{1} << n_macrocells) - 1;

inline Mask mask_of(const Pattern& p) { return static_cast<Mask>(p.to_ulong()); }
inline Pattern pattern_of(Mask m) { return Pattern(m & all_cells_mask); }

// The table index FastDecider::accept() takes for one event.
inline constexpr int bypass_table = -1;  // fail open: bypass, reserved, no valid Az

class FastDecider {
 public:
  explicit FastDecider(const Tables& tables);

  // Table index of a mode and Az: the Az bin for az_tables, ring_table() for ring,
  // bypass_table for bypass or a non-finite Az (as decide() fails open).
  int table_of(Mode mode, double az_deg) const;
  int ring_table() const { return static_cast<int>(rows_.size()) - 1; }
  int n_bins() const { return ring_table(); }

  // Same verdict as decide() for the mode and Az that gave `table`. Masks hold 19 bits.
  bool accept(int table, Mask m1, Mask m2) const {
    if (table < 0 || m1 == 0 || m2 == 0) return true;
    const std::array<Mask, n_macrocells>& rows = rows_[static_cast<std::size_t>(table)];
    for (Mask rest = m1; rest != 0; rest &= rest - 1) {
      if (rows[static_cast<std::size_t>(__builtin_ctz(rest))] & m2) return true;
    }
    return false;
  }
  // The row of `table` for a MAGIC-I macrocell: the MAGIC-II cells accepted with it.
  Mask row(int table, int m1_cell) const {
    return rows_[static_cast<std::size_t>(table)][static_cast<std::size_t>(m1_cell)];
  }

 private:
  std::vector<std::array<Mask, n_macrocells>> rows_;  // Az bins in order, then the ring
  AzBins bins_;
};

}  // namespace topo::chain
