// Mutants of the recorded core (mutate.hpp). Each is a transformation of the netlist that
// topo-rtlgen records from the kernel: it finds the one node, register or ROM word it breaks
// (MutationError if there is none, or more than one), and copies the netlist with that one
// change. The breakages are the ones the tests were first shown to catch as text patches of the
// generated Verilog (the line each replaced is quoted below, as it reads in the 200 MHz core).
#include "mutate.hpp"

#include <algorithm>
#include <sstream>

namespace topo::hls {

// The node as the original has it, built from the copy's operands.
int copy_node(const Netlist& net, Netlist& out, int i, const std::function<int(int)>& at) {
  const Node& n = net.nodes()[i];
  switch (n.op) {
    case Op::constant: return out.constant(n.width, n.value);
    case Op::not_:
    case Op::any: return out.unary(n.op, n.width, at(n.a));
    case Op::and_:
    case Op::or_:
    case Op::xor_:
    case Op::add:
    case Op::sub:
    case Op::eq:
    case Op::ne:
    case Op::lt: return out.binary(n.op, n.width, at(n.a), at(n.b));
    case Op::shl: return out.shift_left(at(n.a), at(n.b));
    case Op::mux:
      return net.is_enable_mux(i) ? out.enable_mux(at(n.a), at(n.b), at(n.c))
                                  : out.mux(at(n.a), at(n.b), at(n.c));
    case Op::slice: return out.slice(n.width, at(n.a), n.lo);
    case Op::concat: return out.concat(at(n.a), at(n.b));
    case Op::rom_read: return out.rom_read(n.index, at(n.a));
    case Op::mem_read: return out.mem_read(n.index, at(n.a));
    default: throw std::logic_error("copy_netlist: an operation it does not know");
  }
}

namespace {

// `plain` with the selected edits of one node or next state around it, the first edit
// outermost.
int with_selected(Netlist& out, const CopyEdits& edits,
                  const std::map<int, std::vector<std::pair<int, Rebuild>>>& table, int key,
                  int plain, const std::vector<int>& map) {
  const auto found = table.find(key);
  if (found == table.end()) return plain;
  if (!edits.selected) throw std::logic_error("copy_netlist: selected edits without a selector");
  const auto& list = found->second;
  // Numbered k, k + 1, ... (in any order): behind selected_any, the chain needs no compare for
  // its last edit, and `plain` is used once (the Verilog writer inlines a node used only in a
  // register's enable at each use).
  std::vector<int> ks;
  for (const auto& edit : list) ks.push_back(edit.first);
  std::sort(ks.begin(), ks.end());
  bool consecutive = edits.selected_any && ks.size() > 1;
  for (std::size_t i = 1; consecutive && i < ks.size(); ++i)
    consecutive = ks[i] == ks[0] + static_cast<int>(i);
  int id = plain;
  for (auto it = list.rbegin(); it != list.rend(); ++it) {
    const int replacement = it->second(out, map);
    if (out.nodes().at(replacement).width != out.nodes().at(plain).width)
      throw std::logic_error("copy_netlist: a replacement of another width");
    id = consecutive && it == list.rbegin() ? replacement
                                            : out.mux(edits.selected(out, it->first), replacement, id);
  }
  if (consecutive) id = out.mux(edits.selected_any(out, ks), id, plain);
  return id;
}

}  // namespace

Netlist copy_netlist(const Netlist& net, const CopyEdits& edits) {
  Netlist out;
  std::vector<RomInfo> roms = net.roms();
  if (edits.roms) edits.roms(roms);
  for (RomInfo& rom : roms) {
    const std::size_t before = out.roms().size();
    if (out.add_rom(std::move(rom)) != static_cast<int>(before))
      throw std::logic_error("copy_netlist: two ROMs of one name");
  }
  for (const MemInfo& m : net.memories()) out.add_memory(m.name, m.addr_bits, m.data_bits, m.comment);

  std::vector<int> map(net.nodes().size(), -1);
  // The copy's index of each register: the original's, unless an edit makes registers of its
  // own before it (the selectable core's selector, mutants.hpp).
  std::vector<int> reg_index(net.regs().size(), -1);
  const std::function<int(int)> at = [&](int id) {
    if (id < 0 || map.at(id) < 0) throw std::logic_error("copy_netlist: operand not copied yet");
    return map[id];
  };
  for (std::size_t i = 0; i < net.nodes().size(); ++i) {
    const Node& n = net.nodes()[i];
    int id = -1;
    // Inputs and registers first, so that their indices are the original's even where an edit
    // replaces their node.
    if (n.op == Op::input) {
      const PortInfo& p = net.inputs().at(n.index);
      id = out.input(p.name, p.width, p.comment);
    } else if (n.op == Op::reg_q) {
      const RegInfo& r = net.regs().at(n.index);
      const auto reset = edits.reset_values.find(n.index);
      reg_index.at(n.index) = static_cast<int>(out.regs().size());
      id = out.reg(r.name, r.width, r.comment, r.reset, r.keep,
                   reset != edits.reset_values.end() ? reset->second : r.reset_value);
    }
    const auto edit = edits.nodes.find(static_cast<int>(i));
    if (edit != edits.nodes.end()) {
      id = edit->second(out, map);
      if (out.nodes().at(id).width != n.width)
        throw std::logic_error("copy_netlist: a replacement of another width");
    } else if (id < 0) {
      id = copy_node(net, out, static_cast<int>(i), at);
      if (n.op == Op::rom_read && edits.rom_reads) id = edits.rom_reads(out, id, at(n.a), n.index);
    }
    const int unselected = id;
    id = with_selected(out, edits, edits.selected_nodes, static_cast<int>(i), id, map);
    if (!n.label.empty()) out.label(id, n.label);
    // A mutation point is a wire of its own: the Verilog writer writes a node used only in a
    // register's enable inline at each use, and a point uses its operands once per mutant,
    // which nested points would multiply.
    if (id != unselected) out.label(id, "mutation_point");
    map[i] = id;
  }
  for (std::size_t r = 0; r < net.regs().size(); ++r) {
    const auto edit = edits.next_states.find(static_cast<int>(r));
    const int d =
        edit != edits.next_states.end() ? edit->second(out, map) : at(net.regs()[r].d_node);
    out.set_next(reg_index.at(r),
                 with_selected(out, edits, edits.selected_next_states, static_cast<int>(r), d, map));
  }
  for (std::size_t m = 0; m < net.memories().size(); ++m) {
    const MemInfo& mem = net.memories()[m];
    out.set_write(static_cast<int>(m), at(mem.we), at(mem.waddr), at(mem.wdata));
  }
  for (const PortInfo& p : net.outputs()) out.output(p.name, at(p.node), p.comment);
  out.check();
  return out;
}

namespace {

[[noreturn]] void missing(const std::string& mutant, const std::string& what) {
  throw MutationError("mutant " + mutant + ": " + what + " not found in the netlist");
}

int reg_index(const Netlist& net, const std::string& mutant, const std::string& name) {
  for (std::size_t i = 0; i < net.regs().size(); ++i)
    if (net.regs()[i].name == name) return static_cast<int>(i);
  missing(mutant, "register " + name);
}

int reg_q(const Netlist& net, const std::string& mutant, const std::string& name) {
  return net.regs()[reg_index(net, mutant, name)].q_node;
}

int input_node(const Netlist& net, const std::string& mutant, const std::string& name) {
  for (const PortInfo& p : net.inputs())
    if (p.name == name) return p.node;
  missing(mutant, "input " + name);
}

// The one node for which `is` holds; MutationError if there is none or more than one.
template <class Pred>
int the_node(const Netlist& net, const std::string& mutant, const std::string& what, Pred is) {
  int found = -1;
  for (std::size_t i = 0; i < net.nodes().size(); ++i) {
    if (!is(net.nodes()[i])) continue;
    if (found >= 0)
      throw MutationError("mutant " + mutant + ": " + what + " found more than once: the change "
                          "would not be one");
    found = static_cast<int>(i);
  }
  if (found < 0) missing(mutant, what);
  return found;
}

int labelled(const Netlist& net, const std::string& mutant, const std::string& label) {
  return the_node(net, mutant, "the node " + label,
                  [&](const Node& n) { return n.label == label; });
}

bool is_bit_of(const Netlist& net, int id, int q, int bit) {
  const Node& n = net.nodes()[id];
  return n.op == Op::slice && n.width == 1 && n.a == q && n.lo == bit;
}

// The register's next state, which must be `op` of two operands, one of them `operand`:
// returns the other.
int other_operand(const Netlist& net, const std::string& mutant, int reg, Op op, int operand,
                  const std::string& what) {
  const RegInfo& r = net.regs()[reg];
  const Node& d = net.nodes()[r.d_node];
  if (d.op != op || (d.a != operand && d.b != operand)) missing(mutant, what);
  return d.a == operand ? d.b : d.a;
}

// rom_bit: `selection_rom[9'h0] = 19'b0000000000000000111;` -> `...101;`. The selection ROM's
// word 0 (Az bin 19-49, MAGIC-I macrocell 0) loses bit 1: it no longer accepts MAGIC-II
// macrocell 1.
CopyEdits rom_bit(const Netlist& net) {
  const std::string m = "rom_bit";
  const auto is_target = [](const RomInfo& rom) { return rom.name == "selection_rom"; };
  bool found = false;
  for (const RomInfo& rom : net.roms()) {
    if (!is_target(rom)) continue;
    if (rom.words.empty() || ((rom.words[0] >> 1) & 1) == 0)
      missing(m, "bit 1 of word 0 set in selection_rom (Az bin 19-49, MAGIC-I 0 accepting "
                 "MAGIC-II 1)");
    found = true;
  }
  if (!found) missing(m, "ROM selection_rom");
  CopyEdits edits;
  edits.roms = [is_target](std::vector<RomInfo>& roms) {
    for (RomInfo& rom : roms)
      if (is_target(rom)) rom.words[0] &= ~std::uint64_t{2};
  };
  return edits;
}

// Whether node `id` is register `q`, or its bits put together with constants (a register
// whose other bits are constants, topo_hls/constant_bits.hpp).
bool is_register_value(const Netlist& net, int id, int q) {
  const Node& n = net.nodes()[id];
  if (id == q) return true;
  if (n.op == Op::slice) return n.a == q;
  if (n.op != Op::concat) return false;
  const auto part = [&](int p) {
    return net.nodes()[p].op == Op::constant || is_register_value(net, p, q);
  };
  return part(n.a) && part(n.b);
}

// hit_gate: `(pair_m1_q[7] ? table_row7_q : 19'h0)` -> `(1'b1 ? table_row7_q : 19'h0)` (the
// row's bits with its constant bits). A broken gate in the decision: table row 7 counts
// whether or not MAGIC-I macrocell 7 fired.
CopyEdits hit_gate(const Netlist& net) {
  const std::string m = "hit_gate";
  const int pair_m1 = reg_q(net, m, "pair_m1");
  const int row7 = reg_q(net, m, "table_row7");
  const int gate =
      the_node(net, m, "the gate (pair_m1_q[7] ? table_row7_q : 0)", [&](const Node& n) {
        return n.op == Op::mux && is_bit_of(net, n.a, pair_m1, 7) &&
               is_register_value(net, n.b, row7) && net.nodes()[n.c].op == Op::constant &&
               net.nodes()[n.c].value == 0;
      });
  CopyEdits edits;
  edits.nodes[gate] = [&net, gate](Netlist& out, const std::vector<int>& map) {
    const Node& n = net.nodes()[gate];
    return out.mux(out.constant(1, 1), map.at(n.b), map.at(n.c));
  };
  return edits;
}

// fail_open: `assign tables_decide1_d = (ctrl_az_valid_q & ...)` -> `(1'b1 & ...)`. A broken
// gate in the fail-open term: az_valid no longer forces an accept.
CopyEdits fail_open(const Netlist& net) {
  const std::string m = "fail_open";
  const int reg = reg_index(net, m, "tables_decide1");
  const int valid = reg_q(net, m, "ctrl_az_valid");
  const int rest = other_operand(net, m, reg, Op::and_, valid,
                                 "tables_decide1's next state (ctrl_az_valid_q & ...)");
  const int width = net.regs()[reg].width;
  CopyEdits edits;
  edits.next_states[reg] = [rest, width](Netlist& out, const std::vector<int>& map) {
    return out.binary(Op::and_, width, out.constant(width, width_mask(width)), map.at(rest));
  };
  return edits;
}

// veto_hold: `assign veto_d = (vetoes | ...)` -> `(vetoes | (|m1_l1_i) | ...)`. The veto line
// rises with the raw MAGIC-I L1 line, either sample (a veto without a decision).
CopyEdits veto_hold(const Netlist& net) {
  const std::string m = "veto_hold";
  const int reg = reg_index(net, m, "veto");
  const int l1 = input_node(net, m, "m1_l1");
  other_operand(net, m, reg, Op::or_, labelled(net, m, "vetoes"), "veto's next state (vetoes | ...)");
  const int d = net.regs()[reg].d_node;
  CopyEdits edits;
  edits.next_states[reg] = [d, l1](Netlist& out, const std::vector<int>& map) {
    return out.binary(Op::or_, 1, map.at(d), out.unary(Op::any, 1, map.at(l1)));
  };
  return edits;
}

// latency: `assign m2_capture_done_d = (... | m2_rise_done);` ->
// `(... | m2_capture_starts_d[0]);`. MAGIC-II's completion of a capture from a rising-edge
// sample reads the start in front of its register instead of the registered one: such captures
// complete (and pair) one cycle early.
CopyEdits latency(const Netlist& net) {
  const std::string m = "latency";
  const int reg = reg_index(net, m, "m2_capture_done");
  const int starts = reg_index(net, m, "m2_capture_starts");
  const int rest = other_operand(net, m, reg, Op::or_, labelled(net, m, "m2_rise_done"),
                                 "m2_capture_done's next state (... | m2_rise_done)");
  const int starts_d = net.regs()[starts].d_node;
  CopyEdits edits;
  edits.next_states[reg] = [rest, starts_d](Netlist& out, const std::vector<int>& map) {
    return out.binary(Op::or_, 1, map.at(rest), out.slice(1, map.at(starts_d), 0));
  };
  return edits;
}

// latency_fall: `= m1_window_fall_q[0];` -> `= m1_capture_starts_q[1];`. A MAGIC-I capture that
// starts in a falling-edge sample completes one step early, in the step a capture from the
// rising-edge sample of its step completes (its window shift reads the start instead of its
// first stage: one cycle short): the decision is no longer one step later for it.
CopyEdits latency_fall(const Netlist& net) {
  const std::string m = "latency_fall";
  const int window_fall = reg_q(net, m, "m1_window_fall");
  const int starts = reg_q(net, m, "m1_capture_starts");
  const int bit = the_node(net, m, "m1_window_fall_q[0]", [&](const Node& n) {
    return n.op == Op::slice && n.width == 1 && n.a == window_fall && n.lo == 0;
  });
  CopyEdits edits;
  edits.nodes[bit] = [starts](Netlist& out, const std::vector<int>& map) {
    return out.slice(1, map.at(starts), 1);
  };
  return edits;
}

// A register's next state tied to 0 (the register must be `width` bits wide).
CopyEdits next_state_zero(const Netlist& net, const std::string& mutant, const std::string& name,
                          int width) {
  const int reg = reg_index(net, mutant, name);
  if (net.regs()[reg].width != width) missing(mutant, std::to_string(width) + "-bit register " + name);
  CopyEdits edits;
  edits.next_states[reg] = [width](Netlist& out, const std::vector<int>&) {
    return out.constant(width, 0);
  };
  return edits;
}

// age_high_stuck: `assign age_high_above_limit_d = (...);` -> `= 1'b0;`. The high byte of the
// Az age compare never says "above": with a limit of 256 ms or more the Az counts as stale
// only while the age's high byte equals the limit's (at the reset value of 1000 ms: from 1000
// to 1023 ms), and the board vetoes again on a stale Az.
CopyEdits age_high_stuck(const Netlist& net) {
  return next_state_zero(net, "age_high_stuck", "age_high_above_limit", 1);
}

// age_no_saturate: `assign az_age_full_d = (az_age_at_max_q & ~...);` -> `= 1'b0;`. The Az age
// no longer stops at its maximum: 65,535 ms after the last write it wraps to 0, and a stale Az
// becomes fresh again.
CopyEdits age_no_saturate(const Netlist& net) {
  return next_state_zero(net, "age_no_saturate", "az_age_full", 1);
}

}  // namespace

const std::vector<Mutant>& core_mutants() {
  static const std::vector<Mutant> list = {
      {"rom_bit", "one ROM bit cleared: Az bin 19-49, MAGIC-I macrocell 0 no longer accepts "
                  "MAGIC-II macrocell 1", rom_bit},
      {"hit_gate", "table row 7 counts whether or not MAGIC-I macrocell 7 fired", hit_gate},
      {"fail_open", "az_valid no longer forces an accept (the fail-open term without it)",
       fail_open},
      {"veto_hold", "the veto line rises with the raw MAGIC-I L1 line (a veto without a "
                    "decision)", veto_hold},
      {"latency", "MAGIC-II captures from a rising-edge sample complete one cycle early",
       latency},
      {"latency_fall", "MAGIC-I captures from a falling-edge sample complete one step early",
       latency_fall},
      {"age_high_stuck", "the high byte of the Az age compare never above the limit's (stale "
                         "only while the high bytes are equal)", age_high_stuck},
      {"age_no_saturate", "the Az age wraps to 0 after 65,535 ms instead of staying there",
       age_no_saturate},
  };
  return list;
}

const Mutant& find_core_mutant(const std::string& name) {
  std::ostringstream known;
  for (const Mutant& m : core_mutants()) {
    if (m.name == name) return m;
    known << (known.tellp() > 0 ? ", " : "") << m.name;
  }
  throw std::invalid_argument("unknown mutant '" + name + "' (known: " + known.str() + ")");
}

}  // namespace topo::hls
