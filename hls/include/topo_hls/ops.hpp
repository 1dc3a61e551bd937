// The operations of the kernel's bit vectors, one row each: arity, result width, Verilog form
// and value. bits<W> (bits.hpp) computes with the rows' evaluations, sym<W> (sym.hpp) takes
// their result widths, the netlist (hls/gen/netlist.cpp) folds constants and the interpreter
// (hls/gen/interpret.cpp) evaluates nodes with them, and the Verilog writer
// (hls/gen/verilog.cpp) prints their forms. Adding an operation is one enumerator and one row.
//
// Evaluation works on plain integers: operands within their widths, the result masked to its
// width by op_eval(). The rows are constexpr so that bits<W>'s operators, which call
// op_eval<Op::...>(), compile to the bare integer operation.
#pragma once

#include <cstdint>

namespace topo::hls {

enum class Op {
  input,    // module input port
  reg_q,    // register output (the value before the clock edge)
  constant, // literal
  not_,
  and_,
  or_,
  xor_,
  add,
  sub,
  eq,
  ne,
  lt,       // unsigned a < b
  shl,      // a << b: a's width, the shift amount b unsigned and of any width
  mux,      // a ? b : c
  slice,    // a[lo + width - 1 : lo]
  concat,   // {a, b}
  any,      // |a
  rom_read, // rom[a]
  mem_read, // mem[a]: the word before this clock edge's write (ram.hpp)
};

constexpr std::uint64_t width_mask(int width) {
  return width >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << width) - 1;
}

// The width of an operation's result.
enum class WidthRule {
  given,    // set by the node itself: ports, registers, constants, slices, ROM and memory data
  operand,  // the width of operand a; for a mux, of its value operands b and c
  one,      // one bit: comparisons and reductions
  sum,      // the widths of a and b added: concatenation
};

// How the Verilog writer prints an operation; `token` is its operator.
enum class Form {
  leaf,     // a name or a literal, never an expression
  prefix,   // token a
  infix,    // (a token b)
  chain,    // (a token b token c ...): associative, nested operands of the same op flattened
  reduce,   // (token a)
  ternary,  // (a ? b : c)
  slice,    // a[hi:lo], or a[lo] for one bit
  concat,   // {a, b}
  index,    // array[a]: the ROM's or the memory's name
};

// The operand values of one evaluation, each within its width, and what the result's width
// and the operation's parameters are.
struct Operands {
  std::uint64_t a = 0, b = 0, c = 0;
  int width = 0;    // of the result
  int b_width = 0;  // of operand b (concat shifts a past it)
  int lo = 0;       // slice offset
};

// The result before masking to its width; nullptr for leaves and for reads of a ROM or a
// memory, whose values come from the netlist's contents, not from operands.
using EvalFn = std::uint64_t (*)(const Operands&);

struct OpInfo {
  Op op;
  const char* name;
  int arity;
  WidthRule width;
  bool commutative;  // the netlist orders the operands so that a op b and b op a are one node
  Form form;
  const char* token;
  EvalFn eval;
};

// op, name, arity, width, commutative, Verilog form, token, evaluation
#define TOPO_HLS_EVAL(expr) [](const Operands& o) -> std::uint64_t { return expr; }
inline constexpr OpInfo op_table[] = {
    {Op::input, "input", 0, WidthRule::given, false, Form::leaf, "", nullptr},
    {Op::reg_q, "reg_q", 0, WidthRule::given, false, Form::leaf, "", nullptr},
    {Op::constant, "constant", 0, WidthRule::given, false, Form::leaf, "", nullptr},
    {Op::not_, "not", 1, WidthRule::operand, false, Form::prefix, "~", TOPO_HLS_EVAL(~o.a)},
    {Op::and_, "and", 2, WidthRule::operand, true, Form::chain, "&", TOPO_HLS_EVAL(o.a & o.b)},
    {Op::or_, "or", 2, WidthRule::operand, true, Form::chain, "|", TOPO_HLS_EVAL(o.a | o.b)},
    {Op::xor_, "xor", 2, WidthRule::operand, true, Form::chain, "^", TOPO_HLS_EVAL(o.a ^ o.b)},
    {Op::add, "add", 2, WidthRule::operand, true, Form::infix, "+", TOPO_HLS_EVAL(o.a + o.b)},
    {Op::sub, "sub", 2, WidthRule::operand, false, Form::infix, "-", TOPO_HLS_EVAL(o.a - o.b)},
    {Op::eq, "eq", 2, WidthRule::one, true, Form::infix, "==", TOPO_HLS_EVAL(o.a == o.b)},
    {Op::ne, "ne", 2, WidthRule::one, true, Form::infix, "!=", TOPO_HLS_EVAL(o.a != o.b)},
    {Op::lt, "lt", 2, WidthRule::one, false, Form::infix, "<", TOPO_HLS_EVAL(o.a < o.b)},
    // An amount at or beyond the width shifts everything out (and would be undefined in C++).
    {Op::shl, "shl", 2, WidthRule::operand, false, Form::infix, "<<",
     TOPO_HLS_EVAL(o.b >= static_cast<std::uint64_t>(o.width) ? 0 : o.a << o.b)},
    {Op::mux, "mux", 3, WidthRule::operand, false, Form::ternary, "?",
     TOPO_HLS_EVAL(o.a ? o.b : o.c)},
    {Op::slice, "slice", 1, WidthRule::given, false, Form::slice, "", TOPO_HLS_EVAL(o.a >> o.lo)},
    {Op::concat, "concat", 2, WidthRule::sum, false, Form::concat, "",
     TOPO_HLS_EVAL((o.a << o.b_width) | o.b)},
    {Op::any, "any", 1, WidthRule::one, false, Form::reduce, "|", TOPO_HLS_EVAL(o.a != 0)},
    {Op::rom_read, "rom_read", 1, WidthRule::given, false, Form::index, "", nullptr},
    {Op::mem_read, "mem_read", 1, WidthRule::given, false, Form::index, "", nullptr},
};
#undef TOPO_HLS_EVAL

inline constexpr int op_count = sizeof(op_table) / sizeof(op_table[0]);

constexpr const OpInfo& op_info(Op op) { return op_table[static_cast<int>(op)]; }

// Every row sits at its enumerator, so that op_info() is an index.
constexpr bool op_table_in_order() {
  for (int i = 0; i < op_count; ++i)
    if (static_cast<int>(op_table[i].op) != i) return false;
  return static_cast<int>(Op::mem_read) + 1 == op_count;
}
static_assert(op_table_in_order(), "op_table: one row per Op, in the enum's order");

// The result width of op on operands of widths a and b (b: the value operand of a mux); -1 for
// a width the node sets itself (WidthRule::given).
constexpr int op_result_width(Op op, int a, int b = 0) {
  switch (op_info(op).width) {
    case WidthRule::operand: return a;
    case WidthRule::one: return 1;
    case WidthRule::sum: return a + b;
    case WidthRule::given: break;
  }
  return -1;
}

// The value of a pure operation (not a leaf, a ROM or a memory read), masked to its width.
constexpr std::uint64_t op_eval(Op op, const Operands& o) {
  return op_info(op).eval(o) & width_mask(o.width);
}

// The same with the operation known at compile time: the row's function is a constant, so the
// call inlines to the integer operation (bits<W>'s hot path).
template <Op op>
constexpr std::uint64_t op_eval(const Operands& o) {
  // (Asked of the form, not of the pointer: under GCC's sanitizers a function pointer's
  // comparison with nullptr is not a constant expression.)
  static_assert(op_info(op).form != Form::leaf && op_info(op).form != Form::index,
                "op_eval of a leaf or a read");
  constexpr EvalFn f = op_info(op).eval;
  return f(o) & width_mask(o.width);
}

}  // namespace topo::hls
