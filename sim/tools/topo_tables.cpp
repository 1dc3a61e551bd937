// topo-tables: validate, summarise, list and draw the Topo-trigger selection tables.
//
// Exit status: 0 success, 1 bad table data (or a file that cannot be written), 2 usage error.
// Every error is one line on stderr.
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "topo/camera_view.hpp"
#include "topo/cli.hpp"
#include "topo/decision.hpp"
#include "topo/tables.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

constexpr const char* program = "topo-tables";

// A mistake on the command line (exit status 2), as opposed to bad table data (1).
using topo::cli::UsageError;

// Options every subcommand accepts.
struct CommonOptions {
  std::string tables_dir;
  bool help = false;
};

po::options_description common_options_description(CommonOptions& common) {
  po::options_description options("Common options");
  options.add_options()
      ("help,h", po::bool_switch(&common.help), "show this help")
      ("tables", po::value<std::string>(&common.tables_dir)->value_name("DIR"),
       "directory holding geometry.txt, az_bins.txt and selection.txt "
       "(default: the project's tables/)");
  return options;
}

std::string tables_dir_or_default(const std::string& dir) {
  if (!dir.empty()) return dir;
  return fs::path(topo::TableFiles::project_defaults().geometry).parent_path().string();
}

topo::Tables load_dir(const std::string& dir) {
  return topo::load_tables(topo::TableFiles::in_dir(tables_dir_or_default(dir)));
}

// Parses the arguments into the variables bound to the options. A --help given before the
// command name stays in force (the command's own --help switch would otherwise reset it).
po::variables_map parse_command(const std::vector<std::string>& args,
                                const po::options_description& options, CommonOptions& common,
                                const po::positional_options_description& positional = {}) {
  const bool help_before = common.help;
  po::variables_map values;
  po::store(po::command_line_parser(args).options(options).positional(positional).run(), values);
  po::notify(values);
  common.help = common.help || help_before;
  return values;
}

double rejection(int combinations) { return topo::accidental_rejection(combinations); }

// ---------------------------------------------------------------------------------------------
// check

const char* check_help =
    "Usage: topo-tables check [DIR...] [--geometry FILE] [--az-bins FILE] [--selection FILE]\n"
    "\n"
    "Validate table sets. Each DIR is one table set laid out like tables/ (geometry.txt,\n"
    "az_bins.txt, selection.txt); several DIRs are checked one after another. Without DIR the\n"
    "set of --tables (default: the project's tables) is checked. --geometry, --az-bins and\n"
    "--selection replace that one file of every set checked, so single files can be checked\n"
    "against the project's other two. Prints 'OK: ...' and each warning ('warning: ...');\n"
    "exit 0 even with warnings, 1 at the first error (file:line: message on stderr).\n";

std::string describe(const topo::TableFiles& files, const std::string& dir, bool replaced) {
  if (!replaced) return dir;
  return files.geometry + ", " + files.az_bins + ", " + files.selection;
}

void report_ok(const std::string& where, const topo::Tables& tables) {
  int total = 0;
  for (const auto& table : tables.az_tables) total += table.combinations();
  std::cout << "OK: " << where << ": " << topo::n_macrocells << " macrocells, "
            << tables.az_bins.bins.size() << " Az bins, " << total
            << " selected combinations, " << tables.warnings.size()
            << (tables.warnings.size() == 1 ? " warning" : " warnings") << "\n";
  for (const auto& warning : tables.warnings) std::cout << "warning: " << warning << "\n";
}

int run_check(const std::vector<std::string>& args, CommonOptions common) {
  std::vector<std::string> dirs;
  std::string geometry, az_bins, selection;
  po::options_description visible("check options");
  visible.add(common_options_description(common));
  visible.add_options()
      ("geometry", po::value<std::string>(&geometry)->value_name("FILE"), "geometry file to use")
      ("az-bins", po::value<std::string>(&az_bins)->value_name("FILE"), "Az bins file to use")
      ("selection", po::value<std::string>(&selection)->value_name("FILE"),
       "selection file to use");
  po::options_description options;
  options.add(visible).add_options()(
      "dir", po::value<std::vector<std::string>>(&dirs), "table set directory");
  po::positional_options_description positional;
  positional.add("dir", -1);
  parse_command(args, options, common, positional);
  if (common.help) {
    std::cout << check_help << "\n" << visible;
    return 0;
  }
  if (dirs.empty()) dirs.push_back(tables_dir_or_default(common.tables_dir));
  for (const auto& dir : dirs) {
    if (!fs::is_directory(dir)) {
      throw UsageError("check: '" + dir + "' is not a directory (a table set); give single "
                       "files with --geometry, --az-bins or --selection");
    }
    topo::TableFiles files = topo::TableFiles::in_dir(dir);
    if (!geometry.empty()) files.geometry = geometry;
    if (!az_bins.empty()) files.az_bins = az_bins;
    if (!selection.empty()) files.selection = selection;
    const bool replaced = !geometry.empty() || !az_bins.empty() || !selection.empty();
    report_ok(describe(files, dir, replaced), topo::load_tables(files));
  }
  return 0;
}

// ---------------------------------------------------------------------------------------------
// stats

const char* stats_help =
    "Usage: topo-tables stats [--tables DIR] [--json]\n"
    "\n"
    "For each Az bin the number N of selected (MAGIC-I, MAGIC-II) macrocell combinations and the\n"
    "fraction (361 - N) / 361 of accidental stereo triggers rejected, assuming accidentals fire\n"
    "one uniformly random macrocell in each camera; the mean over the bins; the same for the\n"
    "Az-independent ring selection (same or neighbouring macrocell). --json prints an object\n"
    "with keys bins (bin, az_from, az_to, combinations, rejection), mean_combinations,\n"
    "mean_rejection, ring_combinations, ring_rejection; rejections are fractions 0-1.\n";

struct BinStats {
  int bin = 0;
  topo::AzBin az;
  int combinations = 0;
};

struct Stats {
  std::vector<BinStats> bins;
  double mean_combinations = 0;
  double mean_rejection = 0;
  int ring_combinations = 0;
};

Stats compute_stats(const topo::Tables& tables) {
  Stats stats;
  for (std::size_t b = 0; b < tables.az_tables.size(); ++b) {
    const int n = tables.az_tables[b].combinations();
    stats.bins.push_back({static_cast<int>(b), tables.az_bins.bins[b], n});
    stats.mean_combinations += n;
    stats.mean_rejection += rejection(n);
  }
  stats.mean_combinations /= static_cast<double>(stats.bins.size());
  stats.mean_rejection /= static_cast<double>(stats.bins.size());
  stats.ring_combinations = tables.ring.combinations();
  return stats;
}

void print_stats_json(const Stats& stats) {
  nlohmann::json bins = nlohmann::json::array();
  for (const auto& bin : stats.bins) {
    bins.push_back({{"bin", bin.bin},
                    {"az_from", bin.az.from_deg},
                    {"az_to", bin.az.to_deg},
                    {"combinations", bin.combinations},
                    {"rejection", rejection(bin.combinations)}});
  }
  const nlohmann::json summary = {{"bins", bins},
                                  {"mean_combinations", stats.mean_combinations},
                                  {"mean_rejection", stats.mean_rejection},
                                  {"ring_combinations", stats.ring_combinations},
                                  {"ring_rejection", rejection(stats.ring_combinations)}};
  std::cout << summary.dump(2) << "\n";
}

void print_stats_table(const Stats& stats, const std::string& dir) {
  std::cout << "Selection tables: " << dir << "\n\n"
            << "bin  Az range   combinations  rejection\n";
  std::cout << std::fixed;
  for (const auto& bin : stats.bins) {
    std::cout << std::setw(3) << bin.bin << "  " << std::left << std::setw(9) << bin.az.label()
              << std::right << std::setw(14) << bin.combinations << std::setw(9)
              << std::setprecision(1) << 100 * rejection(bin.combinations) << " %\n";
  }
  std::cout << "\nmean of " << std::setw(2) << stats.bins.size() << " bins" << std::setw(14)
            << std::setprecision(2) << stats.mean_combinations << std::setw(9)
            << std::setprecision(1) << 100 * stats.mean_rejection << " %\n"
            << "ring selection" << std::setw(14) << stats.ring_combinations << std::setw(9)
            << 100 * rejection(stats.ring_combinations) << " %\n\n"
            << "rejection = (361 - combinations) / 361 of accidental pairs that fire one random\n"
            << "macrocell in each camera.\n";
}

int run_stats(const std::vector<std::string>& args, CommonOptions common) {
  bool json = false;
  po::options_description options("stats options");
  options.add(common_options_description(common));
  options.add_options()("json", po::bool_switch(&json), "print JSON on stdout instead of a table");
  parse_command(args, options, common);
  if (common.help) {
    std::cout << stats_help << "\n" << options;
    return 0;
  }
  const std::string dir = tables_dir_or_default(common.tables_dir);
  const Stats stats = compute_stats(load_dir(dir));
  if (json) print_stats_json(stats);
  else print_stats_table(stats, dir);
  return 0;
}

// ---------------------------------------------------------------------------------------------
// dump

const char* dump_help =
    "Usage: topo-tables dump\n"
    "\n"
    "Every selected pair, one per line as '<bin> <m1> <m2>' (bin = line of az_bins.txt, 0 = the\n"
    "first), sorted by bin, m1, m2. Nothing else is printed on stdout.\n";

int run_dump(const std::vector<std::string>& args, CommonOptions common) {
  po::options_description options("dump options");
  options.add(common_options_description(common));
  parse_command(args, options, common);
  if (common.help) {
    std::cout << dump_help << "\n" << options;
    return 0;
  }
  const topo::Tables tables = load_dir(common.tables_dir);
  for (std::size_t bin = 0; bin < tables.az_tables.size(); ++bin) {
    for (int m1 = 0; m1 < topo::n_macrocells; ++m1) {
      for (int m2 = 0; m2 < topo::n_macrocells; ++m2) {
        if (!tables.az_tables[bin].selected(m1, m2)) continue;
        std::cout << bin << " " << m1 << " " << m2 << "\n";
      }
    }
  }
  return 0;
}

// ---------------------------------------------------------------------------------------------
// show

const char* show_help =
    "Usage: topo-tables show --bin B --m1 K [--svg FILE] [--mode az_tables|ring]\n"
    "\n"
    "Draw the MAGIC-II camera's 19 macrocells, marking those accepted together with MAGIC-I\n"
    "macrocell K in Az bin B, and K's own position. B is a bin number (0 = first line of\n"
    "az_bins.txt) or an Az range label such as 19-49; it is not needed with --mode ring.\n"
    "Prints a text picture; with --svg also writes an SVG file.\n";

int parse_bin(const std::string& text, const topo::AzBins& bins) {
  const int count = static_cast<int>(bins.bins.size());
  for (int b = 0; b < count; ++b) {
    if (bins.bins[b].label() == text) return b;
  }
  std::size_t used = 0;
  int bin = -1;
  try {
    bin = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw UsageError("show: --bin '" + text + "' is neither a bin number nor an Az range label");
  }
  if (bin < 0 || bin >= count) {
    throw UsageError("show: --bin " + text + " out of range 0-" + std::to_string(count - 1));
  }
  return bin;
}

struct ShowRequest {
  std::string bin;
  int m1 = -1;
  std::string svg;
  std::string mode = "az_tables";
};

topo::CameraPicture picture_for(const topo::Tables& tables, const ShowRequest& request,
                                topo::Mode mode) {
  topo::CameraPicture picture;
  picture.m1 = request.m1;
  const std::string cell = "MAGIC-I macrocell " + std::to_string(request.m1);
  if (mode == topo::Mode::ring) {
    picture.title = "Ring selection, " + cell;
    picture.selected = tables.ring.rows[request.m1];
    return picture;
  }
  const int bin = parse_bin(request.bin, tables.az_bins);
  picture.title = "Az " + tables.az_bins.bins[bin].label() + ", " + cell;
  picture.selected = tables.az_tables[bin].rows[request.m1];
  return picture;
}

topo::Mode show_mode(const ShowRequest& request) {
  const topo::Mode mode = [&] {
    try {
      return topo::parse_mode(request.mode);
    } catch (const std::invalid_argument& error) {
      throw UsageError(std::string("show: --mode: ") + error.what());
    }
  }();
  if (mode == topo::Mode::bypass) throw UsageError("show: --mode must be az_tables or ring");
  if (mode == topo::Mode::az_tables && request.bin.empty()) {
    throw UsageError("show: --bin is required with --mode az_tables");
  }
  return mode;
}

int run_show(const std::vector<std::string>& args, CommonOptions common) {
  ShowRequest request;
  po::options_description options("show options");
  options.add(common_options_description(common));
  options.add_options()
      ("bin", po::value<std::string>(&request.bin)->value_name("B"),
       "Az bin: number 0-11 or label such as 19-49")
      ("m1", po::value<int>(&request.m1)->value_name("K"), "MAGIC-I macrocell 0-18 (required)")
      ("svg", po::value<std::string>(&request.svg)->value_name("FILE"), "also write an SVG file")
      ("mode", po::value<std::string>(&request.mode)->value_name("MODE"),
       "az_tables (default) or ring");
  const auto values = parse_command(args, options, common);
  if (common.help) {
    std::cout << show_help << "\n" << options;
    return 0;
  }
  if (values.count("m1") == 0) throw UsageError("show: --m1 is required");
  if (request.m1 < 0 || request.m1 >= topo::n_macrocells) {
    throw UsageError("show: --m1 " + std::to_string(request.m1) + " out of range 0-18");
  }
  const topo::Mode mode = show_mode(request);
  if (values.count("svg")) topo::cli::check_output_path(request.svg, "--svg");  // before work
  const topo::Tables tables = load_dir(common.tables_dir);
  const topo::CameraPicture picture = picture_for(tables, request, mode);
  std::cout << topo::camera_text(tables.geometry, picture);
  if (!request.svg.empty()) {
    topo::cli::write_file_atomically(request.svg, topo::camera_svg(tables.geometry, picture));
    std::cout << "SVG written to " << request.svg << "\n";
  }
  return 0;
}

// ---------------------------------------------------------------------------------------------
// compare

const char* compare_help =
    "Usage: topo-tables compare A B [--json FILE] [--pairs]\n"
    "\n"
    "Compare two table sets (directories laid out like tables/, with the same Az bins): for each\n"
    "bin the selected pairs in both, only in A, only in B, and the Jaccard index\n"
    "both / (both + only A + only B) (1 when neither selects anything); then the sums over the\n"
    "bins with their Jaccard index, and the mean of the bins' Jaccard indices. --pairs also\n"
    "lists the pairs that differ, as (m1,m2). --json FILE writes the same as an object: bins\n"
    "(bin, az_from, az_to, both, only_a, only_b, jaccard, pairs_only_a, pairs_only_b as [m1, m2]),\n"
    "overall (both, only_a, only_b, jaccard), mean_jaccard, a, b.\n";

struct BinComparison {
  int both = 0, only_a = 0, only_b = 0;
  std::vector<std::array<int, 2>> pairs_only_a, pairs_only_b;
  double jaccard() const {
    const int either = both + only_a + only_b;
    return either == 0 ? 1.0 : static_cast<double>(both) / either;
  }
};

BinComparison compare_bin(const topo::SelectionTable& a, const topo::SelectionTable& b) {
  BinComparison c;
  for (int m1 = 0; m1 < topo::n_macrocells; ++m1) {
    for (int m2 = 0; m2 < topo::n_macrocells; ++m2) {
      const bool in_a = a.selected(m1, m2), in_b = b.selected(m1, m2);
      if (in_a && in_b) ++c.both;
      if (in_a && !in_b) c.pairs_only_a.push_back({m1, m2});
      if (in_b && !in_a) c.pairs_only_b.push_back({m1, m2});
    }
  }
  c.only_a = static_cast<int>(c.pairs_only_a.size());
  c.only_b = static_cast<int>(c.pairs_only_b.size());
  return c;
}

std::vector<BinComparison> compare_sets(const topo::Tables& a, const topo::Tables& b,
                                        const std::string& dir_b) {
  const auto& bins_a = a.az_bins.bins;
  const auto& bins_b = b.az_bins.bins;
  const bool same = bins_a.size() == bins_b.size() &&
                    std::equal(bins_a.begin(), bins_a.end(), bins_b.begin(), [](auto& x, auto& y) {
                      return x.from_deg == y.from_deg && x.to_deg == y.to_deg;
                    });
  if (!same) {
    throw topo::TableError(topo::TableFiles::in_dir(dir_b).az_bins, 0,
                           "its Az bins differ from those of the first set; compare needs the "
                           "same bins");
  }
  std::vector<BinComparison> out;
  for (std::size_t bin = 0; bin < a.az_tables.size(); ++bin)
    out.push_back(compare_bin(a.az_tables[bin], b.az_tables[bin]));
  return out;
}

BinComparison overall(const std::vector<BinComparison>& bins) {
  BinComparison sum;
  for (const auto& c : bins) {
    sum.both += c.both;
    sum.only_a += c.only_a;
    sum.only_b += c.only_b;
  }
  return sum;
}

double mean_jaccard(const std::vector<BinComparison>& bins) {
  double sum = 0;
  for (const auto& c : bins) sum += c.jaccard();
  return bins.empty() ? 0 : sum / static_cast<double>(bins.size());
}

nlohmann::json pairs_json(const std::vector<std::array<int, 2>>& pairs) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : pairs) list.push_back({p[0], p[1]});
  return list;
}

nlohmann::json compare_json(const std::vector<BinComparison>& bins, const topo::AzBins& az,
                            const std::string& a, const std::string& b) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < bins.size(); ++i) {
    const BinComparison& c = bins[i];
    list.push_back({{"bin", i}, {"az_from", az.bins[i].from_deg}, {"az_to", az.bins[i].to_deg},
                    {"both", c.both}, {"only_a", c.only_a}, {"only_b", c.only_b},
                    {"jaccard", c.jaccard()}, {"pairs_only_a", pairs_json(c.pairs_only_a)},
                    {"pairs_only_b", pairs_json(c.pairs_only_b)}});
  }
  const BinComparison sum = overall(bins);
  return {{"a", a}, {"b", b}, {"bins", list}, {"mean_jaccard", mean_jaccard(bins)},
          {"overall", {{"both", sum.both}, {"only_a", sum.only_a}, {"only_b", sum.only_b},
                       {"jaccard", sum.jaccard()}}}};
}

std::string pair_list(const std::vector<std::array<int, 2>>& pairs) {
  std::string text;
  for (const auto& p : pairs)
    text += " (" + std::to_string(p[0]) + "," + std::to_string(p[1]) + ")";
  return text.empty() ? " none" : text;
}

void print_comparison(const std::vector<BinComparison>& bins, const topo::AzBins& az,
                      const std::string& a, const std::string& b, bool pairs) {
  std::cout << "A: " << a << "\nB: " << b << "\n\n"
            << "bin  Az range   both  only A  only B  Jaccard\n" << std::fixed;
  auto row = [](const BinComparison& c) {
    std::cout << std::setw(7) << c.both << std::setw(8) << c.only_a << std::setw(8) << c.only_b
              << std::setw(9) << std::setprecision(3) << c.jaccard() << "\n";
  };
  for (std::size_t i = 0; i < bins.size(); ++i) {
    std::cout << std::setw(3) << i << "  " << std::left << std::setw(9) << az.bins[i].label()
              << std::right;
    row(bins[i]);
  }
  std::cout << "all bins      ";
  row(overall(bins));
  std::cout << "mean Jaccard of the bins: " << std::setprecision(3) << mean_jaccard(bins) << "\n";
  if (!pairs) return;
  for (std::size_t i = 0; i < bins.size(); ++i) {
    std::cout << "bin " << az.bins[i].label() << " only A:" << pair_list(bins[i].pairs_only_a)
              << "\nbin " << az.bins[i].label() << " only B:" << pair_list(bins[i].pairs_only_b)
              << "\n";
  }
}

int run_compare(const std::vector<std::string>& args, CommonOptions common) {
  std::vector<std::string> dirs;
  std::string json;
  bool pairs = false;
  po::options_description visible("compare options");
  visible.add(common_options_description(common));
  visible.add_options()
      ("json", po::value<std::string>(&json)->value_name("FILE"), "also write JSON to FILE")
      ("pairs", po::bool_switch(&pairs), "list the pairs that differ");
  po::options_description options;
  options.add(visible).add_options()("dir", po::value<std::vector<std::string>>(&dirs), "sets");
  po::positional_options_description positional;
  positional.add("dir", -1);
  const auto values = parse_command(args, options, common, positional);
  if (common.help) {
    std::cout << compare_help << "\n" << visible;
    return 0;
  }
  if (dirs.size() != 2) throw UsageError("compare: expected two table set directories A B");
  for (const auto& dir : dirs)
    if (!fs::is_directory(dir)) throw UsageError("compare: '" + dir + "' is not a directory");
  if (values.count("json")) topo::cli::check_output_path(json, "--json");
  const topo::Tables a = load_dir(dirs[0]), b = load_dir(dirs[1]);
  const std::vector<BinComparison> bins = compare_sets(a, b, dirs[1]);
  print_comparison(bins, a.az_bins, dirs[0], dirs[1], pairs);
  if (!json.empty()) {
    topo::cli::write_file_atomically(json,
                                     compare_json(bins, a.az_bins, dirs[0], dirs[1]).dump(2) + "\n");
  }
  return 0;
}

// ---------------------------------------------------------------------------------------------
// Dispatch

const char* general_help =
    "Usage: topo-tables [--tables DIR] <command> [options]\n"
    "\n"
    "Validate, summarise, list and draw the Topo-trigger selection tables.\n"
    "\n"
    "Commands:\n"
    "  check [DIR...]   validate table sets (default: the project's tables)\n"
    "  stats [--json]   selected combinations and accidental rejection per Az bin\n"
    "  dump             every selected pair as '<bin> <m1> <m2>'\n"
    "  show --bin B --m1 K [--svg FILE] [--mode az_tables|ring]\n"
    "                   draw the MAGIC-II camera with the macrocells selected for MAGIC-I K\n"
    "  compare A B [--json FILE] [--pairs]\n"
    "                   pairs in both sets, in one only, and the Jaccard index, per Az bin\n"
    "\n"
    "'topo-tables <command> --help' describes one command.\n"
    "Exit status: 0 success, 1 bad table data or unwritable output, 2 usage error.\n";

using Command = std::function<int(const std::vector<std::string>&, CommonOptions)>;

const std::map<std::string, Command>& commands() {
  static const std::map<std::string, Command> table = {
      {"check", run_check}, {"stats", run_stats}, {"dump", run_dump}, {"show", run_show},
      {"compare", run_compare}};
  return table;
}

// Options before the command name are global; the command name and all after it go to the
// command (which also accepts --tables and --help itself).
struct SplitArguments {
  std::vector<std::string> global;
  std::optional<std::string> command;
  std::vector<std::string> command_args;
};

SplitArguments split_arguments(int argc, char** argv) {
  SplitArguments split;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.empty() || arg[0] != '-') {
      split.command = arg;
      split.command_args.assign(argv + i + 1, argv + argc);
      break;
    }
    split.global.push_back(arg);
    if (arg == "--tables" && i + 1 < argc) split.global.push_back(argv[++i]);
  }
  return split;
}

int run(int argc, char** argv) {
  const SplitArguments split = split_arguments(argc, argv);
  CommonOptions common;
  const auto global_options = common_options_description(common);
  parse_command(split.global, global_options, common);
  if (!split.command) {
    if (!common.help) throw UsageError("missing command (check, stats, dump, show or compare)");
    std::cout << general_help << "\n" << global_options;
    return 0;
  }
  const auto command = commands().find(*split.command);
  if (command == commands().end()) {
    throw UsageError("unknown command '" + *split.command +
                     "' (check, stats, dump, show or compare)");
  }
  return command->second(split.command_args, common);
}

int fail(int status, const std::string& message) {
  std::cerr << program << ": " << message << "\n";
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& error) {
    return fail(2, std::string(error.what()) + " (see --help)");
  } catch (const po::error& error) {
    return fail(2, std::string(error.what()) + " (see --help)");
  } catch (const topo::TableError& error) {
    return fail(1, error.what());
  } catch (const std::exception& error) {
    return fail(1, error.what());
  }
}
