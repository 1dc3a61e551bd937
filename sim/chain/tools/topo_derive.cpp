// topo-derive: selection tables from gamma-ray events, by the paper's rule (Sec. 3). Counts the
// events into a hit map, sums hit maps of shards (merge), and writes a table directory that
// topo-tables check accepts.
#include <boost/program_options.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "topo/camera_view.hpp"
#include "topo/file_hash.hpp"
#include "topo/cli.hpp"
#include "topo/derive.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
namespace cli = topo::cli;
using cli::UsageError;
using namespace topo::derive;

namespace {

const char* usage =
    "topo-derive: Topo-trigger selection tables from gamma-ray events (the paper's rule).\n\n"
    "Usage: topo-derive FILE --out DIR [--hitmap FILE] [options]\n"
    "       topo-derive FILE --hitmap FILE\n"
    "       topo-derive merge FILE... --out FILE\n\n"
    "FILE holds gamma events in topo-filter's event format (see topo-filter --help) with an\n"
    "optional fifth field, the event's weight (finite, >= 0; default 1), or a hit map (the\n"
    "events counted per Az bin and macrocell pair, as --hitmap writes it). Every event needs a\n"
    "valid Az and at least one macrocell in each camera.\n\n"
    "Rule: per Az bin, the same-or-neighbouring (MAGIC-I, MAGIC-II) pairs with the most gamma\n"
    "weight are kept, largest first, until --efficiency of the bin's gamma weight is kept; pairs\n"
    "of equal weight are kept or dropped together (a target reached inside such a group keeps the\n"
    "whole group); pairs without gammas are never kept. Only events with exactly one macrocell\n"
    "in each camera count, unless --include-multi.\n\n"
    "--out DIR writes selection.txt (with the input, its SHA-256, the rule and its parameters in\n"
    "its header), geometry.txt and az_bins.txt (copied from --tables). Per bin it prints the\n"
    "events, the combinations kept, the fraction of gammas kept and the accidental rejection\n"
    "(361 - combinations) / 361. merge sums hit maps; the sum does not depend on their order.\n"
    "Bad input: FILE:LINE: message, exit 1, nothing written. Usage error: exit 2.\n\nOptions";

struct Options {
  bool merge = false;
  std::vector<std::string> inputs;
  std::string out, hitmap, tables_dir, svg, svg_bin = "all";
  double efficiency = Rule{}.efficiency;
  bool include_multi = false, ring_target = false;
  int svg_m1 = 0;
};

po::options_description describe(Options& o) {
  po::options_description d(usage);
  d.add_options()("help,h", "show this help")
      ("out", po::value(&o.out)->value_name("DIR|FILE"),
       "table directory to write (merge: the hit map to write)")
      ("hitmap", po::value(&o.hitmap)->value_name("FILE"), "also write the hit map")
      ("efficiency", po::value(&o.efficiency)->default_value(o.efficiency),
       "fraction of each bin's gamma weight to keep, in (0, 1]")
      ("include-multi", po::bool_switch(&o.include_multi),
       "also count events with more than one macrocell in a camera (weight shared equally "
       "among their pairs)")
      ("ring-target", po::bool_switch(&o.ring_target),
       "the efficiency target counts only the gammas on same-or-neighbouring pairs (those a "
       "table can select) instead of all the bin's gammas")
      ("tables", po::value(&o.tables_dir)->value_name("DIR"),
       "Az bins and geometry to use and copy (default: the project's tables/)")
      ("svg", po::value(&o.svg)->value_name("FILE"),
       "also draw, like the paper's Fig. 5, the MAGIC-II camera with the percentage of the 1-1 "
       "gammas of MAGIC-I macrocell --svg-m1 in each cell")
      ("svg-m1", po::value(&o.svg_m1)->default_value(o.svg_m1), "--svg: MAGIC-I macrocell")
      ("svg-bin", po::value(&o.svg_bin)->default_value(o.svg_bin),
       "--svg: Az bin number (its derived row outlined) or 'all'");
  return d;
}

void check_derive(const Options& o) {
  if (o.inputs.size() != 1) throw UsageError("expected one input FILE");
  if (o.out.empty() && o.hitmap.empty()) throw UsageError("nothing to write: give --out or --hitmap");
  cli::check_range(o.efficiency, std::nextafter(0.0, 1.0), 1.0,
                   "--efficiency must be in (0, 1]");
  if (o.svg_m1 < 0 || o.svg_m1 >= topo::n_macrocells) throw UsageError("--svg-m1 must be 0-18");
  if (o.svg_bin != "all" && (o.svg_bin.empty() || o.svg_bin.size() > 3 ||
                             o.svg_bin.find_first_not_of("0123456789") != std::string::npos))
    throw UsageError("--svg-bin " + o.svg_bin + ": expected a bin number or 'all'");
  if (!o.svg.empty() && o.out.empty()) throw UsageError("--svg needs --out (the derived tables)");
  std::error_code ec;
  if (!o.out.empty() && fs::exists(o.out, ec) && !fs::is_directory(o.out, ec))
    throw UsageError("--out " + o.out + ": exists and is not a directory");
  const fs::path parent = fs::path(o.out).parent_path();
  if (!o.out.empty() && !parent.empty() && !fs::is_directory(parent, ec))
    throw UsageError("--out " + o.out + ": no directory " + parent.string());
  std::vector<std::pair<std::string, std::string>> outputs;
  if (!o.hitmap.empty()) outputs.emplace_back("--hitmap", o.hitmap);
  if (!o.svg.empty()) outputs.emplace_back("--svg", o.svg);
  cli::check_outputs(outputs);
}

void check_merge(const Options& o, const po::variables_map& vm) {
  if (o.inputs.empty()) throw UsageError("merge: no hit maps given");
  if (o.out.empty()) throw UsageError("merge: --out FILE is required");
  for (const char* option : {"hitmap", "efficiency", "include-multi", "ring-target", "tables",
                             "svg", "svg-m1", "svg-bin"})
    if (vm.count(option) && !vm[option].defaulted())
      throw UsageError(std::string("merge does not take --") + option);
  cli::check_outputs({{"--out", o.out}});
}

Options parse(int argc, char** argv, bool& help) {
  Options o;
  const po::options_description visible = describe(o);
  po::options_description all;
  all.add(visible).add_options()("input", po::value(&o.inputs));
  po::positional_options_description pos;
  pos.add("input", -1);
  po::variables_map vm;
  help = cli::store_or_usage_error(argc, argv, all, &pos, vm);
  if (help) {
    std::cout << visible << "\n";
    return o;
  }
  o.merge = !o.inputs.empty() && o.inputs.front() == "merge";
  if (o.merge) o.inputs.erase(o.inputs.begin());
  if (o.merge) check_merge(o, vm);
  else check_derive(o);
  return o;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

HitMap load_input(const std::string& path, const topo::AzBins& az_bins) {
  const std::string text = read_text(path);
  std::istringstream in(text);
  if (!is_hitmap(text)) return read_events(in, path, az_bins);
  HitMap map = read_hitmap(in, path);
  const HitMap expected = HitMap::empty_for(az_bins);
  if (map.bin_labels != expected.bin_labels)
    throw InputError(path, 0, "its Az bins are not those of the tables' az_bins.txt");
  return map;
}

std::string input_line(const std::string& path) {
  return path + " (SHA-256 " + topo::sha256_file(path) + ")";
}

int run_merge(const Options& o) {
  std::vector<HitMap> maps;
  std::vector<std::string> sources;
  for (const std::string& path : o.inputs) {
    const std::string text = read_text(path);
    std::istringstream in(text);
    maps.push_back(read_hitmap(in, path));
    sources.push_back("merged from " + input_line(path));
  }
  std::sort(sources.begin(), sources.end());  // the file does not depend on the order either
  const HitMap sum = merge(maps, o.inputs);
  cli::write_file_atomically(o.out, hitmap_text(sum, sources));
  std::cout << "topo-derive merge: " << maps.size() << " hit maps summed into " << o.out << "\n";
  return cli::exit_ok;
}

std::string percent(double fraction) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << 100 * fraction;
  return s.str();
}

// The per-bin lines printed and put into the selection header.
std::vector<std::string> summary_lines(const std::vector<DerivedBin>& bins,
                                       const topo::AzBins& az_bins) {
  std::vector<std::string> lines{
      "bin  Az range    events  combinations  kept %  outside ring %  rejection %"};
  double combinations = 0, kept = 0, rejection = 0;
  char line[160];
  for (std::size_t b = 0; b < bins.size(); ++b) {
    const DerivedBin& d = bins[b];
    const int n = d.table.combinations();
    std::snprintf(line, sizeof line, "%3zu  %-9s %8lld  %12d  %6s  %14s  %11s", b,
                  az_bins.bins[b].label().c_str(), static_cast<long long>(d.events), n,
                  percent(d.kept).c_str(), percent(d.outside_ring).c_str(),
                  percent(topo::accidental_rejection(n)).c_str());
    lines.emplace_back(line);
    combinations += n;
    kept += d.kept;
    rejection += topo::accidental_rejection(n);
  }
  const double count = static_cast<double>(bins.size());
  std::snprintf(line, sizeof line, "mean of %zu bins      %14.2f  %6s  %14s  %11s", bins.size(),
                combinations / count, percent(kept / count).c_str(), "",
                percent(rejection / count).c_str());
  lines.emplace_back(line);
  return lines;
}

std::vector<std::string> selection_header(const Options& o, const std::string& tables_dir,
                                          const std::vector<std::string>& summary) {
  std::ostringstream efficiency;
  efficiency << std::setprecision(17) << o.efficiency;
  std::vector<std::string> header{
      "Topo-trigger selection tables derived from gamma-ray events by topo-derive.",
      "",
      "Input: " + input_line(o.inputs.front()),
      "Az bins and geometry: " + tables_dir + " (az_bins.txt and geometry.txt copied here)",
      "Rule: the paper's (Sec. 3): per Az bin, the same-or-neighbouring (MAGIC-I, MAGIC-II)",
      "  pairs with the most gamma weight, largest first, until their weight reaches the",
      "  efficiency target of the bin's whole gamma weight. Ties: pairs of equal weight are",
      "  kept or dropped together; pairs without gammas are never kept.",
      std::string("Events: ") + (o.include_multi
                                     ? "all (with more than one macrocell: weight shared "
                                       "equally among their pairs)"
                                     : "only those with exactly one macrocell in each camera"),
      std::string("Target: ") + (o.ring_target ? "the bin's gammas on same-or-neighbouring pairs"
                                                : "all the bin's gammas"),
      "Parameters: --efficiency " + efficiency.str() + ", --include-multi " +
          (o.include_multi ? "on" : "off") + ", --ring-target " + (o.ring_target ? "on" : "off"),
      ""};
  header.insert(header.end(), summary.begin(), summary.end());
  header.insert(header.end(), {"", "Format: as tables/selection.txt."});
  return header;
}

// The Fig. 5 picture of the derived set.
std::string fig5_svg(const Options& o, const HitMap& map, const std::vector<DerivedBin>& bins,
                     const topo::Tables& tables) {
  topo::CameraPicture picture;
  picture.m1 = o.svg_m1;
  const int bin = o.svg_bin == "all" ? -1 : std::stoi(o.svg_bin);
  if (bin >= static_cast<int>(bins.size()) || bin < -1)
    throw UsageError("--svg-bin " + o.svg_bin + " is not a bin number or 'all'");
  picture.percent = row_percentages(map, o.svg_m1, bin);
  if (bin >= 0) picture.selected = bins[static_cast<std::size_t>(bin)].table.rows[o.svg_m1];
  picture.title = "Az " + (bin < 0 ? std::string("0-360") : tables.az_bins.bins[bin].label()) +
                  ": % of 1-1 gammas of MAGIC-I macrocell " + std::to_string(o.svg_m1);
  std::cout << picture.title << ":";
  for (int m2 = 0; m2 < topo::n_macrocells; ++m2)
    if ((*picture.percent)[static_cast<std::size_t>(m2)] > 0)
      std::cout << " " << m2 << ": " << percent((*picture.percent)[m2] / 100) << "%";
  std::cout << "\n";
  return topo::camera_svg(tables.geometry, picture);
}

void write_tables(const Options& o, const topo::TableFiles& source, const std::string& selection) {
  const std::string geometry = read_text(source.geometry), az_bins = read_text(source.az_bins);
  fs::create_directories(o.out);
  const topo::TableFiles target = topo::TableFiles::in_dir(o.out);
  cli::write_file_atomically(target.geometry, geometry);
  cli::write_file_atomically(target.az_bins, az_bins);
  cli::write_file_atomically(target.selection, selection);
}

// The selection text must load beside the copied geometry and bins, as topo-tables check does.
void validate(const std::string& selection, const topo::Tables& tables) {
  std::istringstream in(selection);
  topo::parse_selection(in, "derived selection.txt", tables.geometry, tables.az_bins);
}

int run_derive(const Options& o) {
  const std::string tables_dir =
      o.tables_dir.empty()
          ? fs::path(topo::TableFiles::project_defaults().geometry).parent_path().string()
          : o.tables_dir;
  const topo::TableFiles source = topo::TableFiles::in_dir(tables_dir);
  const topo::Tables tables = topo::load_tables(source);
  const HitMap map = load_input(o.inputs.front(), tables.az_bins);
  const std::string map_text = hitmap_text(map, {"counted from " + input_line(o.inputs.front())});
  if (o.out.empty()) {
    cli::write_file_atomically(o.hitmap, map_text);
    std::cout << "topo-derive: hit map written to " << o.hitmap << "\n";
    return cli::exit_ok;
  }
  const std::vector<DerivedBin> bins =
      derive(map, tables.geometry, {o.efficiency, o.include_multi, o.ring_target},
             o.inputs.front());
  const std::vector<std::string> summary = summary_lines(bins, tables.az_bins);
  const std::string selection =
      selection_text(bins, tables.az_bins, selection_header(o, tables_dir, summary));
  validate(selection, tables);
  const std::string svg = o.svg.empty() ? "" : fig5_svg(o, map, bins, tables);
  write_tables(o, source, selection);
  if (!o.hitmap.empty()) cli::write_file_atomically(o.hitmap, map_text);
  if (!svg.empty()) cli::write_file_atomically(o.svg, svg);
  for (const std::string& line : summary) std::cout << line << "\n";
  std::cout << "tables written to " << o.out << "\n";
  return cli::exit_ok;
}

int run(const Options& o) { return o.merge ? run_merge(o) : run_derive(o); }

}  // namespace

int main(int argc, char** argv) { return cli::guarded_main("topo-derive", argc, argv, parse, run); }
