// topo-rtlgen: records the kernel (hls/include/topo_hls/kernel.hpp) once per supported clock
// and writes each netlist as a Verilog module. The Verilog under rtl/ is this tool's output and
// nothing else.
#include <boost/program_options.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "instance.hpp"
#include "topo/file_hash.hpp"
#include "topo/cli.hpp"
#include "topo_hls/record.hpp"
#include "verilog.hpp"

namespace po = boost::program_options;

namespace {

struct Provenance {
  std::string root;
  std::vector<std::string> inputs;
};

template <class Cfg>
std::string module_name() {
  return "topo_veto_core_" + std::to_string(Cfg::clock_mhz) + "mhz";
}

template <class Cfg>
std::vector<std::string> header_lines(const topo::hls::Netlist& net, const Provenance& p) {
  int flops = 0;
  for (const auto& r : net.regs()) flops += r.width;
  std::vector<std::string> lines = {
      "Generated file: do not edit. Regenerate with: cmake --build <build> --target regen-rtl",
      "Generator: topo-rtlgen (hls/gen/rtlgen.cpp), recording VetoKernel<BoardConfig<" +
          std::to_string(Cfg::clock_mhz) + ">>::step() of hls/include/topo_hls/kernel.hpp",
      "Timing (sim/TIMING.md): window " + std::to_string(Cfg::window_cycles) + ", busy " +
          std::to_string(Cfg::busy_cycles) + ", coincidence +-" +
          std::to_string(Cfg::coincidence_cycles) + ", veto hold " +
          std::to_string(Cfg::veto_hold_cycles) + " cycles at " +
          std::to_string(Cfg::clock_mhz) + " MHz",
      "Sampling: trigger lines on both clock edges, " +
          std::to_string(Cfg::samples_per_cycle) + " samples per cycle; window " +
          std::to_string(Cfg::window_samples) + ", busy " + std::to_string(Cfg::busy_samples) +
          ", coincidence +-" + std::to_string(Cfg::coincidence_samples) +
          " samples; core front latency " +
          std::to_string(Cfg::core_sync_stages + Cfg::line_stages) +
          " cycles (after the DDR input register)",
      "Pipeline: front latency " + std::to_string(Cfg::front_latency_cycles) +
          ", decision stages " + std::to_string(Cfg::decision_stages) +
          ", table control stages " + std::to_string(Cfg::table_control_stages) +
          ", max delay " + std::to_string(Cfg::max_delay_cycles) + " cycles",
      "Size: " + std::to_string(net.regs().size()) + " registers, " + std::to_string(flops) +
          " flip-flops",
      "Inputs (SHA-256):"};
  for (const std::string& f : p.inputs)
    lines.push_back("  " + topo::sha256_file(f) + "  " + topo::relative_to(f, p.root));
  return lines;
}

template <class Cfg>
void write_module(const std::string& dir, const Provenance& p) {
  const topo::hls::Netlist net = topo::hls::record_kernel<Cfg>();
  topo::hls::VerilogModule module{module_name<Cfg>(), header_lines<Cfg>(net, p),
                                  "board clock, " + std::to_string(Cfg::clock_mhz) + " MHz"};
  const std::string path = dir + "/" + module.name + ".v";
  topo::cli::write_file_atomically(path, topo::hls::write_verilog(net, module));
  std::cout << "topo-rtlgen: wrote " << path << "\n";
  // The core's instantiation for the harnesses, the benches and the board top.
  const std::string inst = dir + "/" + module.name + "_inst.vh";
  topo::cli::write_file_atomically(inst, topo::hls::write_instance_include(net, module));
  std::cout << "topo-rtlgen: wrote " << inst << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description opts(
      "topo-rtlgen: generate the veto core's Verilog from the kernel, one module per clock\n\n"
      "Usage: topo-rtlgen --out-dir DIR [--source-root DIR] [--input FILE...]\n\nOptions");
  std::string out_dir;
  Provenance p;
  opts.add_options()("help,h", "show this help")
      ("out-dir", po::value(&out_dir)->required(), "directory for topo_veto_core_<f>mhz.v and _inst.vh")
      ("source-root", po::value(&p.root)->default_value("."), "paths in headers are relative to this")
      ("input", po::value(&p.inputs)->multitoken(), "source files to list with their SHA-256");
  po::variables_map vm;
  if (const auto stop = topo::cli::parse(argc, argv, opts, "topo-rtlgen", vm)) return *stop;
  try {
    if (!std::filesystem::is_directory(out_dir))
      throw std::runtime_error("--out-dir " + out_dir + ": not a directory");
    write_module<topo::Board100>(out_dir, p);
    write_module<topo::Board200>(out_dir, p);
    write_module<topo::Board400>(out_dir, p);
  } catch (const std::exception& e) {
    std::cerr << "topo-rtlgen: " << e.what() << "\n";
    return topo::cli::exit_failed;
  }
  return topo::cli::exit_ok;
}
