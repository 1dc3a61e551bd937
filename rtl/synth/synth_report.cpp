// topo-synth-report: synthesizes the generated core with Yosys for four FPGA families, places
// and routes it on an iCE40 HX8K with nextpnr-ice40, adds the decision latency measured by the
// co-simulation, prints a table and writes the JSON report (synth-report.json) that CI reads.
//
//   topo-synth-report --rtl rtl/topo_veto_core_200mhz.v --top topo_veto_core_200mhz
//                     --work-dir DIR --json synth-report.json [--cosim-json F]
//                     [--targets xc7,ice40,ecp5,cyclone] [--target-mhz 200] [--require-clock]
//
// Exit codes: 0 report written and every enforced check passed; 1 a tool failed, the design
// does not fit the HX8K, the latency misses its goal, or (with --require-clock) the iCE40 misses
// the target clock; 2 usage error. The report is written whenever the tools ran, also when a
// check fails, and never half-written.
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "topo/cli.hpp"

namespace po = boost::program_options;
using nlohmann::json;

namespace {

// One FPGA family: how Yosys synthesizes for it and how its cells are counted. Cell types are
// matched by prefix.
struct Family {
  std::string key;                       // JSON key under "targets"
  std::string label;                     // human-readable family name
  std::string synth;                     // Yosys synthesis command (without -top)
  std::vector<std::string> luts;         // look-up-table cells
  std::vector<std::string> ffs;          // flip-flop cells
  std::vector<std::string> memories;     // block or distributed RAM cells
  std::vector<std::string> not_logic;    // cells that are not combinational logic (for ltp)
};

const std::vector<Family>& families() {
  static const std::vector<Family> all = {
      {"xc7", "Xilinx 7-series", "synth_xilinx -family xc7", {"LUT"}, {"FD"},
       {"RAMB", "RAM16", "RAM32", "RAM64", "RAM128", "RAM256"},
       {"IBUF", "OBUF", "BUFG"}},
      {"ice40", "Lattice iCE40", "synth_ice40", {"SB_LUT4"}, {"SB_DFF"}, {"SB_RAM"},
       {"SB_IO", "SB_GB"}},
      {"ecp5", "Lattice ECP5", "synth_ecp5", {"LUT4"}, {"TRELLIS_FF"},
       {"DP16KD", "PDPW16KD", "TRELLIS_DPR16X4"}, {"TRELLIS_IO"}},
      {"cyclone", "Intel Cyclone IV GX", "synth_intel -family cycloneiv",
       {"cycloneiv_lcell_comb"}, {"dffeas"}, {"cycloneiv_ram_block", "altsyncram"},
       {"cycloneiv_io"}},
  };
  return all;
}

struct Options {
  std::string rtl;
  std::string top;
  std::string work_dir;
  std::string json_out;
  std::string cosim_json;
  std::string targets = "xc7,ice40,ecp5,cyclone";
  std::string yosys = "yosys";
  std::string nextpnr = "nextpnr-ice40";
  std::string device = "hx8k";
  std::string package = "ct256";
  std::string pcf;
  double target_mhz = 200.0;
  double window_ns = -1.0;  // capture window, for the latency goal
  int goal_cycles = 3;      // latency goal: window + this many clock cycles
  bool require_clock = false;
  int seed = 1;
};

class ReportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw ReportError("cannot read " + path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f.flush()) {
      std::remove(tmp.c_str());
      throw ReportError("cannot write " + tmp);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw ReportError("cannot rename " + tmp + " to " + path);
  }
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool has_prefix(const std::string& s, const std::vector<std::string>& prefixes) {
  for (const auto& p : prefixes)
    if (s.compare(0, p.size(), p) == 0) return true;
  return false;
}

// The selection of combinational cells for ltp: every wire and every cell except flip-flops,
// memories and I/O buffers (a path ends at a register or a port).
std::string logic_selection(const Family& f) {
  std::string sel = "w:* t:*";
  for (const auto& group : {f.ffs, f.memories, f.not_logic})
    for (const auto& p : group) sel += " t:" + p + "* %d";
  return sel;
}

struct SynthResult {
  int exit_code = -1;
  std::string log;
};

std::string path_in(const Options& o, const std::string& name) { return o.work_dir + "/" + name; }

// Writes the Yosys script of one family and runs it; the result files are read afterwards.
SynthResult run_yosys(const Options& o, const Family& f) {
  std::ostringstream ys;
  ys << "# Generated by topo-synth-report: synthesis of " << o.top << " for " << f.label << "\n"
     << "read_verilog -defer " << o.rtl << "\n"
     << f.synth << " -top " << o.top << "\n"
     << "tee -q -o " << path_in(o, f.key + ".stat.json") << " stat -json\n"
     << "tee -q -o " << path_in(o, f.key + ".ltp.txt") << " ltp -noff " << logic_selection(f)
     << "\n";
  if (f.key == "ice40") ys << "write_json " << path_in(o, "ice40.json") << "\n";
  const std::string script = path_in(o, f.key + ".ys");
  write_file_atomic(script, ys.str());
  SynthResult r;
  r.log = path_in(o, f.key + ".yosys.log");
  const std::string cmd = shell_quote(o.yosys) + " -q -s " + shell_quote(script) + " > " +
                          shell_quote(r.log) + " 2>&1";
  r.exit_code = std::system(cmd.c_str());
  return r;
}

json count_cells(const Options& o, const Family& f) {
  const json stat = json::parse(read_file(path_in(o, f.key + ".stat.json")));
  const json& design = stat.at("design");
  const json by_type = design.value("num_cells_by_type", json::object());
  long luts = 0, ffs = 0, mems = 0;
  for (const auto& [type, n] : by_type.items()) {
    const long count = n.get<long>();
    if (has_prefix(type, f.luts)) luts += count;
    if (has_prefix(type, f.ffs)) ffs += count;
    if (has_prefix(type, f.memories)) mems += count;
  }
  // Memories Yosys left unmapped count too (none is expected).
  mems += design.value("num_memories", 0L);

  const std::string ltp = read_file(path_in(o, f.key + ".ltp.txt"));
  if (ltp.find("Detected loop") != std::string::npos)
    throw ReportError(f.key + ": ltp found a combinational loop (a flip-flop type missing from "
                      "the family's list?); see " + path_in(o, f.key + ".ltp.txt"));
  std::smatch m;
  static const std::regex length_re(R"(Longest topological path in \S+ \(length=(-?\d+)\))");
  if (!std::regex_search(ltp, m, length_re) || std::stol(m[1]) < 0)
    throw ReportError(f.key + ": no logic depth in " + path_in(o, f.key + ".ltp.txt"));

  json t;
  t["family"] = f.label;
  t["synth_command"] = f.synth;
  t["luts"] = luts;
  t["ffs"] = ffs;
  t["memories"] = mems;
  t["logic_depth"] = std::stol(m[1]);
  t["cells_by_type"] = by_type;
  return t;
}

// Places and routes the iCE40 netlist; adds fmax, margin and utilisation to the target.
void run_nextpnr(const Options& o, json& t) {
  const std::string report = path_in(o, "ice40.nextpnr.json");
  const std::string log = path_in(o, "ice40.nextpnr.log");
  std::remove(report.c_str());
  std::ostringstream cmd;
  cmd << shell_quote(o.nextpnr) << " --" << o.device << " --package " << o.package << " --json "
      << shell_quote(path_in(o, "ice40.json")) << " --freq " << o.target_mhz
      << " --timing-allow-fail --seed " << o.seed << " --asc "
      << shell_quote(path_in(o, "ice40.asc")) << " --report " << shell_quote(report);
  if (o.pcf.empty())
    cmd << " --pcf-allow-unconstrained";
  else
    cmd << " --pcf " << shell_quote(o.pcf);
  cmd << " > " << shell_quote(log) << " 2>&1";
  const int rc = std::system(cmd.str().c_str());
  t["device"] = "iCE40 " + o.device + " " + o.package;
  t["pnr_log"] = log;
  std::ifstream probe(report);
  if (rc != 0 || !probe) {
    // nextpnr fails when the design does not fit or cannot be placed/routed.
    t["fits"] = false;
    t["fmax_mhz"] = nullptr;
    std::cerr << "topo-synth-report: nextpnr-ice40 failed (exit " << rc << "); see " << log
              << "\n";
    return;
  }
  const json r = json::parse(read_file(report));
  bool fits = true;
  json util = json::object();
  for (const auto& [res, u] : r.at("utilization").items()) {
    const long used = u.at("used").get<long>();
    const long avail = u.at("available").get<long>();
    if (used > avail) fits = false;
    if (used > 0) util[res] = {{"used", used}, {"available", avail}};
  }
  double fmax = -1.0;
  std::string clock;
  for (const auto& [name, c] : r.at("fmax").items()) {
    if (name.find("clk_i") == std::string::npos) continue;
    const double achieved = c.at("achieved").get<double>();
    if (fmax < 0 || achieved < fmax) {
      fmax = achieved;
      clock = name;
    }
  }
  if (fmax < 0) throw ReportError("nextpnr report " + report + " has no fmax for clk_i");
  t["fits"] = fits;
  t["utilization"] = util;
  t["clock_net"] = clock;
  t["fmax_mhz"] = std::round(fmax * 100.0) / 100.0;
  t["target_mhz"] = o.target_mhz;
  t["margin_mhz"] = std::round((fmax - o.target_mhz) * 100.0) / 100.0;
  t["margin_percent"] = std::round((fmax / o.target_mhz - 1.0) * 1000.0) / 10.0;
  t["meets_target"] = fmax >= o.target_mhz;
}

json latency_from_cosim(const Options& o) {
  const json c = json::parse(read_file(o.cosim_json));
  json l;
  l["source"] = o.cosim_json;
  l["clock_mhz"] = c.at("clock_mhz");
  l["scenario"] = c.value("scenario", "");
  l["latency_ns_min"] = c.at("latency_ns_min");
  l["latency_ns_max"] = c.at("latency_ns_max");
  if (c.at("latency_ns_max").is_null())
    throw ReportError("co-simulation " + o.cosim_json + " decided no pair: no latency");
  if (o.window_ns < 0) throw ReportError("--window-ns is required with --cosim-json");
  const double period_ns = 1000.0 / c.at("clock_mhz").get<double>();
  const double goal = o.window_ns + o.goal_cycles * period_ns;
  l["goal_ns"] = goal;
  l["goal"] = std::to_string(static_cast<int>(o.window_ns)) + " ns window + " +
              std::to_string(o.goal_cycles) + " clock cycles";
  l["meets_goal"] = c.at("latency_ns_max").get<double>() <= goal + 1e-9;
  return l;
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

void print_table(const Options& o, const json& report) {
  std::cout << "topo-synth-report: " << o.top << " (" << o.rtl << ")\n\n";
  std::cout << "  " << std::left << std::setw(10) << "target" << std::setw(22) << "family"
            << std::right << std::setw(7) << "LUTs" << std::setw(7) << "FFs" << std::setw(6)
            << "mem" << std::setw(7) << "depth" << std::setw(12) << "fmax MHz" << "\n";
  for (const auto& [key, t] : report.at("targets").items()) {
    std::string fmax = "-";
    if (t.contains("fmax_mhz") && t.at("fmax_mhz").is_number())
      fmax = fixed(t.at("fmax_mhz").get<double>(), 1);
    std::cout << "  " << std::left << std::setw(10) << key << std::setw(22)
              << t.at("family").get<std::string>() << std::right << std::setw(7)
              << t.at("luts").get<long>() << std::setw(7) << t.at("ffs").get<long>()
              << std::setw(6) << t.at("memories").get<long>() << std::setw(7)
              << t.at("logic_depth").get<long>() << std::setw(12) << fmax << "\n";
  }
  std::cout << "\n  depth: cells on the longest combinational path between registers and ports"
               " (Yosys ltp)\n";
  if (report.at("targets").contains("ice40")) {
    const json& t = report.at("targets").at("ice40");
    if (!t.value("fits", false)) {
      std::cout << "  iCE40 " << o.device << ": does NOT fit or failed to place and route\n";
    } else {
      std::cout << "  iCE40 " << o.device << " " << o.package << " (nextpnr-ice40): fmax "
                << fixed(t.at("fmax_mhz").get<double>(), 2) << " MHz, target "
                << fixed(o.target_mhz, 0) << " MHz, margin "
                << fixed(t.at("margin_mhz").get<double>(), 2) << " MHz ("
                << fixed(t.at("margin_percent").get<double>(), 1) << "%): "
                << (t.at("meets_target").get<bool>() ? "met" : "NOT met") << "\n";
      std::cout << "  iCE40 utilisation:";
      for (const auto& [res, u] : t.at("utilization").items())
        std::cout << " " << res << " " << u.at("used") << "/" << u.at("available");
      std::cout << "\n";
    }
  }
  if (report.contains("decision_latency")) {
    const json& l = report.at("decision_latency");
    std::cout << "  decision latency (co-simulation, " << l.at("clock_mhz") << " MHz): "
              << fixed(l.at("latency_ns_min").get<double>(), 1) << " .. "
              << fixed(l.at("latency_ns_max").get<double>(), 1)
              << " ns after the later L1 edge; goal " << fixed(l.at("goal_ns").get<double>(), 1)
              << " ns (" << l.at("goal").get<std::string>() << "): "
              << (l.at("meets_goal").get<bool>() ? "met" : "NOT met") << "\n";
  }
}

std::vector<const Family*> selected_families(const std::string& list) {
  std::vector<const Family*> out;
  std::stringstream s(list);
  std::string key;
  while (std::getline(s, key, ',')) {
    const Family* found = nullptr;
    for (const auto& f : families())
      if (f.key == key) found = &f;
    if (!found) throw po::error("unknown target '" + key + "' (xc7, ice40, ecp5, cyclone)");
    out.push_back(found);
  }
  if (out.empty()) throw po::error("--targets is empty");
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  po::options_description opts("topo-synth-report: synthesis, place-and-route and latency report");
  opts.add_options()("help,h", "show this help")(
      "rtl", po::value(&o.rtl)->required(), "Verilog file of the core")(
      "top", po::value(&o.top)->required(), "top module")(
      "work-dir", po::value(&o.work_dir)->required(), "folder for scripts, netlists and logs")(
      "json", po::value(&o.json_out)->required(), "report to write (synth-report.json)")(
      "cosim-json", po::value(&o.cosim_json), "topo-cosim --json output, for the latency")(
      "window-ns", po::value(&o.window_ns), "capture window in ns (latency goal)")(
      "goal-cycles", po::value(&o.goal_cycles)->default_value(3),
      "latency goal: window + this many clock cycles")(
      "targets", po::value(&o.targets)->default_value(o.targets), "comma-separated targets")(
      "target-mhz", po::value(&o.target_mhz)->default_value(200.0), "target clock for clk_i")(
      "require-clock", po::bool_switch(&o.require_clock),
      "fail (exit 1) when the iCE40 misses the target clock")(
      "yosys", po::value(&o.yosys)->default_value(o.yosys), "Yosys executable")(
      "nextpnr", po::value(&o.nextpnr)->default_value(o.nextpnr), "nextpnr-ice40 executable")(
      "device", po::value(&o.device)->default_value(o.device), "iCE40 device (nextpnr flag)")(
      "package", po::value(&o.package)->default_value(o.package), "iCE40 package")(
      "pcf", po::value(&o.pcf), "pin constraints (default: unconstrained pins)")(
      "seed", po::value(&o.seed)->default_value(1), "nextpnr placement seed");
  std::vector<const Family*> targets;
  try {
    po::variables_map vm;
    topo::cli::store_options(argc, argv, opts, vm);  // a stray word is an error
    if (vm.count("help")) {
      std::cout << opts << "\n";
      return 0;
    }
    po::notify(vm);
    targets = selected_families(o.targets);
    if (o.target_mhz <= 0) throw po::error("--target-mhz must be positive");
  } catch (const po::error& e) {
    std::cerr << "topo-synth-report: " << e.what() << "\n" << opts << "\n";
    return 2;
  }

  try {
    if (!std::ifstream(o.rtl)) throw ReportError("cannot read the RTL " + o.rtl);
    // Every family in parallel: each Yosys run is single-threaded.
    std::vector<SynthResult> results(targets.size());
    std::vector<std::thread> threads;
    std::cout << "topo-synth-report: synthesizing for " << o.targets << " in parallel ("
              << o.work_dir << ")" << std::endl;
    for (std::size_t i = 0; i < targets.size(); ++i)
      threads.emplace_back([&, i] { results[i] = run_yosys(o, *targets[i]); });
    for (auto& t : threads) t.join();

    json report;
    report["generator"] = "topo-synth-report (rtl/synth/synth_report.cpp)";
    report["rtl"] = o.rtl;
    report["top"] = o.top;
    report["target_clock_mhz"] = o.target_mhz;
    report["targets"] = json::object();
    bool ok = true;
    for (std::size_t i = 0; i < targets.size(); ++i) {
      if (results[i].exit_code != 0)
        throw ReportError("Yosys failed for " + targets[i]->key + "; see " + results[i].log);
      report["targets"][targets[i]->key] = count_cells(o, *targets[i]);
      report["targets"][targets[i]->key]["yosys_log"] = results[i].log;
    }
    json checks = json::object();
    if (report["targets"].contains("ice40")) {
      std::cout << "topo-synth-report: place and route on iCE40 " << o.device << std::endl;
      run_nextpnr(o, report["targets"]["ice40"]);
      const json& t = report["targets"]["ice40"];
      checks["fits_ice40"] = t.at("fits");
      if (!t.at("fits").get<bool>()) ok = false;
      if (t.contains("meets_target")) {
        checks["meets_target_clock"] = t.at("meets_target");
        checks["target_clock_enforced"] = o.require_clock;
        if (o.require_clock && !t.at("meets_target").get<bool>()) ok = false;
      }
    }
    if (!o.cosim_json.empty()) {
      report["decision_latency"] = latency_from_cosim(o);
      checks["latency_meets_goal"] = report["decision_latency"].at("meets_goal");
      if (!report["decision_latency"].at("meets_goal").get<bool>()) ok = false;
    }
    report["checks"] = checks;
    report["pass"] = ok;
    write_file_atomic(o.json_out, report.dump(2) + "\n");
    print_table(o, report);
    std::cout << "  report: " << o.json_out << "\n  result: " << (ok ? "PASS" : "FAIL");
    if (report["targets"].contains("ice40") && !o.require_clock &&
        report["targets"]["ice40"].contains("meets_target") &&
        !report["targets"]["ice40"]["meets_target"].get<bool>())
      std::cout << " (the target clock is reported, not enforced: --require-clock enforces it)";
    std::cout << "\n";
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "topo-synth-report: " << e.what() << "\n";
    return 1;
  }
}
