// The slow-control inputs, registered once: the logic uses the controls presented one step
// earlier (TIMING.md), so that nothing but a register hangs off the input pins.
#pragma once

#include <array>
#include <cstdint>

#include "topo_hls/kernel/gates.hpp"
#include "topo_hls/kernel/ports.hpp"
#include "topo_hls/kernel/registers.hpp"

namespace topo::hls {

template <class Cfg, template <int> class B>
struct ControlLogic {
  static constexpr int delay_one_hot_bits = Cfg::max_delay_cycles + 1;  // delays 0 .. max
  static constexpr int register_delays = 4;  // delays 0 to 3 come from registers, not memory

  // No reset on the delays: in the step after a reset the synchronizer and the delay line hold
  // only zeros, so whatever delay is in force then inserts and shows zeros, as delay 0 would
  // (TIMING.md step 1). A reset would have synthesis fold the decoder into the flip-flops'
  // reset pins, behind the reset's long net. m<n>_uses_memory is a flip-flop of its own, so that
  // the memory's write enable comes straight from a register. The Az's high byte is kept twice,
  // one copy per compare (fan-out).
#define TOPO_HLS_CONTROL_REGS(REG, REG_IF, REGS)                                                \
  REG(m1_delay, Cfg::delay_bits, pipe_reg, "MAGIC-I input delay, previous cycle")               \
  REG(m2_delay, Cfg::delay_bits, pipe_reg, "MAGIC-II input delay, previous cycle")              \
  REG(m1_delay_one_hot, delay_one_hot_bits, pipe_reg,                                           \
      "MAGIC-I input delay (one-hot), previous cycle")                                          \
  REG(m2_delay_one_hot, delay_one_hot_bits, pipe_reg,                                           \
      "MAGIC-II input delay (one-hot), previous cycle")                                         \
  REG(m1_uses_memory, 1, pipe_reg,                                                              \
      "MAGIC-I input delay 4 or more (through the delay memory), previous cycle")               \
  REG(m2_uses_memory, 1, pipe_reg,                                                              \
      "MAGIC-II input delay 4 or more (through the delay memory), previous cycle")              \
  REGS(az_high, 2, 0, 8, copy_reg, "pointing Az of the previous cycle, high byte, copy #")      \
  REG(az_low, 8, state_reg, "pointing Az of the previous cycle, low byte")                      \
  REG(az_valid, 1, state_reg, "Az valid flag of the previous cycle")                            \
  REG(mode, 2, state_reg, "mode of the previous cycle (ModeCode)")                              \
  REG(m1_mask, mc_lines, state_reg, "MAGIC-I macrocell mask of the previous cycle")             \
  REG(m2_mask, mc_lines, state_reg, "MAGIC-II macrocell mask of the previous cycle")            \
  REG(az_strobe, 1, state_reg, "Az write strobe of the previous cycle")                         \
  REG(az_timeout, Cfg::az_age_bits, state_reg, "Az age limit of the previous cycle, ms")     \
  REG(delay_above_limit, 1, state_reg,                                                          \
      "an input delay of the previous cycle above the largest delay in contract")               \
  REG(delay_out_of_contract, 1, state_reg,                                                      \
      "an input delay in force above the largest delay in contract: decisions fail open")

  struct Controls {
    TOPO_HLS_REGISTERS(TOPO_HLS_CONTROL_REGS)
  };
#undef TOPO_HLS_CONTROL_REGS

  static void next(const KernelInputs<B>& in, Controls& d) {
    d.m1_delay = in.m1_delay;
    d.m2_delay = in.m2_delay;
    d.m1_delay_one_hot = one_hot_delay(in.m1_delay);
    d.m2_delay_one_hot = one_hot_delay(in.m2_delay);
    d.m1_uses_memory = uses_memory(in.m1_delay);
    d.m2_uses_memory = uses_memory(in.m2_delay);
    static_assert(Cfg::az_bits == 16, "the Az compare is split into two bytes");
    for (auto& copy : d.az_high) copy = slice<8>(in.az_turn, 8);
    d.az_low = slice<8>(in.az_turn, 0);
    d.az_valid = in.az_valid;
    d.mode = in.mode;
    d.m1_mask = in.m1_mask;
    d.m2_mask = in.m2_mask;
    d.az_strobe = in.az_strobe;
    d.az_timeout = in.az_timeout;
  }

  // The delays against the largest one that meets the prescaler's latch (TIMING.md step 2):
  // compared as presented, then shown one step later, when they are in force. Both registers
  // reset, so that a delay presented at a reset step (ignored by the contract) raises nothing.
  static void contract_next(const KernelInputs<B>& in, const Controls& q, Controls& d) {
    using Delay = B<Cfg::delay_bits>;
    if constexpr (Cfg::max_contract_delay_cycles < Cfg::max_delay_cycles) {
      const Delay limit = Delay(Cfg::max_contract_delay_cycles);
      d.delay_above_limit = (in.m1_delay > limit) | (in.m2_delay > limit);
    } else {
      d.delay_above_limit = B<1>(0);  // every delay the register takes is in contract
    }
    d.delay_out_of_contract = q.delay_above_limit;
  }

 private:
  // One-hot code of the delay: bit i set when the delay is i cycles, one compare per bit.
  // (Written as a shift, 1 << delay, synthesis made each bit a flip-flop with a constant input
  // and the decoder its set/reset pin: an SR path of 5 ns from the board's delay register.)
  static B<delay_one_hot_bits> one_hot_delay(const B<Cfg::delay_bits>& delay) {
    std::array<B<1>, delay_one_hot_bits> is{};
    for (int i = 0; i < delay_one_hot_bits; ++i) is[i] = delay == B<Cfg::delay_bits>(i);
    return pack<delay_one_hot_bits, B>(is.data());
  }

  // The delay reaches the memory: 4 or more.
  static B<1> uses_memory(const B<Cfg::delay_bits>& delay) {
    return ~(delay < B<Cfg::delay_bits>(register_delays));
  }
};

}  // namespace topo::hls
