// topo-rtlgen: records the kernel (hls/include/topo_hls/kernel.hpp) once per supported clock
// and writes each netlist as a Verilog module. The Verilog under rtl/ is this tool's output and
// nothing else. With --mutate NAME it writes a deliberately broken copy of the core instead
// (hls/gen/mutate.hpp), for the tests that must fail on it; with --formal-params DIR the formal
// proofs' parameters (hls/gen/formal_params.hpp).
#include <boost/program_options.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <utility>
#include <vector>

#include "formal_params.hpp"
#include "instance.hpp"
#include "mutate.hpp"
#include "topo/file_hash.hpp"
#include "topo/cli.hpp"
#include "topo_hls/record.hpp"
#include "topo_hls/rom_data.hpp"
#include "verilog.hpp"

namespace po = boost::program_options;

namespace {

template <class Cfg>
std::string module_name() {
  return "topo_veto_core_" + std::to_string(Cfg::clock_mhz) + "mhz";
}

// The configuration's values at one clock as canonical text ("name value" lines): its SHA-256
// names the configuration in the header, so that a comment in config.hpp changes nothing.
template <class Cfg>
std::string config_text() {
  std::ostringstream s;
  auto v = [&](const char* name, auto value) { s << name << " " << value << "\n"; };
  v("clock_mhz", Cfg::clock_mhz);
  v("period_ps", Cfg::period_ps);
  v("samples_per_cycle", Cfg::samples_per_cycle);
  v("window_samples", Cfg::window_samples);
  v("busy_samples", Cfg::busy_samples);
  v("coincidence_samples", Cfg::coincidence_samples);
  v("window_cycles", Cfg::window_cycles);
  v("busy_cycles", Cfg::busy_cycles);
  v("coincidence_cycles", Cfg::coincidence_cycles);
  v("veto_hold_cycles", Cfg::veto_hold_cycles);
  v("max_delay_cycles", Cfg::max_delay_cycles);
  v("az_bits", Cfg::az_bits);
  v("az_age_bits", Cfg::az_age_bits);
  v("cycles_per_age_unit", Cfg::cycles_per_age_unit);
  v("sync_stages", Cfg::sync_stages);
  v("io_register_stages", Cfg::io_register_stages);
  v("core_sync_stages", Cfg::core_sync_stages);
  v("deep_pipeline", Cfg::deep_pipeline);
  v("line_stages", Cfg::line_stages);
  v("decision_stages", Cfg::decision_stages);
  v("table_control_stages", Cfg::table_control_stages);
  v("az_stale_lag_cycles", Cfg::az_stale_lag_cycles);
  v("front_latency_cycles", Cfg::front_latency_cycles);
  v("table_control_enable", Cfg::table_control_enable);
  v("pending_max_age", Cfg::pending_max_age);
  v("busy_bits", Cfg::busy_bits);
  v("hold_bits", Cfg::hold_bits);
  v("delay_bits", Cfg::delay_bits);
  v("ms_cycle_count_bits", Cfg::ms_cycle_count_bits);
  v("ms_wraps", Cfg::ms_wraps);
  v("ms_wrap_count_bits", Cfg::ms_wrap_count_bits);
  return s.str();
}

// The header names what decides the file's content: the tables the kernel's ROM was written
// from, the configuration, and the module itself (the SHA-256 of the Verilog below the header,
// which changes exactly when the recorded netlist does). No source file is hashed: a comment
// edit of the kernel or of a generator changes nothing here.
template <class Cfg>
std::vector<std::string> header_lines(const topo::hls::Netlist& net,
                                      const std::string& module_hash) {
  int flops = 0;
  for (const auto& r : net.regs()) flops += r.width;
  std::vector<std::string> lines = {
      "Generated file: do not edit. Regenerate with: cmake --build <build> --target regen-rtl",
      "Generator: topo-rtlgen, recording VetoKernel<BoardConfig<" +
          std::to_string(Cfg::clock_mhz) + ">>::step()",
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
  for (const auto& file : topo::hls::rom::table_files)
    lines.push_back("  " + std::string(file[0]) + "  " + file[1]);
  lines.push_back("  " + topo::sha256_text(config_text<Cfg>()) + "  BoardConfig<" +
                  std::to_string(Cfg::clock_mhz) + "> (its values, one 'name value' line each)");
  lines.push_back("Netlist: SHA-256 of " + module_name<Cfg>() + ".v without this header:");
  lines.push_back("  " + module_hash);
  return lines;
}

// Writes the core, or with `mutant` its deliberately broken copy (the same module name, so that
// the tests instantiate it in place of the core), its first lines saying so.
template <class Cfg>
void write_module(const std::string& dir, const topo::hls::Mutant* mutant = nullptr) {
  topo::hls::Netlist net = topo::hls::record_kernel<Cfg>();
  std::vector<std::string> header;
  if (mutant) {
    try {
      net = mutant->apply(net);
    } catch (const topo::hls::MutationError& e) {
      throw std::runtime_error(std::string(e.what()) + " (" + module_name<Cfg>() + ")");
    }
    header = {"DELIBERATELY BROKEN COPY of " + module_name<Cfg>() + ", mutant " + mutant->name +
                  ": for the tests that must fail on it; never for a board.",
              "Mutant " + mutant->name + ": " + mutant->summary + " (hls/gen/mutate.cpp).",
              "Written by: topo-rtlgen --mutate " + mutant->name, ""};
  }
  topo::hls::VerilogModule module{module_name<Cfg>(), {},
                                  "board clock, " + std::to_string(Cfg::clock_mhz) + " MHz"};
  const std::string module_hash = topo::sha256_text(topo::hls::write_verilog(net, module));
  for (std::string& line : header_lines<Cfg>(net, module_hash)) header.push_back(std::move(line));
  module.header_lines = header;
  const std::string path = dir + "/" + module.name + ".v";
  topo::cli::write_file_atomically(path, topo::hls::write_verilog(net, module));
  std::cout << "topo-rtlgen: wrote " << path << "\n";
  // The core's instantiation for the harnesses, the benches and the board top.
  const std::string inst = dir + "/" + module.name + "_inst.vh";
  topo::cli::write_file_atomically(inst, topo::hls::write_instance_include(net, module));
  std::cout << "topo-rtlgen: wrote " << inst << "\n";
}

template <class Cfg>
void write_formal_params(const std::string& dir) {
  const std::string path = dir + "/formal_params_" + std::to_string(Cfg::clock_mhz) + "mhz.cmake";
  topo::cli::write_file_atomically(path, topo::hls::formal_params_cmake<Cfg>(module_name<Cfg>()));
  std::cout << "topo-rtlgen: wrote " << path << "\n";
}

template <class Cfg>
struct ClockTag {
  using type = Cfg;
};

template <class F, std::size_t... I>
void for_each_clock(const std::vector<int>& clocks, F f, std::index_sequence<I...>) {
  auto selected = [&](int mhz) {
    return clocks.empty() || std::find(clocks.begin(), clocks.end(), mhz) != clocks.end();
  };
  ((selected(topo::supported_clocks_mhz[I])
        ? f(ClockTag<topo::BoardConfig<topo::supported_clocks_mhz[I]>>{})
        : void()),
   ...);
}

// Calls f(ClockTag<Cfg>{}) for each supported clock (topo/supported_clocks.hpp) selected
// (every one if none is).
template <class F>
void for_each_clock(const std::vector<int>& clocks, F f) {
  for_each_clock(clocks, f, std::make_index_sequence<std::size(topo::supported_clocks_mhz)>{});
}

std::string mutant_list() {
  std::string text = "\nMutants (--mutate NAME; each changes one thing):\n";
  for (const topo::hls::Mutant& m : topo::hls::core_mutants())
    text += "  " + m.name + std::string(m.name.size() < 14 ? 14 - m.name.size() : 1, ' ') +
            m.summary + "\n";
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string usage =
      "topo-rtlgen: generate the veto core's Verilog from the kernel, one module per clock\n\n"
      "Usage: topo-rtlgen --out-dir DIR [--clock MHZ...]\n"
      "       topo-rtlgen --out-dir DIR --mutate NAME [--clock MHZ...]\n"
      "       topo-rtlgen --formal-params DIR [--clock MHZ...]\n" +
      mutant_list() + "\nOptions";
  po::options_description opts(usage);
  std::string out_dir, mutate, formal_dir;
  std::vector<int> clocks;
  opts.add_options()("help,h", "show this help")
      ("out-dir", po::value(&out_dir), "directory for topo_veto_core_<f>mhz.v and _inst.vh")
      ("clock", po::value(&clocks)->multitoken(), "only these clocks, MHz (default: every one)")
      ("mutate", po::value(&mutate),
       "write the deliberately broken copy NAME of the core (listed above) instead of the core")
      ("formal-params", po::value(&formal_dir),
       "write DIR/formal_params_<f>mhz.cmake, the formal proofs' parameters, instead of Verilog");
  po::variables_map vm;
  if (const auto stop = topo::cli::parse(argc, argv, opts, "topo-rtlgen", vm)) return *stop;
  const topo::hls::Mutant* mutant = nullptr;
  try {
    for (int mhz : clocks)
      if (std::find(std::begin(topo::supported_clocks_mhz), std::end(topo::supported_clocks_mhz),
                    mhz) == std::end(topo::supported_clocks_mhz))
        throw std::invalid_argument("--clock " + std::to_string(mhz) + ": not a supported clock");
    if (!mutate.empty()) mutant = &topo::hls::find_core_mutant(mutate);
    if (formal_dir.empty() == out_dir.empty())
      throw std::invalid_argument("give one of --out-dir and --formal-params");
    if (!formal_dir.empty() && mutant)
      throw std::invalid_argument("--mutate writes Verilog (--out-dir), not --formal-params");
  } catch (const std::invalid_argument& e) {
    std::cerr << "topo-rtlgen: " << e.what() << " (see --help)\n";
    return topo::cli::exit_usage;
  }
  try {
    const std::string& dir = formal_dir.empty() ? out_dir : formal_dir;
    if (!std::filesystem::is_directory(dir))
      throw std::runtime_error(dir + ": not a directory");
    if (!formal_dir.empty()) {
      for_each_clock(clocks, [&](auto clock) {
        write_formal_params<typename decltype(clock)::type>(formal_dir);
      });
    } else {
      // A mutant is applied at every clock before anything is written: a mutant that does not
      // apply at one clock writes nothing.
      if (mutant)
        for_each_clock(clocks, [&](auto clock) {
          using Cfg = typename decltype(clock)::type;
          try {
            mutant->apply(topo::hls::record_kernel<Cfg>());
          } catch (const topo::hls::MutationError& e) {
            throw std::runtime_error(std::string(e.what()) + " (" + module_name<Cfg>() + ")");
          }
        });
      for_each_clock(clocks, [&](auto clock) {
        write_module<typename decltype(clock)::type>(out_dir, mutant);
      });
    }
  } catch (const std::exception& e) {
    std::cerr << "topo-rtlgen: " << e.what() << "\n";
    return topo::cli::exit_failed;
  }
  return topo::cli::exit_ok;
}
