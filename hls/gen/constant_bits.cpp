// The constant register bits of a recorded netlist and the ROM bits its reads use
// (topo_hls/constant_bits.hpp).
#include "topo_hls/constant_bits.hpp"

#include <stdexcept>

namespace topo::hls {

namespace {

// What is known of a node's value: the bits of `mask` are `value`.
struct Known {
  std::uint64_t mask = 0;
  std::uint64_t value = 0;
};

Known all_known(int width, std::uint64_t value) {
  return {width_mask(width), value & width_mask(width)};
}

// The words of a ROM that the core can address: those with a label (the kernel labels every
// word its address can select, e.g. the selection ROM's {table, row} of a table and a row that
// exist; topo_hls/kernel/table.hpp), every word of a ROM without labels.
bool addressable(const RomInfo& rom, std::size_t word) {
  for (const std::string& label : rom.word_labels)
    if (!label.empty()) return !rom.word_labels[word].empty();
  return true;
}

// The bits of ROM `rom` that are one value in every word the core can address with an address
// of the known bits `addr`.
Known rom_column(const RomInfo& rom, const Known& addr) {
  std::uint64_t ones = width_mask(rom.data_bits), zeros = width_mask(rom.data_bits);
  bool any_word = false;
  for (std::size_t w = 0; w < rom.words.size(); ++w) {
    if ((w & addr.mask) != addr.value || !addressable(rom, w)) continue;
    any_word = true;
    ones &= rom.words[w];
    zeros &= ~rom.words[w];
  }
  if (!any_word) return {};
  return {ones | zeros, ones};
}

// The known bits of every node, from the assumed constant bits of the registers.
std::vector<Known> known_bits(const Netlist& net, const std::vector<ConstantBits>& assumed) {
  const std::vector<Node>& nodes = net.nodes();
  std::vector<Known> k(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Node& n = nodes[i];
    const std::uint64_t m = width_mask(n.width);
    const Known a = n.a >= 0 ? k[n.a] : Known{};
    const Known b = n.b >= 0 ? k[n.b] : Known{};
    const Known c = n.c >= 0 ? k[n.c] : Known{};
    const auto full = [&](const Known& x, int node) {
      return node >= 0 && x.mask == width_mask(nodes[node].width);
    };
    Known r;
    switch (n.op) {
      case Op::constant: r = all_known(n.width, n.value); break;
      case Op::reg_q: r = {assumed[n.index].mask, assumed[n.index].value}; break;
      case Op::input:
      case Op::mem_read: break;
      case Op::rom_read: r = rom_column(net.roms()[n.index], a); break;
      case Op::not_: r = {a.mask, ~a.value & a.mask}; break;
      case Op::and_: {
        const std::uint64_t zero = (a.mask & ~a.value) | (b.mask & ~b.value);
        const std::uint64_t one = a.mask & b.mask & a.value & b.value;
        r = {zero | one, one};
        break;
      }
      case Op::or_: {
        const std::uint64_t one = (a.mask & a.value) | (b.mask & b.value);
        const std::uint64_t zero = a.mask & b.mask & ~a.value & ~b.value;
        r = {zero | one, one};
        break;
      }
      case Op::xor_: r = {a.mask & b.mask, (a.value ^ b.value) & a.mask & b.mask}; break;
      case Op::mux:
        if (a.mask & 1) {
          r = a.value ? b : c;
        } else {
          const std::uint64_t same = b.mask & c.mask & ~(b.value ^ c.value);
          r = {same, b.value & same};
        }
        break;
      case Op::slice: r = {(a.mask >> n.lo) & m, (a.value >> n.lo) & m}; break;
      case Op::concat: {
        const int lo_width = nodes[n.b].width;
        r = {(a.mask << lo_width) | b.mask, (a.value << lo_width) | b.value};
        break;
      }
      case Op::any:
        if (a.mask & a.value)
          r = all_known(1, 1);
        else if (full(a, n.a))
          r = all_known(1, 0);
        break;
      default: {
        // Arithmetic and compares: known when every operand is.
        const int arity = op_info(n.op).arity;
        if (!full(a, n.a) || (arity >= 2 && !full(b, n.b)) || (arity >= 3 && !full(c, n.c)))
          break;
        Operands o;
        o.a = a.value;
        o.b = b.value;
        o.c = c.value;
        o.width = n.width;
        o.lo = n.lo;
        if (n.b >= 0) o.b_width = nodes[n.b].width;
        r = all_known(n.width, op_eval(n.op, o));
        break;
      }
    }
    r.mask &= m;
    r.value &= r.mask;
    k[i] = r;
  }
  return k;
}

}  // namespace

std::vector<ConstantBits> constant_register_bits(const Netlist& net) {
  net.check();
  const std::vector<RegInfo>& regs = net.regs();
  // Start from every bit constant (a register with a reset at its reset value; one without at
  // what it first loads, 0 until that is known) and drop what a step does not reproduce. A bit
  // of a register without a reset may take its value once (from the first assumption's 0 to
  // the value it loads); a bit whose loaded value changes again is dropped, so that this ends.
  std::vector<ConstantBits> assumed(regs.size());
  std::vector<std::uint64_t> value_set(regs.size(), 0);  // no-reset bits whose value is taken
  for (std::size_t i = 0; i < regs.size(); ++i)
    assumed[i] = {width_mask(regs[i].width), regs[i].reset ? regs[i].reset_value : 0};
  for (bool changed = true; changed;) {
    changed = false;
    const std::vector<Known> k = known_bits(net, assumed);
    for (std::size_t i = 0; i < regs.size(); ++i) {
      const RegInfo& r = regs[i];
      ConstantBits& s = assumed[i];
      int loaded = r.d_node;
      const Node& d = net.nodes()[r.d_node];
      if (!r.reset && d.op == Op::mux && d.c == r.q_node && net.is_enable_mux(r.d_node))
        loaded = d.b;  // what it loads; while it holds, it keeps that
      const Known& x = k[loaded];
      std::uint64_t keep = s.mask & x.mask;
      if (r.reset) {
        keep &= ~(x.value ^ s.value);
      } else {
        const std::uint64_t differs = keep & (x.value ^ s.value);
        keep &= ~(differs & value_set[i]);  // a second change: not constant
        value_set[i] |= keep;
      }
      const ConstantBits next{keep, (r.reset ? s.value : x.value) & keep};
      if (next.mask != s.mask || next.value != s.value) {
        s = next;
        changed = true;
      }
    }
  }
  return assumed;
}

namespace {
// The runs of equal bits of `mask` over `width` bits, from the most significant: {lo, length,
// set}.
struct Run {
  int lo, length;
  bool set;
};
std::vector<Run> runs(std::uint64_t mask, int width) {
  std::vector<Run> out;
  for (int hi = width - 1; hi >= 0;) {
    const bool set = (mask >> hi) & 1;
    int lo = hi;
    while (lo > 0 && (((mask >> (lo - 1)) & 1) != 0) == set) --lo;
    out.push_back({lo, hi - lo + 1, set});
    hi = lo - 1;
  }
  return out;
}
}  // namespace

int widen_register(Netlist& net, int narrow, int width, const ConstantBits& fixed) {
  int value = -1;
  int held_lo = net.nodes().at(narrow).width;  // the narrow register's bits, from the top
  for (const Run& r : runs(fixed.mask, width)) {
    int part;
    if (r.set) {
      part = net.constant(r.length, fixed.value >> r.lo);
    } else {
      held_lo -= r.length;
      part = net.slice(r.length, narrow, held_lo);
    }
    value = value < 0 ? part : net.concat(value, part);
  }
  if (held_lo != 0) throw std::logic_error("widen_register: the register's width is not its held bits'");
  return value;
}

std::string constant_bits_note(int width, const ConstantBits& fixed) {
  auto list = [&](std::uint64_t mask) {
    std::string text;
    for (const Run& r : runs(mask, width)) {
      if (!r.set) continue;
      if (!text.empty()) text += ", ";
      text += std::to_string(r.lo + r.length - 1);
      if (r.length > 1) text += ":" + std::to_string(r.lo);
    }
    return text;
  };
  const std::uint64_t ones = fixed.value & fixed.mask, zeros = fixed.mask & ~fixed.value;
  std::string note = " (bits " + list(width_mask(width) & ~fixed.mask) + " of " +
                     std::to_string(width) + "; ";
  if (ones && zeros)
    note += (ones & (ones - 1) ? "bits " : "bit ") + list(ones) + " always 1, the others always 0)";
  else
    note += std::string(ones ? "the others always 1)" : "the others always 0)");
  return note;
}

int held_bits(Netlist& net, int node, std::uint64_t fixed_mask) {
  int value = -1;
  for (const Run& r : runs(fixed_mask, net.nodes().at(node).width)) {
    if (r.set) continue;
    const int part = net.slice(r.length, node, r.lo);
    value = value < 0 ? part : net.concat(value, part);
  }
  if (value < 0) throw std::logic_error("held_bits: every bit is constant");
  return value;
}

std::vector<std::uint64_t> rom_bits_read(const Netlist& net, int rom_index) {
  const RomInfo& rom = net.roms().at(rom_index);
  const std::vector<Node>& nodes = net.nodes();
  const std::vector<bool> live = reachable_nodes(net);
  // The bits of each read node that its users take.
  std::vector<std::uint64_t> used(nodes.size(), 0);
  auto use_all = [&](int id) {
    if (id >= 0) used[id] = width_mask(nodes[id].width);
  };
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Node& n = nodes[i];
    if (!live[i]) continue;
    if (n.op == Op::slice) {
      used[n.a] |= width_mask(n.width) << n.lo;
    } else {
      use_all(n.a);
      use_all(n.b);
      use_all(n.c);
    }
  }
  for (const RegInfo& r : net.regs()) use_all(r.d_node);
  for (const PortInfo& p : net.outputs()) use_all(p.node);
  for (const MemInfo& m : net.memories()) {
    use_all(m.we);
    use_all(m.waddr);
    use_all(m.wdata);
  }
  // The address's constant bits, from constants alone (no assumption about registers).
  const std::vector<Known> k = known_bits(net, std::vector<ConstantBits>(net.regs().size()));
  std::vector<std::uint64_t> bits(rom.words.size(), 0);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Node& n = nodes[i];
    if (n.op != Op::rom_read || n.index != rom_index || used[i] == 0) continue;
    const Known& addr = k[n.a];
    for (std::size_t w = 0; w < bits.size(); ++w)
      if ((w & addr.mask) == addr.value) bits[w] |= used[i];
  }
  return bits;
}

}  // namespace topo::hls
