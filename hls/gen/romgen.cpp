// topo-romgen: writes the kernel's ROM contents and Az bin thresholds (rom_data.hpp) from the
// project's tables, so that no table is ever copied into code by hand.
#include <boost/program_options.hpp>

#include <algorithm>
#include <iostream>
#include <sstream>
#include <vector>

#include "topo/file_hash.hpp"
#include "topo/cli.hpp"
#include "topo/tables.hpp"

namespace po = boost::program_options;

namespace {

// Lowest az_turn (fraction of a turn, 16 bits) whose angle is at least `deg` degrees:
// az_turn >= threshold exactly when az_turn * 360 / 65536 >= deg, for whole degrees.
unsigned threshold_of(int deg) { return static_cast<unsigned>((deg * 65536LL + 359) / 360); }

std::string hex_row(const topo::Pattern& p) {
  std::ostringstream s;
  s << "0x" << std::hex << p.to_ulong();
  return s.str();
}

std::string rom_header(const topo::Tables& t, const topo::TableFiles& files,
                       const std::string& root) {
  const int n_bins = static_cast<int>(t.az_bins.bins.size());
  std::vector<int> order(n_bins);
  for (int i = 0; i < n_bins; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return t.az_bins.bins[a].from_deg < t.az_bins.bins[b].from_deg;
  });

  std::ostringstream o;
  o << "// Generated file: do not edit. Written by topo-romgen from the tables below.\n";
  o << "#pragma once\n\n#include <cstdint>\n\nnamespace topo::hls::rom {\n\n";
  // The generated Verilog names the tables it was recorded from with these (topo-rtlgen).
  o << "// The table files (SHA-256, path) the data below was written from.\n";
  o << "inline constexpr const char* table_files[3][2] = {\n";
  for (const std::string& f : {files.geometry, files.az_bins, files.selection})
    o << "    {\"" << topo::sha256_file(f) << "\", \"" << topo::relative_to(f, root) << "\"},\n";
  o << "};\n\n";
  o << "inline constexpr int n_az_bins = " << n_bins << ";\n";
  o << "inline constexpr int ring_table = " << n_bins << ";  // after the Az tables\n";
  o << "inline constexpr int n_tables = " << n_bins + 1 << ";\n\n";
  o << "// rows[table][m1]: bit m2 set = (m1, m2) accepted.\n";
  o << "inline constexpr std::uint32_t rows[n_tables][19] = {\n";
  for (int b = 0; b <= n_bins; ++b) {
    const topo::SelectionTable& table = b < n_bins ? t.az_tables[b] : t.ring;
    o << "    {";
    for (int m = 0; m < topo::n_macrocells; ++m) o << (m ? ", " : "") << hex_row(table.rows[m]);
    o << "},  // " << (b < n_bins ? "Az " + t.az_bins.bins[b].label() : std::string("ring")) << "\n";
  }
  o << "};\n\n";
  o << "inline constexpr const char* table_labels[n_tables] = {";
  for (int b = 0; b < n_bins; ++b) o << "\"Az " << t.az_bins.bins[b].label() << "\", ";
  o << "\"ring\"};\n\n";
  o << "// Lower bin edges, ascending, as az_turn thresholds; az_threshold_bin[i] is their bin.\n";
  o << "inline constexpr std::uint32_t az_threshold[n_az_bins] = {";
  for (int i = 0; i < n_bins; ++i)
    o << (i ? ", " : "") << threshold_of(t.az_bins.bins[order[i]].from_deg);
  o << "};\ninline constexpr int az_threshold_bin[n_az_bins] = {";
  for (int i = 0; i < n_bins; ++i) o << (i ? ", " : "") << order[i];
  o << "};\n";
  o << "// The bin of an Az below every threshold: the one that wraps through North.\n";
  o << "inline constexpr int wrap_bin = " << order.back() << ";\n\n";
  o << "}  // namespace topo::hls::rom\n";
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description opts(
      "topo-romgen: write the kernel's ROM data header from the selection tables\n\n"
      "Usage: topo-romgen --tables DIR --out FILE\n\nOptions");
  std::string tables_dir, out_path, root;
  opts.add_options()("help,h", "show this help")
      ("tables", po::value(&tables_dir)->required(), "table directory (as tables/)")
      ("out", po::value(&out_path)->required(), "header to write")
      ("source-root", po::value(&root)->default_value("."), "paths in the header are relative to this");
  po::variables_map vm;
  if (const auto stop = topo::cli::parse(argc, argv, opts, "topo-romgen", vm)) return *stop;
  try {
    const topo::TableFiles files = topo::TableFiles::in_dir(tables_dir);
    const topo::Tables tables = topo::load_tables(files);
    topo::cli::write_file_atomically(out_path, rom_header(tables, files, root));
  } catch (const std::exception& e) {
    std::cerr << "topo-romgen: " << e.what() << "\n";
    return topo::cli::exit_failed;
  }
  return topo::cli::exit_ok;
}
