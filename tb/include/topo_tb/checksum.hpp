// FNV-1a (64 bits) over a run's per-step values: a fingerprint of every output of every cycle,
// so that a restructuring of the code can show that a co-simulation's results did not change.
#pragma once

#include <cstdint>
#include <string>

#include "topo/board_io.hpp"

namespace topo {

class Fnv1a64 {
 public:
  static constexpr std::uint64_t offset_basis = 0xcbf29ce484222325ull;
  static constexpr std::uint64_t prime = 0x100000001b3ull;

  // Adds the `bytes` low bytes of `value`, lowest first.
  void add(std::uint64_t value, int bytes = 8) {
    for (int i = 0; i < bytes; ++i) {
      hash_ ^= (value >> (8 * i)) & 0xffu;
      hash_ *= prime;
    }
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = offset_basis;
};

// Every output of one step, packed: the multi-bit outputs first, then the one-bit ones, each
// group in port order (topo/board_interface.def): decision_m1 in bits 0-18, decision_m2 in
// 19-37, then decision_valid, accept, veto and az_stale. (The order of the checksums recorded
// before the list existed.)
inline std::uint64_t packed(const BoardOutputs& out) {
  std::uint64_t word = 0;
  int pos = 0;
#define TOPO_OUTPUT(port, type, width, format, doc) \
  if ((width) > 1) {                                 \
    word |= port_value(out.port) << pos;             \
    pos += (width);                                  \
  }
#include "topo/board_interface.def"
#define TOPO_OUTPUT(port, type, width, format, doc) \
  if ((width) == 1) {                                \
    word |= port_value(out.port) << pos;             \
    pos += (width);                                  \
  }
#include "topo/board_interface.def"
  return word;
}

// The core's inputs, counted from the list: add_inputs() below names each of them.
constexpr int n_input_ports() {
  int n = 0;
#define TOPO_LINES(tel, kind, width, doc) ++n;
#define TOPO_CONTROL(port, field, type, width, format, doc) ++n;
#define TOPO_PULSE TOPO_CONTROL
#include "topo/board_interface.def"
  return n;
}

// Every field of one step's inputs. Written out, not expanded from the list: its byte layout
// is that of the checksums recorded so far, which must stay comparable. A new input port
// fails the assertion until it is added here (at the end).
static_assert(n_input_ports() == 13, "add the new input to add_inputs()");
inline void add_inputs(Fnv1a64& h, const RawInputs& in) {
  for (const TelescopeLines* t : {&in.m1, &in.m2}) {
    h.add(packed_l1(*t), 1);
    h.add(packed_mc(*t), 5);
  }
  h.add(in.az_turn, 2);
  h.add(std::uint64_t{in.az_valid} | std::uint64_t{in.az_strobe} << 1 |
            std::uint64_t{in.reset} << 2 | std::uint64_t{in.mode} << 3,
        1);
  h.add(in.m1_delay | in.m2_delay << 8, 2);
  h.add(in.m1_mask.to_ullong() | in.m2_mask.to_ullong() << n_macrocells, 5);
  h.add(in.az_timeout_ms, 2);
}

// "0x" and 16 hex digits.
inline std::string hex64(std::uint64_t v) {
  static const char digits[] = "0123456789abcdef";
  std::string text = "0x";
  for (int shift = 60; shift >= 0; shift -= 4) text += digits[(v >> shift) & 0xf];
  return text;
}

}  // namespace topo
