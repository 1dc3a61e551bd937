// topo-mutants: how much breakage the checks notice. Every single-point mutant of the core (at
// each supported clock) runs against the co-simulation's checks in one compiled model per
// clock (topo_tb/core_mutants.hpp); each survivor then goes to a Yosys equivalence proof
// against the unmutated design: proven equivalent (harmless), or undetected. The report gives
// per module and kind the mutants run, killed, proven equivalent and undetected, and lists
// every undetected mutant; the exit code is 0 only when none is left and the unmutated design
// passes every check.
#include <boost/program_options.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <time.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

#include "topo/cli.hpp"
#include "topo/tables.hpp"
#include "topo/timing_contract.hpp"
#include "board_mutants.hpp"  // tests/board/mutants: the board's Yosys mutants
#include "topo_tb/abc_pdr.hpp"
#include "topo_tb/core_mutants.hpp"
#include "topo_tb/mutant_draw.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

using topo::tb::MutantRecord;
using topo::tb::MutantVerdict;

// The equivalence proof's answer for a survivor.
struct Equivalence {
  bool equivalent = false;
  std::string detail;  // how it was proven, or the counterexample / why no proof was found
};

// One compiled model and its mutants: the core at one clock, or the board.
struct Target {
  std::string module;  // "core" or "board"
  int clock_mhz = 0;   // the core's clock; the board runs the board clock's core
  std::vector<MutantRecord> mutants;
  std::function<MutantVerdict(int)> run;
  std::function<Equivalence(int)> prove;
  // Mutants of one non-empty group (the core's reset values of one register) are decided
  // before the checks, most of them more cheaply than by every check: first_checks (the
  // cheapest checks) runs on each, then prove_group proves the group's survivors of those
  // together (`whole`: none of the group was killed), all before the checks start. The
  // mutants it proves are not checked further; the others run every check.
  std::function<std::string(const MutantRecord&)> first_proof_group;
  std::function<MutantVerdict(int)> first_checks;
  std::function<std::map<int, Equivalence>(const std::vector<int>&, bool whole)> prove_group;
  // Sets of survivors proven together first: together_sets divides the survivors' ids into
  // the sets (the core's reset values of one register; runs of its logic mutants), and
  // prove_together gives those of a set that it proves; the others are proven alone.
  std::function<std::vector<std::vector<int>>(const std::vector<int>&)> together_sets;
  std::function<std::map<int, Equivalence>(const std::vector<int>&)> prove_together;

  std::string label() const {
    return module == "board" ? std::string("board") : module + " " + std::to_string(clock_mhz) + " MHz";
  }
};

enum class Status { killed, equivalent, undetected, known };

struct Outcome {
  const Target* target = nullptr;
  const MutantRecord* mutant = nullptr;
  Status status = Status::killed;
  std::string check;   // the killer, or "equivalence"
  std::string detail;  // the undetected mutant's evidence
  double check_seconds = 0;  // CPU seconds of its thread in the checks
  double proof_seconds = 0;  // wall seconds of its proof (Yosys runs in child processes)
  std::string killer;        // the check that killed it, kept when the proof overwrites `check`
};

struct Options {
  std::string module = "all";
  int clock_mhz = 0;  // 0: every supported clock
  std::int64_t sample = 0;
  std::uint64_t seed = 1;
  int jobs = 0;
  std::string json;
  int equivalence_steps = 8;
  double proof_budget = 60;  // CPU seconds per survivor of the core
  bool quiet = false;
  bool list = false;
  bool prove_only = false;  // with --id: the proof alone, the checks not run
  bool prove = true;
  std::string prove_module = "all";  // whose survivors the proof is tried on
  std::string board_proof = "full";  // the board's: "local" (the mutated cell alone) or "full"
  std::string proof_engine = "induction";  // the core's: "induction" (then PDR) or "pdr" alone
  int id = 0;  // one mutant only
  std::string known_survivors;  // the reviewed list of survivors not yet killed or proven
  std::string kind;  // only the mutants of this kind ("": every kind)
  std::string signal;  // only the mutants of this signal ("": every signal)
};

// A survivor listed in the reviewed file: by module, clock, kind, signal and change (not by
// id, which moves when the netlist does), with why it is not killed yet.
struct KnownSurvivor {
  std::string key;
  std::string why;
  int line = 0;
};

std::string survivor_key(const std::string& module, int clock_mhz, const MutantRecord& m) {
  return module + "\t" + std::to_string(clock_mhz) + "\t" + m.kind + "\t" + m.signal + "\t" + m.change;
}

// Lines "module<TAB>clock<TAB>kind<TAB>signal<TAB>change<TAB>why"; '#' starts a comment line.
std::map<std::string, KnownSurvivor> read_known_survivors(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::map<std::string, KnownSurvivor> known;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::istringstream s(line);
    for (std::string f; std::getline(s, f, '\t');) fields.push_back(f);
    if (fields.size() != 6 || fields[5].empty())
      throw std::runtime_error(path + ":" + std::to_string(n) +
                               ": expected module, clock, kind, signal, change and why, tab-separated");
    const std::string key = fields[0] + "\t" + fields[1] + "\t" + fields[2] + "\t" + fields[3] + "\t" + fields[4];
    if (!known.emplace(key, KnownSurvivor{key, fields[5], n}).second)
      throw std::runtime_error(path + ":" + std::to_string(n) + ": listed twice");
  }
  return known;
}

// --- The equivalence proof (Yosys) ------------------------------------------------------------

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// One Yosys run and what it cost.
struct YosysRun {
  int rc = -1;               // its exit status; -1 when a signal stopped it
  std::string text;          // its log
  double cpu = 0;            // CPU seconds (user and system) of Yosys and of what it waited for
  bool over_budget = false;  // stopped at its CPU limit
};

// Runs Yosys (`args`, a shell-quoted argument list) with at most `cpu_limit` CPU seconds (the
// kernel's RLIMIT_CPU, whole seconds; infinity: no limit) and measures the CPU time it took
// (wait4). A budget of CPU seconds, not wall-clock ones, so that a proof's verdict does not
// depend on what else runs on the machine.
YosysRun run_limited(const std::string& exec, const fs::path& log, double cpu_limit);
YosysRun run_yosys(const std::string& args, const fs::path& log, double cpu_limit) {
  return run_limited(std::string(TOPO_YOSYS) + " -q -l '" + log.string() + "' " + args + " > /dev/null 2>&1",
                     log, cpu_limit);
}

// Runs `exec` (a shell command line, which writes its log to `log`) as run_yosys runs Yosys.
YosysRun run_limited(const std::string& exec, const fs::path& log, double cpu_limit) {
  const std::string limit =
      std::isfinite(cpu_limit)
          ? std::to_string(std::max(1L, static_cast<long>(std::ceil(cpu_limit))))
          : "unlimited";
  const std::string command = "ulimit -c 0; ulimit -t " + limit + "; exec " + exec;
  fs::remove(log);
  const char* argv[] = {"/bin/sh", "-c", command.c_str(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char* const*>(argv), environ) != 0)
    throw std::runtime_error("cannot start /bin/sh for Yosys");
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0)
    if (errno != EINTR) throw std::runtime_error("lost the Yosys process");
  YosysRun r;
  r.cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
          static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.over_budget = WIFSIGNALED(status) && (WTERMSIG(status) == SIGXCPU || WTERMSIG(status) == SIGKILL);
  r.text = read_file(log);
  return r;
}

// A survivor's proof budget and what its proof has used so far.
struct ProofBudget {
  double limit = 0;  // CPU seconds
  double used = 0;
  int rounds = 0;    // Yosys inductions run
  int longest = 0;   // the longest induction tried, steps

  double left() const { return limit - used; }
  std::string summary() const {
    std::ostringstream s;
    s << rounds << (rounds == 1 ? " induction" : " inductions") << " of up to " << longest
      << (longest == 1 ? " step" : " steps") << ", " << std::fixed << std::setprecision(1) << used
      << " s CPU";
    return s.str();
  }
};

// The values of the signals a Yosys sat model shows at each of its steps (from 1), from the
// log's text after `from` (the model printed after that line).
using StepValues = std::map<int, std::map<std::string, std::string>>;
StepValues step_values(const std::string& text, std::size_t from) {
  StepValues steps;
  std::istringstream in(text.substr(from));
  for (std::string line; std::getline(in, line);) {
    std::istringstream f(line);
    std::string step, name, value;
    if (!(f >> step >> name >> value) || name.empty() || name[0] != '\\') continue;
    if (step.find_first_not_of("0123456789") != std::string::npos) continue;
    steps[std::stoi(step)][name.substr(1)] = value;
  }
  return steps;
}

// The equivalence by candidate invariants (the Houdini algorithm): the candidates are "register
// r holds the same value in both copies" for every register built twice; the claim is that
// the outputs and every remaining candidate agree on every step after a reset, by temporal
// induction from the state after one (rst_i high in the first step and free after it, so that
// a reset mid-run is covered too; every register starts with any value at power-up, the same
// in both copies: init_equal_o in the first step). A base case that fails on the outputs is a
// counterexample; one that fails on candidates only drops those (a reachable state in which
// they differ), and so does an induction step that fails (its last state); the proof then
// runs again. What remains when the induction closes is an invariant, so the
// outputs agree forever. Unlike requiring every register to converge, it proves a mutant whose
// difference stays in a register that is overwritten before any output sees it (a capture's
// accumulator, after a reset value).
struct Candidates {
  std::vector<std::string> kept;  // the candidates not dropped yet
  std::size_t all = 0;
};

// The candidates of a miter: its same_<register>_o outputs.
Candidates candidates_of(const std::string& miter) {
  Candidates c;
  const std::string marker = "output wire";
  for (std::size_t at = miter.find(marker); at != std::string::npos; at = miter.find(marker, at + 1)) {
    std::istringstream line(miter.substr(at + marker.size(), miter.find('\n', at) - at));
    std::string name;
    line >> name;
    if (name.rfind("same_", 0) == 0) c.kept.push_back(name.substr(0, name.find(',')));
  }
  c.all = c.kept.size();
  return c;
}

// What a series of rounds ended in.
struct Round {
  // stuck: the rounds ran out; no_drop: an induction failed with no candidate left to drop
  enum class End { proven, counterexample, stuck, no_drop, over_budget, error } end;
  std::string detail;
};

// Up to `rounds` rounds of it from `c` (which keeps what is left), each an induction of up to
// `steps` steps. `power_up`: the sat options of the state before the first step. Returns the
// end once there is one, `stuck` when the rounds ran out first.
Round prove_by_candidates(Candidates& c, int rounds, const std::string& power_up, int steps,
                          const std::string& read, const fs::path& dir, ProofBudget& budget) {
  const fs::path log = dir / "yosys.log";
  for (int round = 0; round < rounds; ++round) {
    if (budget.left() <= 0) return {Round::End::over_budget, ""};
    ++budget.rounds;
    budget.longest = std::max(budget.longest, steps);
    std::string props = " -prove differ_o 0 -show differ_o";
    for (const std::string& name : c.kept) props += " -prove " + name + " 1 -show " + name;
    const YosysRun y = run_yosys(
        "-p '" + read + "sat -tempinduct -seq 1 -set-at 1 rst_i 1 " + power_up + props +
            " -maxsteps " + std::to_string(steps) + " -dump_vcd " +
            (dir / "counterexample.vcd").string() + " miter'",
        log, budget.left());
    budget.used += y.cpu;
    const std::string& text = y.text;
    if (y.over_budget) return {Round::End::over_budget, ""};
    if (y.rc == 0 && text.find("Induction step proven: SUCCESS!") != std::string::npos)
      return {Round::End::proven,
              "proven by induction on the outputs and " + std::to_string(c.kept.size()) + " of the " +
                  std::to_string(c.all) + " registers built twice agreeing in both copies "
                  "(candidate invariants; Yosys sat -tempinduct on the miter)"};
    const std::size_t base = text.find("model found for base case: FAIL!");
    const std::size_t induct = text.rfind("Induction step failed.");
    const bool at_max = text.find("Reached maximum number of time steps") != std::string::npos;
    if (base == std::string::npos && !(at_max && induct != std::string::npos))
      return {Round::End::error, "the proof did not run (Yosys exit " + std::to_string(y.rc) +
                                     ", log " + log.string() + ")"};
    const StepValues model = step_values(text, base != std::string::npos ? base : induct);
    const std::map<std::string, std::string> last =
        model.empty() ? std::map<std::string, std::string>{} : model.rbegin()->second;
    if (base != std::string::npos && last.count("differ_o") && last.at("differ_o") != "0")
      return {Round::End::counterexample, "counterexample from reset (waveform " +
                                              (dir / "counterexample.vcd").string() +
                                              ", Yosys log " + log.string() + ")"};
    // A candidate false in a state of the model is dropped. The base case's states after the
    // first step (the reset) are all reachable, so every one of them refutes; an induction
    // step's earlier states are not (they only satisfy the candidates), so its last one alone.
    const auto refuted = [&](const std::string& name) {
      if (base == std::string::npos) return last.count(name) && last.at(name) == "0";
      for (const auto& [step, values] : model)
        if (step > 1 && values.count(name) && values.at(name) == "0") return true;
      return false;
    };
    std::vector<std::string> kept;
    for (const std::string& name : c.kept)
      if (!refuted(name)) kept.push_back(name);
    if (kept.size() == c.kept.size())
      return {Round::End::no_drop, "unresolved: the outputs' induction fails on states the "
                                   "agreeing registers do not exclude, within " +
                                       std::to_string(steps) + " steps (Yosys log " + log.string() + ")"};
    c.kept = kept;
  }
  return {Round::End::stuck, "candidates still refuted after " + std::to_string(budget.rounds) + " rounds"};
}

// The candidate proof's rounds after the first, at most: each costs up to a full induction.
constexpr int max_candidate_rounds = 12;

// The verdict of a proof over its budget (`log`: the Yosys log of the step that ran over).
Equivalence over_budget(const ProofBudget& budget, const fs::path& log) {
  return {false, "unresolved: over the proof budget (" + budget.summary() + " of " +
                     std::to_string(static_cast<int>(budget.limit)) + " s; Yosys log " +
                     log.string() + ")"};
}

// The miter written to `dir` and read and prepared once into Yosys's RTLIL (dir/miter.il),
// which the candidate induction's rounds and ABC's PDR read. A verdict only when that failed.
std::optional<Equivalence> prepare_miter(const std::string& miter_text, const fs::path& dir,
                                         ProofBudget& budget) {
  fs::create_directories(dir);
  std::ofstream(dir / "miter.v") << miter_text;
  const fs::path log = dir / "yosys.log", prepared = dir / "miter.il";
  // No opt_dff: it turns a flip-flop whose next state is itself and that has no reset (the
  // held constant of any reset value; a register_hold mutant of a pipeline stage) into an
  // undefined constant, which sat reads as one value: the proof would no longer be the miter's.
  const YosysRun prepare = run_yosys("-p 'read_verilog " + (dir / "miter.v").string() +
                                         "; proc; memory; opt_expr; opt_merge; opt_clean; "
                                         "write_rtlil " + prepared.string() + "'",
                                     log, budget.left());
  budget.used += prepare.cpu;
  if (prepare.over_budget) return over_budget(budget, log);
  if (prepare.rc != 0 || !fs::exists(prepared))
    return Equivalence{false, "the proof did not run (Yosys exit " + std::to_string(prepare.rc) +
                                  " reading the miter, log " + log.string() + ")"};
  return std::nullopt;
}

// The proof of one miter within `budget`, its candidates less those `refuted` (by the random
// simulation): the miter read and prepared once (Yosys's RTLIL, which
// each round reads in a fraction of the time), one round of the candidate induction; then,
// once, the claim from the iCE40's power-up (every register 0), which the report names (not
// for a reset value: with every candidate it fails at once, on the register itself); then the
// rounds left. (A first induction of one step, dropping candidates on its failures, took
// longer on the survivors measured: the candidates it drops are often ones a longer induction
// needs, so the long one had to run as well.)
Equivalence prove_miter(const std::string& miter_text, const std::vector<std::string>& refuted,
                        int steps, bool try_zero, const fs::path& dir, ProofBudget& budget) {
  if (const std::optional<Equivalence> failed = prepare_miter(miter_text, dir, budget)) return *failed;
  const fs::path log = dir / "yosys.log", prepared = dir / "miter.il";
  auto over = [&] { return over_budget(budget, log); };
  const std::string read = "read_rtlil " + prepared.string() + "; ";
  // Every register at any value at power-up, the same in both copies (init_equal_o).
  const std::string any = "-set-at 1 init_equal_o 1", zero = "-set-init-zero";
  const Candidates every = [&] {
    Candidates c = candidates_of(miter_text);
    std::vector<std::string> kept;
    for (const std::string& name : c.kept)
      if (std::find(refuted.begin(), refuted.end(), name) == refuted.end()) kept.push_back(name);
    c.kept = kept;
    return c;
  }();
  auto verdict = [&](const Round& r) {
    switch (r.end) {
      case Round::End::proven: return Equivalence{true, r.detail + ", " + budget.summary()};
      case Round::End::over_budget: return over();
      default: return Equivalence{false, r.detail + " (" + budget.summary() + ")"};
    }
  };
  Candidates c = every;
  Round r = prove_by_candidates(c, 1, any, steps, read, dir, budget);
  if (r.end != Round::End::stuck) return verdict(r);
  if (try_zero) {
    Candidates all = every;
    Round z = prove_by_candidates(all, 1, zero, steps, read, dir, budget);
    if (z.end == Round::End::proven) {
      z.detail += ", from the iCE40's power-up (every register 0) only: not shown for any power-up value";
      return verdict(z);
    }
    if (z.end == Round::End::over_budget) return verdict(z);
  }
  r = prove_by_candidates(c, max_candidate_rounds, any, steps, read, dir, budget);
  if (r.end == Round::End::stuck)
    r.detail = "unresolved: " + r.detail + " (Yosys log " + log.string() + ")";
  return verdict(r);
}

// The miter's claim by ABC's PDR, after scorr (topo::tb::abc_pdr_commands), when the candidate
// induction is unresolved or for a reset value whose register's proof failed: PDR finds the
// strengthening invariant itself (a reset value that one stage passes on to registers that
// later loads overwrite, which the inductions of up to `steps` steps do not reach). `aiger`:
// the miter as an AIG (CoreMutationRun::miter_aiger: the netlist bit-blasted, its one output
// differ_after_reset, every latch starting at 0): the claim from the iCE40's power-up (every
// register 0), with rst_i and every input free on every step (a reset at any time), on every
// cycle after the first reset (the core's contract: the board's reset synchronizer resets it
// before it runs). Written to `dir` (removed when proven), within `cpu_limit` CPU seconds
// (ABC's own -T and the kernel's limit).
Equivalence prove_by_pdr(const std::string& aiger, const fs::path& dir, double cpu_limit) {
  fs::create_directories(dir);
  const fs::path file = dir / "miter.aig", abc_log = dir / "pdr.log";
  std::ofstream(file, std::ios::binary) << aiger;
  const long seconds = static_cast<long>(std::ceil(std::max(1.0, cpu_limit)));
  // ABC's -T first; the kernel's limit a few seconds behind it.
  const YosysRun abc = run_limited(topo::tb::abc_pdr_command(TOPO_YOSYS_ABC, TOPO_ABC_CPU_CLOCK,
                                                              file.string(), seconds, abc_log.string()),
                                   abc_log, cpu_limit + 5);
  std::ostringstream used;
  used << std::fixed << std::setprecision(1) << abc.cpu << " s CPU";
  if (abc.rc == 0 && abc.text.find("Property proved.") != std::string::npos) {
    fs::remove_all(dir);
    return {true, "proven by ABC's PDR on the miter (its AIG; yosys-abc " +
                      std::string(topo::tb::abc_pdr_commands) + ", " + used.str() +
                      "), from the iCE40's power-up (every register 0) with the reset and every "
                      "input free, after the first reset: not shown for any power-up value"};
  }
  if (abc.text.find("was asserted in frame") != std::string::npos)
    return {false, "counterexample from the iCE40's power-up, by ABC's PDR (log " +
                       abc_log.string() + ")"};
  return {false, "unresolved: ABC's PDR did not conclude within " + std::to_string(seconds) +
                     " s (" + used.str() + "; log " + abc_log.string() + ")"};
}

// The candidates that the miter's random simulation refutes (CoreMutationRun::
// refuted_by_simulation), dropped before the candidate induction's first round.
constexpr int simulation_steps = 3072;

// The proofs of "any reset value" of a register, one per (clock, register) in a run, shared by
// every reset-value survivor of that register: a thread that asks for one being proven waits
// for it.
class AnyResetValueProofs {
 public:
  Equivalence get(const std::string& key, const std::function<Equivalence()>& prove) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (const auto found = proofs_.find(key); found != proofs_.end()) {
      std::shared_future<Equivalence> f = found->second;
      lock.unlock();
      return f.get();
    }
    std::promise<Equivalence> promise;
    const std::shared_future<Equivalence> f = promise.get_future().share();
    proofs_.emplace(key, f);
    lock.unlock();
    try {
      promise.set_value(prove());
    } catch (const std::exception& error) {
      promise.set_value({false, std::string("the proof could not be set up: ") + error.what()});
    }
    return f.get();
  }

  // The answer for `key` known without a proof (a bit of the register killed: some reset value
  // matters), unless a proof already gave one.
  void record(const std::string& key, const Equivalence& known) {
    std::promise<Equivalence> promise;
    promise.set_value(known);
    std::lock_guard<std::mutex> lock(mutex_);
    proofs_.emplace(key, promise.get_future().share());
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_future<Equivalence>> proofs_;
};

// The key of a reset_value mutant's register in AnyResetValueProofs.
std::string any_reset_key(const topo::tb::CoreMutationRun& run, const MutantRecord& mutant) {
  return std::to_string(run.clock_mhz()) + " " + mutant.signal;
}

// The sets of survivors whose proof together was tried, so that none is tried twice (before
// the checks and after them, when the checks killed none of the set's).
class TriedSets {
 public:
  // Whether `ids` of the run at `clock_mhz` is tried for the first time.
  bool first_try(int clock_mhz, const std::vector<int>& ids) {
    std::lock_guard<std::mutex> lock(mutex_);
    return tried_.insert({clock_mhz, ids}).second;
  }

 private:
  std::mutex mutex_;
  std::set<std::pair<int, std::vector<int>>> tried_;
};

// The proof that every reset value of a reset_value mutant's register is harmless (the miter
// of hls/gen/mutants.hpp with any reset value), one per (clock, register) in a run, shared
// through `any_reset`: by the candidate induction from any power-up state (half the budget),
// or with `pdr_only` by ABC's PDR from the iCE40's power-up.
Equivalence prove_any_reset_value(const topo::tb::CoreMutationRun& run, const MutantRecord& mutant,
                                  int steps, double budget_s, bool pdr_only, const fs::path& work,
                                  AnyResetValueProofs& any_reset) {
  const Equivalence any = any_reset.get(any_reset_key(run, mutant), [&] {
    const fs::path dir = work / ("core_" + std::to_string(run.clock_mhz()) + "_" +
                                 std::to_string(mutant.id) + "_any_reset_value");
    if (pdr_only) return prove_by_pdr(run.miter_aiger(mutant.id, true), dir, budget_s);
    ProofBudget own{budget_s / 2};
    Equivalence e = prove_miter(run.miter_verilog(mutant.id, true),
                                run.refuted_by_simulation(mutant.id, true, simulation_steps),
                                steps, false, dir, own);
    if (e.equivalent) fs::remove_all(dir);
    return e;
  });
  if (!any.equivalent) return any;
  return {true, "every reset value of " + mutant.signal + " (a free constant in the mutant's "
                "copy, one proof per register and clock): " + any.detail};
}

// A core survivor's proof (the miter of hls/gen/mutants.hpp, only the mutant's reach built
// twice, proven by prove_miter) within `budget_s` CPU seconds. A reset value first gets the
// proof of its register at any reset value, which proves every reset-value mutant of that
// register at once (shared through `any_reset`); only when that one fails, its own.
Equivalence prove_core(const topo::tb::CoreMutationRun& run, const MutantRecord& mutant, int steps,
                       double budget_s, bool pdr_only, const fs::path& work,
                       AnyResetValueProofs& any_reset) {
  const std::string name = "core_" + std::to_string(run.clock_mhz()) + "_" + std::to_string(mutant.id);
  const fs::path dir = work / name;
  // ABC's PDR on the mutant's own miter (in a folder of its own: the induction's stays).
  const auto pdr_on_own_miter = [&] {
    return prove_by_pdr(run.miter_aiger(mutant.id, false), work / (name + "_pdr"), budget_s);
  };
  std::string any_detail;
  // A reset value from here on is one whose register's proof at any reset value failed.
  const bool any_reset_failed = mutant.kind == "reset_value";
  if (any_reset_failed) {
    const Equivalence any = prove_any_reset_value(run, mutant, steps, budget_s, pdr_only, work, any_reset);
    if (any.equivalent) return any;
    any_detail = "; at any reset value of " + mutant.signal + ": " + any.detail;
  }
  if (pdr_only) {
    // --proof-engine pdr: ABC's PDR on the mutant's own miter, nothing else.
    Equivalence e = pdr_on_own_miter();
    if (!e.equivalent) e.detail += any_detail;
    return e;
  }
  ProofBudget budget{budget_s};
  const auto unresolved = [](const Equivalence& v) { return v.detail.rfind("unresolved", 0) == 0; };
  // A reset value whose register's proof at any value failed (a counterexample: another
  // reset value matters; or unresolved): the candidate induction of the one value gets stuck
  // on the same registers, so ABC's PDR on its miter first (with a budget of its own; seconds
  // after scorr), and the induction only when PDR does not conclude.
  if (any_reset_failed) {
    const Equivalence pdr = pdr_on_own_miter();
    if (pdr.equivalent || !unresolved(pdr)) return {pdr.equivalent, pdr.detail + any_detail};
    any_detail = "; " + pdr.detail + any_detail;
  }
  Equivalence e = prove_miter(run.miter_verilog(mutant.id),
                              run.refuted_by_simulation(mutant.id, false, simulation_steps), steps,
                              mutant.kind != "reset_value", dir, budget);
  // Unresolved (not a counterexample): ABC's PDR on the same miter, with a budget of its own.
  if (!any_reset_failed && !e.equivalent && unresolved(e)) {
    const Equivalence pdr = pdr_on_own_miter();
    if (pdr.equivalent)
      e = {true, pdr.detail + " (the candidate induction: " + e.detail + ")"};
    else
      e.detail += "; " + pdr.detail;
  }
  if (e.equivalent)
    fs::remove_all(dir);
  else
    e.detail += any_detail;
  return e;
}

// Reset-value survivors of one register (`ids`: those of the first checks, before the checks,
// or of every check, after them), proven together by ABC's PDR on one miter (hls/gen/
// mutants.hpp reset_values_miter: each surviving bit's reset value free at once) within
// `budget_s` CPU seconds: some bit of the register matters (a check killed it), so its proof at
// any reset value cannot hold, but the bits that the checks left alone are usually harmless
// together, and one proof then stands for all. Nothing when it fails (then each is checked,
// or proven alone) or when the same set was tried before (`tried`).
// The CPU seconds a proof of a register's survivors together may take (at most the budget of
// one survivor's): where it holds, it takes seconds (100 MHz: 38 bits of m1_memory_word_q in
// 1.9 s); where the bits' effects must be ruled out one by one (100 MHz: 19 bits of
// m1_sync0_q, 7 s each alone), PDR did not conclude in 300 s, and the time is better spent on
// each alone.
constexpr double together_budget_s = 20;

std::map<int, Equivalence> prove_reset_values_together(const topo::tb::CoreMutationRun& run,
                                                       const std::vector<int>& ids, double budget_s,
                                                       const fs::path& work, TriedSets& tried) {
  if (!tried.first_try(run.clock_mhz(), ids)) return {};
  const MutantRecord& first = run.mutants().at(ids.front() - 1);
  const fs::path dir = work / ("core_" + std::to_string(run.clock_mhz()) + "_" +
                               std::to_string(first.id) + "_reset_values_" + std::to_string(ids.size()));
  const Equivalence e = prove_by_pdr(run.reset_values_miter_aiger(ids), dir,
                                     std::min(budget_s, together_budget_s));
  if (!e.equivalent) {
    fs::remove_all(dir);  // a counterexample of the set says nothing of any one bit
    return {};
  }
  std::map<int, Equivalence> proven;
  for (int id : ids)
    proven[id] = {true, "with every other reset value of " + first.signal + " that survived (" +
                            std::to_string(ids.size()) + " bits, each reset value free at once, "
                            "one proof): " + e.detail};
  return proven;
}

// The proof before the checks of a register's reset values that survived the first checks
// (Target::prove_group): with `whole` (the first checks killed none of them), the register's
// proof at any reset value, which proves every bit at once (with a survivor's budget: at
// 400 MHz, four registers took 23 to 51 s of CPU); otherwise (some bit matters, so
// that proof cannot hold) the survivors together, by ABC's PDR only (as every set: see
// core_together_sets's caller). The survivors it proves, each with how.
std::map<int, Equivalence> prove_reset_value_group(const topo::tb::CoreMutationRun& run,
                                                   const std::vector<int>& ids, bool whole,
                                                   const Options& o, const fs::path& work,
                                                   AnyResetValueProofs& any_reset, TriedSets& tried) {
  const MutantRecord& first = run.mutants().at(ids.front() - 1);
  if (!whole) {
    any_reset.record(any_reset_key(run, first),
                     {false, "not proven: the first checks kill a reset value of " + first.signal});
    return o.proof_engine == "pdr" ? prove_reset_values_together(run, ids, o.proof_budget, work, tried)
                                   : std::map<int, Equivalence>{};
  }
  // With every bit of the register here (not a sample's few), the same claim as their set's
  // (every bit free): not tried again after the checks.
  const auto bits = std::count_if(run.mutants().begin(), run.mutants().end(), [&](const MutantRecord& m) {
    return m.kind == "reset_value" && m.signal == first.signal;
  });
  if (static_cast<std::size_t>(bits) == ids.size()) tried.first_try(run.clock_mhz(), ids);
  const Equivalence e = prove_any_reset_value(run, first, o.equivalence_steps, o.proof_budget,
                                              o.proof_engine == "pdr", work, any_reset);
  std::map<int, Equivalence> proven;
  if (e.equivalent)
    for (int id : ids) proven[id] = e;
  return proven;
}

// The sizes of the sets of logic survivors proven together. PDR's time grows faster than the
// set (100 MHz operators: 8 in 0.6 s of CPU, 15 in 1.4 s, 29 in 2.5 s, 58 in 19 s; one alone
// about 1 s, most of it signal correspondence on the whole core), and a larger set more
// likely holds two mutants that together differ: runs of max_logic_set in id order (near in
// the netlist), halved where a set fails, down to min_logic_set.
constexpr std::size_t max_logic_set = 24;
constexpr std::size_t min_logic_set = 6;

// The core's sets of survivors (`ids`, in id order) proven together: the reset values of
// each register with two or more, and runs of the logic mutants (the node kinds and
// register_hold: those behind the selector of logic_mutants_miter).
std::vector<std::vector<int>> core_together_sets(const topo::tb::CoreMutationRun& run,
                                                 const std::vector<int>& ids) {
  std::map<std::string, std::vector<int>> registers;
  std::vector<int> logic;
  for (int id : ids) {
    const MutantRecord& m = run.mutants().at(id - 1);
    if (m.kind == "reset_value")
      registers[m.signal].push_back(id);
    else if (m.kind != "rom_bit" && m.kind != "named")
      logic.push_back(id);
  }
  std::vector<std::vector<int>> sets;
  for (auto& [name, bits] : registers)
    if (bits.size() > 1) sets.push_back(std::move(bits));
  // Runs of as near max_logic_set as the survivors divide into.
  const std::size_t runs = (logic.size() + max_logic_set - 1) / max_logic_set;
  for (std::size_t k = 0; k < runs; ++k) {
    const auto from = logic.begin() + static_cast<std::ptrdiff_t>(logic.size() * k / runs);
    const auto to = logic.begin() + static_cast<std::ptrdiff_t>(logic.size() * (k + 1) / runs);
    if (static_cast<std::size_t>(to - from) >= min_logic_set) sets.emplace_back(from, to);
  }
  return sets;
}

// Logic survivors of the core (`ids`), proven together by ABC's PDR on one miter
// (hls/gen/mutants.hpp logic_mutants_miter: every one behind a selector free in every cycle)
// within together_budget_s of CPU; where that fails, each half of the set likewise, down to
// min_logic_set. The survivors it proves, each with how.
std::map<int, Equivalence> prove_logic_mutants_together(const topo::tb::CoreMutationRun& run,
                                                        const std::vector<int>& ids, double budget_s,
                                                        const fs::path& work) {
  std::map<int, Equivalence> proven;
  const std::function<void(std::vector<int>)> prove = [&](std::vector<int> set) {
    if (set.size() < min_logic_set) return;
    const fs::path dir = work / ("core_" + std::to_string(run.clock_mhz()) + "_" +
                                 std::to_string(set.front()) + "_logic_" + std::to_string(set.size()));
    const Equivalence e = prove_by_pdr(run.logic_mutants_miter_aiger(set), dir,
                                       std::min(budget_s, together_budget_s));
    if (e.equivalent) {
      for (int id : set)
        proven[id] = {true, "with " + std::to_string(set.size() - 1) + " other logic survivors, "
                            "each behind a selector free in every cycle (one proof): " + e.detail};
      return;
    }
    fs::remove_all(dir);  // a counterexample of the set says nothing of any one
    const auto half = set.begin() + static_cast<std::ptrdiff_t>(set.size() / 2);
    prove(std::vector<int>(set.begin(), half));
    prove(std::vector<int>(half, set.end()));
  };
  prove(ids);
  return proven;
}

// --- The Az age proofs as a check ----------------------------------------------------------------

// The unbounded proofs of the Az age (tests/formal: az_age_checker.sv, proof_az_age.ys.in, the
// tests formal_induct_az_age and formal_induct_az_stale), run on a survivor of the lockstep whose
// change reaches what they observe. The lockstep cannot reach an age above 255 ms (25.6 M steps
// at 100 MHz); the proofs cover every age in seconds. A mutant on which they fail (a
// counterexample from reset, or an induction that no longer closes) fails those tests: killed.
class AzAgeProof {
 public:
  AzAgeProof(const topo::tb::CoreMutationRun& run, fs::path work) : run_(run), work_(std::move(work)) {}

  // What the checker observes: its probes of the core (proof_az_age.ys.in) and az_stale_o.
  bool applies(int id) const {
    return run_.reaches(id, {"az_age", "ms_cycle_count", "ms_wrap_count", "ms_tick"}, {"az_stale"});
  }

  // The verdict after the lockstep's (which `v` is): killed when the proofs fail on the mutant.
  // They must hold on the unmutated core first (proven once), or a failure means nothing.
  topo::tb::MutantVerdict check(int id, topo::tb::MutantVerdict v) {
    std::call_once(core_once_, [this] {
      const Result core = prove(0);
      if (core.outcome != Outcome::proven)
        core_error_ = "the Az age proofs do not hold on the unmutated " + run_.module_name() +
                      " (" + core.detail + ")";
    });
    if (!core_error_.empty()) throw std::runtime_error(core_error_);
    const Result r = prove(id);
    if (r.outcome == Outcome::error) throw std::runtime_error(r.detail);
    if (r.outcome == Outcome::failed) {
      v.killed = true;
      v.check = "proof az_age";
      v.detail = r.detail;
    }
    return v;
  }

 private:
  enum class Outcome { proven, failed, error };
  struct Result {
    Outcome outcome;
    std::string detail;
  };

  Result prove(int id) const {
    const fs::path dir = work_ / ("az_age_" + run_.module_name() + "_" + std::to_string(id));
    fs::create_directories(dir);
    const std::string module = run_.module_name();
    std::ofstream(dir / (module + ".v")) << run_.core_verilog(id);
    std::ofstream(dir / (module + "_inst.vh")) << run_.instance_include(id);
    // The properties formal_induct_az_stale proves (tests/formal/CMakeLists.txt): all three,
    // each induction needing the others.
    std::string script = read_file(fs::path(TOPO_FORMAL_DIR) / "proof_az_age.ys.in");
    const std::pair<std::string, std::string> fills[] = {
        {"@PROVE@", "-prove ok_tick_o 1 -prove ok_age_o 1 -prove ok_stale_o 1"},
        {"@formal_az_age_steps@", std::to_string(run_.az_age_proof_steps())}};
    for (const auto& [placeholder, text] : fills) {
      if (script.find(placeholder) == std::string::npos)
        return {Outcome::error, "proof_az_age.ys.in has no " + placeholder};
      for (auto at = script.find(placeholder); at != std::string::npos;
           at = script.find(placeholder, at + text.size()))
        script.replace(at, placeholder.size(), text);
    }
    if (script.find('@') != std::string::npos)
      return {Outcome::error, "proof_az_age.ys.in has a placeholder topo-mutants does not fill"};
    std::ofstream(dir / "proof.ys") << script;
    const fs::path log = dir / "yosys.log";
    const YosysRun y = run_yosys(
        "-p 'read_verilog -sv -I" + dir.string() + " -DCORE_INST=\"" + module + "_inst.vh\" " +
            (dir / (module + ".v")).string() + " " +
            (fs::path(TOPO_FORMAL_DIR) / "az_age_checker.sv").string() + "; " +
            run_.az_age_checker_chparam() + "; script " + (dir / "proof.ys").string() + "'",
        log, std::numeric_limits<double>::infinity());
    const int rc = y.rc;
    const std::string& text = y.text;
    if (rc == 0 && text.find("Induction step proven: SUCCESS!") != std::string::npos) {
      fs::remove_all(dir);
      return {Outcome::proven, "proven"};
    }
    if (text.find("model found for base case: FAIL!") != std::string::npos)
      return {Outcome::failed, "the Az age proofs (az_age_checker.sv) find a counterexample from "
                               "reset (Yosys log " + log.string() + ")"};
    if (text.find("Reached maximum number of time steps -> proof failed.") != std::string::npos)
      return {Outcome::failed, "the Az age proofs (az_age_checker.sv) no longer close: the "
                               "induction step fails at every length up to " +
                                   std::to_string(run_.az_age_proof_steps()) + " (Yosys log " +
                                   log.string() + ")"};
    return {Outcome::error, "the Az age proof did not run (Yosys exit " + std::to_string(rc) +
                                ", log " + log.string() + ")"};
  }

  const topo::tb::CoreMutationRun& run_;
  fs::path work_;
  std::once_flag core_once_;
  std::string core_error_;
};

// --- Running -------------------------------------------------------------------------------------

// CPU seconds of the calling thread: what one mutant's checks cost, whatever else the machine
// runs (the wall clock of a shared machine is not).
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Job {
  const Target* target;
  const MutantRecord* mutant;
};

// The mutants to run: all of them, or a seeded sample of `n` drawn in three equal parts from
// the core's logic mutants, the core's ROM bits and the board (topo_tb/mutant_draw.hpp: by a
// hash of the seed and what each mutant is, so that a changed netlist redraws only the
// mutants it changes; a part with fewer mutants gives all of them).
std::vector<Job> select_jobs(const std::vector<Target>& targets, std::int64_t n, std::uint64_t seed) {
  std::vector<Job> all;
  for (const Target& t : targets)
    for (const MutantRecord& m : t.mutants) all.push_back({&t, &m});
  if (n <= 0) return all;
  std::vector<topo::tb::DrawEntry> entries;
  for (const Job& j : all)
    entries.push_back({j.target->module == "board" ? "board" : j.mutant->kind == "rom_bit" ? "rom" : "logic",
                       survivor_key(j.target->module, j.target->clock_mhz, *j.mutant)});
  std::vector<Job> chosen;
  for (std::size_t i : topo::tb::draw_sample(entries, n, seed)) chosen.push_back(all[i]);
  return chosen;
}

class Progress {
 public:
  // `what` counts the items done ("mutants run"), `counted` those of the kind done() flags.
  Progress(std::size_t total, bool quiet, std::string what = "mutants run",
           std::string counted = "killed")
      : total_(total), quiet_(quiet), what_(std::move(what)), counted_(std::move(counted)),
        start_(clock::now()) {}
  void done(bool flagged) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    flagged_ += flagged;
    const auto now = clock::now();
    if (quiet_ || (now - last_ < std::chrono::seconds(2) && done_ != total_)) return;
    last_ = now;
    std::cerr << "topo-mutants: " << done_ << "/" << total_ << " " << what_ << ", " << flagged_
              << " " << counted_ << ", " << std::fixed << std::setprecision(0) << seconds()
              << " s\n";
  }
  void note(const std::string& line) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::cerr << "topo-mutants: " << line << "\n";
  }
  double seconds() const { return std::chrono::duration<double>(clock::now() - start_).count(); }

 private:
  using clock = std::chrono::steady_clock;
  std::mutex mutex_;
  std::size_t total_, done_ = 0, flagged_ = 0;
  bool quiet_;
  std::string what_, counted_;
  clock::time_point start_, last_{};
};

// Runs `work(i)` for i in [0, n) on `jobs` threads.
void parallel_for(std::size_t n, int jobs, const std::function<void(std::size_t)>& work) {
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < jobs; ++t)
    threads.emplace_back([&]() {
      for (std::size_t i = next++; i < n; i = next++) work(i);
    });
  for (std::thread& t : threads) t.join();
}

// What --id prints of its one mutant's kill.
void print_kill(const MutantVerdict& v) {
  std::cout << "killed by " << v.check << " after " << v.steps << " steps:\n" << v.detail << "\n";
}

// The mutants of the groups (Target::first_proof_group) that are decided before the checks: each
// runs the first checks, and the survivors of each group are proven together, one proof per
// group, all before the checks start (in the checks, a thread that needs a proof another thread
// runs would wait for it). Fills in the outcome of each job it decides (killed or proven) and
// says which; of the others in a group, the outcome holds the seconds spent on them so far.
std::vector<bool> decide_groups_first(const std::vector<Job>& jobs,
                                      const std::map<std::string, KnownSurvivor>& known,
                                      const Options& o, std::vector<Outcome>& outcomes) {
  std::vector<bool> decided(jobs.size(), false);
  std::vector<std::size_t> grouped;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Target& t = *jobs[i].target;
    if (t.first_checks && t.prove_group && t.first_proof_group &&
        !t.first_proof_group(*jobs[i].mutant).empty() &&
        !known.count(survivor_key(t.module, t.clock_mhz, *jobs[i].mutant)))
      grouped.push_back(i);
  }
  if (grouped.empty()) return decided;
  if (!o.quiet)
    std::cerr << "topo-mutants: " << grouped.size()
              << " reset values: the first checks on each, then each register's survivors of "
                 "them proven harmless together\n";
  Progress checked(grouped.size(), o.quiet, "reset values' first checks run");
  parallel_for(grouped.size(), o.jobs, [&](std::size_t k) {
    const std::size_t i = grouped[k];
    const double cpu_start = thread_cpu_seconds();
    MutantVerdict v;
    try {
      v = jobs[i].target->first_checks(jobs[i].mutant->id);
    } catch (const std::exception&) {
      // Left to every check, whose call reports it.
    }
    const double cpu = thread_cpu_seconds() - cpu_start;
    if (v.killed) {
      outcomes[i] = {jobs[i].target, jobs[i].mutant, Status::killed, v.check, v.detail, cpu, 0, v.check};
      decided[i] = true;
      if (o.id > 0) print_kill(v);
    } else {
      outcomes[i].check_seconds = cpu;
    }
    checked.done(v.killed);
  });
  // Each group's members and its survivors of the first checks.
  std::map<std::pair<const Target*, std::string>, std::pair<std::size_t, std::vector<std::size_t>>> groups;
  for (std::size_t i : grouped) {
    auto& [members, survivors] = groups[{jobs[i].target, jobs[i].target->first_proof_group(*jobs[i].mutant)}];
    ++members;
    if (!decided[i]) survivors.push_back(i);
  }
  std::vector<std::pair<bool, std::vector<std::size_t>>> proofs;  // whole, survivors
  for (auto& [group, g] : groups)
    if (!g.second.empty()) proofs.emplace_back(g.second.size() == g.first, std::move(g.second));
  // The most survivors first, so that the last proofs to finish are short.
  std::stable_sort(proofs.begin(), proofs.end(),
                   [](const auto& a, const auto& b) { return a.second.size() > b.second.size(); });
  if (!o.quiet)
    std::cerr << "topo-mutants: " << proofs.size() << " registers with survivors of the first "
              << "checks: proving them harmless together\n";
  Progress progress(proofs.size(), o.quiet, "registers' proofs done", "proven");
  parallel_for(proofs.size(), o.jobs, [&](std::size_t k) {
    const auto& [whole, members] = proofs[k];
    const Target& t = *jobs[members.front()].target;
    std::vector<int> ids;
    for (std::size_t i : members) ids.push_back(jobs[i].mutant->id);
    const auto start = std::chrono::steady_clock::now();
    std::map<int, Equivalence> proven;
    try {
      proven = t.prove_group(ids, whole);
    } catch (const std::exception&) {
      // Left to every check; the survivor's own proof reports it.
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::size_t i : members) {
      outcomes[i].proof_seconds = seconds / static_cast<double>(members.size());
      const auto found = proven.find(jobs[i].mutant->id);
      if (found == proven.end()) continue;
      outcomes[i] = {&t, jobs[i].mutant, Status::equivalent, "equivalence",
                     found->second.detail + " (before the checks)", outcomes[i].check_seconds,
                     outcomes[i].proof_seconds, std::string()};
      decided[i] = true;
      if (o.id > 0) std::cout << "equivalent: " << outcomes[i].detail << "\n";
    }
    progress.done(proven.size() == members.size());
  });
  return decided;
}

// The sets of survivors that their targets prove together (Target::together_sets), proven
// first (Target::prove_together); the survivors left to prove one by one, in their order.
std::vector<std::size_t> prove_sets_together(std::vector<Outcome>& outcomes,
                                             const std::vector<std::size_t>& survivors,
                                             const Options& o) {
  std::map<const Target*, std::vector<int>> ids;
  std::map<std::pair<const Target*, int>, std::size_t> outcome_of;
  for (std::size_t i : survivors) {
    const Target* t = outcomes[i].target;
    if (!t->prove_together || !t->together_sets) continue;
    ids[t].push_back(outcomes[i].mutant->id);
    outcome_of[{t, outcomes[i].mutant->id}] = i;
  }
  std::vector<std::pair<const Target*, std::vector<int>>> sets;
  for (auto& [t, its] : ids) {
    std::sort(its.begin(), its.end());
    for (std::vector<int>& set : t->together_sets(its)) sets.emplace_back(t, std::move(set));
  }
  if (sets.empty()) return survivors;
  // The largest first, so that the last to finish are short.
  std::stable_sort(sets.begin(), sets.end(),
                   [](const auto& a, const auto& b) { return a.second.size() > b.second.size(); });
  if (!o.quiet)
    std::cerr << "topo-mutants: " << sets.size()
              << " sets of survivors (a register's reset values, runs of logic mutants): "
                 "proving each set together\n";
  Progress progress(sets.size(), o.quiet, "proofs of sets of survivors done", "proven whole");
  std::vector<bool> proven(outcomes.size(), false);
  parallel_for(sets.size(), o.jobs, [&](std::size_t k) {
    const Target& t = *sets[k].first;
    const std::vector<int>& set = sets[k].second;
    const auto start = std::chrono::steady_clock::now();
    std::map<int, Equivalence> e;
    try {
      e = t.prove_together(set);
    } catch (const std::exception& error) {
      progress.note(t.label() + " #" + std::to_string(set.front()) +
                    ": the proof of a set of survivors could not be set up: " + error.what());
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (int id : set) {
      Outcome& x = outcomes[outcome_of.at({&t, id})];
      x.proof_seconds += seconds / static_cast<double>(set.size());
      const auto found = e.find(id);
      if (found == e.end()) continue;
      x.check = "equivalence";
      x.status = Status::equivalent;
      x.detail = found->second.detail;
      proven[outcome_of.at({&t, id})] = true;
    }
    progress.done(e.size() == set.size());
  });
  std::vector<std::size_t> left;
  for (std::size_t i : survivors)
    if (!proven[i]) left.push_back(i);
  return left;
}

// --- Report --------------------------------------------------------------------------------------

struct Counts {
  std::int64_t run = 0, killed = 0, equivalent = 0, undetected = 0, known = 0;
  // CPU seconds of the checks (killed and survivors apart) and wall seconds of the proofs.
  double killed_seconds = 0, survivor_seconds = 0, proof_seconds = 0;
  std::map<std::string, std::int64_t> killed_by;  // kills per check
  void add(const Outcome& x) {
    const Status s = x.status;
    ++run;
    killed += s == Status::killed;
    equivalent += s == Status::equivalent;
    undetected += s == Status::undetected;
    known += s == Status::known;
    (x.killer.empty() ? survivor_seconds : killed_seconds) += x.check_seconds;
    proof_seconds += x.proof_seconds;
    if (!x.killer.empty()) ++killed_by[x.killer];
  }
  void add(const Counts& c) {
    run += c.run, killed += c.killed, equivalent += c.equivalent, undetected += c.undetected,
        known += c.known;
    killed_seconds += c.killed_seconds, survivor_seconds += c.survivor_seconds,
        proof_seconds += c.proof_seconds;
    for (const auto& [check, n] : c.killed_by) killed_by[check] += n;
  }
  nlohmann::json json() const {
    return {{"run", run}, {"killed", killed}, {"equivalent", equivalent},
            {"undetected", undetected}, {"known_survivors", known},
            {"seconds", killed_seconds + survivor_seconds},
            {"killed_seconds", killed_seconds}, {"survivor_seconds", survivor_seconds},
            {"proof_seconds", proof_seconds},
            {"killed_by", killed_by}};
  }
};

double score(const Counts& c) {
  const std::int64_t relevant = c.run - c.equivalent;
  return relevant == 0 ? 100.0 : 100.0 * static_cast<double>(c.killed) / static_cast<double>(relevant);
}

// The run's times besides the mutants': each model's start-up (building it and checking the
// unmutated design), wall and CPU seconds; the whole process's CPU seconds.
struct RunTimes {
  double seconds = 0;  // wall, from the first mutant to the report
  std::map<std::string, std::pair<double, double>> startup;  // label: wall, CPU of the process
  double cpu_seconds = 0;       // the process, every thread
  double child_cpu_seconds = 0;  // Yosys and the other child processes
  // The core's checks at each clock, in order, with their steps (label: name, steps).
  std::map<std::string, std::vector<std::pair<std::string, std::int64_t>>> check_steps;
};

// CPU seconds of the process (every thread) and of its finished children.
std::pair<double, double> process_cpu_seconds() {
  auto of = [](int who) {
    rusage u{};
    getrusage(who, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  };
  return {of(RUSAGE_SELF), of(RUSAGE_CHILDREN)};
}

nlohmann::json report_json(const std::vector<Outcome>& outcomes, const RunTimes& times,
                           const Options& o) {
  std::map<std::string, std::map<std::string, Counts>> kinds;
  std::map<std::string, std::map<int, Counts>> clocks;
  std::map<std::string, std::map<int, std::map<std::string, Counts>>> clock_kinds;
  std::map<std::string, nlohmann::json> undetected;
  Counts all;
  for (const Outcome& x : outcomes) {
    kinds[x.target->module][x.mutant->kind].add(x);
    clocks[x.target->module][x.target->clock_mhz].add(x);
    clock_kinds[x.target->module][x.target->clock_mhz][x.mutant->kind].add(x);
    all.add(x);
    if (x.status == Status::undetected || x.status == Status::known)
      undetected[x.target->module].push_back({{"id", x.mutant->id},
                                              {"clock_mhz", x.target->clock_mhz},
                                              {"kind", x.mutant->kind},
                                              {"signal", x.mutant->signal},
                                              {"change", x.mutant->change},
                                              {"known", x.status == Status::known},
                                              {"evidence", x.detail}});
  }
  nlohmann::json modules = nlohmann::json::object();
  for (const auto& [module, by_kind] : kinds) {
    nlohmann::json k = nlohmann::json::object();
    Counts total;
    for (const auto& [kind, c] : by_kind) {
      k[kind] = c.json();
      total.add(c);
    }
    nlohmann::json per_clock = nlohmann::json::object();
    for (const auto& [mhz, c] : clocks[module]) {
      nlohmann::json j = c.json();
      for (const auto& [kind, ck] : clock_kinds[module][mhz]) j["kinds"][kind] = ck.json();
      per_clock[std::to_string(mhz)] = j;
    }
    modules[module] = {{"kinds", k},
                       {"clocks_mhz", per_clock},
                       {"total", total.json()},
                       {"score_percent", score(total)},
                       {"undetected", undetected.count(module) ? undetected[module]
                                                               : nlohmann::json::array()}};
  }
  return {{"total", all.run},
          {"totals", all.json()},
          {"score_percent", score(all)},
          {"modules", modules},
          {"sample", o.sample > 0 ? nlohmann::json(o.sample) : nlohmann::json(nullptr)},
          {"seed", o.sample > 0 ? nlohmann::json(o.seed) : nlohmann::json(nullptr)},
          {"seconds", times.seconds},
          {"cpu_seconds", times.cpu_seconds},
          {"child_cpu_seconds", times.child_cpu_seconds},
          {"startup", [&] {
             nlohmann::json j = nlohmann::json::object();
             for (const auto& [label, t] : times.startup)
               j[label] = {{"seconds", t.first}, {"cpu_seconds", t.second}};
             return j;
           }()},
          {"check_steps", [&] {
             nlohmann::json j = nlohmann::json::object();
             for (const auto& [label, steps] : times.check_steps) {
               j[label] = nlohmann::json::array();
               for (const auto& [name, n] : steps) j[label].push_back({{"check", name}, {"steps", n}});
             }
             return j;
           }()}};
}

void print_report(const nlohmann::json& r) {
  // CPU seconds of the checks, of the killed mutants and of the survivors; wall seconds of
  // the survivors' proofs.
  std::cout << "\nmodule  kind            run   killed  equivalent  undetected  known"
               "  checks s  killed s  surv. s  proof s\n";
  auto line = [](const std::string& module, const std::string& kind, const nlohmann::json& c) {
    std::cout << std::left << std::setw(8) << module << std::setw(14) << kind << std::right
              << std::setw(6) << c["run"].get<std::int64_t>() << std::setw(9)
              << c["killed"].get<std::int64_t>() << std::setw(12)
              << c["equivalent"].get<std::int64_t>() << std::setw(12)
              << c["undetected"].get<std::int64_t>() << std::setw(7)
              << c["known_survivors"].get<std::int64_t>() << std::fixed << std::setprecision(1)
              << std::setw(10) << c["seconds"].get<double>() << std::setw(10)
              << c["killed_seconds"].get<double>() << std::setw(9)
              << c["survivor_seconds"].get<double>() << std::setw(9)
              << c["proof_seconds"].get<double>() << "\n";
  };
  for (const auto& [module, m] : r["modules"].items()) {
    for (const auto& [kind, c] : m["kinds"].items()) line(module, kind, c);
    if (m["clocks_mhz"].size() > 1)
      for (const auto& [mhz, c] : m["clocks_mhz"].items()) line(module, mhz + " MHz", c);
  }
  line("all", "", r["totals"]);
  std::cout << "\nscore: killed / (run - equivalent) = " << std::fixed << std::setprecision(2)
            << r["score_percent"].get<double>() << "% in " << std::setprecision(0)
            << r["seconds"].get<double>() << " s (CPU " << r["cpu_seconds"].get<double>()
            << " s, child processes " << r["child_cpu_seconds"].get<double>() << " s)\n";
  for (const auto& [module, m] : r["modules"].items())
    for (const auto& u : m["undetected"])
      std::cout << (u["known"].get<bool>() ? "KNOWN SURVIVOR " : "UNDETECTED ") << module << " " << u["clock_mhz"].get<int>() << " MHz #"
                << u["id"].get<int>() << " " << u["kind"].get<std::string>() << " "
                << u["signal"].get<std::string>() << ": " << u["change"].get<std::string>()
                << "\n    " << u["evidence"].get<std::string>() << "\n";
}

// --- Command line --------------------------------------------------------------------------------

Options parse(int argc, char** argv, bool& help) {
  Options o;
  std::string seed = "1";
  po::options_description opts(
      "topo-mutants: run every single-point mutant of the core and the board against the "
      "checks\n\nUsage: topo-mutants [--module core|board|all] [--clock-mhz C] "
      "[--sample N --seed S] [--jobs N] [--json FILE]\n\nOptions");
  opts.add_options()("help,h", "show this help")
      ("module", po::value(&o.module)->default_value(o.module), "core, board or all")
      ("clock-mhz", po::value(&o.clock_mhz),
       "the core at this clock only (default: every clock of the mutation run, 100, 200, 400)")
      ("sample", po::value(&o.sample),
       "a seeded sample of N mutants, a third each from the core's logic, the core's ROM bits "
       "and the board (default: every mutant)")
      ("seed", po::value(&seed)->default_value(seed), "the sample's seed")
      ("jobs,j", po::value(&o.jobs), "threads (default: every core)")
      ("json", po::value(&o.json), "write the report as JSON to FILE")
      ("equivalence-steps", po::value(&o.equivalence_steps)->default_value(o.equivalence_steps),
       "the equivalence proof's longest induction, steps (it tries one step first)")
      ("proof-budget", po::value(&o.proof_budget)->default_value(o.proof_budget, "60"),
       "CPU seconds of Yosys per survivor of the core (and as many for ABC's PDR after an "
       "unresolved induction); a proof over it is unresolved")
      ("proof-engine", po::value(&o.proof_engine)->default_value(o.proof_engine),
       "induction or pdr: a core survivor's proof by the candidate induction from any power-up "
       "value (ABC's PDR after it when it does not conclude), or by ABC's PDR alone, from the "
       "iCE40's power-up (every register 0; faster on most survivors, a weaker claim)")
      ("id", po::value(&o.id), "run this one mutant (with --clock-mhz for the core) and print "
       "what killed it, or its proof")
      ("known-survivors", po::value(&o.known_survivors),
       "a reviewed list of survivors (tab-separated: module, clock, kind, signal, change, why): "
       "those are reported as known, not undetected, and not proven again; one that is killed is "
       "an error")
      ("no-equivalence", "report survivors as undetected without the equivalence proof (fast)")
      ("equivalence-module", po::value(&o.prove_module)->default_value(o.prove_module),
       "core, board or all: try the equivalence proof on this module's survivors only (the "
       "board's takes minutes and gigabytes each); the others' are undetected unless listed")
      ("board-proof", po::value(&o.board_proof)->default_value(o.board_proof),
       "local or full: the board's survivors get the local proof only (the mutated cell alone, "
       "or with its input cone, equals the unmutated one for every input; the board top alone "
       "with the core's guarantee, a counter alone: seconds), or that and then the whole board's "
       "(minutes and gigabytes each)")
      ("kind", po::value(&o.kind), "only the mutants of this kind (operator, rom_bit, reset_value, "
       "...: the kinds of --list), for the figures of one kind")
      ("signal", po::value(&o.signal), "only the mutants of this signal (a signal of --list, e.g. "
       "a register's name), alone or with --kind")
      ("prove-only", po::bool_switch(&o.prove_only), "with --id: run the equivalence proof alone, "
       "not the checks (a mutant the checks kill must not be proven: the proof's own test)")
      ("list", po::bool_switch(&o.list), "print the mutants (module, clock, id, kind, signal, "
       "change) and run nothing")
      ("quiet,q", po::bool_switch(&o.quiet), "no progress output");
  po::variables_map vm;
  help = topo::cli::store_or_usage_error(argc, argv, opts, nullptr, vm);
  if (help) {
    std::cout << opts << "\n";
    return o;
  }
  if (o.module != "core" && o.module != "board" && o.module != "all")
    throw topo::cli::UsageError("--module '" + o.module + "': expected core, board or all");
  if (vm.count("clock-mhz")) {
    if (std::find(std::begin(topo::mutant_clocks_mhz), std::end(topo::mutant_clocks_mhz),
                  o.clock_mhz) == std::end(topo::mutant_clocks_mhz))
      throw topo::cli::UsageError("--clock-mhz " + std::to_string(o.clock_mhz) +
                                  ": not a clock of the mutation run");
    if (o.module == "board")
      throw topo::cli::UsageError("--clock-mhz selects the core's clock; the board runs at the board "
                                  "clock (" + std::to_string(topo::board_clock_mhz) + " MHz)");
  }
  if (vm.count("sample") && o.sample < 1)
    throw topo::cli::UsageError("--sample " + std::to_string(o.sample) + ": expected at least 1");
  if (vm.count("seed") && !vm["seed"].defaulted() && !vm.count("sample"))
    throw topo::cli::UsageError("--seed draws a --sample: give --sample too");
  o.seed = topo::cli::parse_seed(seed, "--seed");
  if (vm.count("jobs") && (o.jobs < 1 || o.jobs > 256))
    throw topo::cli::UsageError("--jobs " + std::to_string(o.jobs) + ": expected 1 to 256");
  o.prove = vm.count("no-equivalence") == 0;
  if (o.prove_module != "core" && o.prove_module != "board" && o.prove_module != "all")
    throw topo::cli::UsageError("--equivalence-module '" + o.prove_module +
                                "': expected core, board or all");
  if (!o.prove && !vm["equivalence-module"].defaulted())
    throw topo::cli::UsageError("give one of --equivalence-module and --no-equivalence");
  if (o.board_proof != "local" && o.board_proof != "full")
    throw topo::cli::UsageError("--board-proof '" + o.board_proof + "': expected local or full");
  if (!vm["board-proof"].defaulted() && (!o.prove || o.prove_module == "core" || o.module == "core"))
    throw topo::cli::UsageError("--board-proof: the board's survivors get no proof here (--module, "
                                "--equivalence-module or --no-equivalence)");
  if (o.proof_engine != "induction" && o.proof_engine != "pdr")
    throw topo::cli::UsageError("--proof-engine '" + o.proof_engine + "': expected induction or pdr");
  if (!vm["proof-engine"].defaulted() && (!o.prove || o.prove_module == "board" || o.module == "board"))
    throw topo::cli::UsageError("--proof-engine: the core's survivors get no proof here (--module, "
                                "--equivalence-module or --no-equivalence)");
  if (vm.count("kind") && vm.count("id")) throw topo::cli::UsageError("give one of --id and --kind");
  if (vm.count("signal") && vm.count("id")) throw topo::cli::UsageError("give one of --id and --signal");
  if (vm.count("id")) {
    if (o.id < 1) throw topo::cli::UsageError("--id " + std::to_string(o.id) + ": expected 1 or more");
    if (o.module == "all" || (o.module == "core" && !vm.count("clock-mhz")))
      throw topo::cli::UsageError("--id names a mutant of one model: give --module board, or "
                                  "--module core with --clock-mhz");
    if (vm.count("sample")) throw topo::cli::UsageError("give one of --id and --sample");
  }
  if (o.prove_only && (!vm.count("id") || !o.prove))
    throw topo::cli::UsageError("--prove-only proves the mutant of --id: give --id, and not "
                                "--no-equivalence");
  if (o.jobs == 0) o.jobs = std::max(1u, std::thread::hardware_concurrency());
  if (!(o.proof_budget >= 1 && o.proof_budget <= 86400))
    throw topo::cli::UsageError("--proof-budget " + (std::ostringstream() << o.proof_budget).str() +
                                ": expected 1 to 86400 CPU seconds");
  if (o.equivalence_steps < 1 || o.equivalence_steps > 1000)
    throw topo::cli::UsageError("--equivalence-steps " + std::to_string(o.equivalence_steps) +
                                ": expected 1 to 1000");
  if (!o.json.empty()) topo::cli::check_outputs({{"--json", o.json}});
  return o;
}

// The board's mutants (tests/board/mutants/board_mutants.hpp): Yosys's draw over the board's
// hand-written Verilog, run by the board bench's checks around the board clock's core.
Target board_target(const std::string& proof) {
  namespace bm = topo::board_mutants;
  Target t;
  t.module = "board";
  t.clock_mhz = topo::board_clock_mhz;  // the board runs the board clock's core
  for (const bm::BoardMutant& m : bm::board_mutants())
    t.mutants.push_back({m.id, m.kind, m.module + " " + m.signal, "Yosys mutate -mode " + m.kind});
  t.run = [](int id) {
    const bm::MutantResult r = bm::run_board_mutant(id);
    return MutantVerdict{r.killed, r.check, r.detail, r.cycles};
  };
  t.prove = [proof](int id) {
    // The board's proof works on the whole board twice and takes gigabytes: one at a time.
    static std::mutex one_at_a_time;
    std::unique_lock<std::mutex> lock(one_at_a_time, std::defer_lock);
    if (proof == "full") lock.lock();
    const bm::EquivResult e =
        proof == "local" ? bm::prove_board_mutant_locally(id) : bm::prove_board_mutant_equivalent(id);
    return Equivalence{e.verdict == bm::EquivResult::Verdict::equivalent,
                       std::string(bm::to_string(e.verdict)) + " (" + e.method + "): " + e.detail +
                           " (Yosys log " + e.log + ")"};
  };
  return t;
}

int run(const Options& o) {
  if (!o.known_survivors.empty()) read_known_survivors(o.known_survivors);  // a bad file stops here
  const topo::Tables tables = topo::load_tables(topo::TableFiles::project_defaults());
  std::vector<std::unique_ptr<topo::tb::CoreMutationRun>> core_runs;
  std::vector<std::unique_ptr<AzAgeProof>> az_age_proofs;
  std::vector<Target> targets;
  AnyResetValueProofs any_reset;
  TriedSets tried;
  const fs::path work = fs::temp_directory_path() / ("topo-mutants-" + std::to_string(::getpid()));
  RunTimes times;
  auto timed = [&times](const std::string& label, const auto& what) {
    const auto wall = std::chrono::steady_clock::now();
    const double cpu = process_cpu_seconds().first;
    what();
    auto& [w, c] = times.startup[label];
    w += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    c += process_cpu_seconds().first - cpu;
  };
  if (o.module != "board")
    for (int mhz : topo::mutant_clocks_mhz) {
      if (o.clock_mhz != 0 && mhz != o.clock_mhz) continue;
      timed("core " + std::to_string(mhz) + " MHz",
            [&] { core_runs.push_back(topo::tb::core_mutation_run(mhz, tables)); });
      const topo::tb::CoreMutationRun& r = *core_runs.back();
      az_age_proofs.push_back(std::make_unique<AzAgeProof>(r, work));
      AzAgeProof& az_age = *az_age_proofs.back();
      // The lockstep first; the Az age proofs, seconds each, only for its survivors that reach
      // the age.
      auto checks = [&r, &az_age](int id) {
        const MutantVerdict v = r.run(id);
        return v.killed || id == 0 || !az_age.applies(id) ? v : az_age.check(id, v);
      };
      const bool proofs_first = o.prove && o.prove_module != "board" && !o.prove_only;
      Target t{"core", mhz, r.mutants(), checks,
               [&r, &o, work, &any_reset](int id) {
                 return prove_core(r, r.mutants().at(id - 1), o.equivalence_steps,
                                   o.proof_budget, o.proof_engine == "pdr", work, any_reset);
               },
               nullptr, nullptr, nullptr, nullptr, nullptr};
      // A reset value is decided before the checks: most are harmless, and one proof per
      // register costs less than every check on each of its bits.
      if (proofs_first) {
        t.first_proof_group = [](const MutantRecord& m) {
          return m.kind == "reset_value" ? m.signal : std::string();
        };
        t.first_checks = [&r](int id) { return r.run_first_checks(id); };
        t.prove_group = [&r, &o, work, &any_reset, &tried](const std::vector<int>& ids, bool whole) {
          return prove_reset_value_group(r, ids, whole, o, work, any_reset, tried);
        };
      }
      // The sets' proofs are ABC's PDR, from the iCE40's power-up: not the claim of the
      // induction engine (from any power-up), so with it each survivor has its own proof.
      if (o.proof_engine == "pdr")
        t.together_sets = [&r](const std::vector<int>& ids) { return core_together_sets(r, ids); };
      t.prove_together = [&r, &o, work, &tried](const std::vector<int>& ids) {
        return r.mutants().at(ids.front() - 1).kind == "reset_value"
                   ? prove_reset_values_together(r, ids, o.proof_budget, work, tried)
                   : prove_logic_mutants_together(r, ids, o.proof_budget, work);
      };
      targets.push_back(std::move(t));
    }
  if (o.module != "core") timed("board", [&] { targets.push_back(board_target(o.board_proof)); });

  if (!o.kind.empty() || !o.signal.empty()) {
    std::size_t left = 0;
    for (Target& t : targets) {
      std::vector<MutantRecord> kept;
      for (const MutantRecord& m : t.mutants)
        if ((o.kind.empty() || m.kind == o.kind) && (o.signal.empty() || m.signal == o.signal))
          kept.push_back(m);
      t.mutants = std::move(kept);
      left += t.mutants.size();
    }
    if (left == 0 && o.signal.empty())
      throw topo::cli::UsageError("--kind " + o.kind + ": no mutant of that kind (the kinds of --list)");
    if (left == 0)
      throw topo::cli::UsageError("--signal " + o.signal + (o.kind.empty() ? "" : " --kind " + o.kind) +
                                  ": no such mutant (the signals and kinds of --list)");
  }
  if (o.list) {
    std::cout << "module\tclock_mhz\tid\tkind\tsignal\tchange\n";
    for (const Target& t : targets)
      for (const MutantRecord& m : t.mutants)
        std::cout << t.module << "\t" << t.clock_mhz << "\t" << m.id << "\t" << m.kind << "\t"
                  << m.signal << "\t" << m.change << "\n";
    return topo::cli::exit_ok;
  }

  // The checks must pass on the unmutated design, or a kill means nothing (and none is run
  // with --prove-only).
  for (const Target& t : targets) {
    if (o.prove_only) break;
    MutantVerdict v;
    timed(t.label(), [&] { v = t.run(0); });
    if (v.killed) {
      std::cerr << "topo-mutants: the checks fail on the unmutated " << t.label() << " ("
                << v.check << "):\n" << v.detail << "\n";
      return topo::cli::exit_failed;
    }
    if (!o.quiet)
      std::cerr << "topo-mutants: " << t.label() << ": " << t.mutants.size()
                << " mutants; the unmutated design passes every check (" << v.steps
                << " steps)\n";
  }

  for (const auto& r : core_runs) {
    const std::string label = "core " + std::to_string(r->clock_mhz()) + " MHz";
    times.check_steps[label] = r->check_steps();
    if (!o.quiet) {
      std::string line = "topo-mutants: " + label + ": the checks' steps:";
      for (const auto& [name, n] : times.check_steps[label]) line += " " + name + " " + std::to_string(n);
      std::cerr << line << "\n";
    }
  }
  std::vector<Job> jobs = select_jobs(targets, o.sample, o.seed);
  if (o.id > 0) {
    const Target& t = targets.front();
    if (o.id > static_cast<int>(t.mutants.size()))
      throw topo::cli::UsageError("--id " + std::to_string(o.id) + ": " + t.label() +
                                  " has mutants 1 to " + std::to_string(t.mutants.size()));
    jobs = {{&t, &t.mutants[o.id - 1]}};
  }
  // A listed survivor is not proven again: its line says that no proof is known yet, and the
  // sample of the default suite runs with the list. Nor is a module's the proof is not tried on.
  std::map<std::string, KnownSurvivor> known;
  if (!o.known_survivors.empty()) known = read_known_survivors(o.known_survivors);
  std::vector<Outcome> outcomes(jobs.size());
  Progress progress(jobs.size(), o.quiet);  // from here on: the run's seconds
  const std::vector<bool> decided = decide_groups_first(jobs, known, o, outcomes);
  parallel_for(jobs.size(), o.jobs, [&](std::size_t i) {
    if (decided[i]) {
      progress.done(outcomes[i].status == Status::killed);
      return;
    }
    // The seconds of a grouped mutant's first checks and its group's proof, when they ran.
    const double first_check_seconds = outcomes[i].check_seconds;
    const double first_proof_seconds = outcomes[i].proof_seconds;
    MutantVerdict v;
    const double cpu_start = thread_cpu_seconds();
    try {
      if (!o.prove_only) v = jobs[i].target->run(jobs[i].mutant->id);
    } catch (const std::exception& error) {
      v = {false, "error", std::string("the run stopped: ") + error.what(), 0};
    }
    outcomes[i] = {jobs[i].target, jobs[i].mutant, Status::killed, v.check, v.detail,
                   first_check_seconds + thread_cpu_seconds() - cpu_start, first_proof_seconds,
                   v.killed ? v.check : std::string()};
    if (o.id > 0 && v.killed) print_kill(v);
    if (v.check == "error") {
      // Not a survivor: the checks did not run to their end (a proof that could not run, a
      // file missing). Undetected and not proven, so that the exit code says so.
      outcomes[i].status = Status::undetected;
      progress.note(jobs[i].target->label() + " #" + std::to_string(jobs[i].mutant->id) + ": " +
                    v.detail);
    } else if (!v.killed) {
      outcomes[i].status = Status::undetected;  // until the proof says otherwise
      outcomes[i].detail = "survived every check; not proven equivalent (--no-equivalence)";
      if (!o.quiet)
        progress.note("survived: " + jobs[i].target->label() + " #" +
                      std::to_string(jobs[i].mutant->id) + " " + jobs[i].mutant->kind + " " +
                      jobs[i].mutant->signal + ": " + jobs[i].mutant->change);
    }
    progress.done(v.killed);
  });

  std::vector<std::size_t> survivors;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const Outcome& x = outcomes[i];
    if (x.status != Status::undetected || !o.prove || x.check == "error") continue;
    if (o.prove_module != "all" && x.target->module != o.prove_module) {
      outcomes[i].detail = "survived every check; the proof was not tried (--equivalence-module " +
                           o.prove_module + ")";
      continue;
    }
    if (known.count(survivor_key(x.target->module, x.target->clock_mhz, *x.mutant))) continue;
    survivors.push_back(i);
  }
  survivors = prove_sets_together(outcomes, survivors, o);
  // The board's first: its whole-board proofs take minutes each, and started last they would
  // run on one core while the others idle.
  std::stable_partition(survivors.begin(), survivors.end(),
                        [&](std::size_t i) { return outcomes[i].target->module == "board"; });
  if (!o.quiet && !survivors.empty())
    std::cerr << "topo-mutants: " << survivors.size()
              << " survivors: proving each equivalent to the unmutated design (Yosys)\n";
  Progress proofs(survivors.size(), o.quiet, "proofs of survivors done", "equivalent");
  parallel_for(survivors.size(), o.jobs, [&](std::size_t k) {
    Outcome& x = outcomes[survivors[k]];
    Equivalence e;
    const auto proof_start = std::chrono::steady_clock::now();
    try {
      e = x.target->prove(x.mutant->id);
    } catch (const std::exception& error) {
      e.detail = std::string("the proof could not be set up: ") + error.what();
    }
    x.proof_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - proof_start).count();
    x.check = "equivalence";
    x.status = e.equivalent ? Status::equivalent : Status::undetected;
    x.detail = e.detail;
    if (o.id > 0) std::cout << (e.equivalent ? "equivalent: " : "undetected: ") << e.detail << "\n";
    proofs.done(e.equivalent);
  });
  int stale = 0;
  if (!o.known_survivors.empty()) {
    for (Outcome& x : outcomes) {
      const std::string key = survivor_key(x.target->module, x.target->clock_mhz, *x.mutant);
      const auto k = known.find(key);
      if (k == known.end()) continue;
      if (x.status == Status::undetected) {
        x.status = Status::known;
        x.detail = k->second.why;
      } else {
        ++stale;
        std::cerr << "topo-mutants: " << o.known_survivors << ":" << k->second.line
                  << ": listed as a survivor, but it was " << (x.status == Status::killed ? "killed" : "proven equivalent")
                  << ": remove it\n";
      }
    }
  }
  times.seconds = progress.seconds();
  std::tie(times.cpu_seconds, times.child_cpu_seconds) = process_cpu_seconds();
  const nlohmann::json report = report_json(outcomes, times, o);
  // The proofs of equivalent mutants leave nothing; the evidence of undetected ones stays.
  if (report["totals"]["undetected"].get<std::int64_t>() == 0) fs::remove_all(work);
  print_report(report);
  if (!o.json.empty()) topo::cli::write_file_atomically(o.json, report.dump(2) + "\n");
  return report["totals"]["undetected"].get<std::int64_t>() == 0 && stale == 0
             ? topo::cli::exit_ok
             : topo::cli::exit_failed;
}

}  // namespace

int main(int argc, char** argv) {
  return topo::cli::guarded_main("topo-mutants", argc, argv, parse, run);
}
