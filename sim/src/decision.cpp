// The event-level reference decision. Kept deliberately plain: the firmware kernel is tested
// event by event against this function.
#include "topo/decision.hpp"

#include <cmath>
#include <stdexcept>

namespace topo {

Mode parse_mode(const std::string& name) {
  if (name == "az_tables") return Mode::az_tables;
  if (name == "ring") return Mode::ring;
  if (name == "bypass") return Mode::bypass;
  throw std::invalid_argument("unknown mode '" + name + "' (expected az_tables, ring or bypass)");
}

const char* mode_name(Mode mode) {
  switch (mode) {
    case Mode::az_tables: return "az_tables";
    case Mode::ring: return "ring";
    case Mode::bypass: return "bypass";
  }
  return "unknown";
}

namespace {

// True when some MAGIC-I macrocell i of m1 and some MAGIC-II macrocell j of m2 form a pair
// selected by the table.
bool any_pair_selected(const SelectionTable& table, const Pattern& m1, const Pattern& m2) {
  for (int i = 0; i < n_macrocells; ++i) {
    if (m1.test(i) && (table.rows[i] & m2).any()) return true;
  }
  return false;
}

}  // namespace

Verdict decide(const Tables& tables, const Pattern& m1, const Pattern& m2, double az_deg,
               Mode mode) {
  // Fail open: the trigger must never lose an event because of missing information.
  if (mode == Mode::bypass) return Verdict::accept;
  if (m1.none() || m2.none()) return Verdict::accept;
  if (!std::isfinite(az_deg)) return Verdict::accept;

  const SelectionTable* table = &tables.ring;
  if (mode == Mode::az_tables) {
    const int bin = tables.az_bins.bin_of(az_deg);
    // Validated bins cover 0-360, so this only guards against an incomplete Tables object.
    if (bin < 0 || static_cast<std::size_t>(bin) >= tables.az_tables.size()) {
      return Verdict::accept;
    }
    table = &tables.az_tables[bin];
  }
  return any_pair_selected(*table, m1, m2) ? Verdict::accept : Verdict::veto;
}

}  // namespace topo
