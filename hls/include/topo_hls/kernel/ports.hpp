// The kernel's ports, from their one list (topo/board_interface.def), in port order.
#pragma once

#include <string>

#include "topo/board_interface.hpp"

namespace topo::hls {

inline constexpr int mc_lines = BoardPortBits::mc;  // macrocells per camera

// One telescope's trigger lines, as the capture logic takes them (from KernelInputs). They come
// from the board's DDR input registers (TIMING.md, "Inputs"): two samples of the last cycle,
// bit 0 (l1) or bits 0..18 (mc) at its rising clock edge, bit 1 or bits 19..37 half a period
// later, at the falling edge.
template <template <int> class B>
struct TelescopeInputs {
  B<BoardPortBits::l1> l1;       // L1 trigger line: {fall, rise} samples
  B<BoardPortBits::mc_pair> mc;  // macrocell lines: {fall[18:0], rise[18:0]} samples
};

// The input ports: <tel>_l1, <tel>_mc, the slow-control fields by their port names.
template <template <int> class B>
struct KernelInputs {
#define TOPO_LINES(tel, kind, width, doc) B<width> tel##_##kind;
#define TOPO_CONTROL(port, field, type, width, format, doc) B<width> port;
#define TOPO_PULSE TOPO_CONTROL
#include "topo/board_interface.def"

  TelescopeInputs<B> m1_lines() const { return {m1_l1, m1_mc}; }
  TelescopeInputs<B> m2_lines() const { return {m2_l1, m2_mc}; }

  template <class F>
  void visit(F&& f) {
#define TOPO_LINES(tel, kind, width, doc) f(#tel "_" #kind, tel##_##kind, doc);
#define TOPO_CONTROL(port, field, type, width, format, doc) f(#port, port, doc);
#define TOPO_PULSE TOPO_CONTROL
#include "topo/board_interface.def"
  }
};

// The output ports.
template <template <int> class B>
struct KernelOutputs {
#define TOPO_OUTPUT(port, type, width, format, doc) B<width> port;
#include "topo/board_interface.def"

  template <class F>
  void visit(F&& f) {
#define TOPO_OUTPUT(port, type, width, format, doc) f(#port, port, doc);
#include "topo/board_interface.def"
  }
};

}  // namespace topo::hls
