// The enumerated mutants of a recorded core (mutants.hpp): the list, one mutant applied, and
// all of them behind a selector. Each mutant is a set of copy edits (mutate.hpp); applied alone
// they are unconditional, in the selectable core each applies while the selector names it.
#include "mutants.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "topo_hls/constant_bits.hpp"

namespace topo::hls {

namespace {

struct KindRow {
  MutantKind kind;
  const char* name;
};
constexpr KindRow kind_rows[] = {
    {MutantKind::operator_, "operator"},       {MutantKind::select_0, "select_0"},
    {MutantKind::select_1, "select_1"},        {MutantKind::arms_swapped, "arms_swapped"},
    {MutantKind::inversion, "inversion"},      {MutantKind::constant_bit, "constant_bit"},
    {MutantKind::reset_value, "reset_value"},  {MutantKind::register_hold, "register_hold"},
    {MutantKind::rom_bit, "rom_bit"},          {MutantKind::named, "named"},
};

// The kernel's name for each node: its label, the register or output it is the next state or
// driver of, else the name of the nearest named node it feeds (its last user's).
std::vector<std::string> signal_names(const Netlist& net) {
  std::vector<std::string> names(net.nodes().size());
  for (std::size_t i = 0; i < net.nodes().size(); ++i) {
    const Node& n = net.nodes()[i];
    if (!n.label.empty()) names[i] = n.label;
    if (n.op == Op::input) names[i] = net.inputs()[n.index].name + "_i";
    if (n.op == Op::reg_q) names[i] = net.regs()[n.index].name + "_q";
  }
  for (const RegInfo& r : net.regs())
    if (names[r.d_node].empty()) names[r.d_node] = r.name + "_d";
  for (const PortInfo& p : net.outputs())
    if (names[p.node].empty()) names[p.node] = p.name + "_o";
  for (const MemInfo& m : net.memories())
    for (int root : {m.we, m.waddr, m.wdata})
      if (names[root].empty()) names[root] = m.name + " write port";
  // Users have higher ids than their operands: a node's name is final before its operands.
  for (int id = static_cast<int>(net.nodes().size()) - 1; id >= 0; --id) {
    const Node& n = net.nodes()[id];
    if (names[id].empty()) continue;
    for (int operand : {n.a, n.b, n.c})
      if (operand >= 0 && names[operand].empty()) names[operand] = names[id];
  }
  return names;
}

bool has_enable(const Netlist& net, const RegInfo& r) {
  return net.is_enable_mux(r.d_node) && net.nodes()[r.d_node].c == r.q_node;
}

std::string literal(int width, std::uint64_t value) {
  std::ostringstream s;
  s << width << "'h" << std::hex << value;
  return s.str();
}

struct Lister {
  const Netlist& net;
  std::vector<CoreMutant> list;

  void add(CoreMutant m) {
    m.id = static_cast<int>(list.size()) + 1;
    list.push_back(std::move(m));
  }

  void node_mutants(int id, const std::string& signal) {
    const Node& n = net.nodes()[id];
    auto at_node = [&](MutantKind kind, const std::string& change) {
      CoreMutant m;
      m.kind = kind;
      m.node = id;
      m.signal = signal;
      m.change = change;
      return m;
    };
    auto op_to = [&](Op op, bool swap, bool invert, const std::string& change) {
      CoreMutant m = at_node(MutantKind::operator_, change);
      m.op = op;
      m.swap_operands = swap;
      m.invert = invert;
      add(m);
    };
    switch (n.op) {
      case Op::and_: op_to(Op::or_, false, false, "& -> |"); op_to(Op::xor_, false, false, "& -> ^"); break;
      case Op::or_: op_to(Op::and_, false, false, "| -> &"); op_to(Op::xor_, false, false, "| -> ^"); break;
      case Op::xor_: op_to(Op::and_, false, false, "^ -> &"); op_to(Op::or_, false, false, "^ -> |"); break;
      case Op::add: op_to(Op::sub, false, false, "+ -> -"); break;
      case Op::sub: op_to(Op::add, false, false, "- -> +"); break;
      case Op::eq: op_to(Op::ne, false, false, "== -> !="); break;
      case Op::ne: op_to(Op::eq, false, false, "!= -> =="); break;
      case Op::lt:
        op_to(Op::lt, true, false, "< -> >");
        op_to(Op::lt, true, true, "< -> <=");
        op_to(Op::lt, false, true, "< -> >=");
        break;
      case Op::mux:
        add(at_node(MutantKind::select_0, "select stuck at 0"));
        add(at_node(MutantKind::select_1, "select stuck at 1"));
        add(at_node(MutantKind::arms_swapped, "arms swapped"));
        break;
      case Op::not_: add(at_node(MutantKind::inversion, "~ dropped")); break;
      case Op::constant:
        for (int b = 0; b < n.width; ++b) {
          CoreMutant m = at_node(MutantKind::constant_bit,
                                 "bit " + std::to_string(b) + " of " + literal(n.width, n.value) +
                                     " flipped");
          m.bit = b;
          add(m);
        }
        break;
      default: break;
    }
  }

  void register_mutants(int r) {
    const RegInfo& reg = net.regs()[r];
    if (reg.reset)
      for (int b = 0; b < reg.width; ++b) {
        CoreMutant m;
        m.kind = MutantKind::reset_value;
        m.reg = r;
        m.bit = b;
        m.signal = reg.name + "_q";
        m.change = "reset value bit " + std::to_string(b) + " flipped to " +
                   std::to_string(((reg.reset_value >> b) & 1) ^ 1);
        add(m);
      }
    if (!has_enable(net, reg)) {
      CoreMutant m;
      m.kind = MutantKind::register_hold;
      m.reg = r;
      m.signal = reg.name + "_q";
      m.change = "holds its value";
      add(m);
    }
  }

  void rom_mutants(int r) {
    const RomInfo& rom = net.roms()[r];
    // The bits some read passes on (the recorder makes a ROM column of one value a constant
    // of the register it loads, which then reads no bit of that column).
    const std::vector<std::uint64_t> read = rom_bits_read(net, r);
    for (std::size_t w = 0; w < rom.words.size(); ++w) {
      const std::string& label = rom.word_labels[w];
      if (label.empty()) continue;  // an address the core never forms
      for (int b = 0; b < rom.data_bits; ++b) {
        if (((read[w] >> b) & 1) == 0) continue;
        CoreMutant m;
        m.kind = MutantKind::rom_bit;
        m.rom = r;
        m.word = static_cast<int>(w);
        m.bit = b;
        m.signal = rom.name + "[" + std::to_string(w) + "] (" + label.substr(0, label.find(':')) + ")";
        m.change = "bit " + std::to_string(b) + " flipped to " +
                   std::to_string(((rom.words[w] >> b) & 1) ^ 1);
        add(m);
      }
    }
  }

  void named_mutants() {
    for (const Mutant& named : core_mutants()) {
      try {
        named.edits(net);
      } catch (const MutationError&) {
        continue;  // its target is not in this netlist (another clock's pipeline)
      }
      CoreMutant m;
      m.kind = MutantKind::named;
      m.named = &named;
      m.signal = named.name;
      m.change = named.summary;
      add(m);
    }
  }
};

// The replacement of the mutant's node, built in the copy.
Rebuild node_replacement(const Netlist& net, const CoreMutant& m) {
  const Node n = net.nodes()[m.node];
  switch (m.kind) {
    case MutantKind::operator_:
      return [n, m](Netlist& out, const std::vector<int>& map) {
        int a = map.at(n.a), b = map.at(n.b);
        if (m.swap_operands) std::swap(a, b);
        int id = out.binary(m.op, n.width, a, b);
        if (m.invert) id = out.unary(Op::not_, 1, id);
        return id;
      };
    case MutantKind::select_0:
      return [n](Netlist&, const std::vector<int>& map) { return map.at(n.c); };
    case MutantKind::select_1:
      return [n](Netlist&, const std::vector<int>& map) { return map.at(n.b); };
    case MutantKind::arms_swapped:
      return [n](Netlist& out, const std::vector<int>& map) {
        return out.mux(map.at(n.a), map.at(n.c), map.at(n.b));
      };
    case MutantKind::inversion:
      return [n](Netlist&, const std::vector<int>& map) { return map.at(n.a); };
    case MutantKind::constant_bit:
      return [n, m](Netlist& out, const std::vector<int>&) {
        return out.constant(n.width, n.value ^ (std::uint64_t{1} << m.bit));
      };
    default: throw std::logic_error("node_replacement: not a node mutant");
  }
}

// The output of the copy's register of that name.
int copied_q(const Netlist& out, const std::string& name) {
  for (const RegInfo& r : out.regs())
    if (r.name == name) return r.q_node;
  throw std::logic_error("selectable_core: register " + name + " not copied yet");
}

bool is_node_kind(MutantKind k) {
  return k == MutantKind::operator_ || k == MutantKind::select_0 || k == MutantKind::select_1 ||
         k == MutantKind::arms_swapped || k == MutantKind::inversion ||
         k == MutantKind::constant_bit;
}

// The ROM words a named mutant changes: (ROM, word, bits flipped).
struct RomChange {
  int rom = -1;
  int word = -1;
  std::uint64_t mask = 0;
};
std::vector<RomChange> rom_changes(const Netlist& net, const CopyEdits& edits) {
  std::vector<RomChange> changes;
  if (!edits.roms) return changes;
  std::vector<RomInfo> roms = net.roms();
  edits.roms(roms);
  for (std::size_t r = 0; r < roms.size(); ++r)
    for (std::size_t w = 0; w < roms[r].words.size(); ++w)
      if (roms[r].words[w] != net.roms()[r].words[w])
        changes.push_back({static_cast<int>(r), static_cast<int>(w),
                           roms[r].words[w] ^ net.roms()[r].words[w]});
  return changes;
}

// The edits of each of `mutants` as selected edits (CopyEdits::selected_nodes and
// selected_next_states, numbered by id), for a copy whose `selected` says which is in force.
void add_selected_edits(const Netlist& net, const std::vector<CoreMutant>& mutants, CopyEdits& edits) {
  for (const CoreMutant& m : mutants) {
    const int k = m.id;
    if (is_node_kind(m.kind)) {
      edits.selected_nodes[m.node].push_back({k, node_replacement(net, m)});
    } else if (m.kind == MutantKind::reset_value) {
      // The register holds its value XOR the flipped bit while the mutant is selected, and its
      // next state is stored XOR the same bit: after a reset it reads the flipped reset value,
      // then its own next state, as a register with that reset value would.
      const int reg = m.reg;
      const int width = net.regs()[reg].width;
      const std::uint64_t mask = std::uint64_t{1} << m.bit;
      const int q = net.regs()[reg].q_node, d = net.regs()[reg].d_node;
      const std::string name = net.regs()[reg].name;
      edits.selected_nodes[q].push_back({k, [name, width, mask](Netlist& out, const std::vector<int>&) {
        return out.binary(Op::xor_, width, copied_q(out, name), out.constant(width, mask));
      }});
      edits.selected_next_states[reg].push_back(
          {k, [d, width, mask](Netlist& out, const std::vector<int>& map) {
             return out.binary(Op::xor_, width, map.at(d), out.constant(width, mask));
           }});
    } else if (m.kind == MutantKind::register_hold) {
      const int reg = m.reg;
      const std::string name = net.regs()[reg].name;
      edits.selected_next_states[reg].push_back(
          {k, [name](Netlist& out, const std::vector<int>&) { return copied_q(out, name); }});
    } else if (m.kind == MutantKind::named) {
      const CopyEdits named = m.named->edits(net);
      for (const auto& [node, rebuild] : named.nodes) edits.selected_nodes[node].push_back({k, rebuild});
      for (const auto& [reg, rebuild] : named.next_states)
        edits.selected_next_states[reg].push_back({k, rebuild});
      if (!named.reset_values.empty() || !named.selected_nodes.empty() ||
          !named.selected_next_states.empty())
        throw std::logic_error("selectable_core: mutant " + m.named->name +
                               " has edits a selector cannot hold");
    }
    // rom_bit: through mutant_rom_word / mutant_rom_mask, no edit.
  }
}

}  // namespace

const char* kind_name(MutantKind kind) {
  for (const KindRow& row : kind_rows)
    if (row.kind == kind) return row.name;
  throw std::logic_error("kind_name: an unknown kind");
}

const std::vector<MutantKind>& all_kinds() {
  static const std::vector<MutantKind> kinds = [] {
    std::vector<MutantKind> k;
    for (const KindRow& row : kind_rows) k.push_back(row.kind);
    return k;
  }();
  return kinds;
}

std::vector<CoreMutant> list_core_mutants(const Netlist& net) {
  const std::vector<bool> reachable = reachable_nodes(net);
  const std::vector<std::string> names = signal_names(net);
  Lister lister{net, {}};
  for (std::size_t i = 0; i < net.nodes().size(); ++i)
    if (reachable[i]) lister.node_mutants(static_cast<int>(i), names[i]);
  for (std::size_t r = 0; r < net.regs().size(); ++r) lister.register_mutants(static_cast<int>(r));
  for (std::size_t r = 0; r < net.roms().size(); ++r) lister.rom_mutants(static_cast<int>(r));
  lister.named_mutants();
  return lister.list;
}

Netlist apply_core_mutant(const Netlist& net, const CoreMutant& m) {
  if (m.kind == MutantKind::named) return m.named->apply(net);
  CopyEdits edits;
  if (is_node_kind(m.kind)) {
    edits.nodes[m.node] = node_replacement(net, m);
  } else if (m.kind == MutantKind::reset_value) {
    edits.reset_values[m.reg] = net.regs()[m.reg].reset_value ^ (std::uint64_t{1} << m.bit);
  } else if (m.kind == MutantKind::register_hold) {
    const int reg = m.reg;
    edits.next_states[reg] = [reg](Netlist& out, const std::vector<int>&) {
      return out.regs()[reg].q_node;
    };
  } else if (m.kind == MutantKind::rom_bit) {
    const CoreMutant mutant = m;
    edits.roms = [mutant](std::vector<RomInfo>& roms) {
      roms.at(mutant.rom).words.at(mutant.word) ^= std::uint64_t{1} << mutant.bit;
    };
  }
  return copy_netlist(net, edits);
}

MutantInputs mutant_inputs(const Netlist& net, const CoreMutant& m) {
  MutantInputs in;
  if (m.kind == MutantKind::rom_bit) {
    in.rom_word = static_cast<std::uint64_t>(m.word);
    in.rom_mask = std::uint64_t{1} << m.bit;
    return in;
  }
  if (m.kind == MutantKind::named) {
    const std::vector<RomChange> changes = rom_changes(net, m.named->edits(net));
    if (changes.size() > 1)
      throw std::logic_error("mutant " + m.named->name + " changes more than one ROM word");
    if (!changes.empty()) {
      in.rom_word = static_cast<std::uint64_t>(changes[0].word);
      in.rom_mask = changes[0].mask;
      return in;
    }
  }
  in.select = static_cast<std::uint64_t>(m.id);
  return in;
}

Netlist selectable_core(const Netlist& net, const std::vector<CoreMutant>& mutants) {
  if (net.roms().size() != 1)
    throw std::logic_error("selectable_core: the ROM mutants' inputs address one ROM");
  if (!mutants.empty() && mutants.back().id >= (1 << mutant_select_bits))
    throw std::logic_error("selectable_core: more mutants than mutant_select can number");
  CopyEdits edits;
  // The mutation points read the selector's inputs through registers without a reset, each
  // loading its input at every clock edge: Verilator evaluates the logic that hangs off an
  // input at every eval (twice a step), the rest once a step, and with the points on the
  // inputs that was nearly all of the core. A model sets the inputs before its first clock
  // edge (MutantCoreModel: before its reset), so that the mutant is in force from its first
  // step. Made at the first point reached: the core's registers after it have other indices
  // in the copy, so that the edits below find their registers by name.
  const auto latched = [](Netlist& out, const std::string& name, int width,
                          const std::string& comment) {
    const int in = out.input(name, width, comment);
    const int reg = static_cast<int>(out.regs().size());
    const int q = out.reg(name, width, comment + " (" + name + "_i, latched at every clock edge)",
                          false);
    out.set_next(reg, in);
    return q;
  };
  auto select = std::make_shared<int>(-1);
  edits.selected = [select, latched](Netlist& out, int k) {
    if (*select < 0)
      *select = latched(out, "mutant_select", mutant_select_bits,
                        "the logic mutant in force (topo-rtlgen --list-mutants), 0: none");
    return out.binary(Op::eq, 1, *select, out.constant(mutant_select_bits, k));
  };
  // A point's mutants have consecutive ids (the list makes them together): one compare of
  // the id's distance from the first, where none of them is selected.
  edits.selected_any = [select](Netlist& out, const std::vector<int>& ks) {
    const auto [lo, hi] = std::minmax_element(ks.begin(), ks.end());
    if (*select < 0) throw std::logic_error("selectable_core: a point's range before its mutants");
    const int offset = out.binary(Op::sub, mutant_select_bits, *select,
                                  out.constant(mutant_select_bits, static_cast<std::uint64_t>(*lo)));
    return out.binary(Op::lt, 1, offset,
                      out.constant(mutant_select_bits, static_cast<std::uint64_t>(*hi - *lo + 1)));
  };
  auto rom_inputs = std::make_shared<std::pair<int, int>>(-1, -1);
  const RomInfo& rom = net.roms()[0];
  edits.rom_reads = [rom_inputs, latched, addr_bits = rom.addr_bits, data_bits = rom.data_bits](
                        Netlist& out, int read, int addr, int) {
    if (rom_inputs->first < 0) {
      rom_inputs->first = latched(out, "mutant_rom_word", addr_bits,
                                  "the ROM word whose bits mutant_rom_mask flips");
      rom_inputs->second =
          latched(out, "mutant_rom_mask", data_bits, "the bits flipped in that word, 0: none");
    }
    const int hit = out.binary(Op::eq, 1, addr, rom_inputs->first);
    return out.binary(Op::xor_, data_bits, read,
                      out.mux(hit, rom_inputs->second, out.constant(data_bits, 0)));
  };
  add_selected_edits(net, mutants, edits);
  return copy_netlist(net, edits);
}

namespace {

// The logic mutants' positions in `mutants` (every kind but rom_bit).
std::vector<std::size_t> logic_positions(const std::vector<CoreMutant>& mutants) {
  std::vector<std::size_t> logic;
  for (std::size_t i = 0; i < mutants.size(); ++i)
    if (mutants[i].kind != MutantKind::rom_bit) logic.push_back(i);
  return logic;
}

void check_part(int parts, int part) {
  if (parts < 1 || part < 0 || part >= parts)
    throw std::logic_error("part " + std::to_string(part) + " of " + std::to_string(parts) +
                           " mutant models");
}

}  // namespace

std::vector<CoreMutant> part_mutants(const std::vector<CoreMutant>& mutants, int parts, int part) {
  check_part(parts, part);
  const std::vector<std::size_t> logic = logic_positions(mutants);
  const std::size_t n = logic.size();
  const std::size_t from = n * static_cast<std::size_t>(part) / static_cast<std::size_t>(parts);
  const std::size_t to = n * static_cast<std::size_t>(part + 1) / static_cast<std::size_t>(parts);
  std::vector<CoreMutant> out;
  for (std::size_t i = from; i < to; ++i) out.push_back(mutants[logic[i]]);
  for (const CoreMutant& m : mutants)
    if (m.kind == MutantKind::rom_bit) out.push_back(m);
  std::sort(out.begin(), out.end(), [](const CoreMutant& a, const CoreMutant& b) { return a.id < b.id; });
  return out;
}

int mutant_part(const std::vector<CoreMutant>& mutants, int parts, int id) {
  check_part(parts, 0);
  if (id == 0) return 0;
  const std::vector<std::size_t> logic = logic_positions(mutants);
  for (std::size_t k = 0; k < logic.size(); ++k)
    if (mutants[logic[k]].id == id)
      for (int p = 0; p < parts; ++p)
        if (k < logic.size() * static_cast<std::size_t>(p + 1) / static_cast<std::size_t>(parts))
          return p;
  for (const CoreMutant& m : mutants)
    if (m.id == id) return 0;  // a ROM bit
  throw std::logic_error("mutant_part: no mutant " + std::to_string(id));
}

std::vector<bool> mutant_reach(const Netlist& net, const CoreMutant& mutant) {
  std::vector<bool> in(net.nodes().size(), false);
  if (is_node_kind(mutant.kind)) in[mutant.node] = true;
  if (mutant.kind == MutantKind::reset_value || mutant.kind == MutantKind::register_hold)
    in[net.regs()[mutant.reg].q_node] = true;
  if (mutant.kind == MutantKind::rom_bit)
    for (std::size_t i = 0; i < net.nodes().size(); ++i)
      if (net.nodes()[i].op == Op::rom_read && net.nodes()[i].index == mutant.rom) in[i] = true;
  if (mutant.kind == MutantKind::named) {
    const CopyEdits e = mutant.named->edits(net);
    for (const auto& [node, rebuild] : e.nodes) in[node] = true;
    for (const auto& [reg, rebuild] : e.next_states) in[net.regs()[reg].q_node] = true;
    for (const RomChange& c : rom_changes(net, e))
      for (std::size_t i = 0; i < net.nodes().size(); ++i)
        if (net.nodes()[i].op == Op::rom_read && net.nodes()[i].index == c.rom) in[i] = true;
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < net.nodes().size(); ++i) {
      const Node& n = net.nodes()[i];
      if (in[i]) continue;
      bool reached = false;
      for (int operand : {n.a, n.b, n.c}) reached = reached || (operand >= 0 && in[operand]);
      if (reached) in[i] = changed = true;
    }
    for (const RegInfo& r : net.regs())
      if (in[r.d_node] && !in[r.q_node]) in[r.q_node] = changed = true;
    for (std::size_t m = 0; m < net.memories().size(); ++m) {
      const MemInfo& mem = net.memories()[m];
      bool reached = false;
      for (int port : {mem.we, mem.waddr, mem.wdata}) reached = reached || (port >= 0 && in[port]);
      if (!reached) continue;
      for (std::size_t i = 0; i < net.nodes().size(); ++i) {
        const Node& n = net.nodes()[i];
        if (n.op == Op::mem_read && n.index == static_cast<int>(m) && !in[i]) in[i] = changed = true;
      }
    }
  }
  return in;
}

namespace {

// The miter of the core `net` and `mutant` (the gate), where only `cone` (the change's reach,
// one flag per node of `net`) is built twice; `free_reset_bits`: the registers whose gate copy
// resets to the core's reset value XOR a free constant in those bits (the mutant is then the
// core itself).
Netlist build_miter(const Netlist& net, const Netlist& mutant, const std::vector<bool>& cone,
                    const std::map<int, std::uint64_t>& free_reset_bits) {
  Netlist out;
  for (const RomInfo& rom : net.roms()) out.add_rom(rom);
  std::vector<RomInfo> gate_roms = mutant.roms();
  std::vector<int> gate_rom_index(gate_roms.size());
  for (std::size_t r = 0; r < gate_roms.size(); ++r) {
    if (gate_roms[r].words == net.roms()[r].words) {
      gate_rom_index[r] = static_cast<int>(r);
      continue;
    }
    gate_roms[r].name += "_mutant";
    gate_rom_index[r] = out.add_rom(gate_roms[r]);
  }
  for (const MemInfo& mem : net.memories())
    out.add_memory(mem.name, mem.addr_bits, mem.data_bits, mem.comment);
  std::vector<int> gold(net.nodes().size(), -1);
  const std::function<int(int)> at_gold = [&](int id) { return gold.at(id); };
  for (std::size_t i = 0; i < net.nodes().size(); ++i) {
    const Node& n = net.nodes()[i];
    if (n.op == Op::input) {
      const PortInfo& p = net.inputs()[n.index];
      gold[i] = out.input(p.name, p.width, p.comment);
    } else if (n.op == Op::reg_q) {
      const RegInfo& r = net.regs()[n.index];
      gold[i] = out.reg(r.name, r.width, r.comment, r.reset, r.keep, r.reset_value);
    } else {
      gold[i] = copy_node(net, out, static_cast<int>(i), at_gold);
    }
  }
  for (std::size_t r = 0; r < net.regs().size(); ++r)
    out.set_next(static_cast<int>(r), gold[net.regs()[r].d_node]);
  for (std::size_t m = 0; m < net.memories().size(); ++m) {
    const MemInfo& mem = net.memories()[m];
    out.set_write(static_cast<int>(m), gold[mem.we], gold[mem.waddr], gold[mem.wdata]);
  }
  // A memory whose write port the change reaches is built twice; the others are shared.
  std::vector<int> gate_memory(mutant.memories().size(), -1);
  for (std::size_t m = 0; m < mutant.memories().size(); ++m) {
    const MemInfo& mem = net.memories()[m];
    bool reached = false;
    for (int port : {mem.we, mem.waddr, mem.wdata}) reached = reached || cone[port];
    gate_memory[m] = reached ? out.add_memory(mem.name + "_mutant", mem.addr_bits, mem.data_bits,
                                              mem.comment)
                             : static_cast<int>(m);
  }

  // The gate: the mutant's nodes, shared with the gold's where the change cannot reach. The
  // mutant's ids may differ from the core's past an edit, so it is walked on its own.
  std::vector<int> gate(mutant.nodes().size(), -1);
  const std::vector<bool> gate_cone = [&] {
    // A node of the mutant is outside the change's reach when it is the core's node of the
    // same id and that one is outside the cone (ids agree up to the first edited node).
    std::vector<bool> c(mutant.nodes().size(), true);
    for (std::size_t i = 0; i < mutant.nodes().size() && i < net.nodes().size(); ++i) {
      const Node& a = mutant.nodes()[i];
      const Node& b = net.nodes()[i];
      const bool same = a.op == b.op && a.width == b.width && a.a == b.a && a.b == b.b &&
                        a.c == b.c && a.value == b.value && a.lo == b.lo && a.index == b.index;
      if (!same) break;
      c[i] = cone[i];
    }
    return c;
  }();
  std::vector<int> gate_regs(mutant.regs().size(), -1);
  // The gate's value of each register built twice: its register's output, but for the one of
  // any reset value, which stores its value XOR a free constant and reads it back through the
  // same XOR: after a reset it reads the core's reset value XOR that constant (any value), then
  // its own next state, as a register with that reset value would. The constant is taken from
  // a free input in the cycle of the first reset and held from then on; before the first reset
  // nothing is XORed in, so that from a power-up of every register at 0 (the iCE40's, the one
  // ABC's PDR starts from) the register powers up at 0 as the mutant's would, and from any
  // power-up the constant may be anything too.
  std::vector<int> gate_q(mutant.regs().size(), -1);
  // Per register of free_reset_bits: the free constant's registers and nodes.
  struct FreeReset {
    int delta = -1;    // the held constant's register
    int armed = -1;    // its "a reset has been" flag's register
    int applied = -1;  // the constant while armed, else 0: what the register XORs in
    int input = -1;    // the free value the constant is taken from (its free bits alone)
  };
  std::map<int, FreeReset> free_resets;
  const std::function<int(int)> at_gate = [&](int id) { return gate.at(id); };
  for (std::size_t i = 0; i < mutant.nodes().size(); ++i) {
    const Node& n = mutant.nodes()[i];
    if (!gate_cone[i]) {
      gate[i] = gold[i];
    } else if (n.op == Op::input) {
      // The core's inputs are shared; one of the gate's own (a selector) is the miter's too.
      if (n.index < static_cast<int>(net.inputs().size())) {
        gate[i] = gold[net.inputs()[n.index].node];
      } else {
        const PortInfo& p = mutant.inputs()[n.index];
        gate[i] = out.input(p.name, p.width, p.comment);
      }
    } else if (n.op == Op::reg_q) {
      const RegInfo& r = mutant.regs()[n.index];
      gate_regs[n.index] = static_cast<int>(out.regs().size());
      gate[i] = out.reg(r.name + "_mutant", r.width, r.comment, r.reset, r.keep, r.reset_value);
      if (const auto bits = free_reset_bits.find(n.index); bits != free_reset_bits.end()) {
        FreeReset& f = free_resets[n.index];
        f.input = out.input(r.name + "_any_reset", r.width,
                            "any reset value of " + r.name + ": the value XORed in, taken at "
                            "the first reset");
        if (bits->second != width_mask(r.width))
          f.input = out.binary(Op::and_, r.width, f.input, out.constant(r.width, bits->second));
        f.delta = static_cast<int>(out.regs().size());
        const int delta = out.reg(r.name + "_reset_delta", r.width,
                                  "any reset value of " + r.name + ": XORed in, held from the "
                                  "first reset on", false);
        f.armed = static_cast<int>(out.regs().size());
        const int armed = out.reg(r.name + "_reset_armed", 1,
                                  "any reset value of " + r.name + ": a reset has been", true,
                                  false, 1);
        f.applied = out.mux(armed, delta, out.constant(r.width, 0));
        gate[i] = out.binary(Op::xor_, r.width, gate[i], f.applied);
      }
      gate_q[n.index] = gate[i];
    } else if (n.op == Op::rom_read) {
      gate[i] = out.rom_read(gate_rom_index[n.index], gate[n.a]);
    } else if (n.op == Op::mem_read) {
      gate[i] = out.mem_read(gate_memory[n.index], gate[n.a]);
    } else {
      gate[i] = copy_node(mutant, out, static_cast<int>(i), at_gate);
    }
  }
  for (std::size_t r = 0; r < mutant.regs().size(); ++r) {
    if (gate_regs[r] < 0) {
      // Shared with the gold's: its next state must be the same node, or it is in the cone.
      if (gate[mutant.regs()[r].d_node] != gold[net.regs()[r].d_node])
        throw std::logic_error("miter_netlist: register " + mutant.regs()[r].name +
                               " outside the cone with another next state");
      continue;
    }
    if (const auto f = free_resets.find(static_cast<int>(r)); f != free_resets.end()) {
      // A reset loads the register's reset value and arms the flag; the constant is the input
      // until then. Without a reset the register stores its next state XOR what it XORs in.
      const FreeReset& any = f->second;
      const int delta = out.regs()[any.delta].q_node, armed = out.regs()[any.armed].q_node;
      out.set_next(gate_regs[r], out.binary(Op::xor_, mutant.regs()[r].width,
                                            gate[mutant.regs()[r].d_node], any.applied));
      out.set_next(any.delta, out.mux(armed, delta, any.input));
      out.set_next(any.armed, armed);
      continue;
    }
    out.set_next(gate_regs[r], gate[mutant.regs()[r].d_node]);
  }
  for (const auto& [reg, bits] : free_reset_bits)
    if (!free_resets.count(reg))
      throw std::logic_error("miter_netlist: register " + net.regs()[reg].name +
                             " is not built twice");
  for (std::size_t m = 0; m < mutant.memories().size(); ++m) {
    if (gate_memory[m] == static_cast<int>(m)) continue;
    const MemInfo& mem = mutant.memories()[m];
    out.set_write(gate_memory[m], gate[mem.we], gate[mem.waddr], gate[mem.wdata]);
  }
  int differ = out.constant(1, 0);
  for (std::size_t o = 0; o < net.outputs().size(); ++o) {
    const int g = gold[net.outputs()[o].node], x = gate[mutant.outputs()[o].node];
    differ = out.binary(Op::or_, 1, differ, out.binary(Op::ne, 1, g, x));
  }
  out.output("differ", differ, "an output of the mutant differs from the core's this cycle");
  // The same from the cycle after the first reset on: the core's contract (the board's reset
  // synchronizer holds the core in reset from power-up until the clock runs), the claim that
  // ABC's PDR proves from the iCE40's power-up (every register 0, this flag too).
  const int reset_seen_reg = static_cast<int>(out.regs().size());
  const int reset_seen = out.reg("reset_seen", 1, "a reset has been", true, false, 1);
  out.set_next(reset_seen_reg, reset_seen);
  out.output("differ_after_reset", out.binary(Op::and_, 1, differ, reset_seen),
             "an output of the mutant differs from the core's this cycle, after a reset");
  // Every register built twice holds the same value in both (and no memory is built twice):
  // from such a state on, a mutant that changes only a reset value behaves as the core.
  int converged = out.constant(1, 1);
  for (std::size_t r = 0; r < mutant.regs().size(); ++r)
    if (gate_regs[r] >= 0)
      converged = out.binary(Op::and_, 1, converged,
                             out.binary(Op::eq, 1, gold[net.regs()[r].q_node], gate_q[r]));
  for (std::size_t m = 0; m < gate_memory.size(); ++m)
    if (gate_memory[m] != static_cast<int>(m)) converged = out.constant(1, 0);
  out.output("converged", converged, "the mutant's registers equal the core's");
  // The same over the registers alone, memories aside: the state at power-up, when every
  // register holds any value, the same in both copies (a memory built twice starts with any
  // contents in each, which only makes a proof from there stronger).
  int init_equal = out.constant(1, 1);
  for (std::size_t r = 0; r < mutant.regs().size(); ++r)
    if (gate_regs[r] >= 0)
      init_equal = out.binary(Op::and_, 1, init_equal,
                              out.binary(Op::eq, 1, gold[net.regs()[r].q_node], gate_q[r]));
  // One flag per register built twice, for a proof that looks for the registers that agree
  // in both copies in every reachable state (topo-mutants' candidate invariants).
  for (std::size_t r = 0; r < mutant.regs().size(); ++r)
    if (gate_regs[r] >= 0)
      out.output("same_" + mutant.regs()[r].name,
                 out.binary(Op::eq, 1, gold[net.regs()[r].q_node], gate_q[r]),
                 "register " + mutant.regs()[r].name + " holds the same value in both");
  out.output("init_equal", init_equal, "the mutant's registers equal the core's (memories aside)");
  out.check();
  return out;
}

}  // namespace

Netlist miter_netlist(const Netlist& net, const CoreMutant& mutant, bool any_reset_value) {
  if (!any_reset_value) return build_miter(net, apply_core_mutant(net, mutant), mutant_reach(net, mutant), {});
  if (mutant.kind != MutantKind::reset_value)
    throw std::logic_error("miter_netlist: any reset value asked of a " +
                           std::string(kind_name(mutant.kind)) + " mutant");
  // The gate is the core itself, its register the free constant of build_miter.
  return build_miter(net, net, mutant_reach(net, mutant),
                     {{mutant.reg, width_mask(net.regs()[mutant.reg].width)}});
}

Netlist logic_mutants_miter(const Netlist& net, const std::vector<CoreMutant>& mutants) {
  if (mutants.empty()) throw std::logic_error("logic_mutants_miter: no mutant");
  for (const CoreMutant& m : mutants) {
    if (!is_node_kind(m.kind) && m.kind != MutantKind::register_hold)
      throw std::logic_error("logic_mutants_miter: a " + std::string(kind_name(m.kind)) + " mutant");
    if (m.id >= (1 << mutant_select_bits))
      throw std::logic_error("logic_mutants_miter: more mutants than mutant_select can number");
  }
  // The selector is a free input of every cycle, not latched: the mutant in force may change
  // at any cycle, the first included, so that each mutant held from power-up is one of the
  // miter's input sequences.
  CopyEdits edits;
  auto select = std::make_shared<int>(-1);
  edits.selected = [select](Netlist& out, int k) {
    if (*select < 0)
      *select = out.input("mutant_select", mutant_select_bits,
                          "the mutant in force this cycle (any of the set, or none)");
    return out.binary(Op::eq, 1, *select, out.constant(mutant_select_bits, static_cast<std::uint64_t>(k)));
  };
  add_selected_edits(net, mutants, edits);
  // Built twice whole: the gate's node ids are not the core's past the first point.
  return build_miter(net, copy_netlist(net, edits), std::vector<bool>(net.nodes().size(), true), {});
}

Netlist reset_values_miter(const Netlist& net, const std::vector<CoreMutant>& mutants) {
  if (mutants.empty()) throw std::logic_error("reset_values_miter: no mutant");
  std::vector<bool> cone(net.nodes().size(), false);
  std::map<int, std::uint64_t> bits;
  for (const CoreMutant& m : mutants) {
    if (m.kind != MutantKind::reset_value)
      throw std::logic_error("reset_values_miter: a " + std::string(kind_name(m.kind)) + " mutant");
    const std::vector<bool> reach = mutant_reach(net, m);
    for (std::size_t i = 0; i < cone.size(); ++i) cone[i] = cone[i] || reach[i];
    bits[m.reg] |= std::uint64_t{1} << m.bit;
  }
  return build_miter(net, net, cone, bits);
}

}  // namespace topo::hls
