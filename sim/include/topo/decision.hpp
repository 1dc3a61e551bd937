// The event-level reference decision: the specification that the firmware is held to.
#pragma once

#include <string>

#include "topo/tables.hpp"

namespace topo {

enum class Mode {
  az_tables,  // the Az-dependent selection tables (default)
  ring,       // same or neighbouring macrocell, independent of Az
  bypass,     // never veto
};

// "az_tables", "ring", "bypass"; throws std::invalid_argument on anything else.
Mode parse_mode(const std::string& name);
const char* mode_name(Mode mode);

enum class Verdict { accept, veto };

// Accept when any pair (i in m1, j in m2) is selected by the table of the mode (for az_tables,
// the table of the Az bin of az_deg, which wraps modulo 360). Fails open, i.e. accepts, when
// either pattern is empty, when az_deg is not finite, or in bypass mode.
Verdict decide(const Tables& tables, const Pattern& m1, const Pattern& m2, double az_deg,
               Mode mode);

}  // namespace topo
