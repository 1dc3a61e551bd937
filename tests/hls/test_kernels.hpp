// Small kernels for the generator's tests, written once over a bit-vector type B exactly as
// the real kernel (hls/include/topo_hls/kernel.hpp) is: fixed widths, mux() instead of
// branches, all state in State, and Inputs / State / Outputs with visit(). Outputs depend on
// the registers and the inputs of the same cycle, so that every operation sees fresh random
// operands on every cycle.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "topo_hls/bits.hpp"
#include "topo_hls/kernel/registers.hpp"  // RegKind: state_reg, pipe_reg, copy_reg
#include "topo_hls/ram.hpp"
#include "topo_hls/rom.hpp"
#include "topo_hls/sym.hpp"

namespace topo_hls_test {

// slice<N>(x, lo) has an explicit template argument, so ordinary lookup must see it as a
// template (C++17); the other operations are found by argument-dependent lookup.
using topo::hls::slice;

using topo::hls::copy_reg;
using topo::hls::pipe_reg;
using topo::hls::Ram;
using topo::hls::RegKind;
using topo::hls::Rom;
using topo::hls::state_reg;

// The same-width operations on two W-bit operands: & | ^ ~ + - and the six comparisons.
template <template <int> class B, int W>
struct Arith {
  B<W> and_, or_, xor_, not_, add, sub;
  B<1> eq, ne, lt, le, gt, ge;

  static Arith of(const B<W>& a, const B<W>& b) {
    Arith r;
    r.and_ = a & b;
    r.or_ = a | b;
    r.xor_ = a ^ b;
    r.not_ = ~a;
    r.add = a + b;
    r.sub = a - b;
    r.eq = a == b;
    r.ne = a != b;
    r.lt = a < b;
    r.le = a <= b;
    r.gt = a > b;
    r.ge = a >= b;
    return r;
  }

  template <class F>
  void visit(const std::string& p, F&& f) {
    f(p + "_and", and_, "a & b");
    f(p + "_or", or_, "a | b");
    f(p + "_xor", xor_, "a ^ b");
    f(p + "_not", not_, "~a");
    f(p + "_add", add, "a + b");
    f(p + "_sub", sub, "a - b");
    f(p + "_eq", eq, "a == b");
    f(p + "_ne", ne, "a != b");
    f(p + "_lt", lt, "a < b");
    f(p + "_le", le, "a <= b");
    f(p + "_gt", gt, "a > b");
    f(p + "_ge", ge, "a >= b");
  }
};

// ROM contents with no structure, so that a wrong address shows.
inline constexpr std::array<std::uint64_t, 32> rom32_words = {
    0x000, 0xfff, 0x123, 0x456, 0x789, 0xabc, 0xdef, 0x001, 0x800, 0x7ff, 0x0f0,
    0xf0f, 0x555, 0xaaa, 0x3c3, 0xc3c, 0x111, 0x222, 0x333, 0x444, 0x000, 0x666,
    0x777, 0x888, 0x999, 0xbbb, 0xccc, 0xddd, 0xeee, 0x0ff, 0xff0, 0x5a5};
inline constexpr std::array<std::uint64_t, 2> rom2_words = {0xfedcba9876543210,
                                                            0xffffffffffffffff};
inline std::string rom32_label(int address) { return "word " + std::to_string(address); }

inline constexpr Rom<5, 12> rom32{"rom32", "32 words of 12 bits", rom32_words.data(),
                                  &rom32_label};
inline constexpr Rom<1, 64> rom2{"rom2", "2 words of 64 bits", rom2_words.data(), nullptr};

// Every operation of bits.hpp / sym.hpp (but enable(), EnableKernel's) and a ROM read, at widths 1, 7, 32 and 64 where the
// operation allows, on the inputs and on one register.
template <template <int> class B>
struct OpsKernel {
  static constexpr const char* module_name = "ops_kernel";

  struct Inputs {
    B<1> a1, b1, sel;
    B<7> a7, b7;
    B<32> a32, b32;
    B<64> a64, b64;
    B<5> addr5;
    B<3> sh3;

    template <class F>
    void visit(F&& f) {
      f("a1", a1, "1-bit operand a");
      f("b1", b1, "1-bit operand b");
      f("sel", sel, "mux select");
      f("a7", a7, "7-bit operand a");
      f("b7", b7, "7-bit operand b");
      f("a32", a32, "32-bit operand a");
      f("b32", b32, "32-bit operand b");
      f("a64", a64, "64-bit operand a");
      f("b64", b64, "64-bit operand b");
      f("addr5", addr5, "rom32 address");
      f("sh3", sh3, "3-bit shift amount");
    }
  };

  struct State {
    B<7> acc7;  // so that operations also read a register

    template <class F>
    void visit(F&& f) {
      f("acc7", acc7, "running sum of a7", state_reg);
    }
  };

  struct Outputs {
    Arith<B, 1> w1;
    Arith<B, 7> w7;
    Arith<B, 32> w32;
    Arith<B, 64> w64;
    Arith<B, 7> reg7;  // register against input
    B<1> bit7_0, bit32_17, bit64_63, bit1_0;
    B<8> slice64_hi;
    B<31> slice32_hi;
    B<1> slice7_top;
    B<64> slice64_all;
    B<2> concat1_1;
    B<8> concat7_1;
    B<64> concat32_32;
    B<32> concat_nested;
    B<1> any1, any7, any64;
    B<1> mux1;
    B<7> mux7;
    B<64> mux64;
    B<32> named;
    B<12> rom32_word;
    B<64> rom2_word;
    B<3> rom32_slice;  // a ROM word sliced where it is used: rom32[a][10:8] in the Verilog
    // shl(x, n) at several widths of x and of n, with amounts below, at and above x's width.
    B<1> shl1_1;
    B<7> shl7_3, shl7_5, shl7_64;
    B<8> shl_one_hot;
    B<32> shl32_5, shl32_7;
    B<64> shl64_1, shl64_7, shl64_64;
    B<7> shl_reg7;

    template <class F>
    void visit(F&& f) {
      w1.visit("w1", f);
      w7.visit("w7", f);
      w32.visit("w32", f);
      w64.visit("w64", f);
      reg7.visit("reg7", f);
      f("bit7_0", bit7_0, "bit(a7, 0)");
      f("bit32_17", bit32_17, "bit(a32, 17)");
      f("bit64_63", bit64_63, "bit(a64, 63)");
      f("bit1_0", bit1_0, "bit(a1, 0)");
      f("slice64_hi", slice64_hi, "slice<8>(a64, 56)");
      f("slice32_hi", slice32_hi, "slice<31>(a32, 1)");
      f("slice7_top", slice7_top, "slice<1>(a7, 6)");
      f("slice64_all", slice64_all, "slice<64>(b64, 0)");
      f("concat1_1", concat1_1, "{a1, b1}");
      f("concat7_1", concat7_1, "{a7, b1}");
      f("concat32_32", concat32_32, "{a32, b32}");
      f("concat_nested", concat_nested, "{{a1, b7}, b32[26:3]}");
      f("any1", any1, "|a1");
      f("any7", any7, "|a7");
      f("any64", any64, "|a64");
      f("mux1", mux1, "sel ? a1 : b1");
      f("mux7", mux7, "sel ? a7 : b7");
      f("mux64", mux64, "sel ? a64 : b64");
      f("named", named, "a32 + b32, labelled ops_sum");
      f("rom32_word", rom32_word, "rom32[addr5]");
      f("rom2_word", rom2_word, "rom2[a1]");
      f("rom32_slice", rom32_slice, "rom32[a7[4:0]][10:8]");
      f("shl1_1", shl1_1, "a1 << b1");
      f("shl7_3", shl7_3, "a7 << sh3 (sh3 = 7 shifts all out)");
      f("shl7_5", shl7_5, "a7 << addr5");
      f("shl7_64", shl7_64, "b7 << a64");
      f("shl_one_hot", shl_one_hot, "8'd1 << sh3");
      f("shl32_5", shl32_5, "a32 << addr5");
      f("shl32_7", shl32_7, "a32 << b7");
      f("shl64_1", shl64_1, "a64 << sel");
      f("shl64_7", shl64_7, "a64 << b7");
      f("shl64_64", shl64_64, "b64 << a64");
      f("shl_reg7", shl_reg7, "acc7 << sh3");
    }
  };

  static void step(const State& q, const Inputs& in, State& d) { d.acc7 = q.acc7 + in.a7; }

  static Outputs outputs(const State& q, const Inputs& in) {
    Outputs o;
    o.w1 = Arith<B, 1>::of(in.a1, in.b1);
    o.w7 = Arith<B, 7>::of(in.a7, in.b7);
    o.w32 = Arith<B, 32>::of(in.a32, in.b32);
    o.w64 = Arith<B, 64>::of(in.a64, in.b64);
    o.reg7 = Arith<B, 7>::of(q.acc7, in.a7);
    o.bit7_0 = bit(in.a7, 0);
    o.bit32_17 = bit(in.a32, 17);
    o.bit64_63 = bit(in.a64, 63);
    o.bit1_0 = bit(in.a1, 0);
    o.slice64_hi = slice<8>(in.a64, 56);
    o.slice32_hi = slice<31>(in.a32, 1);
    o.slice7_top = slice<1>(in.a7, 6);
    o.slice64_all = slice<64>(in.b64, 0);
    o.concat1_1 = concat(in.a1, in.b1);
    o.concat7_1 = concat(in.a7, in.b1);
    o.concat32_32 = concat(in.a32, in.b32);
    o.concat_nested = concat(concat(in.a1, in.b7), slice<24>(in.b32, 3));
    o.any1 = any(in.a1);
    o.any7 = any(in.a7);
    o.any64 = any(in.a64);
    o.mux1 = mux(in.sel, in.a1, in.b1);
    o.mux7 = mux(in.sel, in.a7, in.b7);
    o.mux64 = mux(in.sel, in.a64, in.b64);
    o.named = name("ops_sum", in.a32 + in.b32);
    o.rom32_word = rom_read(rom32, in.addr5);
    o.rom2_word = rom_read(rom2, in.a1);
    o.rom32_slice = slice<3>(rom_read(rom32, slice<5>(in.a7, 0)), 8);
    o.shl1_1 = shl(in.a1, in.b1);
    o.shl7_3 = shl(in.a7, in.sh3);
    o.shl7_5 = shl(in.a7, in.addr5);
    o.shl7_64 = shl(in.b7, in.a64);
    o.shl_one_hot = shl(B<8>(1), in.sh3);
    o.shl32_5 = shl(in.a32, in.addr5);
    o.shl32_7 = shl(in.a32, in.b7);
    o.shl64_1 = shl(in.a64, in.sel);
    o.shl64_7 = shl(in.a64, in.b7);
    o.shl64_64 = shl(in.b64, in.a64);
    o.shl_reg7 = shl(q.acc7, in.sh3);
    return o;
  }
};

// One register of each kind, with next states that make a reset visible: a counter and a flag
// (state_reg), a two-stage pipeline (pipe_reg) and a kept pair of replicas (copy_reg).
template <template <int> class B>
struct RegsKernel {
  static constexpr const char* module_name = "regs_kernel";

  struct Inputs {
    B<8> inc;
    B<1> hold;
    B<32> data;

    template <class F>
    void visit(F&& f) {
      f("inc", inc, "counter increment");
      f("hold", hold, "the counter keeps its value");
      f("data", data, "pipeline input");
    }
  };

  struct State {
    B<8> count;
    B<1> flag;
    B<32> stage1, stage2;
    B<16> copy0, copy1;

    template <class F>
    void visit(F&& f) {
      f("count", count, "counter", state_reg);
      f("flag", flag, "toggles when data is not zero", state_reg);
      f("stage1", stage1, "data, one cycle late", pipe_reg);
      f("stage2", stage2, "stage1 + 1, one cycle later", pipe_reg);
      f("copy0", copy0, "{count, data[7:0]}, copy 0", copy_reg);
      f("copy1", copy1, "{count, data[7:0]}, copy 1", copy_reg);
    }
  };

  struct Outputs {
    B<8> count;
    B<1> flag;
    B<32> stage1, stage2;
    B<16> copy0, copy1;

    template <class F>
    void visit(F&& f) {
      f("count", count, "counter");
      f("flag", flag, "flag");
      f("stage1", stage1, "first pipeline stage");
      f("stage2", stage2, "second pipeline stage");
      f("copy0", copy0, "replica 0");
      f("copy1", copy1, "replica 1");
    }
  };

  static void step(const State& q, const Inputs& in, State& d) {
    d.count = mux(in.hold, q.count, q.count + in.inc);
    d.flag = q.flag ^ any(in.data);
    d.stage1 = in.data;
    d.stage2 = q.stage1 + B<32>(1);
    const B<16> both = concat(q.count, slice<8>(in.data, 0));
    d.copy0 = both;
    d.copy1 = both;
  }

  static Outputs outputs(const State& q, const Inputs&) {
    return Outputs{q.count, q.flag, q.stage1, q.stage2, q.copy0, q.copy1};
  }
};

// Registers with an enable (enable(load, x, q)): two enables, each loading a register with a
// reset and one without. Enable a is a port, enable b is computed (and an output, so that the
// tests see it). The writer must put each enable's registers inside `if (<load>)`, and:
//   - a_next = a_count + inc is used by both registers of a and nothing else: private to a,
//     written inline inside a's `if` (twice), with no wire;
//   - shared = data ^ mix is loaded under a and also read by `plain`, a register without an
//     enable: a wire;
//   - b_sum is labelled and used only under b: still a wire of that name;
//   - b_mixed = wide ^ b_acc is used only under b but sliced: a wire.
template <template <int> class B>
struct EnableKernel {
  static constexpr const char* module_name = "enable_kernel";

  struct Inputs {
    B<1> load_a, go;
    B<8> inc, pick;
    B<32> data, mix;
    B<64> wide;

    template <class F>
    void visit(F&& f) {
      f("load_a", load_a, "enable a");
      f("go", go, "enable b, with pick below 0xc0");
      f("inc", inc, "a_count's increment");
      f("pick", pick, "enable b, with go");
      f("data", data, "32-bit operand");
      f("mix", mix, "32-bit operand");
      f("wide", wide, "64-bit operand");
    }
  };

  struct State {
    B<8> a_count;
    B<32> a_word;
    B<64> b_acc;
    B<1> b_flag;
    B<32> b_snap;
    B<32> plain;

    template <class F>
    void visit(F&& f) {
      f("a_count", a_count, "a_count + inc, loaded under enable a", state_reg);
      f("a_word", a_word, "shared - {mix[23:0], a_count + inc}, under enable a", pipe_reg);
      f("b_acc", b_acc, "b_acc + wide, under enable b; reset to a pattern",
        RegKind{true, false, 0x0123456789abcdef});
      f("b_flag", b_flag, "bit 63 of wide ^ b_acc, under enable b", pipe_reg);
      f("b_snap", b_snap, "plain, under enable b", state_reg);
      f("plain", plain, "plain + shared, no enable", state_reg);
    }
  };

  struct Outputs {
    B<1> b_load;
    B<8> a_count;
    B<32> a_word;
    B<64> b_acc;
    B<1> b_flag;
    B<32> b_snap, plain;

    template <class F>
    void visit(F&& f) {
      f("b_load", b_load, "enable b");
      f("a_count", a_count, "register");
      f("a_word", a_word, "register");
      f("b_acc", b_acc, "register");
      f("b_flag", b_flag, "register");
      f("b_snap", b_snap, "register");
      f("plain", plain, "register");
    }
  };

  static B<1> load_b(const Inputs& in) { return in.go & (in.pick < B<8>(0xc0)); }

  static void step(const State& q, const Inputs& in, State& d) {
    const B<32> shared = in.data ^ in.mix;
    const B<8> a_next = q.a_count + in.inc;
    d.a_count = enable(in.load_a, a_next, q.a_count);
    d.a_word = enable(in.load_a, shared - concat(slice<24>(in.mix, 0), a_next), q.a_word);
    const B<1> b = load_b(in);
    d.b_acc = enable(b, name("b_sum", q.b_acc + in.wide), q.b_acc);
    const B<64> b_mixed = in.wide ^ q.b_acc;
    d.b_flag = enable(b, bit(b_mixed, 63), q.b_flag);
    d.b_snap = enable(b, q.plain, q.b_snap);
    d.plain = q.plain + shared;
  }

  static Outputs outputs(const State& q, const Inputs& in) {
    return Outputs{load_b(in), q.a_count, q.a_word, q.b_acc, q.b_flag, q.b_snap, q.plain};
  }
};

// Registers with reset values (RegKind::reset_value) of widths 1 to 64, next states that move
// away from them, and a pipeline stage whose reset value must be ignored (it has no reset).
template <template <int> class B>
struct ResetsKernel {
  static constexpr const char* module_name = "resets_kernel";

  struct Inputs {
    B<1> t1;
    B<7> a7;
    B<8> a8;
    B<16> a16;
    B<32> a32;
    B<64> a64;

    template <class F>
    void visit(F&& f) {
      f("t1", t1, "toggles r1");
      f("a7", a7, "added to r7");
      f("a8", a8, "loaded into r8");
      f("a16", a16, "loaded into p16 and added to c16");
      f("a32", a32, "xored into r32");
      f("a64", a64, "added to r64");
    }
  };

  struct State {
    B<1> r1;
    B<7> r7;
    B<8> r8;
    B<16> c16;
    B<32> r32;
    B<64> r64, z64;
    B<16> p16;

    template <class F>
    void visit(F&& f) {
      f("r1", r1, "reset to 1", RegKind{true, false, 1});
      f("r7", r7, "reset to 0x55", RegKind{true, false, 0x55});
      f("r8", r8, "reset to 0x1ff, i.e. 0xff", RegKind{true, false, 0x1ff});
      f("c16", c16, "kept, reset to 0xbeef", RegKind{true, true, 0xbeef});
      f("r32", r32, "reset to 0xdeadbeef", RegKind{true, false, 0xdeadbeef});
      f("r64", r64, "reset to all ones", RegKind{true, false, ~std::uint64_t{0}});
      f("z64", z64, "reset to 0", state_reg);
      f("p16", p16, "no reset: its reset value is unused", RegKind{false, false, 0x1234});
    }
  };

  struct Outputs {
    B<1> r1;
    B<7> r7;
    B<8> r8;
    B<16> c16;
    B<32> r32;
    B<64> r64, z64;
    B<16> p16;

    template <class F>
    void visit(F&& f) {
      f("r1", r1, "register");
      f("r7", r7, "register");
      f("r8", r8, "register");
      f("c16", c16, "register");
      f("r32", r32, "register");
      f("r64", r64, "register");
      f("z64", z64, "register");
      f("p16", p16, "register");
    }
  };

  static void step(const State& q, const Inputs& in, State& d) {
    d.r1 = q.r1 ^ in.t1;
    d.r7 = q.r7 + in.a7;
    d.r8 = in.a8;
    d.c16 = q.c16 + in.a16;
    d.r32 = q.r32 ^ in.a32;
    d.r64 = q.r64 + in.a64;
    d.z64 = q.z64 - in.a64;
    d.p16 = in.a16;
  }

  static Outputs outputs(const State& q, const Inputs&) {
    return Outputs{q.r1, q.r7, q.r8, q.c16, q.r32, q.r64, q.z64, q.p16};
  }
};

// Memories (ram.hpp) used as the real kernel uses its delay line: written on some steps, read
// into a register without reset (a block RAM's read port) and counted only with valid bits
// kept in registers. A 16 x 40 memory with a registered read, and an 8 x 64 one also read
// combinationally by an output. Each word is valid once written since the last reset; the
// outputs show words only when valid, so a memory's undefined contents after power-up never
// reach them (in the native run they start at zero, in the Verilated model they need not).
template <template <int> class B>
struct RamKernel {
  static constexpr const char* module_name = "ram_kernel";

  struct Inputs {
    B<1> we;
    B<4> waddr, raddr;
    B<40> wdata;
    B<1> we64;
    B<3> waddr64, raddr64;
    B<64> wdata64;

    template <class F>
    void visit(F&& f) {
      f("we", we, "write enable of mem40");
      f("waddr", waddr, "write address of mem40");
      f("raddr", raddr, "read address of mem40");
      f("wdata", wdata, "write data of mem40");
      f("we64", we64, "write enable of mem64");
      f("waddr64", waddr64, "write address of mem64");
      f("raddr64", raddr64, "read address of mem64");
      f("wdata64", wdata64, "write data of mem64");
    }
  };

  struct State {
    Ram<B, 4, 40> mem40;
    Ram<B, 3, 64> mem64;
    B<16> valid40;
    B<8> valid64;
    B<40> word40;
    B<1> word40_valid;

    template <class F>
    void visit_memories(F&& f) {
      f("mem40", mem40, "16 x 40 bits, registered read");
      f("mem64", mem64, "8 x 64 bits, combinational read");
    }
    template <class F>
    void visit(F&& f) {
      f("valid40", valid40, "mem40 words written since the reset", state_reg);
      f("valid64", valid64, "mem64 words written since the reset", state_reg);
      f("word40", word40, "mem40[raddr] of the last cycle (the read port)", pipe_reg);
      f("word40_valid", word40_valid, "word40 was written", state_reg);
    }
  };

  struct Outputs {
    B<40> word40;
    B<64> word64;

    template <class F>
    void visit(F&& f) {
      f("word40", word40, "mem40[raddr] of the last cycle, or 0 if never written");
      f("word64", word64, "mem64[raddr64] now, or 0 if never written");
    }
  };

  static B<1> valid_at(const B<16>& valid, const B<4>& addr) { return any(valid & shl(B<16>(1), addr)); }
  static B<1> valid_at(const B<8>& valid, const B<3>& addr) { return any(valid & shl(B<8>(1), addr)); }

  static void step(const State& q, const Inputs& in, State& d) {
    ram_write(q.mem40, d.mem40, in.we, in.waddr, in.wdata);
    ram_write(q.mem64, d.mem64, in.we64, in.waddr64, in.wdata64);
    d.valid40 = q.valid40 | (shl(B<16>(1), in.waddr) & mux(in.we, B<16>(0xffff), B<16>(0)));
    d.valid64 = q.valid64 | (shl(B<8>(1), in.waddr64) & mux(in.we64, B<8>(0xff), B<8>(0)));
    // Read before the write of the same step: the old word, also at the written address.
    d.word40 = ram_read(q.mem40, in.raddr);
    d.word40_valid = valid_at(q.valid40, in.raddr);
  }

  static Outputs outputs(const State& q, const Inputs& in) {
    Outputs o;
    o.word40 = q.word40 & mux(q.word40_valid, B<40>(~std::uint64_t{0}), B<40>(0));
    o.word64 = ram_read(q.mem64, in.raddr64) &
               mux(valid_at(q.valid64, in.raddr64), B<64>(~std::uint64_t{0}), B<64>(0));
    return o;
  }
};

}  // namespace topo_hls_test
