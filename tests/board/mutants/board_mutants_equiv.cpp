// The equivalence check of a board mutant (Yosys, run from the build's paths):
//   - the mutant netlist read with the core as a black box, flattened, and the core's instance
//     cut out (expose -evert): its inputs become outputs of the board and its outputs free
//     inputs. Equal board outputs and equal core inputs under any core outputs imply equal
//     behaviour with the real core (the core is the same on both sides), so a proof here holds
//     for the board; a difference found here may need core outputs the core never gives (then
//     the runner is the judge, not this check);
//   - two copies, gold with mutsel tied to 0 and gate to the id; clk2fflogic, so that the DDR
//     register's falling-edge flip-flops sample between the rising edges (the clock a free
//     input);
//   - a miter of the two from power-up (every register 0, as in Verilator and on the iCE40) with
//     rst_ni low in the first step, the copies' identical logic merged (opt_merge -share_all):
//     sat -tempinduct proves the outputs equal in every step (induction: "equivalent"), or finds
//     a counterexample ("undetected": which output, which step, the trace), or neither within
//     the bound ("unknown").
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "board_mutants.hpp"

namespace topo::board_mutants {

namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs Yosys on the script; its log in `log`. Returns the exit status.
int run_yosys(const fs::path& script, const fs::path& log) {
  const std::string cmd = std::string("'") + TOPO_YOSYS_BIN + "' -q -l '" + log.string() +
                          "' '" + script.string() + "' > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return rc;
}

// The two copies, gold (mutsel 0) and gate (mutsel id), prepared for the proofs.
std::string prepare(int id) {
  std::ostringstream s;
  s << "read_verilog -lib " << TOPO_BOARD_MUTANTS_CORE << "\n"
    << "read_verilog " << TOPO_BOARD_MUTANTS_NETLIST << "\n"
    << "hierarchy -top topo_veto_board_mutated\nproc\nflatten\n"
    << "expose -evert topo_veto_board_mutated\nrename topo_veto_board_mutated gold\n"
    << "copy gold gate\n";
  for (const auto& [mod, value] : {std::pair<const char*, int>{"gold", 0}, {"gate", id}})
    s << "cd " << mod << "\ndelete -port w:mutsel\nconnect -set mutsel "
      << TOPO_BOARD_MUTANTS_SEL_BITS << "'d" << value << "\ncd\n";
  s << "clk2fflogic\nopt -fast\n";
  return s.str();
}

}  // namespace

EquivResult prove_board_mutant_equivalent(int id, int depth) {
  if (id < 1 || id > static_cast<int>(board_mutants().size()))
    throw std::out_of_range("board mutant " + std::to_string(id) + ": ids are 1.." +
                            std::to_string(board_mutants().size()));
  if (depth <= 0) depth = 24;
  const fs::path work = fs::path(TOPO_BOARD_MUTANTS_WORK) / std::to_string(id);
  fs::create_directories(work);
  EquivResult res;
  const fs::path script = work / "equiv.ys";
  const fs::path log = work / "equiv.log";
  {
    std::ofstream out(script);
    // opt_merge -share_all merges the two copies' identical logic: what is left twice is the
    // mutation's cone, which is what the induction has to relate.
    out << prepare(id) << "miter -equiv -flatten -make_outputs -ignore_gold_x gold gate miter\n"
        << "hierarchy -top miter\nopt -fast\nopt_merge -share_all\nopt_clean\n"
        << "sat -tempinduct -prove trigger 0 -set-init-zero -set-at 1 in_rst_ni 0 -seq 1 "
        << "-maxsteps " << depth << " -show-outputs -dump_vcd "
        << (work / "counterexample.vcd").string() << " miter\n";
  }
  res.log = log.string();
  run_yosys(script, log);
  const std::string text = read_file(log);
  if (text.find("Induction step proven: SUCCESS!") != std::string::npos) {
    res.verdict = EquivResult::Verdict::equivalent;
    res.method = "induction";
    return res;
  }
  if (text.find("model found") == std::string::npos) {
    if (text.find("Reached maximum number of time steps") != std::string::npos ||
        text.find("reached maximum number") != std::string::npos) {
      res.verdict = EquivResult::Verdict::unknown;
      res.method = "bounded " + std::to_string(depth);
      res.detail = "no difference within " + std::to_string(depth) +
                   " steps (half cycles) from power-up; the induction did not close";
      return res;
    }
    throw std::runtime_error("yosys failed on " + script.string() + ", see " + log.string());
  }
  // The first step at which a gold and a gate output differ, from the model's table.
  std::istringstream lines(text);
  std::string line;
  std::map<std::string, std::map<int, std::string>> values;  // side signal -> step -> value
  const std::regex row(R"(^\s*(\d+)\s+\\(gold|gate)_(\S+)\s+\S+\s+\S+\s+(\S+)\s*$)");
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_match(line, m, row))
      values[m[2].str() + " " + m[3].str()][std::stoi(m[1].str())] = m[4].str();
  }
  int first = -1;
  std::string what;
  for (const auto& [key, steps] : values) {
    if (key.rfind("gold ", 0) != 0) continue;
    const std::string sig = key.substr(5);
    const auto gate = values.find("gate " + sig);
    if (gate == values.end()) continue;
    for (const auto& [step, v] : steps) {
      const auto g = gate->second.find(step);
      if (g != gate->second.end() && g->second != v && (first < 0 || step < first)) {
        first = step;
        what = sig + ": unmutated " + v + ", mutant " + g->second;
      }
    }
  }
  res.verdict = EquivResult::Verdict::undetected;
  res.method = "bounded " + std::to_string(depth);
  res.detail = (first < 0 ? std::string("a counterexample")
                          : "differs at step " + std::to_string(first) +
                                " (half cycles from power-up, rst_ni low in step 1): " + what) +
               "; trace " + (work / "counterexample.vcd").string();
  return res;
}

}  // namespace topo::board_mutants
