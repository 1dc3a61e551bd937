// The netlist interpreter (hls/gen/interpret.hpp) on its own: what each register kind and a
// memory do at a clock edge, the real kernel's recorded core against the kernel run natively,
// and random expressions built through the op table (ops.hpp), folded and unfolded, against
// each other. The test kernels' three-way lockstep (native, interpreter, Verilator) is in
// test_hls_rtl.cpp.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "interpret.hpp"
#include "test_recorder.hpp"
#include "topo_hls/config.hpp"
#include "topo_hls/kernel.hpp"
#include "topo_hls/netlist.hpp"
#include "topo_hls/record.hpp"

using topo::hls::Interpreter;
using topo::hls::Netlist;
using topo::hls::Op;
using topo::hls::width_mask;
using topo_hls_test::Values;

namespace {

// Registers of each kind, written by hand: a counter with a reset value, a pipeline stage
// without reset, and a counter with an enable and a reset value.
struct RegisterNet {
  Netlist net;
  int data = net.input("data", 8, "");
  int load = net.input("load", 1, "");
  int counter = net.reg("counter", 8, "", true, false, 0x5a);
  int stage = net.reg("stage", 8, "", false, false, 0x77);
  int held = net.reg("held", 8, "", true, false, 0xc3);

  RegisterNet() {
    const int one = net.constant(8, 1);
    net.set_next(0, net.binary(Op::add, 8, counter, one));
    net.set_next(1, data);
    net.set_next(2, net.enable_mux(load, net.binary(Op::add, 8, held, one), held));
    net.output("counter", counter, "");
    net.output("stage", stage, "");
    net.output("held", held, "");
  }
};

TEST(HlsInterpreter, RegistersStartAtTheirResetValues) {
  RegisterNet r;
  Interpreter in(r.net);
  EXPECT_EQ(in.reg(0), 0x5au);
  EXPECT_EQ(in.reg(1), 0u);  // no reset: what the native kernel's reset_state() holds
  EXPECT_EQ(in.reg(2), 0xc3u);
}

TEST(HlsInterpreter, ResetLoadsResetValuesAndPipelineStagesTheirNextState) {
  RegisterNet r;
  Interpreter in(r.net);
  in.set_inputs({0x10, 1});
  in.clock(false);
  in.clock(false);
  EXPECT_EQ(in.outputs(), (Values{0x5c, 0x10, 0xc5}));
  in.set_inputs({0x21, 1});
  in.clock(true);
  // The reset loads 0x5a and 0xc3 (not 0, nor the value 0x77 a stage without reset ignores);
  // the stage loads its data as on any edge.
  EXPECT_EQ(in.outputs(), (Values{0x5a, 0x21, 0xc3}));
}

TEST(HlsInterpreter, RegisterWithAnEnableHoldsWhileItsLoadIsLow) {
  RegisterNet r;
  Interpreter in(r.net);
  in.set_inputs({0, 0});
  for (int i = 0; i < 5; ++i) in.clock(false);
  EXPECT_EQ(in.reg(2), 0xc3u);
  EXPECT_EQ(in.reg(0), 0x5fu);  // the counter without an enable counts on
  in.set_inputs({0, 1});
  in.clock(false);
  EXPECT_EQ(in.reg(2), 0xc4u);
  in.set_inputs({0, 0});
  in.clock(true);  // a reset wins over a low load
  EXPECT_EQ(in.reg(2), 0xc3u);
}

TEST(HlsInterpreter, ValuesAreMaskedToTheirWidths) {
  RegisterNet r;
  Interpreter in(r.net);
  in.set_inputs({0x1ff, 3});
  in.set_reg(0, 0xfff);
  EXPECT_EQ(in.reg(0), 0xffu);
  in.clock(false);
  EXPECT_EQ(in.reg(0), 0u);     // 0xff + 1 wraps at 8 bits
  EXPECT_EQ(in.reg(1), 0xffu);  // the input, masked
  EXPECT_EQ(in.reg(2), 0xc4u);  // the load, masked to its one bit
  EXPECT_THROW(in.set_inputs({1}), std::invalid_argument);
}

// A 4 x 8 memory written at waddr when we, read combinationally at raddr (ram.hpp).
struct MemoryNet {
  Netlist net;
  int we = net.input("we", 1, "");
  int waddr = net.input("waddr", 2, "");
  int raddr = net.input("raddr", 2, "");
  int wdata = net.input("wdata", 8, "");
  int mem = net.add_memory("mem", 2, 8, "");

  MemoryNet() {
    net.set_write(mem, we, waddr, wdata);
    net.output("word", net.mem_read(mem, raddr), "");
  }
};

TEST(HlsInterpreter, MemoryReadsTheWordBeforeTheEdgeThatWritesIt) {
  MemoryNet m;
  Interpreter in(m.net);
  in.set_inputs({1, 2, 2, 0xab});
  EXPECT_EQ(in.outputs(), Values{0});  // the old word, also at the address being written
  in.clock(false);
  EXPECT_EQ(in.outputs(), Values{0xab});
  EXPECT_EQ(in.word(0, 2), 0xabu);
  in.set_inputs({0, 2, 2, 0xcd});
  in.clock(false);
  EXPECT_EQ(in.word(0, 2), 0xabu);  // not written while we is low
  in.set_inputs({1, 1, 2, 0xcd});
  in.clock(true);  // a memory has no reset: the write happens in a reset cycle too
  EXPECT_EQ(in.word(0, 1), 0xcdu);
  EXPECT_EQ(in.word(0, 2), 0xabu);
}

// The real kernel's core, recorded as topo-rtlgen records it, interpreted, against
// VetoKernel<Cfg, bits> as the native model runs it (tb/include/topo_tb/native_model.hpp):
// every register and every output after every cycle, with random trigger lines and slow
// control that changes now and then; then every output with random resets as well.
template <class Cfg>
class RealKernelRun {
 public:
  using K = topo::hls::VetoKernel<Cfg, topo::hls::bits>;

  RealKernelRun() : net_(topo::hls::record_kernel<Cfg>()), interpreter_(net_), rng_(Cfg::clock_mhz) {
    control_ = draw_inputs(1);
  }

  // Runs `cycles` cycles, resetting on about one in `reset_every` (0: never), and compares
  // the outputs and, without resets, every register. (A native reset loads reset_state(),
  // zeros in the registers without reset, where the hardware's loads their next state, and
  // registers with a reset read those in the next cycle: only the outputs are the same.)
  // Returns the number of decisions made.
  int run(int cycles, int reset_every) {
    int decisions = 0;
    for (int cycle = 0; cycle < cycles; ++cycle) {
      const Values in = next_inputs();
      const bool rst = reset_every > 0 && rng_() % reset_every == 0;
      step_native(in, rst);
      interpreter_.set_inputs(in);
      interpreter_.clock(rst);
      if (reset_every == 0) expect_same_registers(cycle);
      typename K::Outputs out = K::outputs(q_);
      const Values want = topo_hls_test::values_of(out);
      EXPECT_EQ(interpreter_.outputs(), want) << "outputs at cycle " << cycle;
      if (::testing::Test::HasFailure()) return decisions;
      decisions += static_cast<int>(want.at(0));
    }
    return decisions;
  }

 private:
  void step_native(const Values& values, bool rst) {
    if (rst) {
      q_ = K::reset_state();
      return;
    }
    const auto in = topo_hls_test::struct_of<typename K::Inputs>(values);
    typename K::State d;
    K::step(q_, in, d);
    q_ = d;
  }

  // A register the recorder narrowed (its other bits constants, RegInfo::kernel_bits) holds
  // the native register's bits it keeps, and the native register's other bits are the
  // constants; a register it made a constant (Netlist::constant_regs) holds that natively:
  // the recorder's constant bits, checked against the kernel as it runs.
  void expect_same_registers(int cycle) {
    std::size_t i = 0;
    std::size_t constants = 0;
    q_.visit([&](const std::string& name, auto& reg, const std::string&, topo::hls::RegKind) {
      if (constants < net_.constant_regs().size() &&
          net_.constant_regs()[constants].name == name) {
        EXPECT_EQ(reg.v, net_.constant_regs()[constants++].value)
            << name << " (a constant of the netlist) at cycle " << cycle;
        return;
      }
      ASSERT_LT(i, net_.regs().size());
      const topo::hls::RegInfo& r = net_.regs()[i];
      ASSERT_EQ(r.name, name);
      std::uint64_t held = reg.v;
      if (r.kernel_width != 0) {
        EXPECT_EQ(reg.v & ~r.kernel_bits, r.kernel_constants)
            << name << "'s constant bits at cycle " << cycle;
        held = 0;
        int k = 0;
        for (int b = 0; b < r.kernel_width; ++b)
          if ((r.kernel_bits >> b) & 1) held |= ((reg.v >> b) & 1) << k++;
      }
      EXPECT_EQ(interpreter_.reg(static_cast<int>(i++)), held) << name << " at cycle " << cycle;
    });
    ASSERT_EQ(i, net_.regs().size());
    ASSERT_EQ(constants, net_.constant_regs().size());
  }

  // Random values for every input, each line with probability 1 / sparse per bit (1: any).
  Values draw_inputs(int sparse) {
    Values v;
    for (const topo::hls::PortInfo& p : net_.inputs()) {
      std::uint64_t x = rng_() & width_mask(p.width);
      for (int k = 1; k < sparse; ++k) x &= rng_();
      v.push_back(x);
    }
    return v;
  }

  // Trigger lines sparse and fresh every cycle, slow control redrawn now and then (kept
  // within its ranges: delays up to the maximum, the Az strobe only when the Az changes).
  Values next_inputs() {
    const bool new_control = rng_() % 300 == 0;
    if (new_control) control_ = draw_inputs(1);
    Values lines = draw_inputs(6);
    Values in(net_.inputs().size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      const std::string& name = net_.inputs()[i].name;
      const bool line = name.find("_l1") != std::string::npos || name.find("_mc") != std::string::npos;
      in[i] = line ? lines[i] : control_[i];
      if (name.find("_delay") != std::string::npos) in[i] %= Cfg::max_delay_cycles + 1;
      if (name == "az_strobe") in[i] = new_control;
      if (name == "az_valid") in[i] = control_[i] % 8 != 0;
      if (name == "az_timeout") in[i] = control_[i] % 4 == 0 ? 0 : control_[i] % 3;
    }
    return in;
  }

  Netlist net_;
  Interpreter interpreter_;
  std::mt19937_64 rng_;
  Values control_;
  typename K::State q_ = K::reset_state();
};

template <class Cfg>
void expect_real_kernel_matches_native() {
  RealKernelRun<Cfg> run;
  const int decided = run.run(3000, 0);
  ASSERT_FALSE(::testing::Test::HasFailure());
  EXPECT_GT(decided, 10);  // the random lines must form pairs for the comparison to matter
  EXPECT_GT(run.run(3000, 200), 10);
}

TEST(HlsInterpreter, RecordedCoreMatchesNativeKernelAt200MHz) {
  expect_real_kernel_matches_native<topo::Board200>();
}

TEST(HlsInterpreter, RecordedCoreMatchesNativeKernelAt100And400MHz) {
  expect_real_kernel_matches_native<topo::Board100>();
  expect_real_kernel_matches_native<topo::Board400>();
}

}  // namespace
