// topo-rtlgen: records the kernel (hls/include/topo_hls/kernel.hpp) once per supported clock
// and writes each netlist as a Verilog module. The Verilog under rtl/ is this tool's output and
// nothing else. With --mutate NAME it writes a deliberately broken copy of the core instead
// (hls/gen/mutate.hpp), for the tests that must fail on it; with --formal-params DIR the formal
// proofs' parameters (hls/gen/formal_params.hpp).
#include <boost/program_options.hpp>

#include <algorithm>
#include <functional>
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
#include "mutants.hpp"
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

// What a written copy of the core is instead of the core, if it is one: its first lines, and
// the netlist in place of the recorded one.
struct Variant {
  std::vector<std::string> header;
  std::function<topo::hls::Netlist(const topo::hls::Netlist&)> make;
  std::string module_suffix;  // appended to the module's name ("" keeps the core's)
  bool instance_include = true;
};

// Writes the core, or the variant of it (the same module name unless it says otherwise, so
// that the tests instantiate a mutant in place of the core), its first lines saying so.
template <class Cfg>
void write_module(const std::string& dir, const Variant* variant = nullptr) {
  topo::hls::Netlist net = topo::hls::record_kernel<Cfg>();
  std::vector<std::string> header;
  if (variant) {
    try {
      net = variant->make(net);
    } catch (const topo::hls::MutationError& e) {
      throw std::runtime_error(std::string(e.what()) + " (" + module_name<Cfg>() + ")");
    }
    header = variant->header;
  }
  topo::hls::VerilogModule module{module_name<Cfg>() + (variant ? variant->module_suffix : ""),
                                  {}, "board clock, " + std::to_string(Cfg::clock_mhz) + " MHz"};
  const std::string module_hash = topo::sha256_text(topo::hls::write_verilog(net, module));
  for (std::string& line : header_lines<Cfg>(net, module_hash)) header.push_back(std::move(line));
  module.header_lines = header;
  const std::string path = dir + "/" + module.name + ".v";
  topo::cli::write_file_atomically(path, topo::hls::write_verilog(net, module));
  std::cout << "topo-rtlgen: wrote " << path << "\n";
  if (variant && !variant->instance_include) return;
  // The core's instantiation for the harnesses, the benches and the board top.
  const std::string inst = dir + "/" + module.name + "_inst.vh";
  topo::cli::write_file_atomically(inst, topo::hls::write_instance_include(net, module));
  std::cout << "topo-rtlgen: wrote " << inst << "\n";
}

Variant named_mutant_variant(const topo::hls::Mutant& mutant) {
  return {{"DELIBERATELY BROKEN COPY of the core, mutant " + mutant.name +
               ": for the tests that must fail on it; never for a board.",
           "Mutant " + mutant.name + ": " + mutant.summary + " (hls/gen/mutate.cpp).",
           "Written by: topo-rtlgen --mutate " + mutant.name, ""},
          [&mutant](const topo::hls::Netlist& net) { return mutant.apply(net); }, "", true};
}

// Mutant `id` of the clock's list (topo-rtlgen --list-mutants); throws std::invalid_argument
// for an id outside it.
template <class Cfg>
topo::hls::CoreMutant listed_mutant(const topo::hls::Netlist& net, int id) {
  const std::vector<topo::hls::CoreMutant> list = topo::hls::list_core_mutants(net);
  if (id < 1 || id > static_cast<int>(list.size()))
    throw std::invalid_argument("--mutate-id " + std::to_string(id) + ": " + module_name<Cfg>() +
                                " has mutants 1 to " + std::to_string(list.size()));
  return list[id - 1];
}

std::string describe(const topo::hls::CoreMutant& m) {
  return std::string(topo::hls::kind_name(m.kind)) + ", " + m.signal + ": " + m.change;
}

template <class Cfg>
Variant listed_mutant_variant(int id) {
  const topo::hls::CoreMutant m = listed_mutant<Cfg>(topo::hls::record_kernel<Cfg>(), id);
  return {{"DELIBERATELY BROKEN COPY of the core, mutant " + std::to_string(id) +
               " of topo-rtlgen --list-mutants: for the mutation run; never for a board.",
           "Mutant " + std::to_string(id) + ": " + describe(m) + " (hls/gen/mutants.hpp).",
           "Written by: topo-rtlgen --mutate-id " + std::to_string(id) + " --clock " +
               std::to_string(Cfg::clock_mhz),
           ""},
          [m](const topo::hls::Netlist& net) { return topo::hls::apply_core_mutant(net, m); }, "",
          true};
}

// Part `part` of `parts` of the selectable core (mutants.hpp part_mutants); one part: all of it.
template <class Cfg>
Variant mutants_model_variant(int parts, int part) {
  const std::vector<topo::hls::CoreMutant> all =
      topo::hls::list_core_mutants(topo::hls::record_kernel<Cfg>());
  const std::vector<topo::hls::CoreMutant> mine = topo::hls::part_mutants(all, parts, part);
  int first = 0, last = 0;
  for (const topo::hls::CoreMutant& m : mine)
    if (m.kind != topo::hls::MutantKind::rom_bit) {
      if (first == 0) first = m.id;
      last = m.id;
    }
  const std::string which =
      parts == 1 ? "EVERY MUTANT of the core"
                 : "PART " + std::to_string(part) + " OF " + std::to_string(parts) +
                       " of the core's mutants (the logic mutants " + std::to_string(first) +
                       "-" + std::to_string(last) + " of them, and every ROM bit)";
  return {{which + " behind a selector (topo-rtlgen --list-mutants): for the "
           "mutation run; never for a board.",
           "mutant_select_i = id of a logic mutant, mutant_rom_word_i / mutant_rom_mask_i = the "
           "ROM bits a rom_bit mutant flips; all 0: the core; each latched at every clock edge, in "
           "force from the cycle after the first edge with it set (hls/gen/mutants.hpp).",
           "Written by: topo-rtlgen --mutants-model" +
               (parts == 1 ? std::string() : " --parts " + std::to_string(parts)),
           ""},
          [mine](const topo::hls::Netlist& net) { return topo::hls::selectable_core(net, mine); },
          parts == 1 ? "_mutants" : "_mutants_" + std::to_string(part), false};
}

// One line per mutant: clock, id, kind, signal, change (tab-separated, with a header line).
template <class Cfg>
void list_mutants(std::ostream& out) {
  for (const topo::hls::CoreMutant& m : topo::hls::list_core_mutants(topo::hls::record_kernel<Cfg>()))
    out << Cfg::clock_mhz << "\t" << m.id << "\t" << topo::hls::kind_name(m.kind) << "\t"
        << m.signal << "\t" << m.change << "\n";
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
      "       topo-rtlgen --out-dir DIR --mutate-id N --clock MHZ\n"
      "       topo-rtlgen --mutants-model DIR [--parts N] [--clock MHZ...]\n"
      "       topo-rtlgen --list-mutants [--clock MHZ...]\n"
      "       topo-rtlgen --formal-params DIR [--clock MHZ...]\n" +
      mutant_list() + "\nOptions";
  po::options_description opts(usage);
  std::string out_dir, mutate, formal_dir, model_dir;
  std::vector<int> clocks;
  int mutate_id = 0, parts = 1;
  opts.add_options()("help,h", "show this help")
      ("out-dir", po::value(&out_dir), "directory for topo_veto_core_<f>mhz.v and _inst.vh")
      ("clock", po::value(&clocks)->multitoken(), "only these clocks, MHz (default: every one)")
      ("mutate", po::value(&mutate),
       "write the deliberately broken copy NAME of the core (listed above) instead of the core")
      ("mutate-id", po::value(&mutate_id),
       "write mutant N of --list-mutants (at the one --clock) instead of the core")
      ("list-mutants",
       "print every single-point mutant of the core: clock, id, kind, signal, change")
      ("mutants-model", po::value(&model_dir),
       "write DIR/topo_veto_core_<f>mhz_mutants.v: every mutant behind a selector")
      ("parts", po::value(&parts),
       "with --mutants-model: N models, topo_veto_core_<f>mhz_mutants_<p>.v for p = 0 to N-1, "
       "each with its share of the logic mutants and every ROM bit (default 1: one model)")
      ("formal-params", po::value(&formal_dir),
       "write DIR/formal_params_<f>mhz.cmake, the formal proofs' parameters, instead of Verilog");
  po::variables_map vm;
  if (const auto stop = topo::cli::parse(argc, argv, opts, "topo-rtlgen", vm)) return *stop;
  const topo::hls::Mutant* mutant = nullptr;
  const bool list = vm.count("list-mutants") != 0;
  try {
    for (int mhz : clocks)
      if (std::find(std::begin(topo::supported_clocks_mhz), std::end(topo::supported_clocks_mhz),
                    mhz) == std::end(topo::supported_clocks_mhz))
        throw std::invalid_argument("--clock " + std::to_string(mhz) + ": not a supported clock");
    if (!mutate.empty()) mutant = &topo::hls::find_core_mutant(mutate);
    const int outputs = !out_dir.empty() + !formal_dir.empty() + !model_dir.empty() + list;
    if (outputs != 1)
      throw std::invalid_argument(
          "give one of --out-dir, --formal-params, --mutants-model and --list-mutants");
    if ((mutant || vm.count("mutate-id")) && out_dir.empty())
      throw std::invalid_argument("--mutate and --mutate-id write Verilog (--out-dir)");
    if (mutant && vm.count("mutate-id"))
      throw std::invalid_argument("give one of --mutate and --mutate-id");
    if (vm.count("parts") && model_dir.empty())
      throw std::invalid_argument("--parts divides the mutants' model (--mutants-model)");
    if (parts < 1 || parts > 16)
      throw std::invalid_argument("--parts " + std::to_string(parts) + ": give 1 to 16");
    if (vm.count("mutate-id") && clocks.size() != 1)
      throw std::invalid_argument(
          "--mutate-id needs one --clock: each clock's core has its own list of mutants");
  } catch (const std::invalid_argument& e) {
    std::cerr << "topo-rtlgen: " << e.what() << " (see --help)\n";
    return topo::cli::exit_usage;
  }
  try {
    if (list) {
      std::ostringstream text;
      text << "clock_mhz\tid\tkind\tsignal\tchange\n";
      for_each_clock(clocks, [&](auto clock) { list_mutants<typename decltype(clock)::type>(text); });
      std::cout << text.str();
      return topo::cli::exit_ok;
    }
    const std::string& dir = !formal_dir.empty() ? formal_dir : !model_dir.empty() ? model_dir : out_dir;
    if (!std::filesystem::is_directory(dir))
      throw std::runtime_error(dir + ": not a directory");
    if (!formal_dir.empty()) {
      for_each_clock(clocks, [&](auto clock) {
        write_formal_params<typename decltype(clock)::type>(formal_dir);
      });
    } else if (!model_dir.empty()) {
      for_each_clock(clocks, [&](auto clock) {
        using Cfg = typename decltype(clock)::type;
        for (int part = 0; part < parts; ++part) {
          const Variant variant = mutants_model_variant<Cfg>(parts, part);
          write_module<Cfg>(model_dir, &variant);
        }
      });
    } else if (vm.count("mutate-id")) {
      for_each_clock(clocks, [&](auto clock) {
        using Cfg = typename decltype(clock)::type;
        Variant variant;
        try {
          variant = listed_mutant_variant<Cfg>(mutate_id);
        } catch (const std::invalid_argument& e) {
          throw std::runtime_error(e.what());
        }
        write_module<Cfg>(out_dir, &variant);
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
      const Variant named = mutant ? named_mutant_variant(*mutant) : Variant{};
      for_each_clock(clocks, [&](auto clock) {
        write_module<typename decltype(clock)::type>(out_dir, mutant ? &named : nullptr);
      });
    }
  } catch (const std::exception& e) {
    std::cerr << "topo-rtlgen: " << e.what() << "\n";
    return topo::cli::exit_failed;
  }
  return topo::cli::exit_ok;
}
