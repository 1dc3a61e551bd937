// The veto board's inputs and outputs at one clock step, as every model of the board sees them:
// the golden cycle reference, the native kernel and the Verilated RTL. See sim/TIMING.md.
#pragma once

#include <cstdint>
#include <string>

#include "topo/tables.hpp"
#include "topo/timing_contract.hpp"

namespace topo {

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

// The core's packed trigger inputs (kernel.hpp, TelescopeInputs): l1 as {fall, rise}, mc as
// {fall[18:0], rise[18:0]}.
inline unsigned packed_l1(const TelescopeLines& t) {
  return (t.fall.l1 ? 2u : 0u) | (t.rise.l1 ? 1u : 0u);
}
inline std::uint64_t packed_mc(const TelescopeLines& t) {
  return (std::uint64_t{t.fall.mc.to_ulong()} << n_macrocells) | t.rise.mc.to_ulong();
}

// Everything the board is given at one step.
struct RawInputs {
  TelescopeLines m1;             // MAGIC-I trigger lines
  TelescopeLines m2;             // MAGIC-II trigger lines
  std::uint16_t az_turn = 0;     // pointing Az as a fraction of a turn (x 360 / 65536 deg)
  bool az_valid = false;         // slow control: az_turn is current
  unsigned mode = 0;             // ModeCode: 0 az tables, 1 ring, 2 bypass, 3 reserved
  unsigned m1_delay = 0;         // MAGIC-I input delay, cycles (0..max_delay_cycles)
  unsigned m2_delay = 0;         // MAGIC-II input delay, cycles
  Pattern m1_mask;               // MAGIC-I macrocells left out of the pattern
  Pattern m2_mask;               // MAGIC-II macrocells left out of the pattern
  bool az_strobe = false;        // slow control: the Az was written at this step
  std::uint16_t az_timeout_ms = 0;  // Az age limit (ms) before the board fails open; 0: none
  bool reset = false;            // synchronous reset
};

// Everything the board shows after one step (all registered).
struct BoardOutputs {
  bool decision_valid = false;  // a pair was decided (one step per pair)
  bool accept = false;          // the verdict, with decision_valid; 0 otherwise
  bool veto = false;            // the veto line to the prescaler
  Pattern decision_m1;          // MAGIC-I pattern of the decided pair, with decision_valid
  Pattern decision_m2;          // MAGIC-II pattern of the decided pair, with decision_valid
  bool az_stale = false;        // status: the Az is older than its limit (fail open)

  bool operator==(const BoardOutputs& o) const {
    return decision_valid == o.decision_valid && accept == o.accept && veto == o.veto &&
           decision_m1 == o.decision_m1 && decision_m2 == o.decision_m2 &&
           az_stale == o.az_stale;
  }
  bool operator!=(const BoardOutputs& o) const { return !(*this == o); }
};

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
