// The register bits of a recorded netlist that never change once the register has loaded: the
// recorder (record.hpp) makes them constants instead of flip-flops. The table rows' bits that
// are 0 (or 1) in every word of every selection table are such bits: a flip-flop loaded from a
// ROM column that holds one value, which synthesis folds anyway and which no test can toggle.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "topo_hls/netlist.hpp"

namespace topo::hls {

// One register's constant bits: `mask` the bits, `value` their values (0 outside the mask).
struct ConstantBits {
  std::uint64_t mask = 0;
  std::uint64_t value = 0;
};

// Per register of `net`, the bits that hold one value in every cycle, found as the greatest
// set of bits for which the assumption "each of them holds its value" reproduces itself
// through one step (an induction, with the bits known from constants and ROM columns):
//   - a register with a reset: the bits whose next state is its reset value;
//   - a register without a reset (a pipeline stage, which counts only once it has loaded, see
//     RegKind): the bits whose loaded value is one constant (the next state, or for a register
//     with an enable the value loaded when it loads).
// Memories and inputs are never known.
std::vector<ConstantBits> constant_register_bits(const Netlist& net);

// For the recorder: the kernel register's value, `width` bits, from the register `narrow` (a
// reg_q node) that holds its bits outside `fixed.mask`, in order, and the constants of `fixed`.
int widen_register(Netlist& net, int narrow, int width, const ConstantBits& fixed);
// What the comment of such a register adds: which bits it holds and the constants, e.g.
// " (bits 18, 8:6, 2:0 of 19; bit 1 is 1, the others 0 in every cycle)".
std::string constant_bits_note(int width, const ConstantBits& fixed);
// The bits of `node` outside `fixed_mask`, in order (the next state of such a register).
int held_bits(Netlist& net, int node, std::uint64_t fixed_mask);

// The bits of a ROM that some read of `net` can use: per word, the mask of its bits that a
// read whose address can be that word (by the address's constant bits) passes on to a user (a
// slice passes its bits, any other use all bits).
std::vector<std::uint64_t> rom_bits_read(const Netlist& net, int rom_index);

}  // namespace topo::hls
