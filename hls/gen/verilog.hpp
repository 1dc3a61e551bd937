// Writes a recorded netlist as one readable Verilog-2005 module.
#pragma once

#include <string>
#include <vector>

#include "topo_hls/netlist.hpp"

namespace topo::hls {

struct VerilogModule {
  std::string name;                       // module name (also the file's base name)
  std::vector<std::string> header_lines;  // comment lines at the top of the file
  std::string clock_comment;              // comment of the clk_i port
};

std::string write_verilog(const Netlist& net, const VerilogModule& module);

}  // namespace topo::hls
