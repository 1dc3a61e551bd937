// Helpers shared by the co-simulation tests.
#pragma once

#include "topo/tables.hpp"

namespace topo::tb {

// The project's tables, loaded once per test binary.
inline const Tables& project_tables() {
  static const Tables tables = load_tables(TableFiles::project_defaults());
  return tables;
}

// The pattern of a single macrocell.
inline Pattern one(int m) { return Pattern().set(m); }

}  // namespace topo::tb
