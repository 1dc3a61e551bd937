// The netlist bit-blasted into an and-inverter graph (aiger.hpp). Each operation becomes the
// textbook circuit of its bits (ripple adders, a borrow chain for the compare, a barrel
// shifter, mux trees for the ROM and memory reads); the graph hashes its AND gates and folds
// constants, so that a ROM read at a constant address is its word and a mux of equal arms is
// the arm.
#include "aiger.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace topo::hls {

namespace {

using Lit = std::uint32_t;  // 2 * variable + 1 if negated; variable 0 is the constant false
using Bits = std::vector<Lit>;  // LSB first
constexpr Lit lit_false = 0;
constexpr Lit lit_true = 1;
Lit negate(Lit a) { return a ^ 1u; }

// The graph: inputs, then latches, then AND gates in the order made (each gate's operands
// made before it, as the binary format requires).
class Graph {
 public:
  Graph(std::uint32_t inputs, std::uint32_t latches)
      : inputs_(inputs), latches_(latches), next_(latches, lit_false) {}

  Lit input(std::uint32_t i) const { return 2 * (1 + i); }
  Lit latch(std::uint32_t l) const { return 2 * (1 + inputs_ + l); }
  void set_next(std::uint32_t l, Lit next) { next_.at(l) = next; }
  void add_output(Lit o) { outputs_.push_back(o); }

  Lit and2(Lit a, Lit b) {
    if (a > b) std::swap(a, b);
    if (a == lit_false) return lit_false;
    if (a == lit_true || a == b) return b;
    if (a == negate(b)) return lit_false;
    const std::uint64_t key = (std::uint64_t{b} << 32) | a;
    const auto [at, fresh] = gates_.emplace(key, 0);
    if (fresh) {
      ands_.emplace_back(b, a);
      at->second = 2 * (inputs_ + latches_ + static_cast<std::uint32_t>(ands_.size()));
    }
    return at->second;
  }
  Lit or2(Lit a, Lit b) { return negate(and2(negate(a), negate(b))); }
  Lit xor2(Lit a, Lit b) { return or2(and2(a, negate(b)), and2(negate(a), b)); }
  Lit mux(Lit select, Lit then, Lit otherwise) {
    if (then == otherwise) return then;
    return or2(and2(select, then), and2(negate(select), otherwise));
  }

  // aiger 1.9, binary: the header, the latches' next states (no initial value: 0), the
  // outputs, then each gate as two deltas in the 7-bit variable-length code.
  std::string binary() const {
    const std::uint32_t gates = static_cast<std::uint32_t>(ands_.size());
    std::string out = "aig " + std::to_string(inputs_ + latches_ + gates) + " " +
                      std::to_string(inputs_) + " " + std::to_string(latches_) + " " +
                      std::to_string(outputs_.size()) + " " + std::to_string(gates) + "\n";
    for (Lit n : next_) out += std::to_string(n) + "\n";
    for (Lit o : outputs_) out += std::to_string(o) + "\n";
    for (std::uint32_t k = 0; k < gates; ++k) {
      const Lit lhs = 2 * (inputs_ + latches_ + k + 1);
      put_delta(out, lhs - ands_[k].first);
      put_delta(out, ands_[k].first - ands_[k].second);
    }
    return out;
  }

 private:
  static void put_delta(std::string& out, std::uint32_t x) {
    while (x & ~0x7fu) {
      out += static_cast<char>((x & 0x7f) | 0x80);
      x >>= 7;
    }
    out += static_cast<char>(x);
  }

  std::uint32_t inputs_, latches_;
  std::vector<Lit> next_;
  std::vector<Lit> outputs_;
  std::vector<std::pair<Lit, Lit>> ands_;  // (rhs0, rhs1), rhs0 >= rhs1
  std::unordered_map<std::uint64_t, Lit> gates_;
};

Bits constant_bits(std::uint64_t value, int width) {
  Bits out(width);
  for (int i = 0; i < width; ++i) out[i] = i < 64 && ((value >> i) & 1) ? lit_true : lit_false;
  return out;
}

// `v` zero-extended or cut to `width` bits.
Bits resized(Bits v, int width) {
  v.resize(width, lit_false);
  return v;
}

Lit any_bit(Graph& g, const Bits& v) {
  Lit out = lit_false;
  for (Lit b : v) out = g.or2(out, b);
  return out;
}

// a + b + carry_in, `width` bits; the carry out in `carry_out` when asked.
Bits add(Graph& g, const Bits& a, const Bits& b, Lit carry_in, int width, Lit* carry_out = nullptr) {
  Bits out(width);
  Lit carry = carry_in;
  for (int i = 0; i < width; ++i) {
    const Lit half = g.xor2(a[i], b[i]);
    out[i] = g.xor2(half, carry);
    carry = g.or2(g.and2(a[i], b[i]), g.and2(carry, half));
  }
  if (carry_out) *carry_out = carry;
  return out;
}

Lit equal(Graph& g, const Bits& a, const Bits& b) {
  Lit out = lit_true;
  for (std::size_t i = 0; i < a.size(); ++i) out = g.and2(out, negate(g.xor2(a[i], b[i])));
  return out;
}

// Unsigned a < b: the borrow chain from the LSB up.
Lit less(Graph& g, const Bits& a, const Bits& b) {
  Lit lt = lit_false;
  for (std::size_t i = 0; i < a.size(); ++i)
    lt = g.or2(g.and2(negate(a[i]), b[i]), g.and2(negate(g.xor2(a[i], b[i])), lt));
  return lt;
}

// a << amount, a's width; an amount at or past the width gives 0 (ops.hpp's shl).
Bits shift_left(Graph& g, Bits a, const Bits& amount) {
  const int width = static_cast<int>(a.size());
  Lit too_far = lit_false;
  for (std::size_t j = 0; j < amount.size(); ++j) {
    if (j >= 31 || (1 << j) >= width) {
      too_far = g.or2(too_far, amount[j]);
      continue;
    }
    const int step = 1 << j;
    Bits shifted(width, lit_false);
    for (int i = step; i < width; ++i) shifted[i] = a[i - step];
    for (int i = 0; i < width; ++i) a[i] = g.mux(amount[j], shifted[i], a[i]);
  }
  for (Lit& bit : a) bit = g.and2(bit, negate(too_far));
  return a;
}

Bits mux_bits(Graph& g, Lit select, const Bits& then, const Bits& otherwise) {
  Bits out(then.size());
  for (std::size_t i = 0; i < then.size(); ++i) out[i] = g.mux(select, then[i], otherwise[i]);
  return out;
}

// words[address], a mux tree over the address bits from the LSB up; an address past the
// words reads 0 (`width` bits each).
Bits read_word(Graph& g, std::vector<Bits> words, const Bits& address, int width) {
  words.resize(std::size_t{1} << address.size(), Bits(width, lit_false));
  for (Lit bit : address) {
    std::vector<Bits> half(words.size() / 2);
    for (std::size_t k = 0; k < half.size(); ++k) half[k] = mux_bits(g, bit, words[2 * k + 1], words[2 * k]);
    words = std::move(half);
  }
  return words.at(0);
}

// The node's value from its operands' (values of earlier nodes).
Bits blast(Graph& g, const Netlist& net, const Node& n, const std::vector<Bits>& value) {
  const int w = n.width;
  const auto operand = [&](int id, int width) { return resized(value.at(id), width); };
  const auto same_width = [&](int& width) {
    width = std::max(value.at(n.a).size(), value.at(n.b).size());
    return std::make_pair(operand(n.a, width), operand(n.b, width));
  };
  Bits out(w, lit_false);
  switch (n.op) {
    case Op::constant: return constant_bits(n.value, w);
    case Op::not_: {
      out = operand(n.a, w);
      for (Lit& b : out) b = negate(b);
      return out;
    }
    case Op::and_:
    case Op::or_:
    case Op::xor_: {
      const Bits a = operand(n.a, w), b = operand(n.b, w);
      for (int i = 0; i < w; ++i)
        out[i] = n.op == Op::and_ ? g.and2(a[i], b[i]) : n.op == Op::or_ ? g.or2(a[i], b[i]) : g.xor2(a[i], b[i]);
      return out;
    }
    case Op::add: return add(g, operand(n.a, w), operand(n.b, w), lit_false, w);
    case Op::sub: {
      Bits b = operand(n.b, w);
      for (Lit& bit : b) bit = negate(bit);
      return add(g, operand(n.a, w), b, lit_true, w);
    }
    case Op::eq:
    case Op::ne: {
      int width = 0;
      const auto [a, b] = same_width(width);
      const Lit e = equal(g, a, b);
      return resized({n.op == Op::eq ? e : negate(e)}, w);
    }
    case Op::lt: {
      int width = 0;
      const auto [a, b] = same_width(width);
      return resized({less(g, a, b)}, w);
    }
    case Op::shl: return shift_left(g, operand(n.a, w), value.at(n.b));
    case Op::mux: return mux_bits(g, any_bit(g, value.at(n.a)), operand(n.b, w), operand(n.c, w));
    case Op::slice: {
      const Bits& a = value.at(n.a);
      for (int i = 0; i < w; ++i)
        out[i] = n.lo + i < static_cast<int>(a.size()) ? a[n.lo + i] : lit_false;
      return out;
    }
    case Op::concat: {
      out = value.at(n.b);  // the low part
      const Bits& high = value.at(n.a);
      out.insert(out.end(), high.begin(), high.end());
      return resized(out, w);
    }
    case Op::any: return resized({any_bit(g, value.at(n.a))}, w);
    case Op::rom_read: {
      const RomInfo& rom = net.roms().at(n.index);
      std::vector<Bits> words;
      for (std::uint64_t word : rom.words) words.push_back(constant_bits(word, w));
      return read_word(g, words, resized(value.at(n.a), rom.addr_bits), w);
    }
    case Op::input:
    case Op::reg_q:
    case Op::mem_read: break;  // the caller's
  }
  throw std::logic_error("write_aiger: node of op " + std::string(op_info(n.op).name) + " not handled");
}

}  // namespace

std::string write_aiger(const Netlist& net, const std::vector<std::string>& outputs) {
  net.check();
  std::vector<std::uint32_t> input_base, reg_base, memory_base;
  std::uint32_t inputs = 0, latches = 0;
  for (const PortInfo& p : net.inputs()) {
    input_base.push_back(inputs);
    inputs += static_cast<std::uint32_t>(p.width);
  }
  const std::uint32_t reset_input = inputs++;
  for (const RegInfo& r : net.regs()) {
    reg_base.push_back(latches);
    latches += static_cast<std::uint32_t>(r.width);
  }
  for (const MemInfo& m : net.memories()) {
    memory_base.push_back(latches);
    latches += static_cast<std::uint32_t>(m.data_bits) << m.addr_bits;
  }
  Graph g(inputs, latches);
  const auto memory_word = [&](int m, std::uint32_t word) {
    const MemInfo& info = net.memories()[m];
    Bits out(info.data_bits);
    for (int i = 0; i < info.data_bits; ++i)
      out[i] = g.latch(memory_base[m] + word * static_cast<std::uint32_t>(info.data_bits) + i);
    return out;
  };

  std::vector<Bits> value(net.nodes().size());
  for (std::size_t id = 0; id < net.nodes().size(); ++id) {
    const Node& n = net.nodes()[id];
    Bits& v = value[id];
    if (n.op == Op::input) {
      for (int i = 0; i < n.width; ++i) v.push_back(g.input(input_base[n.index] + i));
    } else if (n.op == Op::reg_q) {
      for (int i = 0; i < n.width; ++i) v.push_back(g.latch(reg_base[n.index] + i));
    } else if (n.op == Op::mem_read) {
      const MemInfo& info = net.memories().at(n.index);
      std::vector<Bits> words;
      for (std::uint32_t w = 0; w < (1u << info.addr_bits); ++w) words.push_back(memory_word(n.index, w));
      v = read_word(g, words, resized(value.at(n.a), info.addr_bits), info.data_bits);
      v = resized(v, n.width);
    } else {
      v = blast(g, net, n, value);
    }
  }

  const Lit reset = g.input(reset_input);
  for (std::size_t r = 0; r < net.regs().size(); ++r) {
    const RegInfo& info = net.regs()[r];
    const Bits d = resized(value.at(info.d_node), info.width);
    const Bits loaded = info.reset ? mux_bits(g, reset, constant_bits(info.reset_value, info.width), d) : d;
    for (int i = 0; i < info.width; ++i) g.set_next(reg_base[r] + i, loaded[i]);
  }
  for (std::size_t m = 0; m < net.memories().size(); ++m) {
    const MemInfo& info = net.memories()[m];
    const Lit we = any_bit(g, value.at(info.we));
    const Bits address = resized(value.at(info.waddr), info.addr_bits);
    const Bits data = resized(value.at(info.wdata), info.data_bits);
    for (std::uint32_t w = 0; w < (1u << info.addr_bits); ++w) {
      const Lit hit = g.and2(we, equal(g, address, constant_bits(w, info.addr_bits)));
      const Bits word = memory_word(static_cast<int>(m), w);
      for (int i = 0; i < info.data_bits; ++i)
        g.set_next(memory_base[m] + w * static_cast<std::uint32_t>(info.data_bits) + i,
                   g.mux(hit, data[i], word[i]));
    }
  }
  for (const std::string& name : outputs) {
    const PortInfo* port = nullptr;
    for (const PortInfo& p : net.outputs())
      if (p.name == name) port = &p;
    if (!port) throw std::invalid_argument("write_aiger: no output " + name);
    for (Lit bit : resized(value.at(port->node), port->width)) g.add_output(bit);
  }
  return g.binary();
}

}  // namespace topo::hls
