// Writes random_kernel.hpp: two small register machines whose next states and outputs are random
// expressions over its inputs and registers, drawn from a fixed seed, written over B exactly
// as the hand-written test kernels are. It exercises combinations of operations, widths and
// foldings that nobody would write by hand. Usage: topo-hls-random-kernel SEED OUT_FILE
#include <cstdint>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Signal {
  std::string name;      // member name
  int width;
  std::string kind;      // RegKind for registers, empty for inputs and outputs
  bool enabled = false;  // a register with an enable: enable(<random load>, <random>, q)
};

const std::vector<Signal> inputs = {
    {"i_bit", 1, ""}, {"i_small", 3, ""}, {"i_byte", 8, ""}, {"i_word", 32, ""}, {"i_wide", 64, ""}};
// Pipeline registers (no reset) read only inputs and registers with a reset, so that a reset
// leaves every register with a defined value two cycles later, as the real kernel's valid bits
// ensure. "reset_value" registers get a random reset value (RegKind), the "e_" ones an enable;
// only registers with a reset have one, so that a reset defines them whatever the load does.
const std::vector<Signal> register_shapes = {
    {"r_flag", 1, "state_reg"}, {"r_cnt", 13, "state_reg"}, {"r_acc", 64, "state_reg"},
    {"r_mix", 32, "state_reg"}, {"p_a", 21, "pipe_reg"},    {"p_b", 64, "pipe_reg"},
    {"c_0", 8, "copy_reg"},     {"c_1", 8, "copy_reg"},     {"v_7", 7, "reset_value"},
    {"v_40", 40, "reset_value"}, {"e_cnt", 16, "reset_value", true},
    {"e_flag", 1, "state_reg", true}, {"e_wide", 64, "reset_value", true}};
// Random outputs, then every register as an output of its own so that each one is compared.
const std::vector<Signal> random_outputs = {
    {"o_a", 1, ""}, {"o_b", 5, ""}, {"o_c", 8, ""}, {"o_d", 17, ""}, {"o_e", 32, ""}, {"o_f", 64, ""}};

// The registers of the kernel of this seed: the shapes, with their reset values drawn.
std::vector<Signal> regs;

std::vector<Signal> all_outputs() {
  std::vector<Signal> all = random_outputs;
  for (const Signal& r : regs) all.push_back({"q_" + r.name, r.width, ""});
  return all;
}
const int operand_widths[] = {1, 3, 8, 13, 16, 32, 63, 64};

class Generator {
 public:
  explicit Generator(std::uint64_t seed) : rng_(seed) {}

  // A C++ expression of type B<width>; pipe: whether pipe_reg registers may be read.
  std::string expr(int width, int depth, bool pipe) {
    if (depth == 0) return leaf(width, pipe);
    for (;;) {  // until an operation fits the width
    const int w = any_width();
    switch (pick(11)) {
      case 0: return "(" + expr(width, depth - 1, pipe) + " " + binary_op() + " " + expr(width, depth - 1, pipe) + ")";
      case 1: {
        // The same operand twice: sharing makes it one node, and a&a, a|a, a==a ... fold.
        const std::string a = expr(width, depth - 1, pipe);
        return "(" + a + " " + binary_op() + " " + a + ")";
      }
      case 2: return "~" + expr(width, depth - 1, pipe);
      case 3: return "mux(" + expr(1, depth - 1, pipe) + ", " + expr(width, depth - 1, pipe) + ", " + expr(width, depth - 1, pipe) + ")";
      case 4: return "name(\"rk_" + std::to_string(labels_++) + "\", " + expr(width, depth - 1, pipe) + ")";
      case 5:
        if (width >= 2) {
          const int hi = 1 + pick(width - 1);
          return "concat(" + expr(hi, depth - 1, pipe) + ", " + expr(width - hi, depth - 1, pipe) + ")";
        }
        break;
      case 6:
        if (width < 64) {
          const int from = width + pick(64 - width + 1);
          return "slice<" + std::to_string(width) + ">(" + expr(from, depth - 1, pipe) + ", " + std::to_string(pick(from - width + 1)) + ")";
        }
        break;
      case 7:
        if (width == 1) return "(" + expr(w, depth - 1, pipe) + " " + compare_op() + " " + expr(w, depth - 1, pipe) + ")";
        break;
      case 8:
        if (width == 1) return "any(" + expr(w, depth - 1, pipe) + ")";
        break;
      case 9:
        if (width == 1) return "bit(" + expr(w, depth - 1, pipe) + ", " + std::to_string(pick(w)) + ")";
        break;
      default: return leaf(width, pipe);
    }
    }
  }

  std::uint64_t draw() { return rng_(); }

 private:
  int pick(int n) { return static_cast<int>(rng_() % static_cast<std::uint64_t>(n)); }
  int any_width() { return operand_widths[pick(8)]; }
  std::string binary_op() {
    static const char* ops[] = {"&", "|", "^", "+", "-"};
    return ops[pick(5)];
  }
  std::string compare_op() {
    static const char* ops[] = {"==", "!=", "<", "<=", ">", ">="};
    return ops[pick(6)];
  }

  // A signal of this width, a slice of a wider one, or a constant (often 0 or all ones, the
  // values the folding rules look for).
  std::string leaf(int width, bool pipe) {
    std::vector<std::string> exact, wider;
    auto consider = [&](const std::string& prefix, const Signal& s) {
      if (!pipe && s.kind == "pipe_reg") return;
      if (s.width == width) exact.push_back(prefix + s.name);
      if (s.width > width)
        wider.push_back("slice<" + std::to_string(width) + ">(" + prefix + s.name + ", " +
                        std::to_string(pick(s.width - width + 1)) + ")");
    };
    for (const Signal& s : inputs) consider("in.", s);
    for (const Signal& s : regs) consider("q.", s);
    const int choice = pick(8);
    if (choice < 4 && !exact.empty()) return exact[pick(static_cast<int>(exact.size()))];
    if (choice < 7 && !wider.empty()) return wider[pick(static_cast<int>(wider.size()))];
    return constant(width);
  }

  std::string constant(int width) {
    const std::uint64_t mask = width == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << width) - 1;
    const std::uint64_t values[] = {0, mask, 1, rng_() & mask};
    std::ostringstream s;
    s << "B<" << width << ">(0x" << std::hex << values[pick(4)] << "ull)";
    return s.str();
  }

  std::mt19937_64 rng_;  // the standard fixes its sequence: the same kernel everywhere
  int labels_ = 0;
};

std::string members(const std::vector<Signal>& signals) {
  std::string text;
  for (const Signal& s : signals) text += "    B<" + std::to_string(s.width) + "> " + s.name + ";\n";
  return text;
}

std::string visit(const std::vector<Signal>& signals) {
  std::string text = "    template <class F>\n    void visit(F&& f) {\n";
  for (const Signal& s : signals) {
    text += "      f(\"" + s.name + "\", " + s.name + ", \"" + s.name + "\"";
    text += s.kind.empty() ? ");\n" : ", " + s.kind + ");\n";
  }
  return text + "    }\n";
}

// Draws the reset values of the "reset_value" registers.
void draw_registers(Generator& gen) {
  regs.clear();
  for (Signal r : register_shapes) {
    if (r.kind == "reset_value") {
      const std::uint64_t mask = r.width == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << r.width) - 1;
      std::ostringstream kind;
      kind << "RegKind{true, false, 0x" << std::hex << (gen.draw() & mask) << "ull}";
      r.kind = kind.str();
    }
    regs.push_back(r);
  }
}

// The next state of register r: a random expression, under a random load if it has an enable.
std::string next_state(Generator& gen, const Signal& r) {
  const bool pipe = r.kind != "pipe_reg";
  const std::string x = gen.expr(r.width, 4, pipe);
  if (!r.enabled) return x;
  return "enable(" + gen.expr(1, 3, pipe) + ", " + x + ", q." + r.name + ")";
}

// One random register machine: struct `name`, Verilog module `module`.
std::string kernel(std::uint64_t seed, const std::string& name, const std::string& module) {
  Generator gen(seed);
  draw_registers(gen);
  std::string k = "// From seed " + std::to_string(seed) + ".\ntemplate <template <int> class B>\n"
                  "struct " + name + " {\n  static constexpr const char* module_name = \"" +
                  module + "\";\n\n";
  k += "  struct Inputs {\n" + members(inputs) + visit(inputs) + "  };\n\n";
  k += "  struct State {\n" + members(regs) + visit(regs) + "  };\n\n";
  k += "  struct Outputs {\n" + members(all_outputs()) + visit(all_outputs()) + "  };\n\n";
  k += "  static void step(const State& q, const Inputs& in, State& d) {\n";
  std::string copy_next;  // both replicas get one next state
  for (const Signal& r : regs) {
    const bool is_copy = r.kind == "copy_reg";
    if (!is_copy || copy_next.empty()) copy_next = next_state(gen, r);
    k += "    d." + r.name + " = " + copy_next + ";\n";
    if (!is_copy) copy_next.clear();
  }
  k += "    (void)q;\n    (void)in;\n  }\n\n";
  k += "  static Outputs outputs(const State& q, const Inputs& in) {\n    Outputs o;\n";
  for (const Signal& o : random_outputs)
    k += "    o." + o.name + " = " + gen.expr(o.width, 3, true) + ";\n";
  for (const Signal& r : regs) k += "    o.q_" + r.name + " = q." + r.name + ";\n";
  k += "    (void)q;\n    (void)in;\n    return o;\n  }\n};\n\n";
  return k;
}

// Two machines, from SEED and SEED + 1: RandomKernel (random_kernel) and RandomKernel2
// (random_kernel_2).
std::string header(std::uint64_t seed) {
  return "// Generated by topo-hls-random-kernel from seed " + std::to_string(seed) +
         "; do not edit.\n#pragma once\n\n#include \"test_kernels.hpp\"\n\n"
         "namespace topo_hls_test {\n\n" +
         kernel(seed, "RandomKernel", "random_kernel") +
         kernel(seed + 1, "RandomKernel2", "random_kernel_2") + "}  // namespace topo_hls_test\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: topo-hls-random-kernel SEED OUT_FILE\n";
    return 2;
  }
  std::ofstream out(argv[2]);
  out << header(std::stoull(argv[1]));
  return out ? 0 : 1;
}
