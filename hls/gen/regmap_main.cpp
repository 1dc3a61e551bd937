// topo-regmap: reads the board's register description (board/topo_veto_board_regs.txt) and
// writes what is made from it: the board top's Verilog include, the C++ header for
// slow-control software and benches, and the register table of a Markdown file (docs/board.md);
// from the board top's port list, the board's instance include. With --mutate it writes a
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

// What decides the generated files besides the description, as text: a comment edit of the
// files they come from changes neither.
std::string mode_codes_text() {
  std::string text;
#define TOPO_MODE_CODE(name, code, doc) text += std::string(#name) + " " + std::to_string(code) + "\n";
#include "topo/mode_codes.def"
  return text;
}

std::string port_list_text(const std::vector<topo::regmap::BoardPort>& ports) {
  std::string text;
  for (const auto& port : ports)
    text += std::string(port.output ? "output " : "input ") + std::to_string(port.width) + " " +
            port.name + " " + port.doc + "\n";
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description opts(
      "topo-regmap: write the board's register map (Verilog include, C++ header, Markdown table)\n"
      "from its description, and the board top's instance include from its port list\n\n"
      "Usage: topo-regmap --regs FILE [--verilog FILE] [--cpp FILE]\n"
      "                   [--readme-in FILE --readme-out FILE] [--board-top FILE --board-inst FILE]\n"
      "                   [--source-root DIR]\n"
      "       topo-regmap --regs FILE --mutate swap_decode [--swap A,B] --verilog FILE\n\n"
      "Every output is written whole or not at all; a malformed description stops with\n"
      "FILE:LINE: and exit 1, and nothing is written.\n\nOptions");
  std::string regs_path, verilog_out, cpp_out, readme_in, readme_out, root, mutate, swap;
  std::string board_top, board_inst;
  opts.add_options()("help,h", "show this help")
      ("regs", po::value(&regs_path)->required(), "the register description")
      ("verilog", po::value(&verilog_out), "write the board top's include here")
      ("cpp", po::value(&cpp_out), "write the C++ header here")
      ("readme-in", po::value(&readme_in), "Markdown file holding the table's markers")
      ("readme-out", po::value(&readme_out), "write that file, with the table, here")
      ("board-top", po::value(&board_top), "the board top (Verilog) whose port list --board-inst takes")
      ("board-inst", po::value(&board_inst), "write the board top's instance include here")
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
  if (!board_inst.empty()) outputs.push_back({"--board-inst", board_inst});
  try {
    if (readme_in.empty() != readme_out.empty())
      throw topo::cli::UsageError("--readme-in and --readme-out go together");
    if (board_top.empty() != board_inst.empty())
      throw topo::cli::UsageError("--board-top and --board-inst go together");
    if (outputs.empty())
      throw topo::cli::UsageError("nothing to write (--verilog, --cpp, --readme-out, --board-inst)");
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
    topo::regmap::check_core_controls(map);
    topo::regmap::Provenance p;
    p.regen_hint = "Regenerate with: cmake --build <build> --target regen-rtl";
    p.inputs.push_back({topo::sha256_file(regs_path), topo::relative_to(regs_path, root)});
    p.inputs.push_back({topo::sha256_text(mode_codes_text()),
                        "mode codes (their values, one 'name code' line each)"});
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
    if (!board_inst.empty()) {
      topo::regmap::Provenance bp;
      bp.regen_hint = p.regen_hint;
      bp.from = "the board top's port list";
      const auto ports =
          topo::regmap::parse_board_ports(read_text(board_top), board_top, "topo_veto_board");
      bp.inputs.push_back({topo::sha256_text(port_list_text(ports)),
                           topo::relative_to(board_top, root) + " (its port list)"});
      files.push_back({board_inst, topo::regmap::write_board_inst(ports, "topo_veto_board", bp)});
    }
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
