// A read-only memory of the kernel: 2^AddrBits words of DataBits bits. The contents are
// compile-time data (generated from tables/); natively a read is an array access, and the RTL
// generator writes the same contents out as a Verilog table.
#pragma once

#include <cstdint>
#include <string>

#include "topo_hls/bits.hpp"

namespace topo::hls {

template <int AddrBits, int DataBits>
struct Rom {
  static constexpr int addr_bits = AddrBits;
  static constexpr int data_bits = DataBits;
  static constexpr int depth = 1 << AddrBits;

  const char* name;                  // Verilog array name
  const char* comment;               // what the ROM holds
  const std::uint64_t* words;        // depth words
  std::string (*word_label)(int);    // comment for one word in the Verilog table
};

template <int A, int D>
constexpr bits<D> rom_read(const Rom<A, D>& rom, bits<A> addr) {
  return bits<D>(rom.words[addr.v]);
}

}  // namespace topo::hls
