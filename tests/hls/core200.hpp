// The 200 MHz core as the recorder makes it, recorded once per test binary: the netlist that the
// generator's tests (mutants, mutate, AIGER) work on.
#pragma once

#include "topo_hls/config.hpp"
#include "topo_hls/netlist.hpp"
#include "topo_hls/record.hpp"

namespace topo_hls_test {

inline const topo::hls::Netlist& core200() {
  static const topo::hls::Netlist net = topo::hls::record_kernel<topo::Board200>();
  return net;
}

}  // namespace topo_hls_test
