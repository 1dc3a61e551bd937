// The netlist's own checks (hls/gen/netlist.cpp): a register without a next state and every
// malformed operation throw std::logic_error, and the well-formed counterpart of each does not.
// The operations are called on the Netlist directly, since sym<W>'s static_asserts already
// reject most of these widths at compile time.
#include <gtest/gtest.h>

#include <stdexcept>

#include "topo_hls/netlist.hpp"
#include "topo_hls/rom.hpp"
#include "topo_hls/sym.hpp"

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
  EXPECT_EQ(net.add_rom({"r", "", 2, 8, {}, {}}), rom);  // the same ROM name is one ROM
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
