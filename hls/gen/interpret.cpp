// The netlist interpreter (interpret.hpp). Nodes are in topological order (Netlist::check()
// verifies that every operand is older than its user), so one pass in id order evaluates a
// cycle.
#include "interpret.hpp"

#include <stdexcept>

namespace topo::hls {

Interpreter::Interpreter(const Netlist& net)
    : net_(net),
      inputs_(net.inputs().size(), 0),
      regs_(net.regs().size(), 0),
      values_(net.nodes().size(), 0) {
  net.check();
  for (std::size_t i = 0; i < regs_.size(); ++i)
    if (net.regs()[i].reset) regs_[i] = net.regs()[i].reset_value;
  for (const MemInfo& m : net.memories())
    memories_.emplace_back(std::size_t{1} << m.addr_bits, 0);
}

void Interpreter::set_inputs(const std::vector<std::uint64_t>& values) {
  if (values.size() != inputs_.size()) throw std::invalid_argument("wrong number of inputs");
  for (std::size_t i = 0; i < values.size(); ++i)
    inputs_[i] = values[i] & width_mask(net_.inputs()[i].width);
}

void Interpreter::set_reg(int index, std::uint64_t value) {
  regs_.at(index) = value & width_mask(net_.regs().at(index).width);
}

std::uint64_t Interpreter::leaf(const Node& n) const {
  switch (n.op) {
    case Op::input: return inputs_[n.index];
    case Op::reg_q: return regs_[n.index];
    case Op::constant: return n.value;
    case Op::rom_read: return net_.roms()[n.index].words.at(values_[n.a]);
    case Op::mem_read: return memories_[n.index].at(values_[n.a]);
    default: throw std::logic_error("interpreter: not a leaf");
  }
}

std::uint64_t Interpreter::operation(const Node& n) const {
  const EvalFn eval = op_info(n.op).eval;
  if (!eval) return leaf(n);
  Operands o;
  o.width = n.width;
  o.lo = n.lo;
  if (n.a >= 0) o.a = values_[n.a];
  if (n.b >= 0) {
    o.b = values_[n.b];
    o.b_width = net_.nodes()[n.b].width;
  }
  if (n.c >= 0) o.c = values_[n.c];
  return op_eval(n.op, o);
}

void Interpreter::evaluate() {
  const std::vector<Node>& nodes = net_.nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i) values_[i] = operation(nodes[i]);
}

std::vector<std::uint64_t> Interpreter::outputs() {
  evaluate();
  std::vector<std::uint64_t> out;
  for (const PortInfo& p : net_.outputs()) out.push_back(values_[p.node]);
  return out;
}

void Interpreter::clock(bool rst) {
  evaluate();
  // Every next state and write port from the values before the edge, then the edge.
  for (std::size_t i = 0; i < regs_.size(); ++i) {
    const RegInfo& r = net_.regs()[i];
    regs_[i] = rst && r.reset ? r.reset_value : values_[r.d_node];
  }
  for (std::size_t m = 0; m < memories_.size(); ++m) {
    const MemInfo& info = net_.memories()[m];
    if (values_[info.we]) memories_[m].at(values_[info.waddr]) = values_[info.wdata];
  }
}

}  // namespace topo::hls
