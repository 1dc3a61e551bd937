// topo-sim: the trigger-chain Monte Carlo of both MAGIC telescopes (topo_chain): accidental L1
// rates in, stereo accidental rate before and after the Topo veto out, per Az bin and averaged,
// with statistical errors. Optional sweep and per-bin SVGs, JSON summary, benchmark.
#include <boost/program_options.hpp>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "topo/cli.hpp"
#include "topo/chain.hpp"
#include "topo/chain_plots.hpp"

namespace po = boost::program_options;
using namespace topo::chain;
namespace cli = topo::cli;
using cli::UsageError;

namespace {

struct Options {
  ChainConfig chain;
  std::optional<double> az_deg;
  std::string gamma_model = "table";
  std::string tables_dir;
  std::string json_path, svg_path, svg_bins_path;
  std::string seed_text = "1";
  int sweep_points = 8;
  double sweep_duration_s = 0.5;
  bool compare_nominal = false;
  bool bench = false;
  bool quiet = false;
};

std::string fixed(double v, int precision) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << v;
  return s.str();
}

po::options_description describe(Options& o, double& az) {
  po::options_description d(
      "topo-sim: trigger-chain Monte Carlo of the two MAGIC telescopes. Accidental L1s\n"
      "(Poisson, uniform macrocell, 0.4% on two neighbouring cells), 100 ns L1 busy, the L3\n"
      "coincidence (180 ns window) and the Topo veto in both modes, in every Az bin.\n"
      "Gamma-like showers are a TOY (both telescopes within 5 ns, MAGIC-II on a cell chosen\n"
      "by --gamma-model), not the MAGIC Monte Carlo.\n\n"
      "Usage: topo-sim [options]\n  e.g. topo-sim --l1-rate-m1 78e3 --l1-rate-m2 125e3 "
      "--duration 60\n\nOptions");
  ChainConfig& c = o.chain;
  d.add_options()("help,h", "show this help")
      ("l1-rate-m1", po::value(&c.l1_rate_m1_hz)->default_value(c.l1_rate_m1_hz),
       "MAGIC-I accidental L1 rate before the busy, Hz")
      ("l1-rate-m2", po::value(&c.l1_rate_m2_hz)->default_value(c.l1_rate_m2_hz),
       "MAGIC-II accidental L1 rate before the busy, Hz")
      ("duration", po::value(&c.duration_s)->default_value(c.duration_s),
       "simulated observation time, s")
      ("gamma-rate", po::value(&c.gamma_rate_hz)->default_value(c.gamma_rate_hz),
       "toy gamma-like shower rate, Hz (0: none)")
      ("gamma-model", po::value(&o.gamma_model)->default_value(o.gamma_model),
       "how a shower's MAGIC-II cell is chosen: 'table' (from MAGIC-I's row of the bin's Az "
       "table, --gamma-off-table of them from the unselected same/neighbour cells) or 'ring' "
       "(same cell with probability --gamma-same, else a neighbour)")
      ("gamma-same", po::value(&c.gamma.same_fraction)
                         ->default_value(c.gamma.same_fraction, fixed(c.gamma.same_fraction, 2)),
       "ring model: fraction of showers on the same cell")
      ("gamma-off-table",
       po::value(&c.gamma.off_table_fraction)
           ->default_value(c.gamma.off_table_fraction, fixed(c.gamma.off_table_fraction, 2)),
       "table model: fraction of showers off the Az table")
      ("seed", po::value(&o.seed_text)->default_value(o.seed_text), "random seed (0 to 2^64 - 1)")
      ("az", po::value(&az), "simulate only the Az bin of this pointing (degrees); default: "
                             "all bins")
      ("tables", po::value(&o.tables_dir), "table directory (default: the project's tables/)")
      ("json", po::value(&o.json_path), "write the summary as JSON to FILE")
      ("svg", po::value(&o.svg_path), "write a sweep of the stereo rate against the L1 rates "
                                      "(before/after the veto) as SVG to FILE")
      ("svg-bins", po::value(&o.svg_bins_path), "write the rejection per Az bin as SVG to FILE")
      ("sweep-points", po::value(&o.sweep_points)->default_value(o.sweep_points),
       "--svg: number of L1 rate points (20 kHz to 2.5x the given MAGIC-I rate)")
      ("sweep-duration", po::value(&o.sweep_duration_s)->default_value(o.sweep_duration_s),
       "--svg: simulated time per sweep point, s")
      ("compare-nominal", po::bool_switch(&o.compare_nominal),
       "also simulate the paper's nominal-threshold L1 rates (25 / 39 kHz) and compare the "
       "rate after the veto here with the nominal rate without it")
      ("bench", po::bool_switch(&o.bench),
       "benchmark: simulated time per wall second at the given rates, veto in all bins and "
       "both modes (target 1000x real time); --duration defaults to 60 s here")
      ("quiet,q", po::bool_switch(&o.quiet), "no progress output");
  return d;
}

void check(bool ok, const std::string& message) {
  if (!ok) throw UsageError(message);
}

// Far above any trigger rate (the busy alone caps the issued L1s at 10 MHz); the showers are
// all generated, so their rate also bounds the run's time and memory.
constexpr double max_l1_rate_hz = 1e9;
constexpr double max_gamma_rate_hz = 1e7;

void check_values(const Options& o) {
  using cli::check_range;
  const ChainConfig& c = o.chain;
  check_range(c.l1_rate_m1_hz, 0, max_l1_rate_hz, "--l1-rate-m1 must be a rate from 0 to 1e9 Hz");
  check_range(c.l1_rate_m2_hz, 0, max_l1_rate_hz, "--l1-rate-m2 must be a rate from 0 to 1e9 Hz");
  check(std::isfinite(c.duration_s) && c.duration_s > 0 && c.duration_s < 9000,
        "--duration must be between 0 and 9000 s");
  check_range(c.gamma_rate_hz, 0, max_gamma_rate_hz, "--gamma-rate must be a rate from 0 to 1e7 Hz");
  check_range(c.gamma.same_fraction, 0, 1, "--gamma-same must be in [0, 1]");
  check_range(c.gamma.off_table_fraction, 0, 1, "--gamma-off-table must be in [0, 1]");
  check(o.sweep_points >= 2 && o.sweep_points <= 100, "--sweep-points must be 2 to 100");
  check(o.sweep_duration_s > 0 && o.sweep_duration_s < 9000,
        "--sweep-duration must be between 0 and 9000 s");
}

// The output files, checked before the run (a bad path would otherwise fail after it).
void check_outputs(const Options& o, const po::variables_map& vm) {
  std::vector<std::pair<std::string, std::string>> outputs;
  const std::pair<const char*, const std::string*> files[] = {
      {"json", &o.json_path}, {"svg", &o.svg_path}, {"svg-bins", &o.svg_bins_path}};
  for (const auto& [name, path] : files)
    if (vm.count(name)) outputs.emplace_back(std::string("--") + name, *path);
  if (o.bench && !outputs.empty())
    throw UsageError("--bench writes no files: drop " + outputs.front().first);
  if (o.bench && o.compare_nominal) throw UsageError("--bench does not take --compare-nominal");
  cli::check_outputs(outputs);
}

Options parse(int argc, char** argv, bool& help) {
  Options o;
  double az = 0;
  po::options_description d = describe(o, az);
  po::variables_map vm;
  try {
    // No positional options: a stray word is an error, not ignored.
    po::store(po::command_line_parser(argc, argv).options(d)
                  .positional(po::positional_options_description()).run(),
              vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(e.what());
  }
  help = vm.count("help") > 0;
  if (help) {
    std::cout << d;
    return o;
  }
  // A benchmark of a default 1 s run would time a few milliseconds, mostly noise.
  if (o.bench && vm["duration"].defaulted()) o.chain.duration_s = 60;
  o.chain.seed = cli::parse_seed(o.seed_text, "--seed");
  check_values(o);
  check_outputs(o, vm);
  try {
    o.chain.gamma.kind = parse_gamma_kind(o.gamma_model);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--gamma-model: ") + e.what());
  }
  if (vm.count("az")) {
    check(std::isfinite(az), "--az must be a finite number of degrees");
    o.az_deg = az;
  }
  return o;
}

std::string pm(const Estimate& e, double scale, int precision, const char* unit) {
  return fixed(e.value * scale, precision) + " ± " + fixed(e.error * scale, precision) + unit;
}

// Progress on stderr at most every two seconds of wall time.
std::function<void(double, double)> progress_printer(const std::string& what) {
  auto last = std::make_shared<std::chrono::steady_clock::time_point>(
      std::chrono::steady_clock::now());
  return [what, last](double done, double total) {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::seconds(2)) return;
    *last = now;
    std::cerr << "topo-sim: " << what << " " << fixed(done, 1) << " / " << fixed(total, 1)
              << " s simulated (" << fixed(100 * done / total, 0) << "%)\n";
  };
}

void print_result(const ChainResult& r) {
  const ChainConfig& c = r.config;
  std::cout << "topo-sim: " << c.duration_s << " s simulated, seed " << c.seed << ", "
            << r.bins.size() << " Az bin(s)\n";
  auto row = [](const std::string& label, const std::string& value) {
    std::cout << "  " << std::left << std::setw(24) << label << value << "\n";
  };
  row("L1 rate MAGIC-I", pm(r.l1_rate(topo::TelescopeId::m1), 1e-3, 2, " kHz") + "  (input " +
                             fixed(c.l1_rate_m1_hz / 1e3, 2) + " kHz before the busy)");
  row("L1 rate MAGIC-II", pm(r.l1_rate(topo::TelescopeId::m2), 1e-3, 2, " kHz") + "  (input " +
                              fixed(c.l1_rate_m2_hz / 1e3, 2) + " kHz)");
  row("stereo accidental rate", pm(r.stereo_rate(), 1e-3, 3, " kHz") + "  (R1 R2 W: " +
                                    pm(r.stereo_rate_formula(), 1e-3, 3, " kHz") + ", " +
                                    std::to_string(r.accidental_pairs) + " pairs)");
  if (c.gamma_rate_hz > 0)
    row("toy gamma-like showers", std::to_string(r.showers) + " generated, " +
                                      std::to_string(r.gamma_pairs) + " paired (model " +
                                      gamma_kind_name(c.gamma.kind) +
                                      "; a toy, not the MAGIC Monte Carlo)");
  std::cout << "\n  mode       rate after veto       rejection           predicted  "
               "gamma-like eff.\n";
  for (topo::Mode m : {topo::Mode::az_tables, topo::Mode::ring}) {
    const Estimate g = r.gamma_efficiency(m);
    std::cout << "  " << std::left << std::setw(11) << topo::mode_name(m) << std::setw(22)
              << pm(r.rate_after_veto(m), 1, 1, " Hz") << std::setw(20)
              << pm(r.rejection(m), 100, 2, " %") << std::setw(11)
              << (fixed(100 * r.predicted_rejection(m), 2) + " %")
              << (std::isnan(g.value) ? std::string("-") : pm(g, 100, 2, " %")) << "\n";
  }
  std::cout << "  (Az tables: mean over the bins; predicted: exact for the simulated pattern "
               "mix)\n\n  bin  Az        N    rejection (Az tables)  predicted  (361-N)/361  "
               "gamma-like eff.\n";
  for (std::size_t i = 0; i < r.bins.size(); ++i) {
    const BinResult& b = r.bins[i];
    const int k = static_cast<int>(i);
    const Estimate g = r.gamma_efficiency(topo::Mode::az_tables, k);
    std::cout << "  " << std::left << std::setw(5) << b.bin << std::setw(10) << b.label
              << std::setw(5) << b.combinations << std::setw(23)
              << pm(r.rejection(topo::Mode::az_tables, k), 100, 2, " %") << std::setw(11)
              << (fixed(100 * b.predicted_rejection_az, 2) + " %") << std::setw(13)
              << (fixed(100 * (361.0 - b.combinations) / 361.0, 2) + " %")
              << (std::isnan(g.value) ? std::string("-") : pm(g, 100, 2, " %")) << "\n";
  }
}

ChainConfig base_config(const Options& o, const topo::Tables& tables) {
  ChainConfig c = o.chain;
  if (o.az_deg) c.bins = {tables.az_bins.bin_of(*o.az_deg)};
  if (!o.quiet) c.progress = progress_printer("run");
  return c;
}

// The paper's argument: at reduced thresholds with the veto vs nominal without it.
nlohmann::json compare_nominal(const Options& o, const topo::Tables& tables,
                               const ChainResult& reduced) {
  ChainConfig c = base_config(o, tables);
  c.l1_rate_m1_hz = PaperRates::nominal_m1_hz;
  c.l1_rate_m2_hz = PaperRates::nominal_m2_hz;
  c.gamma_rate_hz = 0;
  c.seed = o.chain.seed + 1;  // an independent sample
  const ChainResult nominal = run_chain(tables, c);
  const Estimate nom = nominal.stereo_rate();
  nlohmann::json j = {{"nominal_l1_rate_m1_hz", c.l1_rate_m1_hz},
                      {"nominal_l1_rate_m2_hz", c.l1_rate_m2_hz},
                      {"nominal_stereo_rate_hz", nom.value},
                      {"nominal_stereo_rate_err_hz", nom.error}};
  std::cout << "\n  compared with the nominal thresholds (L1 " << c.l1_rate_m1_hz / 1e3 << " / "
            << c.l1_rate_m2_hz / 1e3 << " kHz), no veto: " << pm(nom, 1, 1, " Hz") << "\n";
  for (topo::Mode m : {topo::Mode::az_tables, topo::Mode::ring}) {
    const Estimate after = reduced.rate_after_veto(m);
    const Estimate q = ratio(after, nom);
    std::cout << "    these rates, " << std::left << std::setw(10) << topo::mode_name(m)
              << "veto: " << pm(after, 1, 1, " Hz") << " = " << pm(q, 1, 2, "") << " x nominal\n";
    j[topo::mode_name(m)] = {{"rate_after_veto_hz", after.value},
                             {"ratio_to_nominal", q.value}, {"ratio_to_nominal_err", q.error}};
  }
  return j;
}

std::vector<SweepPoint> sweep(const Options& o, const topo::Tables& tables) {
  std::vector<SweepPoint> points;
  const double ratio_m2 = o.chain.l1_rate_m1_hz > 0 ? o.chain.l1_rate_m2_hz / o.chain.l1_rate_m1_hz
                                                    : 1.0;
  const double lo = 20e3, hi = std::max(2.5 * o.chain.l1_rate_m1_hz, 2 * lo);
  for (int i = 0; i < o.sweep_points; ++i) {
    ChainConfig c = base_config(o, tables);
    c.l1_rate_m1_hz = lo * std::pow(hi / lo, i / double(o.sweep_points - 1));
    c.l1_rate_m2_hz = c.l1_rate_m1_hz * ratio_m2;
    c.duration_s = o.sweep_duration_s;
    c.gamma_rate_hz = 0;
    c.seed = o.chain.seed + 100 + static_cast<std::uint64_t>(i);
    if (!o.quiet) c.progress = progress_printer("sweep point " + std::to_string(i + 1));
    points.push_back(sweep_point(run_chain(tables, c)));
  }
  return points;
}

int bench(const Options& o, const topo::Tables& tables) {
  ChainConfig c = base_config(o, tables);
  c.progress = nullptr;  // measured without output
  const ChainResult r = run_chain(tables, c);
  const double speed = c.duration_s / r.wall_seconds;
  const double l1_per_s = static_cast<double>(r.l1_m1 + r.l1_m2) / r.wall_seconds;
  std::cout << "topo-sim --bench: " << c.duration_s << " s simulated at L1 "
            << c.l1_rate_m1_hz / 1e3 << " / " << c.l1_rate_m2_hz / 1e3 << " kHz, "
            << r.bins.size() << " bin(s) x 2 modes, one thread\n"
            << "  wall time            " << fixed(r.wall_seconds, 3) << " s\n"
            << "  L1 triggers          " << r.l1_m1 + r.l1_m2 << " (" << fixed(l1_per_s / 1e6, 1)
            << " M/s)\n  pairs decided        " << r.accidental_pairs + r.gamma_pairs << "\n"
            << "  simulated/wall time  " << fixed(speed, 0) << "x real time (target 1000x: "
            << (speed >= 1000 ? "met" : "NOT met") << ")\n";
  return cli::exit_ok;
}

int run(const Options& o) {
  const topo::Tables tables = topo::load_tables(
      o.tables_dir.empty() ? topo::TableFiles::project_defaults()
                           : topo::TableFiles::in_dir(o.tables_dir));
  if (o.bench) return bench(o, tables);
  const ChainResult r = run_chain(tables, base_config(o, tables));
  print_result(r);
  nlohmann::json j = r.to_json();
  if (o.compare_nominal) j["comparison_with_nominal"] = compare_nominal(o, tables, r);
  if (!o.svg_bins_path.empty()) cli::write_file_atomically(o.svg_bins_path, bins_svg(r));
  if (!o.svg_path.empty()) cli::write_file_atomically(o.svg_path, sweep_svg(sweep(o, tables)));
  if (!o.json_path.empty()) cli::write_file_atomically(o.json_path, j.dump(2) + "\n");
  return cli::exit_ok;
}

}  // namespace

int main(int argc, char** argv) {
  return topo::cli::guarded_main("topo-sim", argc, argv, parse, run);
}
