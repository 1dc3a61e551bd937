// topo-formal-ref: writes the independent reference of the board's decision as Verilog, directly
// from the tables (tables/ loaded and validated by topo_core), for the formal proofs of
// tests/formal/. It does not use the kernel (hls/), its ROM data or the generated RTL: every
// selected pair of every table becomes one AND term, the decision is the OR over them, and the
// Az bin is found from the bin edges in degrees, exactly as the event-level specification
// topo::decide() states it.
//
//   topo-formal-ref --tables DIR --out FILE
//
// Exit codes: 0 written, 1 bad table data or an unwritable file, 2 usage error.
#include <boost/program_options.hpp>

#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "topo/cli.hpp"
#include "topo/tables.hpp"
#include "topo/timing_contract.hpp"

namespace po = boost::program_options;

namespace {

constexpr int az_bits = 16;                        // az_turn: Az as a fraction of 2^16 of a turn
constexpr std::int64_t turn = std::int64_t{1} << az_bits;

// One selected pair (m1, m2) as an AND term of the two pattern inputs.
std::string pair_term(int m1, int m2) {
  return "(m1_i[" + std::to_string(m1) + "] & m2_i[" + std::to_string(m2) + "])";
}

// The OR over every selected pair of a table ("1'b0" if it selects nothing).
std::string table_expression(const topo::SelectionTable& table, const std::string& indent) {
  std::vector<std::string> terms;
  for (int m1 = 0; m1 < topo::n_macrocells; ++m1)
    for (int m2 = 0; m2 < topo::n_macrocells; ++m2)
      if (table.selected(m1, m2)) terms.push_back(pair_term(m1, m2));
  if (terms.empty()) return "1'b0";
  std::string out;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    if (i != 0) out += (i % 4 == 0) ? " |\n" + indent : " | ";
    out += terms[i];
  }
  return out;
}

// The modes the reference fails open on are the codes with the high bit set (mode_i[1] below,
// and in props_checker.sv): checked against the one list of the codes.
#define TOPO_MODE_CODE(name, code, doc)                                                  \
  static_assert(((code) >> 1 != 0) == (topo::ModeCode::name == topo::ModeCode::bypass || \
                                       topo::ModeCode::name == topo::ModeCode::reserved), \
                "mode " #name ": fail open exactly when the high bit is set");
#include "topo/mode_codes.def"

// "0 az_tables, 1 ring, ...": the mode input's comment, from the one list of the codes.
std::string mode_codes_doc() {
  std::string doc;
#define TOPO_MODE_CODE(name, code, doc_) doc += (doc.empty() ? "" : ", ") + std::to_string(code) + " " #name;
#include "topo/mode_codes.def"
  return doc;
}

std::string write_reference(const topo::Tables& tables) {
  std::ostringstream v;
  const auto& bins = tables.az_bins.bins;
  v << "// Generated file: do not edit. Written by topo-formal-ref (tests/formal/gen_decision_ref.cpp)\n"
       "// from tables/ alone (not from the kernel, its ROM data or the generated RTL): the\n"
       "// reference decision of the formal proofs, the OR over the selected pairs of the tables.\n\n";
  v << "module topo_decision_ref (\n"
       "  input  wire [1:0]  mode_i,      // " << mode_codes_doc() << "\n"
       "  input  wire [15:0] az_turn_i,   // pointing Az, fraction of a turn\n"
       "  input  wire        az_valid_i,  // az_turn_i is current\n"
       "  input  wire [18:0] m1_i,        // MAGIC-I macrocell pattern of the pair\n"
       "  input  wire [18:0] m2_i,        // MAGIC-II macrocell pattern of the pair\n"
       "  output wire        accept_o     // 1 = keep the event, 0 = veto\n"
       ");\n\n";
  // Az in degrees is az_turn * 360 / 2^16; a bin holds from <= Az < to, so Az >= from exactly
  // when az_turn * 360 >= from * 2^16 (integers, no rounding).
  v << "  // Az scaled to degrees * 2^16: az_deg >= D exactly when az_scaled >= D * 65536.\n"
       "  wire [31:0] az_scaled = {16'h0, az_turn_i} * 32'd360;\n\n";
  for (std::size_t b = 0; b < bins.size(); ++b) {
    const auto& bin = bins[b];
    const std::int64_t lo = bin.from_deg * turn;
    const std::int64_t hi = bin.to_deg * turn;
    v << "  // Az bin " << b << ": " << bin.from_deg << " <= Az < " << bin.to_deg << " degrees\n";
    v << "  wire in_bin_" << b << " = (az_scaled >= 32'd" << lo << ")"
      << (bin.to_deg < bin.from_deg ? " | " : " & ") << "(az_scaled < 32'd" << hi << ");\n";
  }
  v << "\n";
  for (std::size_t b = 0; b < bins.size(); ++b) {
    v << "  // Pairs selected in Az bin " << bins[b].label() << " ("
      << tables.az_tables[b].combinations() << ")\n";
    v << "  wire sel_bin_" << b << " =\n      " << table_expression(tables.az_tables[b], "      ")
      << ";\n";
  }
  v << "  // Pairs of the ring selection: same or neighbouring macrocell ("
    << tables.ring.combinations() << ")\n";
  v << "  wire sel_ring =\n      " << table_expression(tables.ring, "      ") << ";\n\n";
  v << "  wire sel_az =";
  for (std::size_t b = 0; b < bins.size(); ++b)
    v << (b == 0 ? " " : " |\n                ") << "(in_bin_" << b << " & sel_bin_" << b << ")";
  v << ";\n\n";
  v << "  // Fails open: bypass or reserved mode, no valid Az, or an empty pattern never veto.\n"
       "  wire fail_open = (mode_i[1]) | ~az_valid_i | ~(|m1_i) | ~(|m2_i);\n"
       "  assign accept_o = fail_open | ((mode_i == 2'd"
    << static_cast<unsigned>(topo::ModeCode::az_tables) << ") ? sel_az : sel_ring);\n\n"
       "endmodule\n";
  return v.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::string tables_dir, out_path;
  po::options_description opts("topo-formal-ref: reference decision Verilog from the tables");
  opts.add_options()("help,h", "show this help")(
      "tables", po::value(&tables_dir)->required(), "directory laid out like tables/")(
      "out", po::value(&out_path)->required(), "Verilog file to write");
  po::variables_map vm;
  try {
    topo::cli::store_options(argc, argv, opts, vm);  // a stray word is an error
    if (vm.count("help")) {
      std::cout << opts << "\n";
      return 0;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "topo-formal-ref: " << e.what() << "\n" << opts << "\n";
    return 2;
  }
  try {
    const topo::Tables tables = topo::load_tables(topo::TableFiles::in_dir(tables_dir));
    topo::cli::write_file_atomically(out_path, write_reference(tables));
  } catch (const std::exception& e) {
    std::cerr << "topo-formal-ref: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
