#include "topo/board_io.hpp"

#include <cstdio>
#include <sstream>
#include <utility>

namespace topo {

namespace {

// "0x00005 {0,2}": the raw 19-bit value and the macrocells it names.
std::string describe(const Pattern& p) {
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%05lx", p.to_ulong());
  std::string text = hex;
  text += " {";
  bool first = true;
  for (int i = 0; i < n_macrocells; ++i) {
    if (!p.test(i)) continue;
    if (!first) text += ",";
    text += std::to_string(i);
    first = false;
  }
  return text + "}";
}

}  // namespace

std::string describe(const RawInputs& in) {
  std::ostringstream s;
  for (const auto& [name, lines] : {std::pair{"m1", &in.m1}, std::pair{"m2", &in.m2}}) {
    for (int half = 0; half < 2; ++half) {
      const LineSample& x = lines->sample(half);
      const char* edge = half == 0 ? "rise" : "fall";
      s << name << "." << edge << ".l1 = " << x.l1 << "\n"
        << name << "." << edge << ".mc = " << describe(x.mc) << "\n";
    }
  }
  s << "az_turn    = " << in.az_turn << " (" << az_deg_of_turn(in.az_turn) << " deg)\n"
    << "az_valid   = " << in.az_valid << "\n"
    << "mode       = " << in.mode << "\n"
    << "m1_delay   = " << in.m1_delay << "\n"
    << "m2_delay   = " << in.m2_delay << "\n"
    << "m1_mask    = " << describe(in.m1_mask) << "\n"
    << "m2_mask    = " << describe(in.m2_mask) << "\n"
    << "az_strobe  = " << in.az_strobe << "\n"
    << "az_timeout = " << in.az_timeout_ms << " ms\n"
    << "reset      = " << in.reset << "\n";
  return s.str();
}

std::string describe(const BoardOutputs& out) {
  std::ostringstream s;
  s << "decision_valid = " << out.decision_valid << "\n"
    << "accept         = " << out.accept << "\n"
    << "veto           = " << out.veto << "\n"
    << "decision_m1    = " << describe(out.decision_m1) << "\n"
    << "decision_m2    = " << describe(out.decision_m2) << "\n"
    << "az_stale       = " << out.az_stale << "\n";
  return s.str();
}

}  // namespace topo
