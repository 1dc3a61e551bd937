// The netlist's own checks (hls/gen/netlist.cpp): a register without a next state and every
// malformed operation throw std::logic_error, and the well-formed counterpart of each does not.
// The operations are called on the Netlist directly, since sym<W>'s static_asserts already
// reject most of these widths at compile time.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "topo_hls/netlist.hpp"
#include "topo_hls/rom.hpp"
#include "topo_hls/sym.hpp"
#include "verilog.hpp"

using topo::hls::Netlist;
using topo::hls::Op;
using topo::hls::Recording;
using topo::hls::sym;

namespace {

TEST(HlsChecks, RegisterWithoutNextStateFailsCheck) {
  Netlist net;
  const int a = net.input("a", 4, "");
  net.reg("r", 4, "");
  EXPECT_THROW(net.check(), std::logic_error);
  net.set_next(0, net.binary(Op::xor_, 4, a, net.reg("s", 4, "")));
  EXPECT_THROW(net.check(), std::logic_error);  // r has one now, s has none
}

TEST(HlsChecks, EveryRegisterWithANextStatePassesCheck) {
  Netlist net;
  const int a = net.input("a", 4, "");
  const int r = net.reg("r", 4, "");
  net.reg("s", 4, "", false, false);
  net.set_next(0, net.binary(Op::add, 4, a, r));
  net.set_next(1, r);
  EXPECT_NO_THROW(net.check());
}

TEST(HlsChecks, NextStateOfTheWrongWidthThrows) {
  Netlist net;
  net.reg("r", 4, "");
  EXPECT_THROW(net.set_next(0, net.input("a", 5, "")), std::logic_error);
}

TEST(HlsChecks, BinaryOperandsOfDifferentWidthsThrow) {
  Netlist net;
  const int a4 = net.input("a", 4, ""), b5 = net.input("b", 5, ""), c4 = net.input("c", 4, "");
  for (Op op : {Op::and_, Op::or_, Op::xor_, Op::add, Op::sub})
    EXPECT_THROW(net.binary(op, 4, a4, b5), std::logic_error);
  for (Op op : {Op::eq, Op::ne, Op::lt}) EXPECT_THROW(net.binary(op, 1, a4, b5), std::logic_error);
  // Constants are checked too, before any folding.
  EXPECT_THROW(net.binary(Op::and_, 4, net.constant(4, 0), net.constant(5, 0)), std::logic_error);
  EXPECT_NO_THROW(net.binary(Op::and_, 4, a4, c4));
}

// The result width a caller gives must be the op table's (ops.hpp), and binary() takes only the
// same-width binary operations (shl and concat have constructors of their own).
TEST(HlsChecks, ResultWidthOtherThanTheTablesThrows) {
  Netlist net;
  const int a4 = net.input("a", 4, ""), c4 = net.input("c", 4, "");
  EXPECT_THROW(net.binary(Op::eq, 4, a4, c4), std::logic_error);
  EXPECT_THROW(net.binary(Op::and_, 1, a4, c4), std::logic_error);
  EXPECT_THROW(net.unary(Op::not_, 1, a4), std::logic_error);
  EXPECT_THROW(net.unary(Op::any, 4, a4), std::logic_error);
  EXPECT_THROW(net.binary(Op::shl, 4, a4, c4), std::logic_error);
  EXPECT_THROW(net.binary(Op::concat, 8, a4, c4), std::logic_error);
  EXPECT_NO_THROW(net.binary(Op::lt, 1, a4, c4));
  EXPECT_NO_THROW(net.unary(Op::any, 1, a4));
}

TEST(HlsChecks, MuxSelectWiderThanOneBitThrows) {
  Netlist net;
  const int s1 = net.input("s1", 1, ""), s2 = net.input("s2", 2, "");
  const int a = net.input("a", 8, ""), b = net.input("b", 8, ""), c = net.input("c", 7, "");
  EXPECT_THROW(net.mux(s2, a, b), std::logic_error);
  EXPECT_THROW(net.mux(net.constant(2, 1), a, b), std::logic_error);  // even a constant one
  EXPECT_THROW(net.mux(s1, a, c), std::logic_error);                  // branches differ
  EXPECT_NO_THROW(net.mux(s1, a, b));
}

TEST(HlsChecks, SliceOutOfRangeThrows) {
  Netlist net;
  const int a = net.input("a", 8, "");
  EXPECT_THROW(net.slice(4, a, 5), std::logic_error);
  EXPECT_THROW(net.slice(9, a, 0), std::logic_error);
  EXPECT_THROW(net.slice(1, a, -1), std::logic_error);
  EXPECT_THROW(net.slice(1, a, 8), std::logic_error);
  EXPECT_THROW(net.slice(4, net.constant(8, 0xff), 5), std::logic_error);  // before folding
  EXPECT_NO_THROW(net.slice(4, a, 4));
  EXPECT_NO_THROW(net.slice(1, a, 7));
}

TEST(HlsChecks, ConcatWiderThan64BitsThrows) {
  Netlist net;
  const int a33 = net.input("a", 33, ""), b32 = net.input("b", 32, ""), c31 = net.input("c", 31, "");
  EXPECT_THROW(net.concat(a33, b32), std::logic_error);
  EXPECT_THROW(net.concat(net.constant(64, 0), net.constant(1, 0)), std::logic_error);
  EXPECT_NO_THROW(net.concat(a33, c31));
}

TEST(HlsChecks, RomAddressOfTheWrongWidthThrows) {
  Netlist net;
  const int rom = net.add_rom({"r", "", 2, 8, {1, 2, 3, 4}, {"", "", "", ""}});
  EXPECT_THROW(net.rom_read(rom, net.input("a3", 3, "")), std::logic_error);
  EXPECT_NO_THROW(net.rom_read(rom, net.input("a2", 2, "")));
}

// ROMs are one per content (Netlist::add_rom): two Rom objects with the same words at the same
// widths are one Verilog array, whatever their names; one name for two contents is an error.
TEST(HlsRom, SameContentUnderAnotherNameIsOneRom) {
  Netlist net;
  const int first = net.add_rom({"first", "", 2, 8, {1, 2, 3, 4}, {}});
  EXPECT_EQ(net.add_rom({"second", "", 2, 8, {1, 2, 3, 4}, {}}), first);
  EXPECT_EQ(net.add_rom({"first", "", 2, 8, {1, 2, 3, 4}, {}}), first);
  // Words beyond the data width are the same words once masked to it.
  EXPECT_EQ(net.add_rom({"third", "", 2, 8, {0x101, 2, 3, 4}, {}}), first);
  ASSERT_EQ(net.roms().size(), 1u);
  EXPECT_EQ(net.roms()[0].name, "first");
}

TEST(HlsRom, OtherContentIsAnotherRom) {
  Netlist net;
  const int first = net.add_rom({"first", "", 2, 8, {1, 2, 3, 4}, {}});
  EXPECT_NE(net.add_rom({"words", "", 2, 8, {1, 2, 3, 5}, {}}), first);
  EXPECT_NE(net.add_rom({"wider", "", 2, 9, {1, 2, 3, 4}, {}}), first);  // same words, 9 bits
  EXPECT_EQ(net.roms().size(), 3u);
}

TEST(HlsRom, OneNameForTwoContentsThrows) {
  Netlist net;
  net.add_rom({"r", "", 2, 8, {1, 2, 3, 4}, {}});
  EXPECT_THROW(net.add_rom({"r", "", 2, 8, {1, 2, 3, 5}, {}}), std::logic_error);
  EXPECT_THROW(net.add_rom({"r", "", 2, 9, {1, 2, 3, 4}, {}}), std::logic_error);
  EXPECT_THROW(net.add_rom({"r", "", 1, 8, {1, 2}, {}}), std::logic_error);
  EXPECT_EQ(net.roms().size(), 1u);
}

TEST(HlsRom, NeedsOneWordPerAddress) {
  Netlist net;
  EXPECT_THROW(net.add_rom({"short", "", 2, 8, {1, 2, 3}, {}}), std::logic_error);
  EXPECT_THROW(net.add_rom({"labels", "", 2, 8, {1, 2, 3, 4}, {"", ""}}), std::logic_error);
  EXPECT_TRUE(net.roms().empty());
}

constexpr std::array<std::uint64_t, 4> table_words = {0x11, 0x22, 0x33, 0x44};
constexpr topo::hls::Rom<2, 8> table_a{"table_a", "four words", table_words.data(), nullptr};
constexpr topo::hls::Rom<2, 8> table_b{"table_b", "the same four words", table_words.data(),
                                       nullptr};

// Recorded through sym<W>: reads of both Rom objects read one ROM, the Verilog has one array.
TEST(HlsRom, TwoRomObjectsOfOneContentAreOneArray) {
  Netlist net;
  {
    Recording recording(net);
    const sym<2> a = sym<2>::of_node(net.input("a", 2, ""));
    const sym<2> b = sym<2>::of_node(net.input("b", 2, ""));
    net.output("x", rom_read(table_a, a).id, "");
    net.output("y", rom_read(table_b, b).id, "");
  }
  ASSERT_EQ(net.roms().size(), 1u);
  const std::string v = topo::hls::write_verilog(net, {"rom_test", {}, "clock"});
  EXPECT_NE(v.find("table_a [0:3];"), std::string::npos);
  EXPECT_NE(v.find("assign y_o = table_a[b_i];"), std::string::npos);
  EXPECT_EQ(v.find("table_b"), std::string::npos);
}

TEST(HlsChecks, MemoryNeedsOneWritePortOfItsWidths) {
  Netlist net;
  const int mem = net.add_memory("m", 2, 8, "");
  EXPECT_THROW(net.add_memory("m", 2, 8, ""), std::logic_error);  // a name is one memory
  EXPECT_THROW(net.add_memory("wide", 2, 65, ""), std::logic_error);
  EXPECT_THROW(net.mem_read(mem, net.input("a3", 3, "")), std::logic_error);
  EXPECT_NO_THROW(net.mem_read(mem, net.input("a2", 2, "")));
  EXPECT_THROW(net.check(), std::logic_error);  // no write port yet
  const int we = net.input("we", 1, ""), addr = net.input("wa", 2, "");
  EXPECT_THROW(net.set_write(mem, we, addr, net.input("d7", 7, "")), std::logic_error);
  EXPECT_THROW(net.set_write(mem, addr, addr, net.input("d8", 8, "")), std::logic_error);
  net.set_write(mem, we, addr, net.input("d8", 8, ""));
  EXPECT_NO_THROW(net.check());
  EXPECT_THROW(net.set_write(mem, we, addr, net.input("e8", 8, "")), std::logic_error);
}

TEST(HlsChecks, SymbolsNeedARecordingAndAValue) {
  EXPECT_THROW(sym<4>(1), std::logic_error);  // no Recording alive
  Netlist net;
  Recording recording(net);
  const sym<4> never_assigned;
  EXPECT_THROW(~never_assigned, std::logic_error);
  EXPECT_NO_THROW(~sym<4>(1));
}

}  // namespace
