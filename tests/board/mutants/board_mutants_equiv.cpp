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
//   - equivalence: equiv_make matches the two copies' nets by name (all of them: the netlist is
//     the same), equiv_induct proves the matched nets equal in every state reachable from equal
//     states (both copies power up alike), by induction. A net that differs (the mutated net
//     itself, where its difference is masked downstream) is left out of the matching and the
//     proof repeated, until every matched net is proven; the mutant is equivalent when no
//     output of the board (or input of the core) was left out;
//   - the local proofs, tried first (prove_board_mutant_locally): the mutated cell alone, with its
//     combinational input cone, a counter alone; for the board top, the top alone with its
//     submodules cut out and the core's outputs constrained to a guarantee that is proven on
//     the core first (prove_board_top_mutant, prove_core_guarantee: assume-guarantee);
//   - otherwise a bounded miter (miter -equiv, sat -seq) from power-up (every register 0, as in
//     Verilator and the iCE40) with rst_ni low in the first step, whose counterexample names the
//     output that differs and the step: undetected; no counterexample within the bound: unknown.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include "board_mutants.hpp"
#include "topo_tb/abc_pdr.hpp"

namespace topo::board_mutants {

namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs Yosys on the script in the source folder (the drawing's script reads the board's files
// by paths relative to it; every other path is absolute); its log in `log`. Returns the exit
// status.
int run_yosys(const fs::path& script, const fs::path& log) {
  const std::string cmd = "cd '" + std::string(TOPO_BOARD_MUTANTS_SOURCE_DIR) + "' && '" +
                          TOPO_YOSYS_BIN + "' -q -l '" + log.string() + "' '" + script.string() +
                          "' > /dev/null 2>&1";
  return std::system(cmd.c_str());
}

// One line of the drawn list: mutate -ctrl mutsel <bits> <id> <mode...> -module <module>
// -cell <cell><rest>.
struct ListedMutation {
  std::string mode, module, cell, rest;
};

// A combinational miter of a cut of the mutation's module: the cells `selection` in a module of
// their own (submod `name`), none a flip-flop or a memory, `cut_checks` (Yosys select
// assertions on it), against its copy mutated by the list's command behind a selector of its
// own tied to 1 (a selector, so that the mutation adds cells whatever its mode: const0 / const1
// rewire a port bit without a cell, and a bit already at that constant would otherwise leave no
// trace that the command applied), `gate_checks` on that copy. The cut has no state, so equal
// outputs for every input is equal behaviour wherever the cut is. True when sat proves that.
bool cut_equals_its_mutation(const std::string& preamble, const ListedMutation& mu,
                             const std::string& selection, const std::string& name,
                             const std::string& cut_checks, const std::string& gate_checks,
                             const fs::path& script, const fs::path& log) {
  const std::string gate = "gate_" + name, miter = name + "_miter";
  {
    std::ofstream out(script);
    out << preamble << "submod -name " << name << " " << mu.module << "/" << selection << "\n"
        << cut_checks
        << "select -assert-none " << name << "/t:$dff " << name << "/t:$sdff " << name
        << "/t:$adff " << name << "/t:$dffe " << name << "/t:$sdffe " << name << "/t:$mem*\n"
        << "copy " << name << " " << gate << "\n"
        << "mutate -ctrl local_sel 1 1 " << mu.mode << " -module " << gate << " -cell " << mu.cell
        << mu.rest << "\n"
        << gate_checks
        << "cd " << gate << "\ndelete -port w:local_sel\nconnect -set local_sel 1'1\ncd\n"
        << "miter -equiv -flatten -make_assert " << name << " " << gate << " " << miter << "\n"
        << "hierarchy -top " << miter << "\n"
        << "sat -verify -prove-asserts -show-ports " << miter << "\n";
  }
  return run_yosys(script, log) == 0 &&
         read_file(log).find("SAT proof finished - no model found: SUCCESS!") != std::string::npos;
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

// The board's outputs after the cut: its ports and the core's inputs.
bool is_output(const std::string& name) {
  return name == "veto_o" || name == "reg_rdata_o" ||
         (name.rfind("u_core.", 0) == 0 && name.size() > 2 && name.substr(name.size() - 2) == "_i");
}

// Mutant `id`'s line of the drawn list (line `id`): its mutate command.
ListedMutation listed_mutation(int id) {
  if (id < 1 || id > static_cast<int>(board_mutants().size()))
    throw std::out_of_range("board mutant " + std::to_string(id) + ": ids are 1.." +
                            std::to_string(board_mutants().size()));
  std::string line;
  {
    std::ifstream list(TOPO_BOARD_MUTANTS_LIST);
    for (int n = 1; std::getline(list, line) && n < id; ++n) {}
  }
  const std::regex command(R"(^mutate -ctrl mutsel \d+ (\d+) (.*) -module (\S+) -cell (\S+)(.*)$)");
  std::smatch m;
  if (!std::regex_match(line, m, command) || std::stoi(m[1].str()) != id)
    throw std::runtime_error(std::string(TOPO_BOARD_MUTANTS_LIST) + ":" + std::to_string(id) +
                             ": not the mutate command of mutant " + std::to_string(id));
  return {m[2].str(), m[3].str(), m[4].str(), m[5].str()};
}

// The drawing's reads and renames (its script up to the list), so that a cell is the one the
// list names (Yosys numbers its cells in the order it makes them: nothing may be read before).
std::string drawing_preamble() {
  std::string preamble;
  std::ifstream in(TOPO_BOARD_MUTANTS_SCRIPT);
  for (std::string l; std::getline(in, l) && l.rfind("script ", 0) != 0;) preamble += l + "\n";
  return preamble;
}

// A sequential miter of one module of the drawing: `setup` (the drawing's preamble and what
// prepares `module`, left as the top) then the unmutated module against its copy mutated by the
// list's command behind a selector of its own tied to 1, from power-up (every register 0, as on
// the iCE40), any inputs on every cycle; lowered to an AIG and proven by ABC's PDR (it finds
// the strengthening invariant itself). Files <tag>.ys, .log, .aig and <tag>_pdr.log in `work`.
struct PdrOutcome {
  bool ran = false;     // the AIG was written and ABC ran
  bool proved = false;  // ABC: "Property proved."
  std::string log;      // ABC's log when it ran, else Yosys's
};

// ABC's PDR on `aiger` within 30 s of its own CPU time (pdr -T) and the kernel's 45 s behind
// it, its output in `log`; the shell's exit status.
int run_abc_pdr(const fs::path& aiger, const fs::path& log) {
  const std::string command = "ulimit -c 0; ulimit -t 45; exec " +
                              topo::tb::abc_pdr_command(TOPO_YOSYS_ABC_BIN, TOPO_ABC_CPU_CLOCK,
                                                        aiger.string(), 30, log.string());
  return std::system(command.c_str());
}

PdrOutcome pdr_on_module_miter(const std::string& setup, const std::string& module,
                               const ListedMutation& mu, const fs::path& work, const std::string& tag) {
  const fs::path script = work / (tag + ".ys"), log = work / (tag + ".log"),
                 aiger = work / (tag + ".aig"), abc_log = work / (tag + "_pdr.log");
  fs::remove(aiger);
  {
    std::ofstream out(script);
    out << setup
        << "copy " << module << " gate_module\nrename " << module << " gold_module\n"
        << "mutate -ctrl local_sel 1 1 " << mu.mode << " -module gate_module -cell " << mu.cell
        << mu.rest << "\n"
        << "cd gate_module\ndelete -port w:local_sel\nconnect -set local_sel 1'1\ncd\n"
        << "miter -equiv -flatten -make_assert gold_module gate_module module_miter\n"
        << "hierarchy -top module_miter\nflatten\n"
        // No opt_dff (it may turn a flip-flop into a constant of its undefined init value).
        << "opt_expr\nopt_clean\nsetundef -zero -init\nasync2sync\ntechmap\nopt_expr\nopt_clean\n"
        << "dffunmap\nabc -g AND -fast\nopt_clean\n"
        << "select -assert-min 1 t:$_DFF_*\n"
        << "write_aiger -zinit " << aiger.string() << "\n";
  }
  PdrOutcome out;
  out.log = log.string();
  if (run_yosys(script, log) != 0 || !fs::exists(aiger)) return out;
  // ABC's own time limit (pdr -T, its CPU seconds) and the kernel's behind it; "Property
  // proved" only when it closes.
  const int abc_rc = run_abc_pdr(aiger, abc_log);
  out.ran = true;
  out.log = abc_log.string();
  out.proved = abc_rc == 0 && read_file(abc_log).find("Property proved.") != std::string::npos;
  return out;
}

// The board top's module name in the drawing (its mutants' module).
constexpr const char* board_top = "topo_veto_board";

// The guarantee the assume-guarantee step assumes of the core: the outputs `gated` are 0 in
// every cycle in which `valid` is 0.
constexpr const char* guarantee_valid = "decision_valid_o";
const std::array<const char*, 2> guarantee_gated = {"decision_m1_o", "decision_m2_o"};

struct Port {
  bool output = false;
  int width = 1;
  std::string name;
};

// The board's core's module name and port list, from its generated header (topo-rtlgen writes
// one port a line: `input  wire [W-1:0]  name,  // ...`).
std::pair<std::string, std::vector<Port>> core_ports() {
  const fs::path core = TOPO_BOARD_MUTANTS_CORE;
  std::ifstream in(core);
  if (!in) throw std::runtime_error(core.string() + ": cannot be read");
  const std::regex module_re(R"(^module (\w+) \($)");
  const std::regex port_re(R"(^\s*(input|output)\s+wire\s+(?:\[(\d+):0\]\s+)?(\w+),?\s*(//.*)?$)");
  std::string name;
  std::vector<Port> ports;
  int n = 0;
  for (std::string l; std::getline(in, l);) {
    ++n;
    std::smatch m;
    if (name.empty()) {
      if (std::regex_match(l, m, module_re)) name = m[1].str();
      continue;
    }
    if (l.rfind(");", 0) == 0) break;
    if (!std::regex_match(l, m, port_re))
      throw std::runtime_error(core.string() + ":" + std::to_string(n) + ": not a port line of the form "
                               "'input|output wire [N:0] name, // ...': " + l);
    ports.push_back({m[1].str() == "output", m[2].matched ? std::stoi(m[2].str()) + 1 : 1, m[3].str()});
  }
  if (name.empty() || ports.empty())
    throw std::runtime_error(core.string() + ": no module header with its ports, one a line");
  return {name, ports};
}

// The core behind the guarantee, as a module of the core's ports: an instance of the core
// (u_free: cut out by the proof, its outputs free) whose outputs `guarantee_gated` are AND-ed
// with its `guarantee_valid`, every other output passed on. Every output sequence of the real
// core is one of this module's (the guarantee holds for the core), so a proof with it holds
// with the core.
std::string guaranteed_core(const std::string& core, const std::vector<Port>& ports) {
  const auto find = [&](const std::string& n) -> const Port& {
    for (const Port& p : ports)
      if (p.name == n && p.output) return p;
    throw std::runtime_error(std::string(TOPO_BOARD_MUTANTS_CORE) + ": no output " + n +
                             ", which the assume-guarantee step's guarantee names");
  };
  if (find(guarantee_valid).width != 1)
    throw std::runtime_error(std::string(TOPO_BOARD_MUTANTS_CORE) + ": " + guarantee_valid + " is not one bit");
  std::set<std::string> gated;
  for (const char* g : guarantee_gated) gated.insert(find(g).name);
  std::ostringstream v;
  v << "// Written by the board's mutant proofs (tests/board/mutants/board_mutants_equiv.cpp) from\n"
    << "// " << TOPO_BOARD_MUTANTS_CORE << "'s port list: the core with the guarantee as its form.\n"
    << "module " << core << "_guaranteed (\n";
  for (std::size_t i = 0; i < ports.size(); ++i) {
    const Port& p = ports[i];
    v << "  " << (p.output ? "output" : "input ") << " wire ";
    if (p.width > 1) v << "[" << p.width - 1 << ":0] ";
    v << p.name << (i + 1 < ports.size() ? ",\n" : "\n");
  }
  v << ");\n";
  for (const std::string& g : gated) v << "  wire [" << find(g).width - 1 << ":0] free_" << g << ";\n";
  v << "  " << core << " u_free (";
  for (std::size_t i = 0; i < ports.size(); ++i) {
    const std::string& n = ports[i].name;
    v << (i ? ", " : "") << "." << n << "(" << (gated.count(n) ? "free_" + n : n) << ")";
  }
  v << ");\n";
  for (const std::string& g : gated)
    v << "  assign " << g << " = free_" << g << " & {" << find(g).width << "{" << guarantee_valid << "}};\n";
  v << "endmodule\n";
  return v.str();
}

// The board top alone (the mutant's module): its submodules (the counters, the DDR registers,
// the core) cut out by expose -evert, their inputs outputs of the top (compared), their outputs
// free inputs, the same in both copies; with `assume_guarantee`, the core replaced first by
// guaranteed_core (its own instance of the core cut out the same way), so that only its gated
// outputs are constrained, to the guarantee's form. Equal outputs and equal submodule inputs
// under any such submodule outputs imply equal behaviour with the real submodules (the same on
// both sides, every one of them unmutated: the mutant is the top's), the core's outputs among
// those it can give when the guarantee holds for it.
PdrOutcome board_top_by_pdr(const ListedMutation& mu, const fs::path& work, bool assume_guarantee) {
  const auto [core, ports] = core_ports();
  std::ostringstream setup;
  setup << drawing_preamble();
  if (assume_guarantee) {
    const fs::path contract = work / "guaranteed_core.v";
    {
      std::ofstream out(contract);
      out << guaranteed_core(core, ports);
    }
    setup << "read_verilog " << contract.string() << "\n"
          << "select -assert-count 1 " << board_top << "/t:" << core << "\n"
          << "chtype -set " << core << "_guaranteed " << board_top << "/t:" << core << "\n"
          << "proc\n";
  }
  // Every module but the top (and the guaranteed core, inlined) kept whole, then cut out.
  setup << "setattr -mod -set keep_hierarchy 1 * " << board_top << " %d"
        << (assume_guarantee ? " " + core + "_guaranteed %d" : std::string()) << "\n"
        << "hierarchy -top " << board_top << "\nflatten\n"
        << "expose -evert " << board_top << "/c:* " << board_top << "/t:$* %d\n"
        << "select -assert-none " << board_top << "/c:* " << board_top << "/t:$* %d\n";
  // The top lowered once, before its copy (its read multiplexers' wide shifts take most of the
  // time): every cell but the mutated one, which the mutation needs as the list names it (the
  // select fails the run if it is gone); every register 0 at power-up first, so that wreduce
  // keeps a register whose constant next state differs from it.
  const std::string others = std::string(board_top) + "/c:* " + board_top + "/c:" + mu.cell + " %d";
  setup << "setundef -zero -init\nopt_expr " << others << "\nwreduce " << others << "\nopt_clean\n"
        << "techmap " << others << "\nopt_expr " << others << "\nopt_clean\n"
        << "select -assert-count 1 " << board_top << "/c:" << mu.cell << "\n";
  return pdr_on_module_miter(setup.str(), board_top, mu, work, assume_guarantee ? "guaranteed" : "top");
}

// The guarantee's proof on the board's core, once per process (the proofs of several mutants
// may ask at once).
const GuaranteeProof& board_core_guarantee() {
  static std::mutex mutex;
  static std::optional<GuaranteeProof> proof;
  std::lock_guard<std::mutex> lock(mutex);
  if (!proof) proof = prove_core_guarantee();
  return *proof;
}

}  // namespace

EquivResult prove_board_mutant_locally(int id, bool with_board_top) {
  const ListedMutation mu = listed_mutation(id);
  const std::string& module = mu.module;
  const std::string& cell = mu.cell;
  const std::string preamble = drawing_preamble();
  const fs::path work = fs::path(TOPO_BOARD_MUTANTS_WORK) / std::to_string(id);
  fs::create_directories(work);
  EquivResult res;
  // The cell alone (its constant inputs kept).
  const fs::path log = work / "local.log";
  res.log = log.string();
  res.method = "local";
  if (cut_equals_its_mutation(preamble, mu, cell, "local_cell", "select -assert-count 1 local_cell/c:*\n",
                              "select -assert-min 3 gate_local_cell/c:*\n", work / "local.ys", log)) {
    res.verdict = EquivResult::Verdict::equivalent;
    res.detail = "the mutated cell " + cell + " of " + module + " equals the unmutated one for every input";
    return res;
  }
  res.verdict = EquivResult::Verdict::unknown;
  res.detail = "the mutated cell alone differs from the unmutated one, or is not combinational";
  // The cell with its combinational input cone (Yosys %cie*: every combinational cell that
  // drives it, up to flip-flops, memories, submodules and the module's ports): a difference of
  // the cell that its own inputs can never show (a read multiplexer's data bit at an offset its
  // index computation cannot reach) is proven harmless here, and the cone's inputs are still
  // free, so the proof holds wherever the cone is.
  const fs::path cone_log = work / "cone.log";
  if (cut_equals_its_mutation(preamble, mu, cell + " %cie*", "local_cone",
                              "select -assert-min 2 local_cone/c:*\n", "", work / "cone.ys", cone_log)) {
    res.verdict = EquivResult::Verdict::equivalent;
    res.method = "cone";
    res.log = cone_log.string();
    res.detail = "the mutated cell " + cell + " of " + module + " with its combinational input cone "
                 "equals the unmutated cone for every input";
    return res;
  }
  res.detail += "; with its combinational input cone too";
  if (module == board_top) {
    if (!with_board_top) return res;
    // A cell of the board top: the top alone, sequentially, with the core's guarantee.
    const EquivResult top = prove_board_top_mutant(id);
    if (top.verdict == EquivResult::Verdict::equivalent) return top;
    res.detail += "; " + top.detail;
    res.log = top.log;
    return res;
  }
  if (module.rfind("topo_veto_board_counter_w", 0) != 0) return res;
  // A counter's cell: the counter alone (a few dozen flip-flops), the unmutated module against
  // the mutated one (behind its own selector tied to 1), from the power-up state, every
  // register 0, which is also the state its clear loads (every register of the counter is
  // cleared by clr_i), so that it covers every state the counter reaches on the board; any
  // inputs on every cycle. ABC's PDR finds the invariant itself (a counter's mutant may be
  // harmless only because a segment above the lowest never steps on two cycles in a row).
  const PdrOutcome pdr = pdr_on_module_miter(preamble + "hierarchy -top " + module + "\n", module, mu, work, "module");
  res.log = pdr.log;
  if (pdr.proved) {
    res.verdict = EquivResult::Verdict::equivalent;
    res.method = "module";
    res.detail = "the mutated " + module + " equals the unmutated one from power-up (every register 0, "
                 "as its clear leaves it) for any inputs (ABC pdr on the miter of the module alone)";
  } else {
    res.detail += pdr.ran ? "; the counter alone differs, or ABC's PDR did not conclude within 30 s"
                          : "; the counter's module proof did not run (Yosys log " + pdr.log + ")";
  }
  return res;
}

GuaranteeProof prove_core_guarantee(const std::string& mutation) {
  // A folder of the process's own: every process that proves a board top mutant runs this.
  const fs::path work = fs::path(TOPO_BOARD_MUTANTS_WORK) /
                        ((mutation.empty() ? "guarantee_" : "guarantee_mutated_") + std::to_string(::getpid()));
  fs::create_directories(work);
  // The formal test's script (tests/formal/proof_patterns_gated.ys.in), its one placeholder
  // filled in as run_proof.cmake does.
  std::string text = read_file(TOPO_BOARD_MUTANTS_GUARANTEE_SCRIPT);
  const std::string marker = "\n@MUTATION@\n";
  const std::size_t at = text.find(marker);
  if (at == std::string::npos)
    throw std::runtime_error(std::string(TOPO_BOARD_MUTANTS_GUARANTEE_SCRIPT) + ": no line @MUTATION@");
  text.replace(at, marker.size(), mutation.empty() ? "\n# (no mutation: the core as written)\n"
                                                   : "\nscript " + mutation + "\n");
  if (text.find('@') != std::string::npos)
    throw std::runtime_error(std::string(TOPO_BOARD_MUTANTS_GUARANTEE_SCRIPT) +
                             ": a placeholder other than @MUTATION@, which this proof does not fill in");
  const fs::path proof = work / "proof.ys", script = work / "guarantee.ys", log = work / "guarantee.log",
                 aiger = work / "guarantee.aig", abc_log = work / "guarantee_pdr.log";
  {
    std::ofstream out(proof);
    out << text;
  }
  // The harness instantiates the core through its generated include, as in the formal test.
  const fs::path inst = TOPO_BOARD_MUTANTS_CORE_INST;
  const std::string read = "read_verilog -sv -I" + inst.parent_path().string() + " -DCORE_INST=\"" +
                           inst.filename().string() + "\" ";
  fs::remove(aiger);
  {
    std::ofstream out(script);
    out << read << TOPO_BOARD_MUTANTS_CORE << "\n"
        << read << TOPO_BOARD_MUTANTS_GUARANTEE_HARNESS << "\n"
        << "script " << proof.string() << "\n"
        << "script " << TOPO_BOARD_MUTANTS_AIGER_LOWER << "\n"
        << "write_aiger -zinit " << aiger.string() << "\n";
  }
  GuaranteeProof g;
  g.log = log.string();
  const std::string what = "ABC pdr on " + std::string(TOPO_BOARD_MUTANTS_GUARANTEE_HARNESS) + " with " +
                           TOPO_BOARD_MUTANTS_GUARANTEE_SCRIPT + " (the proof of the formal tests "
                           "formal_induct_patterns_gated*) around " + TOPO_BOARD_MUTANTS_CORE +
                           (mutation.empty() ? std::string() : " mutated by " + mutation);
  if (run_yosys(script, log) != 0 || !fs::exists(aiger)) {
    g.detail = what + ": not run, Yosys failed (log " + log.string() + ")";
    return g;
  }
  const int abc_rc = run_abc_pdr(aiger, abc_log);
  const std::string abc = read_file(abc_log);
  g.log = abc_log.string();
  g.proven = abc_rc == 0 && abc.find("Property proved.") != std::string::npos;
  // A folder of each process: the core's AIG and Yosys's log (half a megabyte) kept only as the
  // evidence of a failure.
  fs::remove(aiger);
  if (g.proven) fs::remove(log);
  g.detail = what + (g.proven ? ": proved from the iCE40's power-up (every register 0), rst_i and every "
                                "input free on every cycle"
                              : abc.find("was asserted in frame") != std::string::npos
                                    ? ": a counterexample (log " + abc_log.string() + ")"
                                    : ": ABC's PDR did not conclude within 30 s (log " + abc_log.string() + ")");
  return g;
}

EquivResult prove_board_top_mutant(int id, bool assume_guarantee) {
  const ListedMutation mu = listed_mutation(id);
  if (mu.module != board_top)
    throw std::invalid_argument("board mutant " + std::to_string(id) + " is one of " + mu.module +
                                ", not of the board top " + board_top);
  const fs::path work = fs::path(TOPO_BOARD_MUTANTS_WORK) / std::to_string(id);
  fs::create_directories(work);
  std::string without;  // why the guarantee is not assumed after all
  const GuaranteeProof* guarantee = nullptr;
  if (assume_guarantee) {
    guarantee = &board_core_guarantee();
    if (!guarantee->proven) {
      without = "the core's guarantee not proven (" + guarantee->detail + "), so not assumed; ";
      assume_guarantee = false;
    }
  }
  const PdrOutcome pdr = board_top_by_pdr(mu, work, assume_guarantee);
  EquivResult res;
  res.log = pdr.log;
  res.method = assume_guarantee ? "assume-guarantee" : "top";
  const std::string claim =
      "the mutated " + std::string(board_top) + " alone (its counters, DDR registers and core cut out: "
      "their inputs compared, their outputs free) equals the unmutated one from power-up (every "
      "register 0) for any inputs" +
      (assume_guarantee ? std::string(", the core's ") + guarantee_gated[0] + " and " + guarantee_gated[1] +
                              " 0 while its " + guarantee_valid + " is 0" : std::string());
  if (pdr.proved) {
    res.verdict = EquivResult::Verdict::equivalent;
    res.detail = without + claim + " (ABC pdr on the miter of the top alone)" +
                 (assume_guarantee ? "; that guarantee: " + guarantee->detail : std::string());
  } else {
    res.verdict = EquivResult::Verdict::unknown;
    res.detail = without + (pdr.ran ? "not shown that " + claim + " (a counterexample, or ABC's PDR did "
                                      "not conclude within 30 s)"
                                    : "the board top's proof did not run (Yosys log " + pdr.log + ")");
  }
  return res;
}

EquivResult prove_board_mutant_equivalent(int id, int depth) {
  if (id < 1 || id > static_cast<int>(board_mutants().size()))
    throw std::out_of_range("board mutant " + std::to_string(id) + ": ids are 1.." +
                            std::to_string(board_mutants().size()));
  if (EquivResult local = prove_board_mutant_locally(id); local.verdict == EquivResult::Verdict::equivalent)
    return local;
  // The bounded search holds both copies of the whole board per step (about 0.5 GB a step:
  // 40 steps ran out of 24 GB); 24 steps (12 cycles) reach a read after the reset.
  if (depth <= 0) depth = 24;
  const fs::path work = fs::path(TOPO_BOARD_MUTANTS_WORK) / std::to_string(id);
  fs::create_directories(work);
  EquivResult res;

  // Left out of the matching from the start: the selector and every mutant's enable (the
  // comparisons of mutsel, `assign _N_ = mutsel == W'hK;`), which differ by construction.
  std::set<std::string> left_out = {"mutsel"};
  {
    const std::string netlist = read_file(TOPO_BOARD_MUTANTS_NETLIST);
    const std::regex enable(R"(assign (\S+) = mutsel == )");
    for (std::sregex_iterator it(netlist.begin(), netlist.end(), enable), end; it != end; ++it)
      left_out.insert((*it)[1].str());
    if (left_out.size() < 2) throw std::runtime_error("no mutant enables in the netlist");
  }
  const std::regex unproven_re(R"(Unproven \$equiv \S+ \\(\S+)_gold)");
  const std::regex counts_re(R"(Of those cells (\d+) are proven and (\d+) are unproven)");
  for (int round = 0; round < 6; ++round) {
    const fs::path bl = work / "blacklist.txt";
    {
      std::ofstream out(bl);
      for (const std::string& n : left_out) out << n << '\n';
    }
    const fs::path script = work / ("induct" + std::to_string(round) + ".ys");
    const fs::path log = work / ("induct" + std::to_string(round) + ".log");
    {
      std::ofstream out(script);
      out << prepare(id) << "equiv_make -blacklist " << bl.string() << " gold gate equiv\n"
          << "hierarchy -top equiv\nequiv_simple\nequiv_induct -seq 1\ntee -o " << (work / "status.txt").string()
          << " equiv_status\n";
    }
    res.log = log.string();
    if (run_yosys(script, log) != 0)
      throw std::runtime_error("yosys failed on " + script.string() + ", see " + log.string());
    const std::string status = read_file(work / "status.txt");
    std::smatch m;
    if (!std::regex_search(status, m, counts_re))
      throw std::runtime_error("no equiv_status summary in " + (work / "status.txt").string());
    if (std::stoul(m[2].str()) == 0) {
      bool output_left_out = false;
      for (const std::string& n : left_out) output_left_out |= is_output(n);
      if (!output_left_out) {
        res.verdict = EquivResult::Verdict::equivalent;
        res.method = "induction";
        res.detail = std::to_string(left_out.size() - 1) + " nets left out of the matching";
        return res;
      }
      break;
    }
    std::size_t before = left_out.size();
    bool output = false;
    for (std::sregex_iterator it(status.begin(), status.end(), unproven_re), end; it != end; ++it) {
      left_out.insert((*it)[1].str());
      output |= is_output((*it)[1].str());
    }
    if (output || left_out.size() == before) break;
  }

  // A bounded search for the difference, from power-up through a reset.
  const fs::path script = work / "bmc.ys";
  const fs::path log = work / "bmc.log";
  {
    std::ofstream out(script);
    out << prepare(id) << "miter -equiv -flatten -make_outputs -ignore_gold_x gold gate miter\n"
        << "hierarchy -top miter\n"
        << "sat -seq " << depth << " -prove trigger 0 -set-init-zero -set-at 1 in_rst_ni 0 "
        << "-show-outputs -dump_vcd " << (work / "counterexample.vcd").string() << " miter\n";
  }
  res.log = log.string();
  run_yosys(script, log);
  const std::string text = read_file(log);
  if (text.find("SAT proof finished - no model found: SUCCESS") != std::string::npos) {
    res.verdict = EquivResult::Verdict::unknown;
    res.method = "bounded " + std::to_string(depth);
    res.detail = "no difference within " + std::to_string(depth) +
                 " steps (half cycles) from reset, not proven by induction";
    return res;
  }
  if (text.find("model found") == std::string::npos)
    throw std::runtime_error("yosys failed on " + script.string() + ", see " + log.string());
  // The first step at which a gold and a gate output differ, from the model's table.
  std::istringstream lines(text);
  std::string line;
  std::map<std::string, std::map<int, std::string>> values;  // signal -> step -> value
  const std::regex row(R"(^\s*(\d+)\s+\\((gold|gate)_(\S+))\s+\S+\s+\S+\s+(\S+)\s*$)");
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_match(line, m, row)) values[m[3].str() + " " + m[4].str()][std::stoi(m[1].str())] = m[5].str();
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
  res.detail = first < 0 ? "counterexample in " + (work / "counterexample.vcd").string()
                         : "differs at step " + std::to_string(first) + " (half cycles from " +
                               "power-up, reset in step 1): " + what + "; trace " +
                               (work / "counterexample.vcd").string();
  return res;
}

}  // namespace topo::board_mutants
