// The veto board's inputs and outputs at one clock step, as every model of the board sees them:
// the golden cycle reference, the native kernel and the Verilated RTL. See sim/TIMING.md. The
// records are expanded from the one list of the core's ports, topo/board_interface.def.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "topo/board_interface.hpp"
#include "topo/tables.hpp"
#include "topo/timing_contract.hpp"

namespace topo {

static_assert(BoardPortBits::mc == n_macrocells, "a mask or pattern port: one bit a macrocell");

// The levels of one telescope's trigger lines at one sampling instant.
struct LineSample {
  bool l1 = false;  // L1 trigger line
  Pattern mc;       // the 19 macrocell lines

  bool operator==(const LineSample& o) const { return l1 == o.l1 && mc == o.mc; }
};

// One telescope's trigger lines as the core receives them at a step: the two samples that the
// board's DDR input registers took in the clock cycle before (sim/TIMING.md, "Inputs").
struct TelescopeLines {
  LineSample rise;  // at the rising clock edge that began the cycle
  LineSample fall;  // half a period later, at the falling edge

  // Sample 0 (rise) or 1 (fall), in time order.
  const LineSample& sample(int half) const { return half == 0 ? rise : fall; }
  LineSample& sample(int half) { return half == 0 ? rise : fall; }
  // Lines that hold the same levels through the cycle.
  static TelescopeLines held(bool l1, const Pattern& mc = {}) {
    return {{l1, mc}, {l1, mc}};
  }
};

// The core's packed trigger inputs (kernel/ports.hpp, TelescopeInputs): l1 as {fall, rise}, mc as
// {fall[18:0], rise[18:0]}.
inline unsigned packed_l1(const TelescopeLines& t) {
  return (t.fall.l1 ? 2u : 0u) | (t.rise.l1 ? 1u : 0u);
}
inline std::uint64_t packed_mc(const TelescopeLines& t) {
  return (std::uint64_t{t.fall.mc.to_ulong()} << n_macrocells) | t.rise.mc.to_ulong();
}

// Everything the board is given at one step. The fields are the core's ports, from their one
// list (topo/board_interface.def), in port order; the reset comes last.
struct RawInputs {
#define TOPO_LINES(tel, kind, width, doc) TOPO_LINES_MEMBER_##kind(tel, doc)
#define TOPO_LINES_MEMBER_l1(tel, doc) TelescopeLines tel;  // the trigger lines of `tel`
#define TOPO_LINES_MEMBER_mc(tel, doc)                     // part of the TelescopeLines above
#define TOPO_CONTROL(port, field, type, width, format, doc) type field{};
#define TOPO_PULSE(port, field, type, width, format, doc) type field{};
#include "topo/board_interface.def"
#undef TOPO_LINES_MEMBER_l1
#undef TOPO_LINES_MEMBER_mc
  bool reset = false;  // synchronous reset
};

// Everything the board shows after one step (all registered).
struct BoardOutputs {
#define TOPO_OUTPUT(port, type, width, format, doc) type port{};
#include "topo/board_interface.def"

  // Every output the same (board_io.cpp: a function of sim/, not an expansion of the port list
  // in each caller, so that its branches are sim/'s wherever it is called).
  bool operator==(const BoardOutputs& o) const;
  bool operator!=(const BoardOutputs& o) const { return !(*this == o); }
};

// The names of the outputs that differ, in port order.
std::vector<std::string> differing_outputs(const BoardOutputs& a, const BoardOutputs& b);

// A field's value as its core port takes it, and back.
inline std::uint64_t port_value(bool v) { return v ? 1u : 0u; }
inline std::uint64_t port_value(unsigned v) { return v; }
inline std::uint64_t port_value(std::uint16_t v) { return v; }
inline std::uint64_t port_value(const Pattern& p) { return p.to_ullong(); }
template <class T>
T from_port(std::uint64_t v);
template <>
inline bool from_port<bool>(std::uint64_t v) { return v != 0; }
template <>
inline unsigned from_port<unsigned>(std::uint64_t v) { return static_cast<unsigned>(v); }
template <>
inline std::uint16_t from_port<std::uint16_t>(std::uint64_t v) {
  return static_cast<std::uint16_t>(v);
}
template <>
inline Pattern from_port<Pattern>(std::uint64_t v) { return Pattern(v); }

// One line per field, for mismatch reports.
std::string describe(const RawInputs& in);
std::string describe(const BoardOutputs& out);

// A model of the board that can be stepped: the reference, the kernel, the RTL.
class BoardModel {
 public:
  virtual ~BoardModel() = default;
  virtual const char* name() const = 0;
  virtual BoardOutputs step(const RawInputs& in) = 0;
};

}  // namespace topo
