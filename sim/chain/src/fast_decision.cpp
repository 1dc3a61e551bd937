#include "topo/fast_decision.hpp"

#include <cmath>

namespace topo::chain {

namespace {

std::array<Mask, n_macrocells> rows_of(const SelectionTable& table) {
  std::array<Mask, n_macrocells> rows{};
  for (int i = 0; i < n_macrocells; ++i) rows[static_cast<std::size_t>(i)] = mask_of(table.rows[i]);
  return rows;
}

}  // namespace

FastDecider::FastDecider(const Tables& tables) {
  for (const SelectionTable& t : tables.az_tables) rows_.push_back(rows_of(t));
  rows_.push_back(rows_of(tables.ring));
  bins_ = tables.az_bins;
}

int FastDecider::table_of(Mode mode, double az_deg) const {
  // The order of decide(): bypass and a missing Az fail open in every mode.
  if (mode == Mode::bypass || !std::isfinite(az_deg)) return bypass_table;
  if (mode == Mode::ring) return ring_table();
  const int bin = bins_.bin_of(az_deg);
  return bin < 0 || bin >= n_bins() ? bypass_table : bin;
}

}  // namespace topo::chain
