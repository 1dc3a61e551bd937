// Constant folding and node sharing in the recorded netlist (hls/gen/netlist.cpp): for each
// folding rule, the node the operation records (the operand itself, a constant, or a simpler
// node), and that the recorded netlist, interpreted (hls/gen/interpret.hpp), computes what the
// same expression computes natively, folded and with folding off. Then random expressions over
// every operation of the op table, folded and unfolded, interpreted side by side.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "interpret.hpp"
#include "topo_hls/bits.hpp"
#include "topo_hls/netlist.hpp"
#include "topo_hls/rom.hpp"
#include "topo_hls/sym.hpp"

using topo::hls::bits;
using topo::hls::Interpreter;
using topo::hls::Netlist;
using topo::hls::Node;
using topo::hls::Op;
using topo::hls::Recording;
using topo::hls::slice;  // explicit template argument: ordinary lookup must see it (C++17)
using topo::hls::sym;
using topo::hls::width_mask;

namespace {

// A recording with inputs x and y of W bits and a one-bit select s (inputs 0, 1 and 2).
// Commutative operations order their operands by node id, so a rule for a constant on the
// left runs only when the constant is older than the other operand: with constants_first,
// the constants the rules look for (0, 1, all ones) exist before the inputs.
// With folding false the netlist records every operation as written: the reference.
template <int W>
struct Rec {
  explicit Rec(bool constants_first = false, bool folding = true)
      : early(prepare(constants_first, folding)) {}

  Netlist net;
  Recording recording{net};
  int early;
  sym<W> x = input<W>("x");
  sym<W> y = input<W>("y");
  sym<1> s = input<1>("s");

  template <int N>
  sym<N> input(const char* name) {
    return sym<N>::of_node(net.input(name, N, ""));
  }
  template <int N>
  const Node& node(const sym<N>& v) const {
    return net.nodes().at(v.id);
  }
  int prepare(bool constants_first, bool folding) {
    net.set_folding(folding);
    return constants_first ? make_constants() : 0;
  }
  int make_constants() {
    for (std::uint64_t v : {std::uint64_t{0}, std::uint64_t{1}, width_mask(W)}) {
      net.constant(W, v);
      net.constant(1, v);
    }
    return 1;
  }
  // Folded away: nothing but inputs and constants was recorded.
  bool only_leaves() const {
    for (const Node& n : net.nodes())
      if (n.op != Op::input && n.op != Op::constant) return false;
    return true;
  }
};

// A value of the same kind (bits or sym) as x but N bits wide: shl's amount has a width of its
// own.
template <class T, int N>
struct resized;
template <template <int> class B, int W, int N>
struct resized<B<W>, N> {
  using type = B<N>;
};
template <int N, class T>
typename resized<T, N>::type of_width(const T&, std::uint64_t value) {
  return typename resized<T, N>::type(value);
}

// Operand values at which the rules matter (0, 1, all ones) and a few random ones.
template <int W>
std::vector<std::uint64_t> test_values() {
  const std::uint64_t m = width_mask(W);
  std::vector<std::uint64_t> v = {0, 1 & m, m, (m - 1) & m};
  std::mt19937_64 rng(W);
  for (int i = 0; i < 4; ++i) v.push_back(rng() & m);
  return v;
}

// f(x, y, s), written once over sym and bits, recorded and evaluated: what it records must
// pass `recorded`, and the netlist must compute the native value for every operand value, as
// must the same expression recorded with folding off (so that a wrong rule shows as a
// difference from both). Both with the constants recorded after the inputs and before them
// (see Rec).
template <int W, class F, class Check>
void expect_records(F f, Check recorded, bool both_orders = true) {
  for (bool constants_first : {false, true}) {
    if (constants_first && !both_orders) continue;
    SCOPED_TRACE(constants_first ? "constants recorded first" : "inputs recorded first");
    Rec<W> r(constants_first);
    const auto out = f(r.x, r.y, r.s);
    recorded(r, out);
    Rec<W> plain(constants_first, false);
    const auto plain_out = f(plain.x, plain.y, plain.s);
    Interpreter folded(r.net), unfolded(plain.net);
    for (std::uint64_t x : test_values<W>())
      for (std::uint64_t y : test_values<W>())
        for (std::uint64_t s : {0, 1}) {
          const auto native = f(bits<W>(x), bits<W>(y), bits<1>(s));
          folded.set_inputs({x, y, s});
          folded.evaluate();
          unfolded.set_inputs({x, y, s});
          unfolded.evaluate();
          ASSERT_EQ(folded.value(out.id), native.value()) << "x=" << x << " y=" << y << " s=" << s;
          ASSERT_EQ(unfolded.value(plain_out.id), native.value())
              << "unfolded, x=" << x << " y=" << y << " s=" << s;
        }
  }
}

// The rule returns operand x (or y, s) itself, recording nothing.
template <int W, class F>
void expect_folds_to_x(F f, bool both_orders = true) {
  expect_records<W>(
      f,
      [](const auto& r, const auto& out) {
        EXPECT_EQ(out.id, r.x.id);
        EXPECT_TRUE(r.only_leaves());
      },
      both_orders);
}
template <int W, class F>
void expect_folds_to_y(F f) {
  expect_records<W>(f, [](const auto& r, const auto& out) {
    EXPECT_EQ(out.id, r.y.id);
    EXPECT_TRUE(r.only_leaves());
  });
}
template <int W, class F>
void expect_folds_to_s(F f) {
  expect_records<W>(f, [](const auto& r, const auto& out) {
    EXPECT_EQ(out.id, r.s.id);
    EXPECT_TRUE(r.only_leaves());
  });
}

// The rule returns a constant of that value, recording no operation.
template <int W, class F>
void expect_folds_to_constant(F f, std::uint64_t value) {
  expect_records<W>(f, [value](const auto& r, const auto& out) {
    EXPECT_EQ(r.node(out).op, Op::constant);
    EXPECT_EQ(r.node(out).value, value);
    EXPECT_TRUE(r.only_leaves());
  });
}

// Nothing to fold: the operation is recorded as one node of its own.
template <int W, class F>
void expect_node(F f, Op op) {
  expect_records<W>(f, [op](const auto& r, const auto& out) { EXPECT_EQ(r.node(out).op, op); });
}

template <int W>
void and_rules() {
  const std::uint64_t m = width_mask(W);
  expect_folds_to_constant<W>([](auto x, auto, auto) { return x & decltype(x)(0); }, 0);
  expect_folds_to_constant<W>([](auto x, auto, auto) { return decltype(x)(0) & x; }, 0);
  expect_folds_to_x<W>([m](auto x, auto, auto) { return x & decltype(x)(m); });
  expect_folds_to_x<W>([m](auto x, auto, auto) { return decltype(x)(m) & x; });
  expect_folds_to_x<W>([](auto x, auto, auto) { return x & x; });
  expect_node<W>([](auto x, auto y, auto) { return x & y; }, Op::and_);
}

TEST(HlsFolding, And) {
  and_rules<1>();
  and_rules<8>();
  and_rules<64>();
}

template <int W>
void or_rules() {
  const std::uint64_t m = width_mask(W);
  expect_folds_to_constant<W>([m](auto x, auto, auto) { return x | decltype(x)(m); }, m);
  expect_folds_to_constant<W>([m](auto x, auto, auto) { return decltype(x)(m) | x; }, m);
  expect_folds_to_x<W>([](auto x, auto, auto) { return x | decltype(x)(0); });
  expect_folds_to_x<W>([](auto x, auto, auto) { return decltype(x)(0) | x; });
  expect_folds_to_x<W>([](auto x, auto, auto) { return x | x; });
  expect_node<W>([](auto x, auto y, auto) { return x | y; }, Op::or_);
}

TEST(HlsFolding, Or) {
  or_rules<1>();
  or_rules<8>();
  or_rules<64>();
}

template <int W>
void xor_rules() {
  expect_folds_to_x<W>([](auto x, auto, auto) { return x ^ decltype(x)(0); });
  expect_folds_to_x<W>([](auto x, auto, auto) { return decltype(x)(0) ^ x; });
  // x ^ all ones is ~x, and x ^ x is 0: neither is a rule, both stay xor nodes (and correct).
  expect_node<W>([](auto x, auto, auto) { return x ^ decltype(x)(width_mask(W)); }, Op::xor_);
  expect_node<W>([](auto x, auto, auto) { return x ^ x; }, Op::xor_);
}

TEST(HlsFolding, Xor) {
  xor_rules<1>();
  xor_rules<8>();
  xor_rules<64>();
}

template <int W>
void add_sub_rules() {
  expect_folds_to_x<W>([](auto x, auto, auto) { return x + decltype(x)(0); });
  expect_folds_to_x<W>([](auto x, auto, auto) { return decltype(x)(0) + x; });
  expect_folds_to_x<W>([](auto x, auto, auto) { return x - decltype(x)(0); });
  // 0 - x is -x, not x: subtraction does not commute.
  expect_node<W>([](auto x, auto, auto) { return decltype(x)(0) - x; }, Op::sub);
  expect_node<W>([](auto x, auto y, auto) { return x + y; }, Op::add);
}

TEST(HlsFolding, AddAndSubtractZero) {
  add_sub_rules<1>();
  add_sub_rules<8>();
  add_sub_rules<64>();
}

template <int W>
void compare_rules() {
  expect_folds_to_constant<W>([](auto x, auto, auto) { return x < decltype(x)(0); }, 0);
  expect_folds_to_constant<W>([](auto x, auto, auto) { return x >= decltype(x)(0); }, 1);
  expect_folds_to_constant<W>([](auto x, auto, auto) { return x < x; }, 0);
  expect_folds_to_constant<W>([](auto x, auto, auto) { return x > x; }, 0);
  expect_folds_to_constant<W>([](auto x, auto, auto) { return x <= x; }, 1);
  expect_folds_to_constant<W>([](auto x, auto, auto) { return x >= x; }, 1);
  expect_folds_to_constant<W>([](auto x, auto, auto) { return x == x; }, 1);
  expect_folds_to_constant<W>([](auto x, auto, auto) { return x != x; }, 0);
  // 0 < x is x != 0, not a rule: it stays a comparison.
  expect_node<W>([](auto x, auto, auto) { return decltype(x)(0) < x; }, Op::lt);
  expect_node<W>([](auto x, auto y, auto) { return x == y; }, Op::eq);
  expect_node<W>([](auto x, auto y, auto) { return x != y; }, Op::ne);
  // a > b is recorded as b < a, a <= b as ~(b < a).
  expect_node<W>([](auto x, auto y, auto) { return x > y; }, Op::lt);
  expect_node<W>([](auto x, auto y, auto) { return x <= y; }, Op::not_);
}

// Commutative operations put the older operand on the left, so a zero recorded before x (an
// earlier k<W>(0), or a constant shared with other logic) is the left operand of x + 0: the add
// rule must fold a zero on either side. Subtraction is never reordered.
TEST(HlsFolding, AddOfAnOlderZeroIsFolded) {
  Rec<8> r(true);
  const std::size_t nodes = r.net.nodes().size();
  EXPECT_EQ((r.x + sym<8>(0)).id, r.x.id);
  EXPECT_EQ((sym<8>(0) + r.x).id, r.x.id);
  EXPECT_EQ((r.x - sym<8>(0)).id, r.x.id);
  EXPECT_EQ(r.net.nodes().size(), nodes);  // nothing recorded
  EXPECT_EQ(r.node(sym<8>(0) - r.x).op, Op::sub);
}

TEST(HlsFolding, Comparisons) {
  compare_rules<1>();
  compare_rules<8>();
  compare_rules<64>();
}

TEST(HlsFolding, ConstantOperandsAreEvaluatedAtTheirWidth) {
  // Wrap-around at the operands' width, as bits<W> and the Verilog do.
  expect_folds_to_constant<8>([](auto x, auto, auto) { using T = decltype(x); return T(0xff) + T(1); }, 0);
  expect_folds_to_constant<8>([](auto x, auto, auto) { using T = decltype(x); return T(0) - T(1); }, 0xff);
  expect_folds_to_constant<64>([](auto x, auto, auto) { using T = decltype(x); return T(0) - T(1); }, ~std::uint64_t{0});
  expect_folds_to_constant<8>([](auto x, auto, auto) { using T = decltype(x); return T(0x0f) & T(0x3c); }, 0x0c);
  expect_folds_to_constant<8>([](auto x, auto, auto) { using T = decltype(x); return T(0x0f) | T(0x30); }, 0x3f);
  expect_folds_to_constant<8>([](auto x, auto, auto) { using T = decltype(x); return T(0x0f) ^ T(0x3c); }, 0x33);
  expect_folds_to_constant<8>([](auto x, auto, auto) { using T = decltype(x); return T(3) == T(3); }, 1);
  expect_folds_to_constant<8>([](auto x, auto, auto) { using T = decltype(x); return T(3) != T(4); }, 1);
  expect_folds_to_constant<8>([](auto x, auto, auto) { using T = decltype(x); return T(3) < T(4); }, 1);
  expect_folds_to_constant<64>([](auto x, auto, auto) { using T = decltype(x); return T(~0ull) > T(1); }, 1);
}

TEST(HlsFolding, Not) {
  // The inner ~x is recorded (and, unused, not written); the outer one returns x.
  auto is_x = [](const auto& r, const auto& out) { EXPECT_EQ(out.id, r.x.id); };
  expect_records<8>([](auto x, auto, auto) { return ~~x; }, is_x);
  expect_records<1>([](auto x, auto, auto) { return ~~x; }, is_x);
  expect_folds_to_constant<8>([](auto x, auto, auto) { return ~decltype(x)(0x0f); }, 0xf0);
  expect_folds_to_constant<64>([](auto x, auto, auto) { return ~decltype(x)(0); }, ~std::uint64_t{0});
  expect_node<8>([](auto x, auto, auto) { return ~~~x; }, Op::not_);
}

template <int W>
void mux_rules() {
  expect_folds_to_x<W>([](auto x, auto y, auto s) { return mux(decltype(s)(1), x, y); });
  expect_folds_to_y<W>([](auto x, auto y, auto s) { return mux(decltype(s)(0), x, y); });
  expect_folds_to_x<W>([](auto x, auto, auto s) { return mux(s, x, x); });
  expect_node<W>([](auto x, auto y, auto s) { return mux(s, x, y); }, Op::mux);
}

TEST(HlsFolding, Mux) {
  mux_rules<1>();
  mux_rules<8>();
  mux_rules<64>();
}

// shl(x, n): a constant amount >= x's width gives 0, an amount 0 gives x, a constant by a
// constant is a constant, and 0 shifted by anything is that 0. Amounts of x's width, of one bit
// and of 64 bits.
template <int W>
void shl_rules() {
  const std::uint64_t m = width_mask(W);
  // At and beyond the width, also with amounts far beyond it.
  expect_folds_to_constant<W>([](auto x, auto, auto) { return shl(x, decltype(x)(W)); }, 0);
  expect_folds_to_constant<W>([](auto x, auto, auto) { return shl(x, of_width<64>(x, W)); }, 0);
  expect_folds_to_constant<W>([](auto x, auto, auto) { return shl(x, of_width<64>(x, ~0ull)); }, 0);
  expect_folds_to_constant<W>([](auto x, auto, auto) { return shl(x, of_width<8>(x, 0xff)); }, 0);
  // A one-bit amount of 1 shifts all of a one-bit x out, and a wider x by one place.
  if (W == 1)
    expect_folds_to_constant<W>([](auto x, auto, auto) { return shl(x, of_width<1>(x, 1)); }, 0);
  else
    expect_node<W>([](auto x, auto, auto) { return shl(x, of_width<1>(x, 1)); }, Op::shl);
  // Amount 0.
  expect_folds_to_x<W>([](auto x, auto, auto) { return shl(x, decltype(x)(0)); });
  expect_folds_to_x<W>([](auto x, auto, auto) { return shl(x, of_width<1>(x, 0)); });
  expect_folds_to_x<W>([](auto x, auto, auto) { return shl(x, of_width<64>(x, 0)); });
  // Both constant.
  expect_folds_to_constant<W>([](auto x, auto, auto) { return shl(decltype(x)(1), of_width<7>(x, W - 1)); },
                              std::uint64_t{1} << (W - 1));
  expect_folds_to_constant<W>([m](auto x, auto, auto) { return shl(decltype(x)(m), of_width<3>(x, 1)); },
                              (m << 1) & m);
  // Zero by a signal.
  expect_folds_to_constant<W>([](auto x, auto y, auto) { return shl(decltype(x)(0), y); }, 0);
  expect_folds_to_constant<W>([](auto x, auto, auto s) { return shl(decltype(x)(0), s); }, 0);
  // Nothing to fold: a signal by a signal, a non-zero constant by a signal, a signal by a
  // constant amount inside the width.
  expect_node<W>([](auto x, auto y, auto) { return shl(x, y); }, Op::shl);
  expect_node<W>([](auto x, auto, auto s) { return shl(x, s); }, Op::shl);
  expect_node<W>([](auto x, auto y, auto) { return shl(decltype(x)(1), y); }, Op::shl);
  if (W > 1)
    expect_node<W>([](auto x, auto, auto) { return shl(x, of_width<7>(x, W - 1)); }, Op::shl);
}

TEST(HlsFolding, ShiftLeft) {
  shl_rules<1>();
  shl_rules<8>();
  shl_rules<64>();
}

TEST(HlsFolding, ShiftLeftOfConstantsIsEvaluatedAtTheirWidth) {
  expect_folds_to_constant<8>([](auto x, auto, auto) { return shl(decltype(x)(0x0f), of_width<3>(x, 2)); }, 0x3c);
  expect_folds_to_constant<8>([](auto x, auto, auto) { return shl(decltype(x)(0xff), of_width<3>(x, 4)); }, 0xf0);
  expect_folds_to_constant<8>([](auto x, auto, auto) { return shl(decltype(x)(0x81), of_width<3>(x, 7)); }, 0x80);
  expect_folds_to_constant<64>([](auto x, auto, auto) { return shl(decltype(x)(0x8000000000000001), of_width<7>(x, 63)); },
                               std::uint64_t{1} << 63);
  expect_folds_to_constant<64>([](auto x, auto, auto) { return shl(decltype(x)(3), of_width<7>(x, 64)); }, 0);
}

TEST(HlsFolding, OneBitMuxOfConstantsIsTheSelect) {
  expect_folds_to_s<1>([](auto, auto, auto s) { using T = decltype(s); return mux(s, T(1), T(0)); });
  expect_records<1>([](auto, auto, auto s) { using T = decltype(s); return mux(s, T(0), T(1)); },
                    [](const auto& r, const auto& out) {
                      EXPECT_EQ(r.node(out).op, Op::not_);
                      EXPECT_EQ(r.node(out).a, r.s.id);
                    });
  expect_folds_to_constant<1>([](auto, auto, auto s) { using T = decltype(s); return mux(s, T(1), T(1)); }, 1);
  // Wider than one bit, a mux of constants stays a mux.
  expect_node<8>([](auto x, auto, auto s) { using T = decltype(x); return mux(s, T(1), T(0)); }, Op::mux);
}

TEST(HlsFolding, SliceOfItsWholeSourceIsTheSource) {
  expect_folds_to_x<8>([](auto x, auto, auto) { return slice<8>(x, 0); });
  expect_folds_to_x<64>([](auto x, auto, auto) { return slice<64>(x, 0); });
  expect_folds_to_x<1>([](auto x, auto, auto) { return bit(x, 0); });
  expect_folds_to_x<1>([](auto x, auto, auto) { return any(x); });  // |x of one bit is x
}

TEST(HlsFolding, SliceOfAConstantIsAConstant) {
  expect_folds_to_constant<64>([](auto x, auto, auto) { return slice<8>(decltype(x)(0x0123456789abcdef), 24); }, 0x89);
  expect_folds_to_constant<8>([](auto x, auto, auto) { return bit(decltype(x)(0x80), 7); }, 1);
}

TEST(HlsFolding, SliceOfASliceIsOneSlice) {
  expect_records<64>([](auto x, auto, auto) { return slice<4>(slice<16>(x, 40), 3); },
                     [](const auto& r, const auto& out) {
                       EXPECT_EQ(r.node(out).op, Op::slice);
                       EXPECT_EQ(r.node(out).a, r.x.id);
                       EXPECT_EQ(r.node(out).lo, 43);
                       EXPECT_EQ(r.node(out).width, 4);
                     });
}

// The concatenation itself is recorded before the slice folds it away (and, unused, is not
// written): these check the slice's result, not that nothing was recorded.
template <int W, class F>
void expect_slice_of(F f, bool of_x, int lo) {
  expect_records<W>(f, [of_x, lo](const auto& r, const auto& out) {
    const int part = of_x ? r.x.id : r.y.id;
    if (r.node(out).op == Op::slice) {
      EXPECT_EQ(r.node(out).a, part);
      EXPECT_EQ(r.node(out).lo, lo);
    } else {
      EXPECT_EQ(out.id, part);  // the whole part
    }
  });
}

TEST(HlsFolding, SliceOfAConcatWithinOnePartIsASliceOfThatPart) {
  // concat(x, y) of 8 + 8 bits: y is bits 0..7, x bits 8..15.
  expect_slice_of<8>([](auto x, auto y, auto) { return slice<8>(concat(x, y), 0); }, false, 0);
  expect_slice_of<8>([](auto x, auto y, auto) { return slice<8>(concat(x, y), 8); }, true, 0);
  expect_slice_of<8>([](auto x, auto y, auto) { return slice<3>(concat(x, y), 10); }, true, 2);
  expect_slice_of<8>([](auto x, auto y, auto) { return slice<3>(concat(x, y), 1); }, false, 1);
  // Across the boundary it stays a slice of the concatenation.
  expect_records<8>([](auto x, auto y, auto) { return slice<4>(concat(x, y), 6); },
                    [](const auto& r, const auto& out) {
                      EXPECT_EQ(r.node(out).op, Op::slice);
                      EXPECT_EQ(r.net.nodes().at(r.node(out).a).op, Op::concat);
                    });
}

TEST(HlsFolding, ConcatAndAnyOfConstants) {
  expect_folds_to_constant<8>([](auto x, auto, auto) { using T = decltype(x); return concat(T(0xab), T(0xcd)); }, 0xabcd);
  expect_folds_to_constant<32>([](auto x, auto, auto) { using T = decltype(x); return concat(T(0xffffffff), T(1)); }, 0xffffffff00000001);
  expect_folds_to_constant<8>([](auto x, auto, auto) { return any(decltype(x)(0)); }, 0);
  expect_folds_to_constant<64>([](auto x, auto, auto) { return any(decltype(x)(std::uint64_t{1} << 63)); }, 1);
  expect_node<8>([](auto x, auto y, auto) { return concat(x, y); }, Op::concat);
  expect_node<8>([](auto x, auto, auto) { return any(x); }, Op::any);
}

constexpr std::array<std::uint64_t, 4> rom_words = {0x11, 0x22, 0x33, 0x44};
constexpr topo::hls::Rom<2, 8> test_rom{"test_rom", "four words", rom_words.data(), nullptr};

TEST(HlsFolding, RomReadAtAConstantAddressIsTheWord) {
  for (std::uint64_t a = 0; a < 4; ++a)
    expect_folds_to_constant<2>([a](auto x, auto, auto) { return rom_read(test_rom, decltype(x)(a)); },
                                rom_words[a]);
  expect_node<2>([](auto x, auto, auto) { return rom_read(test_rom, x); }, Op::rom_read);
}

// With folding off every rule is skipped: the operation is recorded as written.
TEST(HlsFolding, FoldingOffRecordsEveryOperation) {
  Rec<8> r(false, false);
  using T = sym<8>;
  EXPECT_EQ(r.node(r.x & T(0)).op, Op::and_);
  EXPECT_EQ(r.node(T(3) + T(4)).op, Op::add);
  EXPECT_EQ(r.node(~~r.x).op, Op::not_);
  EXPECT_EQ(r.node(slice<8>(r.x, 0)).op, Op::slice);
  EXPECT_EQ(r.node(mux(sym<1>(1), r.x, r.y)).op, Op::mux);
  EXPECT_EQ(r.node(shl(r.x, T(0))).op, Op::shl);
  EXPECT_EQ(r.node(concat(T(1), T(2))).op, Op::concat);
  EXPECT_EQ(r.node(any(sym<1>(0))).op, Op::any);
  EXPECT_EQ(r.node(rom_read(test_rom, sym<2>(1))).op, Op::rom_read);
  EXPECT_EQ((r.x & r.y).id, (r.y & r.x).id);  // identical nodes are still shared
}

// Random expressions built with the Netlist's constructors on two netlists at once, one folding
// and one not: the same calls, so entry i of the pool is one expression in both. The operation
// of each call is drawn from the op table, its operands from the pool (often the same operand
// twice) and from constants that the rules look for (0, 1, all ones).
class RandomExpressions {
 public:
  explicit RandomExpressions(std::uint64_t seed) : rng_(seed) {
    plain_.set_folding(false);
    for (int w : {1, 3, 8, 13, 64}) {
      pool_.push_back({folded_.input("i" + std::to_string(w), w, ""),
                       plain_.input("i" + std::to_string(w), w, ""), w});
      input_widths_.push_back(w);
    }
    rom_ = both([&](Netlist& net) {
      return net.add_rom({"rom", "", 3, 8, {0, 0xff, 1, 0x80, 0x5a, 0, 0xa5, 0x7f}, {}});
    }).folded;
  }

  void build(int operations) {
    while (operations > 0) operations -= add_operation() ? 1 : 0;
  }

  // Every pool entry, folded and unfolded, on random inputs (often 0, 1 or all ones).
  void expect_same_values(int vectors) {
    Interpreter folded(folded_), plain(plain_);
    for (int v = 0; v < vectors; ++v) {
      std::vector<std::uint64_t> in;
      for (int w : input_widths_) in.push_back(constant_value(w));
      folded.set_inputs(in);
      plain.set_inputs(in);
      folded.evaluate();
      plain.evaluate();
      for (std::size_t i = 0; i < pool_.size(); ++i)
        ASSERT_EQ(folded.value(pool_[i].folded), plain.value(pool_[i].plain))
            << "entry " << i << " (" << topo::hls::op_info(plain_.nodes()[pool_[i].plain].op).name
            << ") on input vector " << v;
    }
  }

  std::size_t folded_nodes() const { return folded_.nodes().size(); }
  std::size_t plain_nodes() const { return plain_.nodes().size(); }

 private:
  struct Entry {
    int folded, plain, width;
  };

  template <class F>
  Entry both(F f) {
    const int a = f(folded_), b = f(plain_);
    return {a, b, plain_.nodes().at(b).width};
  }

  int pick(std::size_t n) { return static_cast<int>(rng_() % n); }

  // The entry's node in this netlist.
  int of(const Netlist& net, const Entry& e) const { return &net == &folded_ ? e.folded : e.plain; }

  std::uint64_t constant_value(int width) {
    const std::uint64_t m = width_mask(width);
    const std::uint64_t values[] = {0, 1 & m, m, rng_() & m};
    return values[pick(4)];
  }

  // An operand of this width: a pool entry (the last one drawn again, one time in four) or a
  // constant, or -1 if the pool has none of that width.
  int operand(int width) {
    if (pick(3) == 0) {
      const std::uint64_t v = constant_value(width);
      pool_.push_back(both([&](Netlist& net) { return net.constant(width, v); }));
      return static_cast<int>(pool_.size()) - 1;
    }
    if (last_ >= 0 && pool_[last_].width == width && pick(4) == 0) return last_;
    std::vector<int> fits;
    for (std::size_t i = 0; i < pool_.size(); ++i)
      if (pool_[i].width == width) fits.push_back(static_cast<int>(i));
    if (fits.empty()) return -1;
    return last_ = fits[pick(fits.size())];
  }

  int any_width() { return pool_[pick(pool_.size())].width; }

  // One operation of the table on operands from the pool; false if none fitted.
  bool add_operation() {
    const Op op = static_cast<Op>(pick(topo::hls::op_count));
    const topo::hls::OpInfo& info = topo::hls::op_info(op);
    if (!info.eval && op != Op::rom_read) return false;  // leaves and memory reads
    const int w = op == Op::rom_read ? 3 : any_width();
    const int a = operand(op == Op::mux ? 1 : w);
    if (a < 0) return false;
    const Entry x = pool_[a];
    Entry made{};
    if (op == Op::not_ || op == Op::any) {
      made = both([&](Netlist& net) {
        return net.unary(op, topo::hls::op_result_width(op, w), of(net, x));
      });
    } else {
      made = made_of(op, x, w);
      if (made.width == 0) return false;
    }
    pool_.push_back(made);
    return true;
  }

  // The operations other than the unary ones.
  Entry made_of(Op op, const Entry& x, int w) {
    if (op == Op::slice) {
      const int n = 1 + pick(static_cast<std::size_t>(w));
      const int lo = pick(static_cast<std::size_t>(w - n + 1));
      return both([&](Netlist& net) { return net.slice(n, of(net, x), lo); });
    }
    if (op == Op::rom_read) return both([&](Netlist& net) { return net.rom_read(rom_, of(net, x)); });
    if (op == Op::shl) {
      const int b = operand(any_width());
      if (b < 0) return {};
      const Entry n = pool_[b];
      return both([&](Netlist& net) { return net.shift_left(of(net, x), of(net, n)); });
    }
    if (op == Op::concat) {
      const int b = operand(any_width());
      if (b < 0 || pool_[b].width + w > 64) return {};
      const Entry lo = pool_[b];
      return both([&](Netlist& net) { return net.concat(of(net, x), of(net, lo)); });
    }
    const int vw = any_width();
    const int b = operand(op == Op::mux ? vw : w), c = op == Op::mux ? operand(vw) : -1;
    if (b < 0 || (op == Op::mux && c < 0)) return {};
    const Entry y = pool_[b];
    if (op == Op::mux) {
      const Entry z = pool_[c];
      return both([&](Netlist& net) { return net.mux(of(net, x), of(net, y), of(net, z)); });
    }
    return both([&](Netlist& net) {
      return net.binary(op, topo::hls::op_result_width(op, w), of(net, x), of(net, y));
    });
  }

  std::mt19937_64 rng_;
  Netlist folded_, plain_;
  std::vector<Entry> pool_;
  std::vector<int> input_widths_;
  int rom_ = -1;
  int last_ = -1;
};

TEST(HlsFolding, RandomExpressionsFoldedAndUnfoldedAgree) {
  std::size_t folded = 0, plain = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    RandomExpressions e(seed);
    e.build(300);
    e.expect_same_values(100);
    if (::testing::Test::HasFailure()) return;
    folded += e.folded_nodes();
    plain += e.plain_nodes();
  }
  // The rules must have fired for the comparison to test them.
  EXPECT_LT(folded, plain * 9 / 10);
}

TEST(HlsSharing, SameOperationTwiceIsOneNode) {
  Rec<8> r;
  const auto a = r.x + r.y;
  const std::size_t nodes = r.net.nodes().size();
  EXPECT_EQ((r.x + r.y).id, a.id);
  EXPECT_EQ((r.y + r.x).id, a.id);  // commutative: one canonical operand order
  EXPECT_EQ((r.y & r.x).id, (r.x & r.y).id);
  EXPECT_EQ((r.y == r.x).id, (r.x == r.y).id);
  EXPECT_EQ(r.net.nodes().size(), nodes + 2);  // only & and == were new
  EXPECT_NE((r.x - r.y).id, (r.y - r.x).id);
  EXPECT_NE((r.x < r.y).id, (r.y < r.x).id);
}

TEST(HlsSharing, InputsAndRegistersOfOneShapeStayApart) {
  Netlist net;
  EXPECT_NE(net.input("a", 8, ""), net.input("b", 8, ""));
  EXPECT_NE(net.reg("r", 8, ""), net.reg("s", 8, ""));
  EXPECT_EQ(net.constant(8, 5), net.constant(8, 0x105));  // masked to its width first
  EXPECT_NE(net.constant(8, 5), net.constant(9, 5));
}

TEST(HlsLabels, NameLabelsAnOperationButNotAPortOrAConstant) {
  Rec<8> r;
  const auto sum = name("sum", r.x + r.y);
  name("later", sum);
  name("port", r.x);
  name("lit", sym<8>(3));
  EXPECT_EQ(r.node(sum).label, "sum");  // a node named twice keeps the first name
  EXPECT_EQ(r.node(r.x).label, "");
  EXPECT_EQ(r.node(sym<8>(3)).label, "");
}

}  // namespace
