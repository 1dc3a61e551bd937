// The generated Verilog of each test kernel, Verilated, and its recorded netlist, interpreted
// (hls/gen/interpret.hpp), against the same kernel run natively over bits<W>: every output on
// every cycle, with random inputs and random resets (and random load patterns for the
// registers with an enable). Then what a reset does to each register
// kind and reset value, that a register with an enable holds while its load is low, and the
// text the writer gives each kind.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <regex>
#include <string>

#include "Venable_kernel_ports.hpp"
#include "Vops_kernel_ports.hpp"
#include "Vram_kernel_ports.hpp"
#include "Vrandom_kernel_2_ports.hpp"
#include "Vrandom_kernel_ports.hpp"
#include "Vregs_kernel_ports.hpp"
#include "Vresets_kernel_ports.hpp"
#include "random_kernel.hpp"
#include "test_kernels.hpp"
#include "test_recorder.hpp"
#include "interpret.hpp"
#include "verilated.h"
#include "verilog.hpp"

using namespace topo_hls_test;

namespace {

// Random port values, often 0, 1, all ones or all ones but one: the values at which
// comparisons, carries and foldings change their answer, and at which two operands are equal.
class Stimulus {
 public:
  explicit Stimulus(std::uint64_t seed) : rng_(seed) {}

  Values inputs(const std::vector<int>& widths) {
    Values v;
    for (int w : widths) v.push_back(value(w));
    return v;
  }
  bool reset() { return rng_() % 32 == 0; }

 private:
  std::uint64_t value(int width) {
    const std::uint64_t mask = topo::hls::width_mask(width);
    switch (rng_() % 8) {
      case 0: return 0;
      case 1: return 1;
      case 2: return mask;
      case 3: return mask - 1;
      default: return rng_() & mask;
    }
  }
  std::mt19937_64 rng_;
};

// A load (enable) input in stretches: mostly low, mostly high or either, switching now and
// then, so that registers with an enable hold for many cycles in a row and load on many.
class LoadPattern {
 public:
  explicit LoadPattern(std::uint64_t seed) : rng_(seed) {}
  bool next() {
    if (rng_() % 32 == 0) mode_ = static_cast<int>(rng_() % 3);
    const std::uint64_t r = rng_() % 16;
    return mode_ == 0 ? r == 0 : mode_ == 1 ? r != 0 : r < 8;
  }

 private:
  std::mt19937_64 rng_;
  int mode_ = 2;
};

// A Verilated model driven one clock cycle at a time, with the port glue that topo-hls-test-gen
// wrote for it.
template <class Ports>
class RtlRun {
 public:
  RtlRun() : model_(std::make_unique<typename Ports::Model>(&context_)) {
    model_->clk_i = 0;
    model_->rst_i = 0;
  }
  // Outputs in the cycle with these inputs (they also read the inputs, combinationally).
  Values outputs(const Values& inputs, bool rst) {
    Ports::set_inputs(*model_, inputs);
    model_->rst_i = rst;
    model_->eval();
    return Ports::outputs(*model_);
  }
  void clock() {
    model_->clk_i = 1;
    model_->eval();
    model_->clk_i = 0;
    model_->eval();
  }

 private:
  VerilatedContext context_;
  std::unique_ptr<typename Ports::Model> model_;
};

// Registers without reset hold whatever the model starts with until they have loaded data
// that was itself defined: the first cycles are resets and are not compared.
constexpr int warmup_cycles = 4;

template <template <template <int> class> class Kernel>
std::vector<std::string> output_names() {
  std::vector<std::string> names;
  typename Kernel<topo::hls::bits>::Outputs out;
  out.visit([&](const std::string& name, auto&, const std::string&) { names.push_back(name); });
  return names;
}

// Leaves the random inputs as they are.
struct NoShape {
  void operator()(Values&, int) const {}
};

// shape(inputs, cycle) may overwrite some of each cycle's random inputs (e.g. load patterns).
template <template <template <int> class> class Kernel, class Ports, class Shape = NoShape>
void expect_lockstep(int cycles, std::uint64_t seed, Shape shape = {}) {
  using K = Kernel<topo::hls::bits>;
  const auto widths = widths_of<typename K::Inputs>();
  const auto names = output_names<Kernel>();
  NativeRun<Kernel> native;
  RtlRun<Ports> rtl;
  const topo::hls::Netlist net = record_test_kernel<Kernel>();
  topo::hls::Interpreter interpreter(net);
  Stimulus stimulus(seed);
  int resets = 0;
  for (int cycle = 0; cycle < warmup_cycles + cycles; ++cycle) {
    Values in = stimulus.inputs(widths);
    shape(in, cycle);
    const bool rst = cycle < warmup_cycles || stimulus.reset();
    resets += rst;
    const Values want = native.outputs(in);
    const Values got = rtl.outputs(in, rst);
    interpreter.set_inputs(in);
    const Values interpreted = interpreter.outputs();
    if (cycle >= warmup_cycles) {
      ASSERT_EQ(got.size(), want.size());
      ASSERT_EQ(interpreted.size(), want.size());
      for (std::size_t i = 0; i < want.size(); ++i) {
        ASSERT_EQ(got[i], want[i]) << "Verilog output " << names[i] << " at cycle " << cycle;
        ASSERT_EQ(interpreted[i], want[i])
            << "interpreted output " << names[i] << " at cycle " << cycle;
      }
    }
    native.clock(in, rst);
    rtl.clock();
    interpreter.clock(rst);
  }
  // The random resets must have happened for the check to cover them.
  EXPECT_GT(resets, warmup_cycles + cycles / 64);
}

constexpr int lockstep_cycles = 5000;

TEST(HlsRtl, OpsKernelMatchesNative) {
  expect_lockstep<OpsKernel, Vops_kernel_ports>(lockstep_cycles, 1);
}

TEST(HlsRtl, RegsKernelMatchesNative) {
  expect_lockstep<RegsKernel, Vregs_kernel_ports>(lockstep_cycles, 2);
}

TEST(HlsRtl, ResetsKernelMatchesNative) {
  expect_lockstep<ResetsKernel, Vresets_kernel_ports>(lockstep_cycles, 5);
}

// EnableKernel's inputs and outputs, in visit order.
namespace enable_in {
enum { load_a, go, inc, pick, data, mix, wide };
}
namespace enable_out {
enum { b_load, a_count, a_word, b_acc, b_flag, b_snap, plain };
}

// Random load patterns for EnableKernel's two enables; during the warm-up both load, so that
// its registers without reset hold defined data from then on.
struct EnableLoads {
  LoadPattern a{10}, b{11};
  void operator()(Values& in, int cycle) {
    const bool warmup = cycle < warmup_cycles;
    in.at(enable_in::load_a) = warmup || a.next();
    in.at(enable_in::go) = warmup || b.next();
    if (warmup) in.at(enable_in::pick) = 0;  // b loads when go and pick < 0xc0
  }
};

TEST(HlsRtl, EnableKernelMatchesNative) {
  expect_lockstep<EnableKernel, Venable_kernel_ports>(lockstep_cycles, 6, EnableLoads{});
}

TEST(HlsRtl, RandomKernelMatchesNative) {
  expect_lockstep<RandomKernel, Vrandom_kernel_ports>(lockstep_cycles, 3);
}

TEST(HlsRtl, SecondRandomKernelMatchesNative) {
  expect_lockstep<RandomKernel2, Vrandom_kernel_2_ports>(lockstep_cycles, 4);
}

// RamKernel's inputs, in visit order.
namespace ram_in {
enum { we, waddr, raddr, wdata, we64, waddr64, raddr64, wdata64 };
}

// Small address ranges at times, so that reads often find words written a few cycles before
// (and at the address written in the same cycle, which must read the old word).
struct RamAccesses {
  std::mt19937_64 rng{12};
  void operator()(Values& in, int) {
    if (rng() % 2 == 0) {
      in.at(ram_in::waddr) &= 3;
      in.at(ram_in::raddr) &= 3;
      in.at(ram_in::waddr64) &= 1;
      in.at(ram_in::raddr64) &= 1;
    }
  }
};

TEST(HlsRtl, RamKernelMatchesNative) {
  expect_lockstep<RamKernel, Vram_kernel_ports>(lockstep_cycles, 7, RamAccesses{});
}

// The memory's Verilog: an array marked no_rw_check (block RAM with no read-during-write
// emulation), written in the block without reset, read as an array index.
TEST(HlsRtl, MemoryIsAnArrayWrittenWithoutReset) {
  const std::string v =
      topo::hls::write_verilog(record_test_kernel<RamKernel>(), {"ram_kernel", {}, "clock"});
  EXPECT_TRUE(std::regex_search(v, std::regex(R"(\(\* no_rw_check \*\) reg \[39:0\] mem40 \[0:15\];)")));
  EXPECT_TRUE(std::regex_search(v, std::regex(R"(\(\* no_rw_check \*\) reg \[63:0\] mem64 \[0:7\];)")));
  EXPECT_TRUE(std::regex_search(v, std::regex(R"(assign word40_d = mem40\[raddr_i\];)")));
  // The writes sit in the always block without reset (after its `always`, not under rst_i).
  const std::size_t pipe_block = v.rfind("always @(posedge clk_i)");
  const std::size_t write = v.find("if (we_i) mem40[waddr_i] <= wdata_i;");
  ASSERT_NE(write, std::string::npos);
  EXPECT_GT(write, pipe_block);
  EXPECT_NE(v.find("if (we64_i) mem64[waddr64_i] <= wdata64_i;"), std::string::npos);
}

// RegsKernel's output order (RegsKernel::Outputs::visit).
enum RegsOut { count_o, flag_o, stage1_o, stage2_o, copy0_o, copy1_o };

Values regs_inputs(std::uint64_t inc, bool hold, std::uint64_t data) { return {inc, hold, data}; }

// Clocks the model through these cycles and returns the outputs after the last edge.
Values run_regs(RtlRun<Vregs_kernel_ports>& rtl, const std::vector<std::pair<Values, bool>>& cycles) {
  for (const auto& [in, rst] : cycles) {
    rtl.outputs(in, rst);
    rtl.clock();
  }
  return rtl.outputs(regs_inputs(0, true, 0), false);
}

TEST(HlsRtl, ResetClearsStateRegistersAndLoadsPipeRegisters) {
  RtlRun<Vregs_kernel_ports> rtl;
  const Values loaded = run_regs(rtl, {{regs_inputs(0, false, 0), true},
                                       {regs_inputs(0, false, 0), true},
                                       {regs_inputs(3, false, 0x11), false},
                                       {regs_inputs(3, false, 0x22), false},
                                       {regs_inputs(3, false, 0x33), false}});
  // Before the reset every register holds something other than 0.
  ASSERT_EQ(loaded[count_o], 9u);
  ASSERT_EQ(loaded[flag_o], 1u);
  ASSERT_EQ(loaded[copy0_o], 0x0633u);
  ASSERT_EQ(loaded[stage2_o], 0x23u);

  const Values after = run_regs(rtl, {{regs_inputs(5, false, 0xdeadbeef), true}});
  EXPECT_EQ(after[count_o], 0u);  // state_reg
  EXPECT_EQ(after[flag_o], 0u);   // state_reg
  EXPECT_EQ(after[copy0_o], 0u);  // copy_reg: a replica with reset
  EXPECT_EQ(after[copy1_o], 0u);
  // pipe_reg: no reset, so the stages go on loading their next state during the reset.
  EXPECT_EQ(after[stage1_o], 0xdeadbeefu);
  EXPECT_EQ(after[stage2_o], 0x34u);
}

TEST(HlsRtl, ReplicasBehaveIdentically) {
  RtlRun<Vregs_kernel_ports> rtl;
  Stimulus stimulus(4);
  const auto widths = widths_of<RegsKernel<topo::hls::bits>::Inputs>();
  int differed_from_zero = 0;
  for (int cycle = 0; cycle < 2000; ++cycle) {
    const Values out = rtl.outputs(stimulus.inputs(widths), cycle < 2 || stimulus.reset());
    if (cycle >= 2) {
      ASSERT_EQ(out[copy0_o], out[copy1_o]) << "cycle " << cycle;
    }
    differed_from_zero += out[copy0_o] != 0;
    rtl.clock();
  }
  EXPECT_GT(differed_from_zero, 1000);
}

// On the running model: a register with an enable keeps its value on every edge at which its
// load is low (also during a reset if it has none), loads its reset value at a reset if it has
// one, and takes a new value on many of the edges at which it loads.
TEST(HlsRtl, RegistersWithAnEnableHoldWhileTheirLoadIsLow) {
  using namespace enable_out;
  RtlRun<Venable_kernel_ports> rtl;
  Stimulus stimulus(7);
  EnableLoads loads;
  const auto widths = widths_of<EnableKernel<topo::hls::bits>::Inputs>();
  struct Reg {
    int out;
    bool load_b;  // under enable b, else a
    bool reset;
    std::uint64_t reset_value;
  };
  const std::vector<Reg> regs = {{a_count, false, true, 0},
                                 {a_word, false, false, 0},
                                 {b_acc, true, true, 0x0123456789abcdef},
                                 {b_flag, true, false, 0},
                                 {b_snap, true, true, 0}};
  Values before;
  bool was_rst = false, was_load_a = false, was_load_b = false;
  int held = 0, reset = 0, changed = 0;
  for (int cycle = 0; cycle < warmup_cycles + 4000; ++cycle) {
    Values in = stimulus.inputs(widths);
    loads(in, cycle);
    const bool rst = cycle < warmup_cycles || stimulus.reset();
    const Values now = rtl.outputs(in, rst);
    if (cycle > warmup_cycles) {
      for (const Reg& r : regs) {
        const bool loaded = r.load_b ? was_load_b : was_load_a;
        if (was_rst && r.reset) {
          ASSERT_EQ(now[r.out], r.reset_value) << "output " << r.out << " at cycle " << cycle;
          ++reset;
        } else if (!loaded) {
          ASSERT_EQ(now[r.out], before[r.out]) << "output " << r.out << " at cycle " << cycle;
          ++held;
        } else {
          changed += now[r.out] != before[r.out];
        }
      }
    }
    before = now;
    was_rst = rst;
    was_load_a = in[enable_in::load_a] != 0;
    was_load_b = now[b_load] != 0;
    rtl.clock();
  }
  // Each case happened often enough to be covered.
  EXPECT_GT(held, 4000);
  EXPECT_GT(changed, 4000);
  EXPECT_GT(reset, 200);
}

// ResetsKernel's input and output order (its visit()s), and the values a reset loads.
namespace resets_in {
enum { t1, a7, a8, a16, a32, a64 };
}
namespace resets_out {
enum { r1, r7, r8, c16, r32, r64, z64, p16 };
}
const Values reset_values = {1, 0x55, 0xff, 0xbeef, 0xdeadbeef, ~std::uint64_t{0}, 0};

// After every reset, natively and in the Verilated model, each register with a reset reads its
// reset value (r8's 0x1ff masked to its 8 bits), and the pipeline stage p16 loads as usual.
TEST(HlsRtl, ResetLoadsTheResetValues) {
  NativeRun<ResetsKernel> native;
  RtlRun<Vresets_kernel_ports> rtl;
  Stimulus stimulus(8);
  const auto widths = widths_of<ResetsKernel<topo::hls::bits>::Inputs>();
  std::mt19937_64 rng(9);
  int resets = 0, moved = 0;
  for (int cycle = 0; cycle < 2000; ++cycle) {
    const Values in = stimulus.inputs(widths);
    const bool rst = cycle == 0 || rng() % 8 == 0;
    rtl.outputs(in, rst);
    native.clock(in, rst);
    rtl.clock();
    const Values n = native.outputs(in), v = rtl.outputs(in, false);
    if (rst) {
      ++resets;
      for (std::size_t i = 0; i < reset_values.size(); ++i) {
        ASSERT_EQ(n[i], reset_values[i]) << "native, register " << i << " at cycle " << cycle;
        ASSERT_EQ(v[i], reset_values[i]) << "Verilated, register " << i << " at cycle " << cycle;
      }
      ASSERT_EQ(n[resets_out::p16], in[resets_in::a16]) << "native p16 at cycle " << cycle;
      ASSERT_EQ(v[resets_out::p16], in[resets_in::a16]) << "Verilated p16 at cycle " << cycle;
    } else {
      for (std::size_t i = 0; i < reset_values.size(); ++i) moved += n[i] != reset_values[i];
    }
  }
  EXPECT_GT(resets, 100);
  EXPECT_GT(moved, 5000);  // between resets the registers leave their reset values
}

// The text of the always blocks: the one with the reset and the one without.
struct AlwaysBlocks {
  std::string with_reset, without_reset;
};

AlwaysBlocks always_blocks(const std::string& verilog) {
  AlwaysBlocks blocks;
  std::size_t at = 0;
  while ((at = verilog.find("always @(posedge clk_i) begin", at)) != std::string::npos) {
    const std::size_t end = verilog.find("\n  end\n", at);
    const std::string block = verilog.substr(at, end - at);
    (block.find("if (rst_i)") != std::string::npos ? blocks.with_reset : blocks.without_reset) +=
        block;
    at = end;
  }
  return blocks;
}

std::string regs_verilog() {
  return topo::hls::write_verilog(record_test_kernel<RegsKernel>(), {"regs_kernel", {}, "clock"});
}

TEST(HlsVerilog, PipeRegistersAreInTheBlockWithoutReset) {
  const AlwaysBlocks blocks = always_blocks(regs_verilog());
  for (const std::string pipe : {"stage1", "stage2"}) {
    EXPECT_NE(blocks.without_reset.find(pipe + "_q <= " + pipe + "_d;"), std::string::npos) << pipe;
    EXPECT_EQ(blocks.with_reset.find(pipe + "_q <="), std::string::npos) << pipe;  // nor cleared
  }
  for (const char* reset : {"count_q <= 8'h0;", "flag_q <= 1'd0;", "copy0_q <= 16'h0;",
                            "copy1_q <= 16'h0;", "count_q <= count_d;"}) {
    EXPECT_NE(blocks.with_reset.find(reset), std::string::npos) << reset;
    EXPECT_EQ(blocks.without_reset.find(reset), std::string::npos) << reset;
  }
}

TEST(HlsVerilog, OnlyReplicasAreKept) {
  const std::string v = regs_verilog();
  EXPECT_TRUE(std::regex_search(v, std::regex(R"(\(\* keep \*\) reg +\[15:0\] +copy0_q;)")));
  EXPECT_TRUE(std::regex_search(v, std::regex(R"(\(\* keep \*\) reg +\[15:0\] +copy1_q;)")));
  EXPECT_FALSE(std::regex_search(v, std::regex(R"(keep.*(count|flag|stage1|stage2)_q)")));
}

TEST(HlsVerilog, ResetValuesAreLiteralsInTheResetBranch) {
  const std::string v = topo::hls::write_verilog(record_test_kernel<ResetsKernel>(),
                                                 {"resets_kernel", {}, "clock"});
  const AlwaysBlocks blocks = always_blocks(v);
  const std::string reset_branch = blocks.with_reset.substr(0, blocks.with_reset.find("end else"));
  for (const char* line : {"r1_q <= 1'd1;", "r7_q <= 7'h55;", "r8_q <= 8'hff;",
                           "c16_q <= 16'hbeef;", "r32_q <= 32'hdeadbeef;",
                           "r64_q <= 64'hffffffffffffffff;", "z64_q <= 64'h0;"})
    EXPECT_NE(reset_branch.find(line), std::string::npos) << line;
  // p16 has no reset: its RegKind's reset value 0x1234 is written nowhere.
  EXPECT_EQ(blocks.with_reset.find("p16_q"), std::string::npos);
  EXPECT_NE(blocks.without_reset.find("p16_q <= p16_d;"), std::string::npos);
  EXPECT_EQ(v.find("1234"), std::string::npos);
}

// The text from `if (<load>) begin` to its `end` in one always block ("" if there is none).
std::string if_block(const std::string& block, const std::string& load) {
  const std::size_t at = block.find("if (" + load + ") begin");
  if (at == std::string::npos) return "";
  return block.substr(at, block.find(" end\n", at) - at);
}

std::string first_match(const std::string& text, const std::string& pattern) {
  std::smatch m;
  return std::regex_search(text, m, std::regex(pattern)) ? m[1].str() : "";
}

TEST(HlsVerilog, RegistersWithAnEnableLoadInsideTheirIf) {
  const std::string v = topo::hls::write_verilog(record_test_kernel<EnableKernel>(),
                                                 {"enable_kernel", {}, "clock"});
  const AlwaysBlocks blocks = always_blocks(v);
  // Enable b is computed, once, as a wire (it is also an output).
  const std::string b = first_match(v, R"(wire (t\d+) = \(go_i & \(pick_i < 8'hc0\)\);)");
  ASSERT_NE(b, "");
  const std::string a_reset = if_block(blocks.with_reset, "load_a_i");
  const std::string a_pipe = if_block(blocks.without_reset, "load_a_i");
  const std::string b_reset = if_block(blocks.with_reset, b);
  const std::string b_pipe = if_block(blocks.without_reset, b);
  // No register with an enable has a _d; the one without has, and loads it outside any if.
  for (const char* reg : {"a_count", "a_word", "b_acc", "b_flag", "b_snap"})
    EXPECT_EQ(v.find(std::string(reg) + "_d"), std::string::npos) << reg;
  EXPECT_NE(v.find("wire [31:0]  plain_d;"), std::string::npos);
  EXPECT_NE(blocks.with_reset.find("      plain_q <= plain_d;"), std::string::npos);
  EXPECT_EQ(a_reset.find("plain_q"), std::string::npos);
  EXPECT_EQ(b_reset.find("plain_q <="), std::string::npos);
  // a_next = a_count + inc, private to enable a: inline in both of a's ifs, never a wire.
  EXPECT_NE(a_reset.find("a_count_q <= (inc_i + a_count_q);"), std::string::npos) << a_reset;
  EXPECT_NE(a_pipe.find(", (inc_i + a_count_q)});"), std::string::npos) << a_pipe;
  EXPECT_FALSE(std::regex_search(v, std::regex(R"(wire[^;]*\(inc_i \+ a_count_q\))")));
  // shared = data ^ mix, loaded under a and read by plain: a wire, used by both.
  const std::string shared = first_match(v, R"(wire \[31:0\] (t\d+) = \(data_i \^ mix_i\);)");
  ASSERT_NE(shared, "");
  EXPECT_NE(a_pipe.find("a_word_q <= (" + shared + " - {mix_i[23:0], "), std::string::npos)
      << a_pipe;
  EXPECT_NE(v.find("assign plain_d = (plain_q + " + shared + ");"), std::string::npos);
  // The labelled b_sum, used only under b: a wire of its name.
  EXPECT_NE(v.find("wire [63:0] b_sum = (wide_i + b_acc_q);"), std::string::npos);
  EXPECT_NE(b_reset.find("b_acc_q <= b_sum;"), std::string::npos) << b_reset;
  EXPECT_NE(b_reset.find("b_snap_q <= plain_q;"), std::string::npos) << b_reset;
  // wide ^ b_acc, used only under b but sliced: a wire.
  const std::string mixed = first_match(v, R"(wire \[63:0\] (t\d+) = \(wide_i \^ b_acc_q\);)");
  ASSERT_NE(mixed, "");
  EXPECT_NE(b_pipe.find("b_flag_q <= " + mixed + "[63];"), std::string::npos) << b_pipe;
  // Each register is in the if of its own enable, in the block of its kind, and nowhere else.
  EXPECT_EQ(a_reset.find("a_word_q"), std::string::npos);
  EXPECT_EQ(b_reset.find("b_flag_q"), std::string::npos);
  EXPECT_EQ(blocks.without_reset.find("a_count_q <="), std::string::npos);
  EXPECT_EQ(blocks.without_reset.find("b_acc_q <="), std::string::npos);
  EXPECT_EQ(b_pipe.find("a_word_q"), std::string::npos);
  EXPECT_EQ(a_pipe.find("b_flag_q"), std::string::npos);
}

TEST(HlsVerilog, ShiftIsWrittenAsAShift) {
  const std::string v =
      topo::hls::write_verilog(record_test_kernel<OpsKernel>(), {"ops_kernel", {}, "clock"});
  EXPECT_NE(v.find("assign shl7_3_o = (a7_i << sh3_i);"), std::string::npos);
  EXPECT_NE(v.find("assign shl64_64_o = (b64_i << a64_i);"), std::string::npos);
  EXPECT_NE(v.find("assign shl_one_hot_o = (8'h1 << sh3_i);"), std::string::npos);
}

TEST(HlsVerilog, NamedNodeBecomesAWire) {
  const std::string v =
      topo::hls::write_verilog(record_test_kernel<OpsKernel>(), {"ops_kernel", {}, "clock"});
  EXPECT_NE(v.find("wire [31:0] ops_sum = (a32_i + b32_i);"), std::string::npos);
  EXPECT_NE(v.find("assign named_o = ops_sum;"), std::string::npos);
}

}  // namespace
