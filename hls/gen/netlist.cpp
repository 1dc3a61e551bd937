// Netlist construction with constant folding and sharing of identical nodes, so that the
// recorded kernel is as small as its logic and the Verilog stays readable.
#include "topo_hls/netlist.hpp"

#include <stdexcept>

namespace topo::hls {

namespace {
Netlist* g_recording = nullptr;
}  // namespace

Netlist& current_netlist() {
  if (!g_recording) throw std::logic_error("sym<W> used outside a Recording");
  return *g_recording;
}

Recording::Recording(Netlist& netlist) : previous_(g_recording) { g_recording = &netlist; }
Recording::~Recording() { g_recording = previous_; }

int Netlist::intern(const Node& n) {
  // Inputs and registers are distinct even when their shape is alike; their index tells apart.
  const auto key = std::make_tuple(static_cast<int>(n.op), n.width, n.a, n.b, n.c, n.value,
                                   n.lo, n.index);
  const auto found = unique_.find(key);
  if (found != unique_.end()) return found->second;
  nodes_.push_back(n);
  const int id = static_cast<int>(nodes_.size()) - 1;
  unique_.emplace(key, id);
  return id;
}

// An operation whose operands are all constants is the constant the op table computes.
int Netlist::fold_constants(const Node& n) {
  const EvalFn eval = op_info(n.op).eval;
  if (!eval) return -1;
  Operands o;
  o.width = n.width;
  o.lo = n.lo;
  std::uint64_t* values[] = {&o.a, &o.b, &o.c};
  const int operands[] = {n.a, n.b, n.c};
  for (int i = 0; i < op_info(n.op).arity; ++i) {
    if (!is_const(operands[i])) return -1;
    *values[i] = cval(operands[i]);
  }
  if (n.b >= 0) o.b_width = nodes_[n.b].width;
  return constant(n.width, op_eval(n.op, o));
}

// An operation no rule simplified: a constant if its operands are, else a (shared) node.
int Netlist::make(const Node& n) {
  if (folding_) {
    const int folded = fold_constants(n);
    if (folded >= 0) return folded;
  }
  return intern(n);
}

int Netlist::input(const std::string& name, int width, const std::string& comment) {
  Node n{Op::input, width};
  n.index = static_cast<int>(inputs_.size());
  const int id = intern(n);
  inputs_.push_back({name, width, comment, id});
  return id;
}

int Netlist::reg(const std::string& name, int width, const std::string& comment, bool reset,
                 bool keep, std::uint64_t reset_value) {
  Node n{Op::reg_q, width};
  n.index = static_cast<int>(regs_.size());
  const int id = intern(n);
  regs_.push_back({name, width, comment, id, -1, reset, keep, reset_value & width_mask(width)});
  return id;
}

void Netlist::set_next(int reg_index, int d_node) {
  RegInfo& r = regs_.at(reg_index);
  if (nodes_.at(d_node).width != r.width)
    throw std::logic_error("register " + r.name + ": next state of the wrong width");
  r.d_node = d_node;
}

void Netlist::set_kernel_bits(int reg_index, int kernel_width, std::uint64_t bits,
                              std::uint64_t constants) {
  RegInfo& r = regs_.at(reg_index);
  int count = 0;
  for (std::uint64_t b = bits; b; b &= b - 1) ++count;
  if (kernel_width < r.width || kernel_width > 64 || count != r.width ||
      (bits & ~width_mask(kernel_width)) != 0 ||
      (constants & (bits | ~width_mask(kernel_width))) != 0)
    throw std::logic_error("register " + r.name + ": kernel bits that are not its width");
  r.kernel_width = kernel_width;
  r.kernel_bits = bits;
  r.kernel_constants = constants;
}

int Netlist::constant_register(const std::string& name, int width, const std::string& comment,
                               std::uint64_t value) {
  constant_regs_.push_back({name, width, comment, value & width_mask(width)});
  return constant(width, value);
}

void Netlist::output(const std::string& name, int node, const std::string& comment) {
  outputs_.push_back({name, nodes_.at(node).width, comment, node});
}

int Netlist::constant(int width, std::uint64_t value) {
  Node n{Op::constant, width};
  n.value = value & width_mask(width);
  return intern(n);
}

int Netlist::unary(Op op, int width, int a) {
  const Node& x = nodes_.at(a);
  if (op != Op::not_ && op != Op::any)
    throw std::logic_error(std::string(op_info(op).name) + " is not a unary operation");
  check_width(op, width, x.width);
  Node n{op, width};
  n.a = a;
  if (folding_) {
    const int folded = fold_constants(n);
    if (folded >= 0) return folded;
    if (op == Op::not_ && x.op == Op::not_) return x.a;
    if (op == Op::any && x.width == 1) return a;
  }
  return intern(n);
}

// The width a caller gives an operation must be its row's (ops.hpp).
void Netlist::check_width(Op op, int width, int operand_width) const {
  if (op_info(op).width == WidthRule::given) return;
  if (width != op_result_width(op, operand_width))
    throw std::logic_error(std::string(op_info(op).name) + " of the wrong result width");
}

// The algebraic rules of the binary operations (constant operands are folded before).
int Netlist::fold_binary(Op op, int width, int a, int b) {
  const std::uint64_t m = width_mask(nodes_[a].width);
  const bool ca = is_const(a), cb = is_const(b);
  switch (op) {
    case Op::and_:
      if ((ca && cval(a) == 0) || (cb && cval(b) == 0)) return constant(width, 0);
      if (ca && cval(a) == m) return b;
      if (cb && cval(b) == m) return a;
      if (a == b) return a;
      break;
    case Op::or_:
      if ((ca && cval(a) == m) || (cb && cval(b) == m)) return constant(width, m);
      if (ca && cval(a) == 0) return b;
      if (cb && cval(b) == 0) return a;
      if (a == b) return a;
      break;
    case Op::xor_:
      if (ca && cval(a) == 0) return b;
      if (cb && cval(b) == 0) return a;
      break;
    case Op::add:  // commutative: the canonical order may put the zero on either side
      if (ca && cval(a) == 0) return b;
      if (cb && cval(b) == 0) return a;
      break;
    case Op::sub:
      if (cb && cval(b) == 0) return a;
      break;
    case Op::lt:
      if (cb && cval(b) == 0) return constant(1, 0);  // nothing is below zero
      if (a == b) return constant(1, 0);
      break;
    case Op::eq:
      if (a == b) return constant(1, 1);
      break;
    case Op::ne:
      if (a == b) return constant(1, 0);
      break;
    default:
      break;
  }
  return -1;
}

int Netlist::binary(Op op, int width, int a, int b) {
  if (nodes_.at(a).width != nodes_.at(b).width)
    throw std::logic_error("binary operation on operands of different widths");
  if (op_info(op).arity != 2 || op == Op::shl || op == Op::concat)
    throw std::logic_error(std::string(op_info(op).name) + " is not a same-width binary operation");
  check_width(op, width, nodes_[a].width);
  // Commutative operations get a canonical operand order so that a&b and b&a are one node.
  if (op_info(op).commutative && a > b) std::swap(a, b);
  Node n{op, width};
  n.a = a;
  n.b = b;
  if (folding_) {
    int folded = fold_constants(n);
    if (folded < 0) folded = fold_binary(op, width, a, b);
    if (folded >= 0) return folded;
  }
  return intern(n);
}

int Netlist::mux(int sel, int a, int b) {
  if (nodes_.at(sel).width != 1) throw std::logic_error("mux select wider than one bit");
  if (nodes_.at(a).width != nodes_.at(b).width)
    throw std::logic_error("mux of operands of different widths");
  const int width = nodes_[a].width;
  Node n{Op::mux, width};
  n.a = sel;
  n.b = a;
  n.c = b;
  if (!folding_) return intern(n);
  if (is_const(sel)) return cval(sel) ? a : b;
  if (a == b) return a;
  // A one-bit mux between constants is the select itself or its inverse.
  if (width == 1 && is_const(a) && is_const(b)) return cval(a) ? sel : unary(Op::not_, 1, sel);
  return intern(n);
}

int Netlist::enable_mux(int load, int x, int q) {
  const int id = mux(load, x, q);
  if (nodes_[id].op == Op::mux && nodes_[id].a == load && nodes_[id].c == q)
    enable_muxes_.insert(id);
  return id;
}

int Netlist::slice(int width, int a, int lo) {
  const Node& x = nodes_.at(a);
  if (lo < 0 || width < 1 || lo + width > x.width) throw std::logic_error("slice out of range");
  Node n{Op::slice, width};
  n.a = a;
  n.lo = lo;
  if (!folding_) return intern(n);
  if (lo == 0 && width == x.width) return a;
  const int folded = fold_constants(n);
  if (folded >= 0) return folded;
  if (x.op == Op::slice) return slice(width, x.a, x.lo + lo);
  if (x.op == Op::concat) {
    const int low_width = nodes_[x.b].width;
    if (lo + width <= low_width) return slice(width, x.b, lo);
    if (lo >= low_width) return slice(width, x.a, lo - low_width);
  }
  return intern(n);
}

int Netlist::shift_left(int a, int b) {
  const int width = nodes_.at(a).width;
  nodes_.at(b);
  Node n{Op::shl, width};
  n.a = a;
  n.b = b;
  if (!folding_) return intern(n);
  const int folded = fold_constants(n);
  if (folded >= 0) return folded;
  if (is_const(b)) {
    const std::uint64_t by = cval(b);
    if (by >= static_cast<std::uint64_t>(width)) return constant(width, 0);
    if (by == 0) return a;
  }
  if (is_const(a) && cval(a) == 0) return a;
  return intern(n);
}

int Netlist::concat(int hi, int lo) {
  const int lo_width = nodes_.at(lo).width;
  const int width = nodes_.at(hi).width + lo_width;
  if (width > 64) throw std::logic_error("concatenation wider than 64 bits");
  Node n{Op::concat, width};
  n.a = hi;
  n.b = lo;
  return make(n);
}

// One ROM per content: the kernel may read one table through several Rom objects (or one
// Rom from several places), and synthesis should see one array. A name stands for one content.
int Netlist::add_rom(RomInfo rom) {
  if (rom.words.size() != std::size_t{1} << rom.addr_bits ||
      (!rom.word_labels.empty() && rom.word_labels.size() != rom.words.size()))
    throw std::logic_error("ROM " + rom.name + ": one word (and label) per address");
  for (std::uint64_t& word : rom.words) word &= width_mask(rom.data_bits);
  for (std::size_t i = 0; i < roms_.size(); ++i) {
    const RomInfo& old = roms_[i];
    const bool same_content = old.addr_bits == rom.addr_bits &&
                              old.data_bits == rom.data_bits && old.words == rom.words;
    if (same_content) return static_cast<int>(i);
    if (old.name == rom.name)
      throw std::logic_error("ROM " + rom.name + " declared twice with different contents");
  }
  roms_.push_back(std::move(rom));
  return static_cast<int>(roms_.size()) - 1;
}

int Netlist::rom_read(int rom_index, int addr) {
  const RomInfo& rom = roms_.at(rom_index);
  if (nodes_.at(addr).width != rom.addr_bits)
    throw std::logic_error("ROM " + rom.name + " read with an address of the wrong width");
  if (folding_ && is_const(addr)) return constant(rom.data_bits, rom.words.at(cval(addr)));
  Node n{Op::rom_read, rom.data_bits};
  n.a = addr;
  n.index = rom_index;
  return intern(n);
}

int Netlist::add_memory(const std::string& name, int addr_bits, int data_bits,
                        const std::string& comment) {
  for (const MemInfo& m : memories_)
    if (m.name == name) throw std::logic_error("memory " + name + " declared twice");
  if (addr_bits < 1 || addr_bits > 16 || data_bits < 1 || data_bits > 64)
    throw std::logic_error("memory " + name + ": 1 to 16 address bits, 1 to 64 data bits");
  memories_.push_back({name, comment, addr_bits, data_bits});
  return static_cast<int>(memories_.size()) - 1;
}

int Netlist::mem_read(int mem_index, int addr) {
  const MemInfo& m = memories_.at(mem_index);
  if (nodes_.at(addr).width != m.addr_bits)
    throw std::logic_error("memory " + m.name + " read with an address of the wrong width");
  Node n{Op::mem_read, m.data_bits};
  n.a = addr;
  n.index = mem_index;
  return intern(n);
}

void Netlist::set_write(int mem_index, int we, int waddr, int wdata) {
  MemInfo& m = memories_.at(mem_index);
  if (m.we >= 0) throw std::logic_error("memory " + m.name + " written twice in one step");
  if (nodes_.at(we).width != 1 || nodes_.at(waddr).width != m.addr_bits ||
      nodes_.at(wdata).width != m.data_bits)
    throw std::logic_error("memory " + m.name + ": write port of the wrong widths");
  m.we = we;
  m.waddr = waddr;
  m.wdata = wdata;
}

void Netlist::label(int node, const std::string& name) {
  Node& n = nodes_.at(node);
  // Ports, registers and constants keep their own names; a node named twice keeps the first.
  if (n.op == Op::input || n.op == Op::reg_q || n.op == Op::constant) return;
  if (n.label.empty()) n.label = name;
}

void Netlist::check() const {
  for (const RegInfo& r : regs_)
    if (r.d_node < 0) throw std::logic_error("register " + r.name + " has no next state");
  for (const MemInfo& m : memories_)
    if (m.we < 0) throw std::logic_error("memory " + m.name + " has no write port");
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    for (int operand : {n.a, n.b, n.c})
      if (operand >= static_cast<int>(i)) throw std::logic_error("netlist is not in order");
  }
}

std::vector<bool> reachable_nodes(const Netlist& net) {
  std::vector<bool> seen(net.nodes().size(), false);
  std::vector<int> todo;
  for (const RegInfo& r : net.regs()) todo.push_back(r.d_node);
  for (const PortInfo& p : net.outputs()) todo.push_back(p.node);
  for (const MemInfo& m : net.memories()) todo.insert(todo.end(), {m.we, m.waddr, m.wdata});
  while (!todo.empty()) {
    const int id = todo.back();
    todo.pop_back();
    if (id < 0 || seen[id]) continue;
    seen[id] = true;
    const Node& n = net.nodes()[id];
    for (int operand : {n.a, n.b, n.c}) todo.push_back(operand);
  }
  return seen;
}

}  // namespace topo::hls
