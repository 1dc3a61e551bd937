// Every single-point mutant of a recorded core, enumerated (topo-rtlgen --list-mutants,
// --mutate-id N), and one netlist that holds them all behind a selector (topo-rtlgen
// --mutants-model), so that one compiled model runs every mutant (topo-mutants).
//
// The list is made from the netlist alone, in node order, so that an id names the same
// mutation for as long as the netlist is the same. Kinds:
//   operator       and/or/xor each to the other two, eq <-> ne, add <-> sub, a < b to
//                  a > b, a <= b and a >= b
//   select_0/1     a multiplexer's select stuck at 0 / at 1
//   arms_swapped   a multiplexer's two data arms swapped
//   inversion      a ~ dropped
//   constant_bit   one bit of a constant flipped (a constant node is shared by its users)
//   reset_value    one bit of a register's reset value flipped
//   register_hold  a register stuck holding its value (registers without an enable; for one
//                  with an enable, select_0 of its load is the same mutant)
//   rom_bit        one bit of a ROM word that the core can address (a word with a label)
//   named          the hand-written mutants of mutate.hpp (topo-rtlgen --mutate NAME)
// Only logic that reaches a register, an output or a memory port is mutated: a change
// elsewhere could not show.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mutate.hpp"
#include "topo_hls/netlist.hpp"

namespace topo::hls {

enum class MutantKind {
  operator_,
  select_0,
  select_1,
  arms_swapped,
  inversion,
  constant_bit,
  reset_value,
  register_hold,
  rom_bit,
  named,
};

// "operator", "select_0", ...: the names the list and the reports use.
const char* kind_name(MutantKind kind);
const std::vector<MutantKind>& all_kinds();

struct CoreMutant {
  int id = 0;  // 1, 2, ... in list order; 0 is the unmutated core
  MutantKind kind = MutantKind::operator_;
  std::string signal;  // the kernel's name for what it changes (a wire, a register, a ROM word)
  std::string change;  // what it does, e.g. "and -> or", "bit 3 flipped to 1"
  // What it edits, by kind: the node (operator, select, arms, inversion, constant_bit), the
  // register (reset_value, register_hold), the bit (constant_bit, reset_value, rom_bit), the
  // replacement operator (operator: `op`, and `swap_operands`/`invert` for the compares), the
  // ROM word (rom_bit), the named mutant (named).
  int node = -1;
  int reg = -1;
  int bit = -1;
  Op op = Op::input;
  bool swap_operands = false;
  bool invert = false;
  int rom = -1;
  int word = -1;
  const Mutant* named = nullptr;
};

// Every mutant of the netlist, ids from 1.
std::vector<CoreMutant> list_core_mutants(const Netlist& net);

// The netlist with that one mutant.
Netlist apply_core_mutant(const Netlist& net, const CoreMutant& mutant);

// The netlist with every mutant of `mutants` behind three inputs: mutant_select (the id of a
// logic mutant, 0 for none), mutant_rom_word and mutant_rom_mask (the bits flipped in that
// word of the ROM whenever it is read; mask 0 for none). mutant_inputs() gives a mutant's
// values for them. The core reads each through a register of the same name, without a reset,
// that loads the input at every clock edge: the selection is in force from the cycle after
// the first edge with the inputs set (or from the first, with the registers set: a model sets
// the inputs before its reset). With all three 0 it is the core.
Netlist selectable_core(const Netlist& net, const std::vector<CoreMutant>& mutants);

// The selectable core in `parts` models (topo-rtlgen --mutants-model --parts), so that a
// step of one evaluates only its share of the mutation points: part p holds the p-th of
// `parts` runs of the logic mutants in id order (as near equal in number as they divide), and
// every part the ROM bits. mutant_part(): the part that runs a mutant: its run's for a logic
// mutant, 0 for a ROM bit and for the core itself (id 0).
std::vector<CoreMutant> part_mutants(const std::vector<CoreMutant>& mutants, int parts, int part);
int mutant_part(const std::vector<CoreMutant>& mutants, int parts, int id);

// The equivalence miter of the core and one mutant, for a proof: one netlist with the core's
// inputs and one output, `differ`, high in a cycle in which any output of the mutant differs
// from the core's (`differ_after_reset`: the same from the cycle after the first reset on, for
// a proof from the iCE40's power-up). Only the mutant's sequential fan-out (the logic and registers its change can
// reach, through register feedback) is built twice; everything else is shared, so that the
// proof's size is that of the change's reach, not of the core. A second output, `converged`,
// is high when every register built twice holds the same value in both (and no memory is built
// twice); `init_equal` when those registers do (memories aside: the constraint of a power-up
// state, every register any value, the same in both); `same_<register>` when that one does.
// `any_reset_value` (a reset_value mutant only): the mutant's register resets to a free
// constant instead of the one flipped bit (any value, taken from an input of its own at the
// first reset and held from then on; before it the register is the core's), so that one proof
// covers every reset value of that register, from any power-up state or from every register
// at 0.
Netlist miter_netlist(const Netlist& net, const CoreMutant& mutant, bool any_reset_value = false);

// The miter of the core and a set of reset_value mutants at once: each register they name
// resets to its reset value XOR a free constant in the bits they flip (the constants of
// miter_netlist's `any_reset_value`, one per register, masked to those bits). Each mutant of
// the set is one choice of those constants, so that a proof of this miter proves every one
// of them equivalent; a counterexample says nothing of any one alone.
Netlist reset_values_miter(const Netlist& net, const std::vector<CoreMutant>& mutants);

// The miter of the core and a set of logic mutants (the node kinds and register_hold) behind a
// selector that is a free input of every cycle (mutant_select: the id of the one in force, or
// none), the core built twice whole. Each mutant held from power-up is one of its input
// sequences, so that a proof of this miter proves every one of them equivalent; it claims
// more (the mutant in force changing at any cycle), so a counterexample says nothing of any
// one alone.
Netlist logic_mutants_miter(const Netlist& net, const std::vector<CoreMutant>& mutants);

// What the mutant's change can reach, one flag per node of `net`: the nodes it edits, every
// node with a flagged operand, every register whose next state is flagged (its output then),
// every read of a memory whose write port is flagged. Outside it, the mutant is the core.
std::vector<bool> mutant_reach(const Netlist& net, const CoreMutant& mutant);

struct MutantInputs {
  std::uint64_t select = 0;
  std::uint64_t rom_word = 0;
  std::uint64_t rom_mask = 0;
};
MutantInputs mutant_inputs(const Netlist& net, const CoreMutant& mutant);

inline constexpr int mutant_select_bits = 16;

}  // namespace topo::hls
