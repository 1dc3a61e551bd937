// topo-filter: the Topo-trigger decision applied offline to recorded macrocell patterns (the
// paper's piggy-back analysis). Reads events, writes each one's verdict, and a summary.
// --bench N measures the decision rate on N generated in-memory events.
#include <boost/program_options.hpp>

#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "topo/cli.hpp"
#include "topo/event_file.hpp"
#include "topo/fast_decision.hpp"

namespace po = boost::program_options;
using namespace topo::chain;
namespace cli = topo::cli;
using cli::UsageError;

namespace {

const char* format_help =
    "Input format: one event per line, fields separated by blanks or tabs:\n"
    "  <id> <az> <MAGIC-I macrocells> <MAGIC-II macrocells>\n"
    "  id     any token without blanks\n"
    "  az     pointing Az in degrees (any real value, wrapped modulo 360); '-' = no valid\n"
    "         Az, which fails open (accept)\n"
    "  cells  a comma-separated list of macrocell ids 0-18 (0,1,2), a 19-bit hex mask with\n"
    "         0x prefix (0x00007 = cells 0, 1, 2), or '-' for none (fails open)\n"
    "Blank lines and lines starting with '#' are ignored; '#' after the fourth field starts a\n"
    "comment. Example:  ev17  123.4  0,1  0x00004\n\n"
    "Output: one line per event, '<id> <Az bin> <accept|veto>' (bin '-' without a valid Az),\n"
    "to stdout or --out FILE; the summary (events, accepted, vetoed, per bin, skipped lines)\n"
    "on stderr, or as JSON with --json FILE. A bad line stops the run with FILE:LINE and what\n"
    "is wrong (exit 1, no output written) unless --skip-bad: then every skipped line is\n"
    "counted and listed in the summary.\n";

struct Options {
  std::string input;
  std::string out_path, json_path, tables_dir;
  std::string mode = "az_tables";
  bool skip_bad = false;
  std::int64_t bench = 0;
  std::string seed_text = "1";
  std::uint64_t seed = 1;
};

// The generated text of --bench takes ~24 bytes per event, and the events as many again.
constexpr std::int64_t max_bench_events = 50'000'000;

void check_bench(Options& o, const po::variables_map& vm) {
  if (o.bench < 1 || o.bench > max_bench_events)
    throw UsageError("--bench must be 1 to " + std::to_string(max_bench_events) + " events");
  if (!o.input.empty()) throw UsageError("--bench takes no input file");
  for (const char* option : {"out", "json", "skip-bad"})
    if (vm.count(option) && !vm[option].defaulted())
      throw UsageError(std::string("--bench does not take --") + option);
  o.seed = cli::parse_seed(o.seed_text, "--seed");
}

void check_filter(const Options& o, const po::variables_map& vm) {
  if (o.input.empty()) throw UsageError("no input file given (use '-' for stdin)");
  if (!vm["seed"].defaulted()) throw UsageError("--seed is for --bench only");
  std::vector<std::pair<std::string, std::string>> outputs;
  if (vm.count("out")) outputs.emplace_back("--out", o.out_path);
  if (vm.count("json")) outputs.emplace_back("--json", o.json_path);
  cli::check_outputs(outputs);
}

Options parse(int argc, char** argv, bool& help) {
  Options o;
  po::options_description d(
      "topo-filter: apply the Topo-trigger selection to recorded events.\n\n"
      "Usage: topo-filter [options] FILE   (FILE '-' = stdin)\n"
      "       topo-filter --bench N\n\nOptions");
  d.add_options()("help,h", "show this help and the input format")
      ("mode", po::value(&o.mode)->default_value(o.mode), "az_tables, ring or bypass")
      ("out", po::value(&o.out_path), "write the decisions to FILE instead of stdout")
      ("json", po::value(&o.json_path), "write the summary as JSON to FILE (else stderr)")
      ("skip-bad", po::bool_switch(&o.skip_bad), "skip bad lines (counted and listed)")
      ("tables", po::value(&o.tables_dir), "table directory (default: the project's tables/)")
      ("bench", po::value(&o.bench), "benchmark: decisions per second on N generated "
                                     "in-memory events, time split into parsing and deciding")
      ("seed", po::value(&o.seed_text)->default_value(o.seed_text), "--bench: random seed");
  po::options_description hidden;
  hidden.add_options()("input", po::value(&o.input));
  po::options_description all;
  all.add(d).add(hidden);
  po::positional_options_description pos;
  pos.add("input", 1);
  po::variables_map vm;
  help = cli::store_or_usage_error(argc, argv, all, &pos, vm);
  if (help) {
    std::cout << d << "\n" << format_help;
    return o;
  }
  try {
    topo::parse_mode(o.mode);
  } catch (const std::invalid_argument&) {
    throw UsageError("--mode " + o.mode + ": expected az_tables, ring or bypass");
  }
  if (vm.count("bench")) check_bench(o, vm);
  else check_filter(o, vm);
  return o;
}

struct Counts {
  std::int64_t events = 0, accepted = 0, vetoed = 0;
  void add(bool accept) {
    ++events;
    (accept ? accepted : vetoed)++;
  }
};

std::string bin_label(const topo::Tables& t, double az) {
  const int b = t.az_bins.bin_of(az);
  return b < 0 ? "-" : t.az_bins.bins[static_cast<std::size_t>(b)].label();
}

nlohmann::json summary_json(const Options& o, const topo::Tables& t, const EventFile& f,
                            const Counts& total, const std::vector<Counts>& per_bin) {
  nlohmann::json bins = nlohmann::json::array();
  for (std::size_t b = 0; b < per_bin.size(); ++b) {
    const bool none = b == t.az_bins.bins.size();
    bins.push_back({{"bin", none ? nlohmann::json(nullptr) : nlohmann::json(b)},
                    {"az", none ? "-" : t.az_bins.bins[b].label()},
                    {"events", per_bin[b].events}, {"accepted", per_bin[b].accepted},
                    {"vetoed", per_bin[b].vetoed}});
  }
  nlohmann::json skipped = nlohmann::json::array();
  for (const SkippedLine& s : f.skipped) skipped.push_back({{"line", s.line}, {"reason", s.reason}});
  return {{"input", o.input}, {"mode", o.mode}, {"events", total.events},
          {"accepted", total.accepted}, {"vetoed", total.vetoed}, {"bins", bins},
          {"skipped_count", f.skipped.size()}, {"skipped", skipped}};
}

void print_summary(const nlohmann::json& j) {
  std::cerr << "topo-filter: " << j["events"] << " events (mode " << j["mode"].get<std::string>()
            << "): " << j["accepted"] << " accepted, " << j["vetoed"] << " vetoed\n"
            << "  Az bin    events  accepted  vetoed\n";
  for (const nlohmann::json& b : j["bins"]) {
    if (b["events"] == 0) continue;
    std::cerr << "  " << std::left << std::setw(10) << b["az"].get<std::string>() << std::right
              << std::setw(6) << b["events"].get<long long>() << std::setw(10)
              << b["accepted"].get<long long>() << std::setw(8) << b["vetoed"].get<long long>()
              << "\n";
  }
  if (j["skipped_count"] != 0) {
    std::cerr << "  skipped " << j["skipped_count"] << " bad line(s):\n";
    for (const nlohmann::json& s : j["skipped"])
      std::cerr << "    line " << s["line"] << ": " << s["reason"].get<std::string>() << "\n";
  }
}

// Progress on stderr at most every two seconds, for long files.
std::function<void(long)> progress_printer() {
  auto last = std::make_shared<std::chrono::steady_clock::time_point>(
      std::chrono::steady_clock::now());
  return [last](long line) {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::seconds(2)) return;
    *last = now;
    std::cerr << "topo-filter: " << line << " lines read\n";
  };
}

EventFile read_input(const Options& o) {
  if (o.input == "-") return read_events(std::cin, "<stdin>", o.skip_bad, progress_printer());
  std::ifstream in(o.input);
  if (!in) throw std::runtime_error(o.input + ": cannot open");
  return read_events(in, o.input, o.skip_bad, progress_printer());
}

int filter(const Options& o, const topo::Tables& tables) {
  const EventFile f = read_input(o);
  const FastDecider fast(tables);
  const topo::Mode mode = topo::parse_mode(o.mode);
  Counts total;
  std::vector<Counts> per_bin(tables.az_bins.bins.size() + 1);  // last: no valid Az
  std::ostringstream out;
  for (const RecordedEvent& e : f.events) {
    const bool accept = fast.accept(fast.table_of(mode, e.az_deg), e.m1, e.m2);
    const int b = tables.az_bins.bin_of(e.az_deg);
    total.add(accept);
    per_bin[b < 0 ? per_bin.size() - 1 : static_cast<std::size_t>(b)].add(accept);
    out << e.id << ' ' << bin_label(tables, e.az_deg) << ' ' << (accept ? "accept" : "veto")
        << '\n';
  }
  const nlohmann::json j = summary_json(o, tables, f, total, per_bin);
  if (o.out_path.empty()) std::cout << out.str();
  else cli::write_file_atomically(o.out_path, out.str());
  if (o.json_path.empty()) print_summary(j);
  else cli::write_file_atomically(o.json_path, j.dump(2) + "\n");
  return cli::exit_ok;
}

// ---------------------------------------------------------------------------------------------
// Benchmark

// Event lines like a recorded file: mostly one cell per telescope, some two, lists and masks.
std::string generate_lines(std::int64_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> az(-90, 320);
  std::uniform_int_distribution<int> cell(0, topo::n_macrocells - 1);
  std::string text;
  text.reserve(static_cast<std::size_t>(n) * 24);
  char buf[96];
  for (std::int64_t i = 0; i < n; ++i) {
    const int a = cell(rng), b = cell(rng), c = cell(rng);
    if (i % 4 == 3)
      std::snprintf(buf, sizeof buf, "%lld %.2f 0x%05x %d\n", static_cast<long long>(i), az(rng),
                    (1u << a) | (1u << c), b);
    else
      std::snprintf(buf, sizeof buf, "%lld %.2f %d %d\n", static_cast<long long>(i), az(rng), a, b);
    text += buf;
  }
  return text;
}

struct Compact {
  int table;
  Mask m1, m2;
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

int bench(const Options& o, const topo::Tables& tables) {
  const FastDecider fast(tables);
  const topo::Mode mode = topo::parse_mode(o.mode);
  const std::string text = generate_lines(o.bench, o.seed);
  std::vector<Compact> events;
  std::vector<double> azs;  // for the reference decide() only
  events.reserve(static_cast<std::size_t>(o.bench));
  azs.reserve(static_cast<std::size_t>(o.bench));
  auto t0 = std::chrono::steady_clock::now();
  std::string_view rest = text;
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    const std::optional<RecordedEvent> e = parse_event_line(rest.substr(0, nl));
    rest.remove_prefix(nl == std::string_view::npos ? rest.size() : nl + 1);
    if (!e) continue;
    events.push_back({fast.table_of(mode, e->az_deg), e->m1, e->m2});
    azs.push_back(e->az_deg);
  }
  const double parse_s = seconds_since(t0);

  // The decision itself, repeated so that the timing covers at least ~0.3 s.
  const int repeats = static_cast<int>(std::max<std::int64_t>(1, 300'000'000 / o.bench));
  std::int64_t accepted = 0;
  t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r)
    for (const Compact& e : events) accepted += fast.accept(e.table, e.m1, e.m2);
  const double decide_s = seconds_since(t0);
  const double decisions = static_cast<double>(events.size()) * repeats;

  // The reference decide() on (up to) the first million events: speed and agreement.
  const std::size_t n_ref = std::min<std::size_t>(events.size(), 1'000'000);
  std::int64_t disagree = 0;
  t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < n_ref; ++i) {
    const Compact& e = events[i];
    const bool ref = topo::decide(tables, pattern_of(e.m1), pattern_of(e.m2), azs[i], mode) ==
                     topo::Verdict::accept;
    disagree += ref != fast.accept(e.table, e.m1, e.m2);
  }
  const double ref_s = seconds_since(t0);

  std::cout << std::fixed << std::setprecision(1) << "topo-filter --bench: " << events.size()
            << " generated events (mode " << o.mode << "), one thread\n"
            << "  parsing    " << parse_s << " s  " << events.size() / parse_s / 1e6
            << " M events/s (text -> Az bin + masks)\n"
            << "  deciding   " << decide_s << " s for " << repeats << " pass(es)  "
            << decisions / decide_s / 1e6 << " M decisions/s (per-bin 19x19 bit table; target "
            << "100 M/s: " << (decisions / decide_s >= 100e6 ? "met" : "NOT met") << ")\n"
            << "  decide()   " << n_ref / ref_s / 1e6 << " M decisions/s (the reference, "
            << n_ref << " events; " << disagree << " disagreements)\n"
            << "  accepted   " << accepted / repeats << " of " << events.size() << "\n";
  return disagree == 0 ? cli::exit_ok : cli::exit_failed;
}

int run(const Options& o) {
  const topo::Tables tables = topo::load_tables(
      o.tables_dir.empty() ? topo::TableFiles::project_defaults()
                           : topo::TableFiles::in_dir(o.tables_dir));
  return o.bench > 0 ? bench(o, tables) : filter(o, tables);
}

}  // namespace

int main(int argc, char** argv) {
  return topo::cli::guarded_main("topo-filter", argc, argv, parse, run);
}
