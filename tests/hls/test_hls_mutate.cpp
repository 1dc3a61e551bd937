// The core's mutants (hls/gen/mutate.cpp, topo-rtlgen --mutate): the netlist copy they are made
// with changes nothing by itself; each mutant changes the core's netlist; a mutant whose target
// is missing throws instead of returning an unmodified copy; and topo-rtlgen refuses an unknown
// mutant with a usage error, writing nothing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "core200.hpp"
#include "mutate.hpp"
#include "run_tool.hpp"
#include "test_kernels.hpp"
#include "test_recorder.hpp"
#include "topo_hls/config.hpp"
#include "topo_hls/record.hpp"
#include "verilog.hpp"

using topo::hls::Netlist;

namespace {

std::string verilog(const Netlist& net) {
  return topo::hls::write_verilog(net, {"topo_veto_core_200mhz", {}, "board clock"});
}

using topo_hls_test::core200;

TEST(HlsMutate, CopyWithoutEditsIsTheSameNetlist) {
  const Netlist copy = topo::hls::copy_netlist(core200());
  ASSERT_EQ(copy.nodes().size(), core200().nodes().size());
  for (std::size_t i = 0; i < copy.nodes().size(); ++i) {
    const auto& a = copy.nodes()[i];
    const auto& b = core200().nodes()[i];
    EXPECT_TRUE(a.op == b.op && a.width == b.width && a.a == b.a && a.b == b.b && a.c == b.c &&
                a.value == b.value && a.lo == b.lo && a.index == b.index && a.label == b.label)
        << "node " << i;
  }
  EXPECT_EQ(verilog(copy), verilog(core200()));
}

TEST(HlsMutate, CopyOfATestKernelIsTheSame) {
  const Netlist net = topo_hls_test::record_test_kernel<topo_hls_test::EnableKernel>();
  EXPECT_EQ(verilog(topo::hls::copy_netlist(net)), verilog(net));
}

TEST(HlsMutate, EveryMutantChangesTheCoreNetlist) {
  const std::string original = verilog(core200());
  ASSERT_FALSE(topo::hls::core_mutants().empty());
  for (const topo::hls::Mutant& m : topo::hls::core_mutants()) {
    SCOPED_TRACE(m.name);
    const Netlist mutant = m.apply(core200());
    EXPECT_NO_THROW(mutant.check());
    EXPECT_NE(verilog(mutant), original);
    EXPECT_EQ(mutant.inputs().size(), core200().inputs().size());
    EXPECT_EQ(mutant.outputs().size(), core200().outputs().size());
    EXPECT_EQ(mutant.regs().size(), core200().regs().size());
  }
}

TEST(HlsMutate, RomBitClearsOneBitOfOneWord) {
  const Netlist mutant = topo::hls::find_core_mutant("rom_bit").apply(core200());
  ASSERT_EQ(mutant.roms().size(), core200().roms().size());
  int bits_changed = 0;
  for (std::size_t r = 0; r < mutant.roms().size(); ++r)
    for (std::size_t w = 0; w < mutant.roms()[r].words.size(); ++w)
      bits_changed += __builtin_popcountll(mutant.roms()[r].words[w] ^ core200().roms()[r].words[w]);
  EXPECT_EQ(bits_changed, 1);
}

TEST(HlsMutate, AMutantWithoutItsTargetThrows) {
  // A small test kernel has none of the core's registers, ROMs or nodes.
  const Netlist net = topo_hls_test::record_test_kernel<topo_hls_test::OpsKernel>();
  for (const topo::hls::Mutant& m : topo::hls::core_mutants()) {
    SCOPED_TRACE(m.name);
    EXPECT_THROW(m.apply(net), topo::hls::MutationError);
  }
  // At 100 MHz the kernel has no line register stage: the latency mutants' targets are absent.
  const Netlist core100 = topo::hls::record_kernel<topo::Board100>();
  EXPECT_THROW(topo::hls::find_core_mutant("latency").apply(core100), topo::hls::MutationError);
}

TEST(HlsMutate, AnUnknownMutantIsRefused) {
  EXPECT_THROW(topo::hls::find_core_mutant("no_such_mutant"), std::invalid_argument);
}

TEST(HlsMutate, TheGeneratorRefusesAnUnknownMutantAndWritesNothing) {
  const std::filesystem::path dir = topo_test::make_temp_dir("topo_mutate_test");
  const topo_test::ToolRun r = topo_test::run_tool(
      std::string(TOPO_RTLGEN_BIN) + " --out-dir " + dir.string() + " --mutate no_such_mutant");
  EXPECT_EQ(r.status, 2);  // topo::cli::exit_usage
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  EXPECT_NE(r.err.find("unknown mutant 'no_such_mutant'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rom_bit"), std::string::npos) << r.err;  // the known ones are named
  std::filesystem::remove_all(dir);
}

TEST(HlsMutate, TheGeneratorWritesAMutantThatSaysSo) {
  const std::filesystem::path dir = topo_test::make_temp_dir("topo_mutate_test_w");
  const topo_test::ToolRun r = topo_test::run_tool(
      std::string(TOPO_RTLGEN_BIN) + " --out-dir " + dir.string() + " --mutate hit_gate --clock 200");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = topo_test::slurp(dir / "topo_veto_core_200mhz.v");
  const std::string line = text.substr(0, text.find('\n'));
  EXPECT_EQ(line.rfind("// DELIBERATELY BROKEN COPY", 0), 0u) << line;
  EXPECT_NE(line.find("mutant hit_gate"), std::string::npos) << line;
  std::filesystem::remove_all(dir);
}

}  // namespace
