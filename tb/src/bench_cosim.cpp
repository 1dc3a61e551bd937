// topo-bench-cosim: how fast the co-simulation runs. Measures, on one pre-sampled stimulus,
// the full lockstep run (reference + native kernel + Verilated RTL) and each model alone, then
// runs the same RTL on the same first cycles under Icarus Verilog and prints the ratio. The
// Verilator and Icarus runs must agree on a checksum of every output of every cycle.
#include <boost/program_options.hpp>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "topo/cli.hpp"
#include "topo_tb/lockstep.hpp"
#include "topo_tb/sampler.hpp"
#include "topo_tb/models.hpp"

namespace po = boost::program_options;

namespace {

using topo::BoardPortBits;  // the widths of topo/board_interface.def

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::vector<topo::RawInputs> sample_all(const topo::Stimulus& stimulus, std::int64_t period_ps) {
  topo::Sampler sampler(stimulus, period_ps);
  std::vector<topo::RawInputs> inputs;
  inputs.reserve(static_cast<std::size_t>(sampler.end_step()) + 1);
  topo::RawInputs reset;  // one reset cycle first: Icarus starts with every register unknown
  reset.reset = true;
  inputs.push_back(reset);
  while (sampler.step() < sampler.end_step()) inputs.push_back(sampler.next());
  return inputs;
}

// The outputs in port order (topo/board_interface.def), the first in bit 0: the word
// tb_bench.v adds to its checksum.
std::uint64_t output_word(const topo::BoardOutputs& o) {
  std::uint64_t word = 0;
  int pos = 0;
#define TOPO_OUTPUT(port, type, width, format, doc) \
  word |= topo::port_value(o.port) << pos;           \
  pos += (width);
#include "topo/board_interface.def"
  return word;
}

struct Timing {
  double seconds = 0;
  std::uint64_t checksum = 0;
  double cycles_per_second(std::size_t cycles) const { return cycles / seconds; }
};

// Steps one model over the first `cycles` inputs; the checksum is the one tb_bench.v computes.
Timing run_alone(topo::BoardModel& model, const std::vector<topo::RawInputs>& inputs,
                 std::size_t cycles) {
  Timing t;
  const auto start = Clock::now();
  for (std::size_t n = 0; n < cycles; ++n)
    t.checksum = t.checksum * 31 + output_word(model.step(inputs[n]));
  t.seconds = seconds_since(start);
  return t;
}

// The packing of tb/icarus/tb_bench.v, lowest bit first, in a 192-bit word (48 hex digits).
class PackedWord {
 public:
  void put(std::uint64_t value, int width) {
    if (pos_ + width > 192) throw std::logic_error("the inputs exceed tb_bench.v's 192-bit word");
    for (int i = 0; i < width; ++i, ++pos_) {
      if ((value >> i) & 1) parts_[pos_ / 64] |= std::uint64_t{1} << (pos_ % 64);
    }
  }
  std::string hex() const {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%016llx%016llx%016llx",
                  static_cast<unsigned long long>(parts_[2]),
                  static_cast<unsigned long long>(parts_[1]),
                  static_cast<unsigned long long>(parts_[0]));
    return buf;
  }

 private:
  std::uint64_t parts_[3] = {0, 0, 0};
  int pos_ = 0;
};

// Every input but the reset in port order (topo/board_interface.def), then the reset: the
// packing tb_bench.v unpacks with the core's generated TOPO_CORE_INPUTS.
std::string hex_word(const topo::RawInputs& in) {
  PackedWord w;
#define TOPO_LINES(tel, kind, width, doc) w.put(topo::packed_##kind(in.tel), width);
#define TOPO_CONTROL(port, field, type, width, format, doc) w.put(topo::port_value(in.field), width);
#define TOPO_PULSE TOPO_CONTROL
#include "topo/board_interface.def"
  w.put(in.reset, 1);
  return w.hex();
}

struct IcarusRun {
  double compile_seconds = 0;
  double run_seconds = 0;
  std::uint64_t checksum = 0;
};

int run_command(const std::string& command) { return std::system(command.c_str()); }

IcarusRun run_icarus(const std::vector<topo::RawInputs>& inputs, std::size_t cycles, int mhz,
                     const std::string& work_dir) {
  namespace fs = std::filesystem;
  fs::create_directories(work_dir);
  const std::string stim = work_dir + "/stimulus.hex", vvp = work_dir + "/bench.vvp",
                    out = work_dir + "/icarus.out";
  {
    std::ofstream f(stim);
    for (std::size_t n = 0; n < cycles; ++n) f << hex_word(inputs[n]) << "\n";
    if (!f) throw std::runtime_error(stim + ": cannot write");
  }
  const std::string core = "topo_veto_core_" + std::to_string(mhz) + "mhz";
  IcarusRun r;
  auto start = Clock::now();
  const std::string compile = std::string(TOPO_IVERILOG) + " -g2005 -o " + vvp + " -I" +
                              TOPO_SOURCE_DIR + "/rtl '-DCORE_INST=\"" + core + "_inst.vh\"'" +
                              " -DCYCLES=" + std::to_string(cycles) + " '-DSTIM_FILE=\"" + stim +
                              "\"' " + TOPO_SOURCE_DIR + "/tb/icarus/tb_bench.v " +
                              TOPO_SOURCE_DIR + "/rtl/" + core + ".v";
  if (run_command(compile) != 0) throw std::runtime_error("iverilog failed: " + compile);
  r.compile_seconds = seconds_since(start);
  start = Clock::now();
  if (run_command(std::string(TOPO_VVP) + " -n " + vvp + " > " + out) != 0)
    throw std::runtime_error("vvp failed on " + vvp);
  r.run_seconds = seconds_since(start);
  std::ifstream result(out);
  std::string word, hex;
  while (result >> word)
    if (word == "checksum" && result >> hex) r.checksum = std::stoull(hex, nullptr, 16);
  return r;
}

std::string rate(double cycles_per_second) {
  std::ostringstream s;
  if (cycles_per_second >= 1e6)
    s << std::fixed << std::setprecision(2) << cycles_per_second / 1e6 << " M cycles/s";
  else
    s << std::fixed << std::setprecision(1) << cycles_per_second / 1e3 << " k cycles/s";
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  topo::ScenarioConfig scenario;
  scenario.events = 2000;
  int mhz = 200;
  std::int64_t icarus_cycles_option = 200'000;  // signed: "-1" must be refused, not wrapped
  int repeats = 3;
  std::string json_path, work_dir = "topo-bench-work", seed_text = "1";
  po::options_description opts(
      "topo-bench-cosim: co-simulation speed, and Verilator against Icarus on the same RTL and\n"
      "stimulus\n\nUsage: topo-bench-cosim [options]\n\nOptions");
  opts.add_options()("help,h", "show this help")
      ("events", po::value(&scenario.events)->default_value(scenario.events), "events of the stimulus")
      ("scenario", po::value(&scenario.scenario)->default_value(scenario.scenario), "stimulus scenario")
      ("seed", po::value(&seed_text)->default_value(seed_text), "random seed, 0 to 2^64 - 1")
      ("clock-mhz", po::value(&mhz)->default_value(mhz), "board clock: 100, 200 or 400")
      ("icarus-cycles", po::value(&icarus_cycles_option)->default_value(icarus_cycles_option),
       "cycles to run under Icarus (it is slow): the first of the stimulus")
      ("repeat", po::value(&repeats)->default_value(repeats),
       "time each model alone this many times and keep the fastest (a loaded machine is noisy)")
      ("work-dir", po::value(&work_dir)->default_value(work_dir), "where the Icarus files go")
      ("json", po::value(&json_path), "also write the figures as JSON to FILE");
  po::variables_map vm;
  if (const auto stop = topo::cli::parse(argc, argv, opts, "topo-bench-cosim", vm)) return *stop;
  try {
    topo::tb::timing_of(mhz);
    if (icarus_cycles_option < 1)
      throw std::invalid_argument("--icarus-cycles must be at least 1");
    if (repeats < 1) throw std::invalid_argument("--repeat must be at least 1");
    if (scenario.events < 1) throw std::invalid_argument("--events must be at least 1");
    scenario.seed = topo::cli::parse_seed(seed_text, "--seed");
    if (vm.count("json")) topo::cli::check_outputs({{"--json", json_path}});
    if (work_dir.empty()) throw std::invalid_argument("--work-dir needs a folder name");
  } catch (const std::exception& e) {
    std::cerr << "topo-bench-cosim: " << e.what() << " (see --help)\n";
    return topo::cli::exit_usage;
  }
  try {
    const topo::Tables tables = topo::load_tables(topo::TableFiles::project_defaults());
    topo::tb::ModelSet set = topo::tb::make_models(mhz, tables);
    const topo::Stimulus stimulus = topo::generate_stimulus(scenario, tables.geometry, set.timing);
    std::cerr << "topo-bench-cosim: sampling the stimulus\n";
    const std::vector<topo::RawInputs> inputs = sample_all(stimulus, set.timing.period_ps);
    const std::size_t cycles = inputs.size();
    const std::size_t icarus_cycles =
        std::min(static_cast<std::size_t>(icarus_cycles_option), cycles);

    std::cerr << "topo-bench-cosim: full lockstep run over " << cycles << " cycles\n";
    const topo::Summary lockstep = topo::run_lockstep(set.models(), stimulus, set.timing);
    if (lockstep.mismatches != 0) throw std::runtime_error("the lockstep run found a mismatch");

    std::cerr << "topo-bench-cosim: each model alone, best of " << repeats << "\n";
    auto best_of = [&](auto pick) {
      Timing best;
      for (int r = 0; r < repeats; ++r) {
        topo::tb::ModelSet fresh = topo::tb::make_models(mhz, tables);
        const Timing t = run_alone(*pick(fresh), inputs, cycles);
        if (r == 0 || t.seconds < best.seconds) best = t;
      }
      return best;
    };
    const Timing rtl = best_of([](topo::tb::ModelSet& m) { return m.rtl.get(); });
    const Timing native = best_of([](topo::tb::ModelSet& m) { return m.native.get(); });
    const Timing reference =
        best_of([](topo::tb::ModelSet& m) -> topo::BoardModel* { return m.reference.get(); });
    topo::tb::ModelSet same = topo::tb::make_models(mhz, tables);
    const Timing rtl_head = run_alone(*same.rtl, inputs, icarus_cycles);

    std::cerr << "topo-bench-cosim: Icarus Verilog over the first " << icarus_cycles << " cycles\n";
    const IcarusRun icarus = run_icarus(inputs, icarus_cycles, mhz, work_dir);
    const double icarus_rate = icarus_cycles / icarus.run_seconds;
    const double verilator_rate = rtl.cycles_per_second(cycles);
    const bool same_outputs = icarus.checksum == rtl_head.checksum;

    std::cout << "topo-bench-cosim: " << mhz << " MHz, scenario " << scenario.scenario << ", "
              << cycles << " cycles, one core\n";
    auto row = [](const std::string& label, const std::string& value) {
      std::cout << "  " << std::left << std::setw(46) << label << value << "\n";
    };
    row("full lockstep (reference + kernel + RTL)", rate(lockstep.cycles_per_second));
    row("Verilated RTL alone", rate(verilator_rate));
    row("native kernel alone", rate(native.cycles_per_second(cycles)));
    row("golden cycle reference alone", rate(reference.cycles_per_second(cycles)));
    row("Icarus Verilog, same RTL, first " + std::to_string(icarus_cycles) + " cycles",
        rate(icarus_rate));
    std::ostringstream ratio;
    ratio << std::fixed << std::setprecision(0) << verilator_rate / icarus_rate << " x";
    row("Verilator / Icarus (RTL alone, same stimulus)", ratio.str());
    row("outputs, Verilator vs Icarus (checksum)", same_outputs ? "identical" : "DIFFERENT");
    row("target: Verilated RTL >= 20 M cycles/s", verilator_rate >= 20e6 ? "met" : "not met");

    if (!json_path.empty()) {
      nlohmann::json j = {{"clock_mhz", mhz},
                          {"cycles", cycles},
                          {"lockstep_cycles_per_second", lockstep.cycles_per_second},
                          {"verilator_cycles_per_second", verilator_rate},
                          {"native_cycles_per_second", native.cycles_per_second(cycles)},
                          {"reference_cycles_per_second", reference.cycles_per_second(cycles)},
                          {"icarus_cycles", icarus_cycles},
                          {"icarus_cycles_per_second", icarus_rate},
                          {"verilator_over_icarus", verilator_rate / icarus_rate},
                          {"outputs_identical", same_outputs}};
      topo::cli::write_file_atomically(json_path, j.dump(2) + "\n");
    }
    return same_outputs ? topo::cli::exit_ok : topo::cli::exit_failed;
  } catch (const std::exception& e) {
    std::cerr << "topo-bench-cosim: " << e.what() << "\n";
    return topo::cli::exit_failed;
  }
}
