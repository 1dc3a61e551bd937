// Writes the include that instantiates a generated core, so that no harness, bench or board top
// types the core's port list again (rtl/topo_veto_core_<f>mhz_inst.vh).
#pragma once

#include <string>

#include "topo_hls/netlist.hpp"
#include "verilog.hpp"

namespace topo::hls {

std::string write_instance_include(const Netlist& net, const VerilogModule& module);

}  // namespace topo::hls
