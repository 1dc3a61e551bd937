// The instantiation include of a generated core. One file per core, in sections chosen by a
// macro defined before the include (the file undefines it): the core's inputs as port or wire
// declarations, its outputs as wires, the packed port vectors of a replaying bench, and the
// instance itself, connected by name (.m1_l1_i(m1_l1_i)) or, for a top whose own pins already
// use the core's names, to core_-prefixed signals. The ports come from the recorded netlist,
// that is from the kernel's list (sim/include/topo/board_interface.def).
#include "instance.hpp"

#include <sstream>

namespace topo::hls {

namespace {

struct Port {
  std::string dir;  // "input " or "output"
  int width;
  std::string name;  // with its _i / _o suffix
  std::string comment;
};

std::string range(int width) {
  return width == 1 ? std::string() : "[" + std::to_string(width - 1) + ":0] ";
}

std::string pad(const std::string& text, std::size_t width) {
  return text.size() >= width ? text + " " : text + std::string(width - text.size(), ' ');
}

// clk_i and rst_i, then the recorded inputs and outputs, in the module's port order.
std::vector<Port> ports_of(const Netlist& net, const VerilogModule& module) {
  std::vector<Port> ports = {
      {"input ", 1, "clk_i", module.clock_comment},
      {"input ", 1, "rst_i", "synchronous reset, active high: loads each register's reset value"}};
  for (const PortInfo& p : net.inputs()) ports.push_back({"input ", p.width, p.name + "_i", p.comment});
  for (const PortInfo& p : net.outputs()) ports.push_back({"output", p.width, p.name + "_o", p.comment});
  return ports;
}

// The ports a harness or bench drives: every input but the clock and the reset.
bool is_data_input(const Port& p) {
  return p.dir == "input " && p.name != "clk_i" && p.name != "rst_i";
}

void declarations(std::ostream& out, const std::vector<Port>& ports, const std::string& what,
                  bool inputs, const std::string& prefix, const std::string& end) {
  for (const Port& p : ports) {
    if (inputs ? !is_data_input(p) : p.dir != "output") continue;
    out << "  " << pad(what + range(p.width), 20) << pad(prefix + p.name + end, 26) << "// "
        << p.comment << "\n";
  }
}

// {last port, ..., first port} of the data inputs or the outputs (of their core_<port> wires
// with the prefix), and their total width.
void packing(std::ostream& out, const std::vector<Port>& ports, bool inputs,
             const std::string& macro, const std::string& prefix) {
  std::string list;
  int bits = 0;
  for (auto it = ports.rbegin(); it != ports.rend(); ++it) {
    if (inputs ? !is_data_input(*it) : it->dir != "output") continue;
    list += (list.empty() ? "" : ", ") + prefix + it->name;
    bits += it->width;
  }
  if (prefix.empty()) out << "`define " << macro << "_BITS " << bits << "\n";
  out << "`define " << macro << " {" << list << "}\n";
}

void instance(std::ostream& out, const std::vector<Port>& ports, const VerilogModule& module,
              const std::string& prefix) {
  out << "  " << module.name << " u_core (\n";
  for (std::size_t i = 0; i < ports.size(); ++i) {
    const Port& p = ports[i];
    const std::string signal = p.name == "clk_i" ? p.name : prefix + p.name;
    out << "    " << pad("." + p.name, 22) << "(" << signal << ")"
        << (i + 1 == ports.size() ? "" : ",") << "\n";
  }
  out << "  );\n";
}

void usage(std::ostream& out, const VerilogModule& module) {
  out << "//\n"
      << "// Instantiates " << module.name << " as u_core. Define one macro before the include:\n"
      << "//   (none)                    the instance, every port connected to the signal of its\n"
      << "//                             own name (clk_i, rst_i, m1_l1_i, ..., az_stale_o)\n"
      << "//   TOPO_CORE_INPUT_PORTS     the inputs but clk_i and rst_i as input ports, each line\n"
      << "//                             ending in a comma (inside an ANSI port list)\n"
      << "//   TOPO_CORE_INPUT_WIRES     the same inputs as wires\n"
      << "//   TOPO_CORE_OUTPUT_WIRES    the outputs as wires\n"
      << "//   TOPO_CORE_PACKING         `define TOPO_CORE_INPUTS / _OUTPUTS: {last, ..., first}\n"
      << "//                             of the same inputs / of the outputs, and their _BITS;\n"
      << "//                             TOPO_CORE_PREFIXED_INPUTS / _OUTPUTS: of core_<port>\n"
      << "//   TOPO_CORE_PREFIXED_WIRES  wires core_<port> for every port but clk_i\n"
      << "//   TOPO_CORE_PREFIXED        the instance connected to those core_<port> wires (for\n"
      << "//                             a top whose own pins have the core's port names)\n"
      << "// The file undefines the macro it used.\n\n";
}

}  // namespace

std::string write_instance_include(const Netlist& net, const VerilogModule& module) {
  const std::vector<Port> ports = ports_of(net, module);
  std::ostringstream out;
  for (const std::string& line : module.header_lines) out << "// " << line << "\n";
  usage(out, module);
  out << "`ifdef TOPO_CORE_INPUT_PORTS\n";
  declarations(out, ports, "input  wire ", true, "", ",");
  out << "`undef TOPO_CORE_INPUT_PORTS\n`elsif TOPO_CORE_INPUT_WIRES\n";
  declarations(out, ports, "wire ", true, "", ";");
  out << "`undef TOPO_CORE_INPUT_WIRES\n`elsif TOPO_CORE_OUTPUT_WIRES\n";
  declarations(out, ports, "wire ", false, "", ";");
  out << "`undef TOPO_CORE_OUTPUT_WIRES\n`elsif TOPO_CORE_PACKING\n";
  packing(out, ports, true, "TOPO_CORE_INPUTS", "");
  packing(out, ports, false, "TOPO_CORE_OUTPUTS", "");
  packing(out, ports, true, "TOPO_CORE_PREFIXED_INPUTS", "core_");
  packing(out, ports, false, "TOPO_CORE_PREFIXED_OUTPUTS", "core_");
  out << "`undef TOPO_CORE_PACKING\n`elsif TOPO_CORE_PREFIXED_WIRES\n";
  out << "  " << pad("wire ", 20) << pad("core_rst_i;", 26) << "// " << ports[1].comment << "\n";
  declarations(out, ports, "wire ", true, "core_", ";");
  declarations(out, ports, "wire ", false, "core_", ";");
  out << "`undef TOPO_CORE_PREFIXED_WIRES\n`elsif TOPO_CORE_PREFIXED\n";
  instance(out, ports, module, "core_");
  out << "`undef TOPO_CORE_PREFIXED\n`else\n";
  instance(out, ports, module, "");
  out << "`endif\n";
  return out.str();
}

}  // namespace topo::hls
