// The register bits that the recorder makes constants (topo_hls/constant_bits.hpp): the rules on
// hand-written netlists, and on the real core exactly the table rows' bits that are one value
// in every selection table of this build's tables (topo_hls/rom_data.hpp, from tables/ or
// -DTOPO_TABLES_DIR), at every clock; the ROM bits left for the mutants' list.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "topo_hls/config.hpp"
#include "topo_hls/constant_bits.hpp"
#include "topo_hls/kernel.hpp"
#include "topo_hls/netlist.hpp"
#include "topo_hls/record.hpp"
#include "topo_hls/rom_data.hpp"

using topo::hls::ConstantBits;
using topo::hls::constant_register_bits;
using topo::hls::Netlist;
using topo::hls::Op;
using topo::hls::RomInfo;

namespace {

// A ROM of 4 words of 4 bits, labelled 0..2 (word 3 is one the core never addresses).
int add_test_rom(Netlist& net) {
  RomInfo rom{"rom", "", 2, 4, {0b0101, 0b0111, 0b1101, 0b0000}, {"w0", "w1", "w2", ""}};
  return net.add_rom(rom);
}

TEST(HlsConstantBits, RegisterWithAResetIsConstantOnlyAtItsResetValue) {
  Netlist net;
  const int in = net.input("in", 4, "");
  const int hold = net.reg("hold", 4, "", true, false, 0x9);      // d = q: constant 0x9
  const int flip = net.reg("flip", 4, "", true, false, 0x0);      // d = ~q: no bit constant
  const int other = net.reg("other", 4, "", true, false, 0x3);    // d = 0x3 | (in & 0x4)
  const int to_one = net.reg("to_one", 4, "", true, false, 0x0);  // d = 0xf: not its reset
  net.set_next(0, hold);
  net.set_next(1, net.unary(Op::not_, 4, flip));
  net.set_next(2, net.binary(Op::or_, 4, net.constant(4, 0x3),
                             net.binary(Op::and_, 4, in, net.constant(4, 0x4))));
  net.set_next(3, net.constant(4, 0xf));
  net.output("o", net.binary(Op::xor_, 4, net.binary(Op::xor_, 4, hold, flip),
                             net.binary(Op::xor_, 4, other, to_one)), "");
  const std::vector<ConstantBits> c = constant_register_bits(net);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].mask, 0xfu);
  EXPECT_EQ(c[0].value, 0x9u);
  EXPECT_EQ(c[1].mask, 0x0u);
  EXPECT_EQ(c[2].mask, 0xbu);  // bit 2 follows the input
  EXPECT_EQ(c[2].value, 0x3u);
  EXPECT_EQ(c[3].mask, 0x0u);
}

TEST(HlsConstantBits, PipelineStageWithAnEnableIsConstantWhereTheRomColumnIs) {
  Netlist net;
  const int addr = net.input("addr", 2, "");
  const int load = net.input("load", 1, "");
  const int rom = add_test_rom(net);
  const int row = net.reg("row", 4, "", false);
  net.set_next(0, net.enable_mux(load, net.rom_read(rom, addr), row));
  net.output("row", row, "");
  const std::vector<ConstantBits> c = constant_register_bits(net);
  // Over the labelled words 0101, 0111, 1101: bit 0 always 1, bit 2 always 1; bits 1 and 3
  // differ. Word 3 (0000, never addressed) does not count.
  EXPECT_EQ(c[0].mask, 0x5u);
  EXPECT_EQ(c[0].value, 0x5u);
  // The mutants' list: a read uses every bit of every labelled word it can address.
  const std::vector<std::uint64_t> read = topo::hls::rom_bits_read(net, rom);
  EXPECT_EQ(read, (std::vector<std::uint64_t>{0xf, 0xf, 0xf, 0xf}));
}

TEST(HlsConstantBits, AnAddressWithConstantBitsSelectsItsWordsOnly) {
  Netlist net;
  const int a = net.input("a", 1, "");
  const int rom = add_test_rom(net);
  const int row = net.reg("row", 4, "", false);
  // Address {a, 0}: words 0 and 2 (0101, 1101): bits 0, 1, 2 constant.
  const int word = net.rom_read(rom, net.concat(a, net.constant(1, 0)));
  net.set_next(0, word);
  net.output("o", net.slice(2, row, 1), "");
  const std::vector<ConstantBits> c = constant_register_bits(net);
  EXPECT_EQ(c[0].mask, 0x7u);
  EXPECT_EQ(c[0].value, 0x5u);
  // The read's word feeds the register whole: every bit of words 0 and 2.
  EXPECT_EQ(topo::hls::rom_bits_read(net, rom), (std::vector<std::uint64_t>{0xf, 0, 0xf, 0}));
}

TEST(HlsConstantBits, RomBitsReadAreTheBitsASliceTakes) {
  Netlist net;
  const int a = net.input("a", 2, "");
  const int rom = add_test_rom(net);
  net.output("o", net.slice(2, net.rom_read(rom, a), 1), "");
  EXPECT_EQ(topo::hls::rom_bits_read(net, rom),
            (std::vector<std::uint64_t>{0x6, 0x6, 0x6, 0x6}));
}

// The bits of table row `row` that are one value in every selection table, from the tables'
// data alone: ones = 1 in every table, mask = ones or 0 in every table.
ConstantBits table_column(int row) {
  std::uint64_t ones = (std::uint64_t{1} << topo::hls::mc_lines) - 1, zeros = ones;
  for (int t = 0; t < topo::hls::rom::n_tables; ++t) {
    ones &= topo::hls::rom::rows[t][row];
    zeros &= ~static_cast<std::uint64_t>(topo::hls::rom::rows[t][row]);
  }
  return {ones | zeros, ones};
}

template <class Cfg>
void expect_table_rows_constant_where_every_table_agrees() {
  SCOPED_TRACE(Cfg::clock_mhz);
  const Netlist net = topo::hls::record_kernel<Cfg>();
  int narrowed = 0, constant_bits = 0;
  for (const topo::hls::RegInfo& r : net.regs()) {
    if (r.kernel_width == 0) continue;
    ++narrowed;
    ASSERT_EQ(r.name.rfind("table_row", 0), 0u) << r.name << ": only the table rows narrow";
    const ConstantBits want = table_column(std::stoi(r.name.substr(9)));
    EXPECT_EQ(r.kernel_bits, ~want.mask & ((std::uint64_t{1} << r.kernel_width) - 1)) << r.name;
    EXPECT_EQ(r.kernel_constants, want.value) << r.name;
    constant_bits += r.kernel_width - r.width;
  }
  int want_bits = 0;
  for (int row = 0; row < topo::hls::mc_lines; ++row)
    for (std::uint64_t m = table_column(row).mask; m; m &= m - 1) ++want_bits;
  EXPECT_EQ(constant_bits, want_bits);
  if (want_bits > 0) {
    EXPECT_GT(narrowed, 0);
  }
  // Whole registers made constants: the delay's contract flags where every delay the register
  // takes is in contract (controls.hpp), nothing else.
  std::vector<std::string> constant_regs;
  for (const topo::hls::ConstantRegInfo& r : net.constant_regs()) {
    constant_regs.push_back(r.name);
    EXPECT_EQ(r.value, 0u) << r.name;
  }
  if (Cfg::max_contract_delay_cycles >= Cfg::max_delay_cycles)
    EXPECT_EQ(constant_regs,
              (std::vector<std::string>{"ctrl_delay_above_limit", "ctrl_delay_out_of_contract"}));
  else
    EXPECT_TRUE(constant_regs.empty());
  // Nothing is left for the recorder to find.
  for (const ConstantBits& c : constant_register_bits(net)) EXPECT_EQ(c.mask, 0u);
  // No mutant flips a ROM bit that no register reads any more.
  ASSERT_EQ(net.roms().size(), 1u);
  const std::vector<std::uint64_t> read = topo::hls::rom_bits_read(net, 0);
  for (int t = 0; t < topo::hls::rom::n_tables; ++t)
    for (int row = 0; row < topo::hls::mc_lines; ++row) {
      const int word = (t << topo::hls::row_bits) | row;
      EXPECT_EQ(read.at(word), ~table_column(row).mask & ((1u << topo::hls::mc_lines) - 1))
          << "table " << t << " row " << row;
    }
}

TEST(HlsConstantBits, TableRowBitsOneValueInEveryTableAreConstantsAtEveryClock) {
  expect_table_rows_constant_where_every_table_agrees<topo::BoardConfig<100>>();
  expect_table_rows_constant_where_every_table_agrees<topo::BoardConfig<180>>();
  expect_table_rows_constant_where_every_table_agrees<topo::BoardConfig<200>>();
  expect_table_rows_constant_where_every_table_agrees<topo::BoardConfig<400>>();
}

// With the tables of this repository (tables/): 258 bits 0 in every table (pairs neither the
// same macrocell nor neighbours) and 19 that are 1 in every one (each macrocell with itself).
TEST(HlsConstantBits, TheRepositorysTablesGive277ConstantBitsPerCore) {
  if (std::string(topo::hls::rom::table_files[2][1]) != "tables/selection.txt")
    GTEST_SKIP() << "a build of another table set (" << topo::hls::rom::table_files[2][1] << ")";
  int zeros = 0, ones = 0;
  for (int row = 0; row < topo::hls::mc_lines; ++row) {
    const ConstantBits c = table_column(row);
    for (std::uint64_t m = c.mask & ~c.value; m; m &= m - 1) ++zeros;
    for (std::uint64_t m = c.value; m; m &= m - 1) ++ones;
    EXPECT_EQ(c.value, std::uint64_t{1} << row);
  }
  EXPECT_EQ(zeros, 258);
  EXPECT_EQ(ones, 19);
}

}  // namespace
