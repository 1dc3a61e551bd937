// Verilog writer. Every register of the kernel becomes a <name>_q / <name>_d pair, every
// labelled node a wire of that name, nodes used more than once a wire t<id>; the rest is
// written inline. A register with an enable has no _d: it loads inside `if (<load>)`, with the
// logic only it uses written out there. The ROM is a Verilog array with one commented line per
// word; a memory (ram.hpp) an array written in the block of the registers without reset.
#include "verilog.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace topo::hls {

namespace {

std::string range(int width) {
  return width == 1 ? std::string() : "[" + std::to_string(width - 1) + ":0] ";
}

std::string literal(int width, std::uint64_t value) {
  std::ostringstream s;
  if (width <= 4)
    s << width << "'d" << value;
  else
    s << width << "'h" << std::hex << value;
  return s.str();
}

std::string pad(const std::string& text, std::size_t width) {
  return text.size() >= width ? text + " " : text + std::string(width - text.size(), ' ');
}

class Writer {
 public:
  Writer(const Netlist& net, const VerilogModule& module) : net_(net), module_(module) {
    find_enables();
    mark_reachable();
    count_uses();
    find_private_nodes();
    assign_names();
  }

  std::string write() {
    header();
    ports();
    roms();
    memories();
    registers();
    logic();
    sequential();
    outputs();
    out_ << "\nendmodule\n";
    return out_.str();
  }

 private:
  const Node& node(int id) const { return net_.nodes()[id]; }

  // A register whose next state is an enable mux of itself, enable(load, x, q), is written as
  // `if (load) q <= x`: enable_[r] is the load node, loaded_[r] the node x (else both -1).
  void find_enables() {
    enable_.assign(net_.regs().size(), -1);
    loaded_.assign(net_.regs().size(), -1);
    for (std::size_t i = 0; i < net_.regs().size(); ++i) {
      const RegInfo& r = net_.regs()[i];
      const Node& d = node(r.d_node);
      if (!net_.is_enable_mux(r.d_node) || d.c != r.q_node) continue;
      enable_[i] = d.a;
      loaded_[i] = d.b;
    }
  }
  bool has_enable(std::size_t reg) const { return enable_[reg] >= 0; }

  // The nodes a register's next state is written from: the next state, or the load and the
  // loaded value of a register with an enable.
  std::vector<int> roots_of(std::size_t reg) const {
    if (has_enable(reg)) return {enable_[reg], loaded_[reg]};
    return {net_.regs()[reg].d_node};
  }

  // Nodes used only inside the `if (load)` of one enable ("private" to it) are written inline
  // there, not as wires: a simulator then evaluates them only while the enable is set.
  // private_to_[id] is that load node, or -1.
  void find_private_nodes() {
    constexpr int unseen = -2, shared = -1;
    std::vector<int> context(net_.nodes().size(), unseen);
    auto meet = [&](int id, int c) {
      if (id < 0) return;
      context[id] = context[id] == unseen || context[id] == c ? c : shared;
    };
    for (std::size_t i = 0; i < net_.regs().size(); ++i) {
      if (has_enable(i)) {
        meet(enable_[i], shared);
        meet(loaded_[i], enable_[i]);
      } else {
        meet(net_.regs()[i].d_node, shared);
      }
    }
    for (const PortInfo& p : net_.outputs()) meet(p.node, shared);
    for (int root : memory_roots()) meet(root, shared);
    // Operands have lower ids than their users, so every use is seen before the node itself.
    for (int id = static_cast<int>(net_.nodes().size()) - 1; id >= 0; --id) {
      if (context[id] == unseen) continue;
      for (int operand : {node(id).a, node(id).b, node(id).c}) meet(operand, context[id]);
    }
    private_to_.assign(net_.nodes().size(), -1);
    for (std::size_t i = 0; i < context.size(); ++i)
      if (context[i] >= 0) private_to_[i] = context[i];
  }

  // The nodes of every memory's write port.
  std::vector<int> memory_roots() const {
    std::vector<int> roots;
    for (const MemInfo& m : net_.memories()) roots.insert(roots.end(), {m.we, m.waddr, m.wdata});
    return roots;
  }

  void mark_reachable() {
    reachable_.assign(net_.nodes().size(), false);
    std::vector<int> todo;
    for (std::size_t i = 0; i < net_.regs().size(); ++i)
      for (int root : roots_of(i)) todo.push_back(root);
    for (const PortInfo& p : net_.outputs()) todo.push_back(p.node);
    for (int root : memory_roots()) todo.push_back(root);
    while (!todo.empty()) {
      const int id = todo.back();
      todo.pop_back();
      if (id < 0 || reachable_[id]) continue;
      reachable_[id] = true;
      for (int operand : {node(id).a, node(id).b, node(id).c}) todo.push_back(operand);
    }
  }

  void count_uses() {
    uses_.assign(net_.nodes().size(), 0);
    sliced_.assign(net_.nodes().size(), false);
    for (std::size_t i = 0; i < net_.nodes().size(); ++i) {
      if (!reachable_[i]) continue;
      const Node& n = node(static_cast<int>(i));
      for (int operand : {n.a, n.b, n.c})
        if (operand >= 0) ++uses_[operand];
      if (n.op == Op::slice) sliced_[n.a] = true;
    }
    for (std::size_t i = 0; i < net_.regs().size(); ++i)
      for (int root : roots_of(i)) ++uses_[root];
    for (const PortInfo& p : net_.outputs()) ++uses_[p.node];
    for (int root : memory_roots()) ++uses_[root];
  }

  static bool is_leaf(Op op) { return op_info(op).form == Form::leaf; }

  // A multiplexer choosing between two multiplexers (a level of a mux tree) gets a wire of its
  // own, so that a tree reads as one line per node instead of one nested expression.
  bool mux_tree_level(const Node& n) const {
    return n.op == Op::mux && node(n.b).op == Op::mux && node(n.c).op == Op::mux;
  }

  void assign_names() {
    std::set<std::string> taken;
    for (const PortInfo& p : net_.inputs()) taken.insert(p.name + "_i");
    for (const PortInfo& p : net_.outputs()) taken.insert(p.name + "_o");
    for (const RegInfo& r : net_.regs()) {
      taken.insert(r.name + "_q");
      taken.insert(r.name + "_d");
    }
    for (const MemInfo& m : net_.memories()) taken.insert(m.name);
    names_.assign(net_.nodes().size(), std::string());
    for (std::size_t i = 0; i < net_.nodes().size(); ++i) {
      const Node& n = node(static_cast<int>(i));
      if (n.op == Op::input) names_[i] = net_.inputs()[n.index].name + "_i";
      if (n.op == Op::reg_q) names_[i] = net_.regs()[n.index].name + "_q";
      if (!reachable_[i] || is_leaf(n.op)) continue;
      // A Verilog expression cannot be sliced: a sliced node is a wire wherever it is used,
      // but for a ROM's word (rom[a][hi:lo] is Verilog), which can then stay inside the enable
      // of the register it loads.
      const bool in_enable = private_to_[i] >= 0;
      const bool sliced = sliced_[i] && n.op != Op::rom_read;
      const bool wire = !n.label.empty() || sliced ||
                        (!in_enable && (uses_[i] > 1 || mux_tree_level(n)));
      if (!wire) continue;
      std::string name = n.label.empty() ? "t" + std::to_string(i) : n.label;
      if (taken.count(name)) name += "_" + std::to_string(i);
      taken.insert(name);
      names_[i] = name;
    }
  }

  // The expression for a node: its name, a literal, or the operation written out.
  std::string ref(int id) const {
    const Node& n = node(id);
    if (n.op == Op::constant) return literal(n.width, n.value);
    if (!names_[id].empty()) return names_[id];
    return expression(id);
  }

  bool inlined(int id) const { return names_[id].empty() && !is_leaf(node(id).op); }

  // Operands of a chain of one associative operation, e.g. a | b | c for (a | (b | c)).
  void chain_operands(int id, Op op, std::vector<int>& operands) const {
    const Node& n = node(id);
    for (int operand : {n.a, n.b}) {
      if (inlined(operand) && node(operand).op == op)
        chain_operands(operand, op, operands);
      else
        operands.push_back(operand);
    }
  }

  std::string chain(int id, const char* op) const {
    std::vector<int> operands;
    chain_operands(id, node(id).op, operands);
    std::string text = "(";
    for (std::size_t i = 0; i < operands.size(); ++i)
      text += (i ? std::string(" ") + op + " " : std::string()) + ref(operands[i]);
    return text + ")";
  }

  // A priority chain (a mux whose else branch is another inlined mux), one case per line.
  std::string mux_chain(int id, const std::string& indent) const {
    std::string text;
    int at = id;
    do {
      const Node& n = node(at);
      text += "\n" + indent + ref(n.a) + " ? " + ref(n.b) + " :";
      at = n.c;
    } while (inlined(at) && node(at).op == Op::mux);
    return text + "\n" + indent + ref(at);
  }

  // The right-hand side of a wire or assign: long mux chains are split over lines.
  std::string rhs(int id) const {
    const Node& n = node(id);
    const bool priority_chain = n.op == Op::mux && inlined(n.c) && node(n.c).op == Op::mux &&
                                !(inlined(n.b) && node(n.b).op == Op::mux);
    if (priority_chain) return mux_chain(id, "      ");
    return " " + expression(id);
  }

  // The operation written out in its row's form (ops.hpp).
  std::string expression(int id) const {
    const Node& n = node(id);
    const OpInfo& op = op_info(n.op);
    switch (op.form) {
      case Form::prefix:
        // ~(a < b) reads better as a >= b.
        if (n.op == Op::not_ && inlined(n.a) && node(n.a).op == Op::lt)
          return "(" + ref(node(n.a).a) + " >= " + ref(node(n.a).b) + ")";
        return op.token + ref(n.a);
      case Form::chain: return chain(id, op.token);
      case Form::infix: return "(" + ref(n.a) + " " + op.token + " " + ref(n.b) + ")";
      case Form::reduce: return "(" + std::string(op.token) + ref(n.a) + ")";
      case Form::ternary: return "(" + ref(n.a) + " ? " + ref(n.b) + " : " + ref(n.c) + ")";
      case Form::slice:
        if (n.width == 1) return ref(n.a) + "[" + std::to_string(n.lo) + "]";
        return ref(n.a) + "[" + std::to_string(n.lo + n.width - 1) + ":" + std::to_string(n.lo) +
               "]";
      case Form::concat: return "{" + ref(n.a) + ", " + ref(n.b) + "}";
      case Form::index: return array_name(n) + "[" + ref(n.a) + "]";
      case Form::leaf: break;
    }
    throw std::logic_error("leaf node written as an expression");
  }

  const std::string& array_name(const Node& n) const {
    if (n.op == Op::rom_read) return net_.roms()[n.index].name;
    return net_.memories()[n.index].name;
  }

  void header() {
    for (const std::string& line : module_.header_lines) out_ << "// " << line << "\n";
    // Linting rtl/ as a whole sees one core per clock, each a top module by design.
    out_ << "\n/* verilator lint_off MULTITOP */\n";
    out_ << "module " << module_.name << " (\n";
  }

  void port_line(const std::string& dir, int width, const std::string& name,
                 const std::string& comment, bool last) {
    out_ << "  " << pad(dir + " wire " + range(width), 20) << pad(name + (last ? "" : ","), 22)
         << "// " << comment << "\n";
  }

  void ports() {
    port_line("input ", 1, "clk_i", module_.clock_comment, false);
    port_line("input ", 1, "rst_i",
              "synchronous reset, active high: loads each register's reset value", false);
    for (const PortInfo& p : net_.inputs()) port_line("input ", p.width, p.name + "_i", p.comment, false);
    for (std::size_t i = 0; i < net_.outputs().size(); ++i) {
      const PortInfo& p = net_.outputs()[i];
      port_line("output", p.width, p.name + "_o", p.comment, i + 1 == net_.outputs().size());
    }
    out_ << ");\n";
  }

  void roms() {
    for (const RomInfo& rom : net_.roms()) {
      const int depth = 1 << rom.addr_bits;
      out_ << "\n  // ROM: " << rom.comment << "\n";
      out_ << "  reg " << range(rom.data_bits) << rom.name << " [0:" << depth - 1 << "];\n";
      out_ << "  integer " << rom.name << "_addr;\n";
      out_ << "  initial begin\n";
      out_ << "    for (" << rom.name << "_addr = 0; " << rom.name << "_addr < " << depth << "; "
           << rom.name << "_addr = " << rom.name << "_addr + 1)\n";
      out_ << "      " << rom.name << "[" << rom.name << "_addr] = " << literal(rom.data_bits, 0)
           << ";\n";
      for (int a = 0; a < depth; ++a) {
        if (rom.word_labels[a].empty() && rom.words[a] == 0) continue;
        std::ostringstream bitsline;
        for (int b = rom.data_bits - 1; b >= 0; --b) bitsline << ((rom.words[a] >> b) & 1);
        out_ << "    " << rom.name << "[" << literal(rom.addr_bits, a) << "] = " << rom.data_bits
             << "'b" << bitsline.str() << ";  // " << rom.word_labels[a] << "\n";
      }
      out_ << "  end\n";
    }
  }

  // no_rw_check: the kernel never reads a word in the step that writes it (ram.hpp), so a block
  // RAM's undefined read-during-write output is never seen, and synthesis need not emulate it.
  void memories() {
    for (const MemInfo& m : net_.memories()) {
      out_ << "\n  // Memory (no reset; a word counts only with its valid bit): " << m.comment << "\n";
      out_ << "  (* no_rw_check *) reg " << range(m.data_bits) << m.name << " [0:"
           << (1 << m.addr_bits) - 1 << "];\n";
    }
  }

  void registers() {
    if (!net_.constant_regs().empty()) {
      out_ << "\n  // Registers of the kernel that are constants at this configuration (no flip-flop):\n";
      for (const ConstantRegInfo& r : net_.constant_regs())
        out_ << "  //   " << r.name << " = " << literal(r.width, r.value) << ": " << r.comment << "\n";
    }
    out_ << "\n  // Registers: <name>_q is the register, <name>_d its next state.\n";
    for (std::size_t i = 0; i < net_.regs().size(); ++i) {
      const RegInfo& r = net_.regs()[i];
      std::string notes = r.reset ? "" : " (no reset)";
      if (r.reset && r.reset_value != 0) notes += " (reset to " + literal(r.width, r.reset_value) + ")";
      if (has_enable(i)) notes += " (loads when " + ref(enable_[i]) + ")";
      out_ << "  " << (r.keep ? "(* keep *) " : "") << pad("reg  " + range(r.width), 13)
           << pad(r.name + "_q;", 22) << "// " << r.comment << notes << "\n";
      if (!has_enable(i)) out_ << "  " << pad("wire " + range(r.width), 13) << r.name << "_d;\n";
    }
  }

  void logic() {
    out_ << "\n  // Combinational logic, in the order the kernel computes it.\n";
    for (std::size_t i = 0; i < net_.nodes().size(); ++i) {
      const int id = static_cast<int>(i);
      if (names_[i].empty() || is_leaf(node(id).op)) continue;
      out_ << "  wire " << range(node(id).width) << names_[i] << " =" << rhs(id) << ";\n";
    }
    out_ << "\n  // Next state of every register.\n";
    for (std::size_t i = 0; i < net_.regs().size(); ++i) {
      const RegInfo& r = net_.regs()[i];
      if (has_enable(i)) continue;  // written inside its enable (sequential())
      const bool inline_rhs = inlined(r.d_node);
      out_ << "  assign " << r.name << "_d =" << (inline_rhs ? rhs(r.d_node) : " " + ref(r.d_node))
           << ";\n";
    }
  }

  // The loads of one always block: registers without an enable from their _d, then each
  // enable's registers inside `if (load)`, their next state written out there.
  void loads(bool with_reset, const std::string& indent) {
    std::vector<int> enables;
    for (std::size_t i = 0; i < net_.regs().size(); ++i) {
      const RegInfo& r = net_.regs()[i];
      if (r.reset != with_reset) continue;
      if (!has_enable(i)) {
        out_ << indent << r.name << "_q <= " << r.name << "_d;\n";
      } else if (std::find(enables.begin(), enables.end(), enable_[i]) == enables.end()) {
        enables.push_back(enable_[i]);
      }
    }
    for (int load : enables) {
      out_ << indent << "if (" << ref(load) << ") begin\n";
      for (std::size_t i = 0; i < net_.regs().size(); ++i)
        if (net_.regs()[i].reset == with_reset && enable_[i] == load)
          out_ << indent << "  " << net_.regs()[i].name << "_q <= " << ref(loaded_[i]) << ";\n";
      out_ << indent << "end\n";
    }
  }

  // Registers with a reset in one block, pure pipeline stages (no reset) in another.
  void sequential() {
    out_ << "\n  always @(posedge clk_i) begin\n    if (rst_i) begin\n";
    for (const RegInfo& r : net_.regs())
      if (r.reset) out_ << "      " << r.name << "_q <= " << literal(r.width, r.reset_value) << ";\n";
    out_ << "    end else begin\n";
    loads(true, "      ");
    out_ << "    end\n  end\n";
    bool any_pipe = !net_.memories().empty();
    for (const RegInfo& r : net_.regs()) any_pipe = any_pipe || !r.reset;
    if (!any_pipe) return;
    out_ << "\n  // Pipeline stages and memories without reset: their contents count only with a valid "
            "bit.\n";
    out_ << "  always @(posedge clk_i) begin\n";
    loads(false, "    ");
    for (const MemInfo& m : net_.memories()) {
      const bool always = node(m.we).op == Op::constant;
      if (always && node(m.we).value == 0) continue;
      out_ << "    " << (always ? "" : "if (" + ref(m.we) + ") ") << m.name << "[" << ref(m.waddr)
           << "] <= " << ref(m.wdata) << ";\n";
    }
    out_ << "  end\n";
  }

  void outputs() {
    out_ << "\n";
    for (const PortInfo& p : net_.outputs()) out_ << "  assign " << p.name << "_o = " << ref(p.node) << ";\n";
  }

  const Netlist& net_;
  const VerilogModule& module_;
  std::vector<int> enable_;      // per register: its load node, or -1
  std::vector<int> loaded_;      // per register with an enable: the node it loads
  std::vector<int> private_to_;  // per node: the load node of the only enable using it, or -1
  std::vector<bool> reachable_;
  std::vector<int> uses_;
  std::vector<bool> sliced_;
  std::vector<std::string> names_;
  std::ostringstream out_;
};

}  // namespace

std::string write_verilog(const Netlist& net, const VerilogModule& module) {
  return Writer(net, module).write();
}

}  // namespace topo::hls
