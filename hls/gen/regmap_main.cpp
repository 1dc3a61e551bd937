// topo-regmap: reads the board's register description (rtl/topo_veto_board_regs.txt) and
// writes what is made from it: the board top's Verilog include, the C++ header for
// slow-control software and the README's register table. With --mutate it writes a
// deliberately broken Verilog include for the tests instead.
#include <boost/program_options.hpp>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "topo/file_hash.hpp"
#include "regmap.hpp"
#include "topo/cli.hpp"

namespace po = boost::program_options;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description opts(
      "topo-regmap: write the board's register map (Verilog include, C++ header, README table)\n"
      "from its description\n\n"
      "Usage: topo-regmap --regs FILE [--verilog FILE] [--cpp FILE]\n"
      "                   [--readme-in FILE --readme-out FILE] [--source-root DIR]\n"
      "       topo-regmap --regs FILE --mutate swap_decode [--swap A,B] --verilog FILE\n\n"
      "Every output is written whole or not at all; a malformed description stops with\n"
      "FILE:LINE: and exit 1, and nothing is written.\n\nOptions");
  std::string regs_path, verilog_out, cpp_out, readme_in, readme_out, root, mutate, swap;
  opts.add_options()("help,h", "show this help")
      ("regs", po::value(&regs_path)->required(), "the register description")
      ("verilog", po::value(&verilog_out), "write the board top's include here")
      ("cpp", po::value(&cpp_out), "write the C++ header here")
      ("readme-in", po::value(&readme_in), "README holding the table's markers")
      ("readme-out", po::value(&readme_out), "write that README, with the table, here")
      ("source-root", po::value(&root)->default_value("."), "paths in headers are relative to this")
      ("mutate", po::value(&mutate),
       "write a broken include for the tests: swap_decode (two registers trade addresses, in "
       "the write decode and the read table alike)")
      ("swap", po::value(&swap)->default_value("MASK_M1,MASK_M2"),
       "swap_decode: the two registers, A,B");
  po::variables_map vm;
  if (const auto stop = topo::cli::parse(argc, argv, opts, "topo-regmap", vm)) return *stop;

  std::vector<std::pair<std::string, std::string>> outputs;
  if (!verilog_out.empty()) outputs.push_back({"--verilog", verilog_out});
  if (!cpp_out.empty()) outputs.push_back({"--cpp", cpp_out});
  if (!readme_out.empty()) outputs.push_back({"--readme-out", readme_out});
  try {
    if (readme_in.empty() != readme_out.empty())
      throw topo::cli::UsageError("--readme-in and --readme-out go together");
    if (outputs.empty()) throw topo::cli::UsageError("nothing to write (--verilog, --cpp, --readme-out)");
    if (!mutate.empty()) {
      if (mutate != "swap_decode")
        throw topo::cli::UsageError("--mutate " + mutate + ": unknown (swap_decode)");
      if (verilog_out.empty() || outputs.size() != 1)
        throw topo::cli::UsageError("--mutate writes --verilog only");
    }
    topo::cli::check_outputs(outputs);
  } catch (const topo::cli::UsageError& e) {
    std::cerr << "topo-regmap: " << e.what() << " (see --help)\n";
    return topo::cli::exit_usage;
  }

  try {
    topo::regmap::RegMap map = topo::regmap::load_regmap(regs_path);
    topo::regmap::Provenance p;
    p.regen_hint = "Regenerate with: cmake --build <build> --target regen-rtl";
    p.inputs.push_back({topo::sha256_file(regs_path), topo::relative_to(regs_path, root)});
    if (mutate == "swap_decode") {
      const std::size_t comma = swap.find(',');
      if (comma == std::string::npos) {
        std::cerr << "topo-regmap: --swap " << swap << ": expected A,B (see --help)\n";
        return topo::cli::exit_usage;
      }
      const std::string a = swap.substr(0, comma);
      const std::string b = swap.substr(comma + 1);
      try {
        topo::regmap::swap_addresses(map, a, b);
      } catch (const std::invalid_argument& e) {
        std::cerr << "topo-regmap: --swap " << swap << ": " << e.what() << " (see --help)\n";
        return topo::cli::exit_usage;
      }
      p.mutation = "swap_decode: " + a + " and " + b + " trade addresses";
    }
    // Everything is made before anything is written.
    std::vector<std::pair<std::string, std::string>> files;
    if (!verilog_out.empty()) files.push_back({verilog_out, topo::regmap::write_verilog(map, p)});
    if (!cpp_out.empty()) files.push_back({cpp_out, topo::regmap::write_cpp_header(map, p)});
    if (!readme_out.empty())
      files.push_back({readme_out, topo::regmap::replace_readme_table(
                                       read_text(readme_in), readme_in,
                                       topo::regmap::write_readme_table(map, p))});
    for (const auto& [path, text] : files) {
      topo::cli::write_file_atomically(path, text);
      std::cout << "topo-regmap: wrote " << path << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "topo-regmap: " << e.what() << "\n";
    return topo::cli::exit_failed;
  }
  return topo::cli::exit_ok;
}
