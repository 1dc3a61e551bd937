// The widths of the veto core's ports, for the one list of them (topo/board_interface.def). Part
// of the specification: the widths follow from the timing contract, the same at every clock,
// so the reference (which is not templated on a clock), the firmware and the testbench agree.
#pragma once

#include "topo/timing_contract.hpp"

namespace topo {

// Bits that hold 0..max_value.
constexpr int port_bits_for(int max_value) {
  int bits = 1;
  while ((max_value >> bits) != 0) ++bits;
  return bits;
}

struct BoardPortBits {
  static constexpr int mc = 19;                  // macrocells per camera (n_macrocells)
  static constexpr int samples = 2;              // {fall, rise}: both clock edges
  static constexpr int l1 = samples;             // one L1 line, both samples
  static constexpr int mc_pair = samples * mc;   // the macrocell lines, both samples
  static constexpr int delay = port_bits_for(TimingContract::max_input_delay_cycles);
  static constexpr int az = TimingContract::az_bits;
  static constexpr int az_age = TimingContract::az_age_bits;
  static constexpr int mode = 2;                 // ModeCode, 4 codes
};

// The models check a slow-control value against its port's width only; for the delay that is
// the contract's range, so a delay the board cannot hold is refused, not truncated.
static_assert(TimingContract::max_input_delay_cycles == (1 << BoardPortBits::delay) - 1,
              "the delay port holds exactly the contract's delay range");

}  // namespace topo
