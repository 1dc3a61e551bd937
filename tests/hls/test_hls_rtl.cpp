// The generated Verilog of each test kernel, Verilated, against the same kernel run natively
// over bits<W>: every output on every cycle, with random inputs and random resets. Then what a
// reset does to each register kind, and the text the writer gives each kind.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <regex>
#include <string>

#include "Vops_kernel_ports.hpp"
#include "Vrandom_kernel_ports.hpp"
#include "Vregs_kernel_ports.hpp"
#include "random_kernel.hpp"
#include "test_kernels.hpp"
#include "test_recorder.hpp"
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

template <template <template <int> class> class Kernel, class Ports>
void expect_lockstep(int cycles, std::uint64_t seed) {
  using K = Kernel<topo::hls::bits>;
  const auto widths = widths_of<typename K::Inputs>();
  const auto names = output_names<Kernel>();
  NativeRun<Kernel> native;
  RtlRun<Ports> rtl;
  Stimulus stimulus(seed);
  int resets = 0;
  for (int cycle = 0; cycle < warmup_cycles + cycles; ++cycle) {
    const Values in = stimulus.inputs(widths);
    const bool rst = cycle < warmup_cycles || stimulus.reset();
    resets += rst;
    const Values want = native.outputs(in);
    const Values got = rtl.outputs(in, rst);
    if (cycle >= warmup_cycles) {
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t i = 0; i < want.size(); ++i)
        ASSERT_EQ(got[i], want[i]) << "output " << names[i] << " at cycle " << cycle;
    }
    native.clock(in, rst);
    rtl.clock();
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

TEST(HlsRtl, RandomKernelMatchesNative) {
  expect_lockstep<RandomKernel, Vrandom_kernel_ports>(lockstep_cycles, 3);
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

TEST(HlsVerilog, NamedNodeBecomesAWire) {
  const std::string v =
      topo::hls::write_verilog(record_test_kernel<OpsKernel>(), {"ops_kernel", {}, "clock"});
  EXPECT_NE(v.find("wire [31:0] ops_sum = (a32_i + b32_i);"), std::string::npos);
  EXPECT_NE(v.find("assign named_o = ops_sum;"), std::string::npos);
}

}  // namespace
