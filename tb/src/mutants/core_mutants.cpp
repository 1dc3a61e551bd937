// The core's mutation run (topo_tb/core_mutants.hpp). The stimuli are the co-simulation's own:
// the shipped scenarios at short lengths and the single-pair sweep of every Az table, in an
// order per kind of mutant that puts the checks most likely to kill it first (a mutant stops
// at its first mismatch). No stimulus reacts to the models' outputs, so the reference's
// outputs for each are recorded once, when the run is built, and a mutant is compared with
// the record: it runs alone.
#include "topo_tb/core_mutants.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <iterator>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <utility>

#include "aiger.hpp"          // hls/gen: the miter as an AIG, for ABC
#include "formal_params.hpp"  // hls/gen: the Az age proofs' parameters
#include "instance.hpp"       // hls/gen: the core's instantiation include
#include "interpret.hpp"      // hls/gen: the netlist interpreter, for the miter's candidates
#include "mutants.hpp"  // hls/gen: the list, the selector's values, one mutant's netlist
#include "topo/decision.hpp"
#include "topo_hls/kernel/table.hpp"  // the selection ROM's address: {table, M1 macrocell}
#include "topo_hls/record.hpp"
#include "topo_tb/checksum.hpp"
#include "topo_tb/event_driver.hpp"
#include "topo_tb/lockstep.hpp"
#include "topo_tb/rtl_model.hpp"
#include "topo_tb/sampler.hpp"
#include "verilog.hpp"
#include "verilated_mutant_cores.hpp"  // generated: VerilatedMutantCore<MHz, Part>

namespace topo::tb {

namespace {

// The selectable core with one mutant selected (all selector inputs 0: the core itself). The
// core latches the selector at every clock edge (hls/gen/mutants.hpp): set before the reset
// that RtlModel's constructor clocks, it is in force from the first step.
template <class Cfg, class V>
class MutantCoreModel : public RtlModel<Cfg, V> {
 public:
  explicit MutantCoreModel(const hls::MutantInputs& selected)
      : RtlModel<Cfg, V>([&selected](V& top) {
          top.mutant_select_i = static_cast<std::remove_reference_t<decltype(top.mutant_select_i)>>(selected.select);
          top.mutant_rom_word_i = static_cast<std::remove_reference_t<decltype(top.mutant_rom_word_i)>>(selected.rom_word);
          top.mutant_rom_mask_i = static_cast<std::remove_reference_t<decltype(top.mutant_rom_mask_i)>>(selected.rom_mask);
        }) {}
  const char* name() const override { return "mutant"; }
};

// f(model) on a fresh MutantCoreModel of part `part` of the selectable core (its models:
// hls/gen/mutants.hpp part_mutants) with `selected`.
template <int MHz, class F, int... Part>
void with_part_model(int part, const hls::MutantInputs& selected, F&& f,
                     std::integer_sequence<int, Part...>) {
  const auto run = [&](auto tag) {
    MutantCoreModel<BoardConfig<MHz>, typename VerilatedMutantCore<MHz, decltype(tag)::value>::model>
        model(selected);
    f(static_cast<BoardModel&>(model));
    return true;
  };
  if (!((part == Part && run(std::integral_constant<int, Part>{})) || ...))
    throw std::logic_error("no model of part " + std::to_string(part) + " of the mutants");
}
template <int MHz, class F>
void with_part_model(int part, const hls::MutantInputs& selected, F&& f) {
  with_part_model<MHz>(part, selected, std::forward<F>(f),
                       std::make_integer_sequence<int, mutant_model_parts>{});
}

// Every output of one step from its packed word: the inverse of packed() (topo_tb/checksum.hpp),
// field by field in the same order.
BoardOutputs unpacked(std::uint64_t word) {
  BoardOutputs out;
  int pos = 0;
  const auto field = [&](int width) {
    const std::uint64_t v = (word >> pos) & ((std::uint64_t{1} << width) - 1);
    pos += width;
    return v;
  };
#define TOPO_OUTPUT(port, type, width, format, doc) \
  if ((width) > 1) out.port = from_port<type>(field(width));
#include "topo/board_interface.def"
#define TOPO_OUTPUT(port, type, width, format, doc) \
  if ((width) == 1) out.port = from_port<type>(field(width));
#include "topo/board_interface.def"
  return out;
}

// The reference's outputs on one check's inputs, packed, one word a step, and a fingerprint of
// those inputs.
struct Tape {
  std::vector<std::uint64_t> outputs;
  std::uint64_t inputs = 0;
};

// Drives one check's inputs step by step and compares a model with the reference: recording
// the reference alone onto a tape, replaying a tape against a model, or both models live. The
// first step on which the model differs is kept, as the lockstep reports it (inputs, expected,
// got, the inputs before); the steps after it are not run.
class CheckDriver {
 public:
  // Records the reference's outputs.
  CheckDriver(const CycleTiming& timing, CycleReference& reference, Tape& record)
      : timing_(timing), reference_(&reference), record_(&record) {}
  // Compares `model` with the record; `verify_inputs`: and checks at the end that the inputs
  // were the recorded ones (the unmutated run, so that a check whose inputs are not the same
  // every time fails there).
  CheckDriver(const CycleTiming& timing, BoardModel& model, const Tape& replay, bool verify_inputs)
      : timing_(timing), model_(&model), replay_(&replay), verify_(verify_inputs) {}
  // Compares `model` with the reference, both stepped.
  CheckDriver(const CycleTiming& timing, CycleReference& reference, BoardModel& model)
      : timing_(timing), reference_(&reference), model_(&model) {}

  void step(const RawInputs& in) {
    if (mismatch_) {  // not run; counted, as a check may wait for a step number
      ++step_;
      return;
    }
    if (verify_ || record_) add_inputs(inputs_, in);
    if (record_) {
      const BoardOutputs out = reference_->step(in);
      const std::uint64_t word = packed(out);
      if (unpacked(word) != out) throw std::logic_error("the mutation run's record loses an output");
      record_->outputs.push_back(word);
    } else {
      const BoardOutputs got = model_->step(in);
      if (replay_) {
        if (step_ >= static_cast<std::int64_t>(replay_->outputs.size()))
          throw std::logic_error("a check of the mutation run runs past its record");
        const std::uint64_t expected = replay_->outputs[static_cast<std::size_t>(step_)];
        if (packed(got) != expected) report(in, unpacked(expected), got);
      } else {
        const BoardOutputs expected = reference_->step(in);
        if (got != expected) report(in, expected, got);
      }
      history_[static_cast<std::size_t>(step_) % history_.size()] = in;
    }
    ++step_;
  }

  void idle(const RawInputs& in, int count) {
    for (int i = 0; i < count && !mismatch_; ++i) step(in);
  }

  // One coincidence, as EventDriver::coincidence makes it: the controls presented until they
  // are in force, MAGIC-I's lines high for one step, MAGIC-II's `dt_steps` later (or earlier,
  // when negative), then quiet until every register is idle again.
  void coincidence(const RawInputs& controls, const Pattern& m1, const Pattern& m2, int dt_steps = 0) {
    idle(EventDriver::quiet(controls), timing_.table_control_stages);
    const int m1_at = dt_steps < 0 ? -dt_steps : 0;
    const int m2_at = dt_steps < 0 ? 0 : dt_steps;
    for (int n = 0; n <= std::max(m1_at, m2_at); ++n) {
      RawInputs in = controls;
      in.m1 = n == m1_at ? TelescopeLines::held(true, m1) : TelescopeLines{};
      in.m2 = n == m2_at ? TelescopeLines::held(true, m2) : TelescopeLines{};
      step(in);
    }
    idle(EventDriver::quiet(controls), settle_steps());
  }

  int settle_steps() const { return EventDriver::settle_steps(timing_); }
  std::int64_t steps() const { return step_; }
  bool killed() const { return mismatch_.has_value(); }
  const std::optional<MismatchReport>& mismatch() const { return mismatch_; }
  // The part of the check running now, for the verdict ("" for the whole check).
  void part(const char* name) { part_ = name; }
  const std::string& part_of_mismatch() const { return mismatch_part_; }

  // After the check: the record's length and the inputs' fingerprint.
  void finish() {
    if (record_) record_->inputs = inputs_.value();
    if (mismatch_ || !replay_) return;
    if (step_ != static_cast<std::int64_t>(replay_->outputs.size()) ||
        (verify_ && inputs_.value() != replay_->inputs))
      throw std::logic_error("a check of the mutation run drove other inputs than it recorded");
  }

 private:
  void report(const RawInputs& in, const BoardOutputs& expected, const BoardOutputs& got) {
    MismatchReport r;
    r.step = step_;
    r.model = "mutant";
    r.fields = differing_fields(expected, got);
    r.inputs = in;
    r.expected = expected;
    r.got = got;
    const std::int64_t first = std::max<std::int64_t>(0, step_ - static_cast<std::int64_t>(history_.size()));
    for (std::int64_t n = first; n < step_; ++n)
      r.preceding.emplace_back(n, history_[static_cast<std::size_t>(n) % history_.size()]);
    mismatch_ = std::move(r);
    mismatch_part_ = part_;
  }

  CycleTiming timing_;
  CycleReference* reference_ = nullptr;
  BoardModel* model_ = nullptr;
  Tape* record_ = nullptr;
  const Tape* replay_ = nullptr;
  bool verify_ = false;
  std::int64_t step_ = 0;
  Fnv1a64 inputs_;
  std::array<RawInputs, 8> history_{};  // the inputs of the latest steps, for the report
  std::optional<MismatchReport> mismatch_;
  std::string part_, mismatch_part_;
};

// The scenarios every mutant runs, with their lengths: short and dense in pairs (the slow
// traffic scenarios at 1 MHz of L1s per telescope rather than their own rates), so that a
// survivor costs little, and seeded, so that every run is the same. The Az timeout, the
// masks and the delays are driven directly (CoreRun::controls_cases).
struct ScenarioPlan {
  const char* scenario;
  std::int64_t events;  // 0: the scenario's default
  double l1_rate_hz;    // 0: the scenario's own
};
constexpr double dense_hz = 1e6;
constexpr ScenarioPlan scenario_plan[] = {
    {"pileup", 300, 0},           {"gamma", 60, 0},
    {"edges", 0, 0},              {"mixed", 200, dense_hz},
    {"glitches", 100, dense_hz},  {"edge-aligned", 100, dense_hz},
    {"l1-faults", 200, dense_hz}, {"stuck-macrocell", 200, dense_hz},
    {"accidental", 100, dense_hz},
};
constexpr std::uint64_t scenario_seed = 24;

// The checks of run_first_checks: the first four of the order a logic mutant runs (pileup,
// bin_edges, controls, resets), 1.5-2% of its steps, which kill nine in ten of the reset
// values that any check kills (the full run at 5184981: 163 of 187 at 100 MHz). The next ones
// would not pay: with the pairs check and the two before it, the reset values' first checks
// at 400 MHz took 102 s instead of 21 s, for 18 more kills.
constexpr std::size_t first_checks = 4;

RawInputs controls(std::uint16_t az_turn, ModeCode mode, bool az_valid) {
  RawInputs in;
  in.az_turn = az_turn;
  in.az_valid = az_valid;
  in.mode = static_cast<unsigned>(mode);
  return in;
}

// The Az in the middle of a bin, as az_turn.
std::uint16_t bin_centre(const AzBin& bin) {
  const int width = (bin.to_deg - bin.from_deg + 360) % 360;
  return az_turn_at_least(std::fmod(bin.from_deg + width / 2.0, 360.0));
}

template <int MHz>
class CoreRun final : public CoreMutationRun {
  using Cfg = BoardConfig<MHz>;

 public:
  explicit CoreRun(const Tables& tables)
      : tables_(tables), timing_(CycleTiming::of<Cfg>()), net_(hls::record_kernel<Cfg>()),
        list_(hls::list_core_mutants(net_)) {
    for (const hls::CoreMutant& m : list_)
      records_.push_back({m.id, hls::kind_name(m.kind), m.signal, m.change});
    for (const ScenarioPlan& plan : scenario_plan) {
      ScenarioConfig config;
      config.scenario = plan.scenario;
      if (plan.events > 0) config.events = plan.events;
      if (plan.l1_rate_hz > 0) config.l1_rate_m1_hz = config.l1_rate_m2_hz = plan.l1_rate_hz;
      config.seed = scenario_seed;
      config.shower_tables = &tables_;
      stimuli_.push_back(generate_stimulus(config, tables_.geometry, timing_));
    }
    // The scenario pileup first (dense: most mutants stop there), then the pairs, then the
    // other scenarios.
    const auto scenario = [this](std::size_t i) {
      return Check{scenario_plan[i].scenario, [this, i](CheckDriver& d) {
                     Sampler sampler(stimuli_[i], timing_);
                     while (sampler.step() < sampler.end_step() && !d.killed()) d.step(sampler.next());
                   }, {}};
    };
    checks_.push_back(scenario(0));
    checks_.push_back({"pairs", [this](CheckDriver& d) { pairs(d); }, {}});
    for (std::size_t i = 1; i < stimuli_.size(); ++i) checks_.push_back(scenario(i));
    checks_.push_back({"az_bytes", [this](CheckDriver& d) { az_bytes(d); }, {}});
    checks_.push_back({"control_bursts", [this](CheckDriver& d) { control_bursts(d); }, {}});
    checks_.push_back({"table_reloads", [this](CheckDriver& d) { table_reloads(d); }, {}});
    checks_.push_back({"delay_gaps", [this](CheckDriver& d) { delay_gaps(d); }, {}});
    checks_.push_back({"resets_in_traffic", [this](CheckDriver& d) { resets_in_traffic(d); }, {}});
    // Before them, for a logic mutant: short, dense parts of the pairs check, each alone from
    // reset, where most logic mutants show (a kill there is a mismatch like any other; the
    // whole list follows for a mutant they miss).
    const auto part = [this](const char* name, auto check) {
      return Check{name, [check](CheckDriver& d) { check(d, [&d] { return d.killed(); }); }, {}};
    };
    first_.push_back(part("bin_edges", [this](CheckDriver& d, auto k) { bin_edges(d, k); }));
    first_.push_back(part("controls", [this](CheckDriver& d, auto k) { controls_cases(d, k, false); }));
    first_.push_back(part("resets", [this](CheckDriver& d, auto k) { traffic_from_resets(d, k); }));
    first_.push_back(part("traffic", [this](CheckDriver& d, auto k) { traffic(d, k); }));
    first_.push_back(part("row_pairs", [this](CheckDriver& d, auto k) { row_pairs(d, k); }));
  }

  // The reference's outputs on every check, recorded at the first run (not for --list).
  void record() const {
    std::call_once(recorded_, [this] {
      for (std::vector<Check>* list : {&first_, &checks_})
        for (Check& c : *list) {
          CycleReference reference(tables_, timing_);
          CheckDriver record(timing_, reference, c.tape);
          c.inputs(record);
          record.finish();
        }
    });
  }

  int clock_mhz() const override { return MHz; }
  const std::vector<MutantRecord>& mutants() const override { return records_; }

  MutantVerdict run(int id) const override {
    return run_checks(id, std::numeric_limits<std::size_t>::max());
  }

  MutantVerdict run_first_checks(int id) const override { return run_checks(id, first_checks); }

  std::vector<std::pair<std::string, std::int64_t>> check_steps() const override {
    record();
    std::vector<std::pair<std::string, std::int64_t>> steps = {
        {"rom_pair", timing_.table_control_stages + 1 + EventDriver::settle_steps(timing_)}};
    for (const Check* c : logic_order()) steps.emplace_back(c->name, static_cast<std::int64_t>(c->tape.outputs.size()));
    return steps;
  }

  // The mutants of these ids.
  std::vector<hls::CoreMutant> listed(const std::vector<int>& ids) const {
    std::vector<hls::CoreMutant> mutants;
    for (int id : ids) mutants.push_back(list_.at(id - 1));
    return mutants;
  }

  std::string miter_verilog(int id, bool any_reset_value) const override {
    return hls::write_verilog(hls::miter_netlist(net_, list_.at(id - 1), any_reset_value),
                              {"miter", {}, "board clock"});
  }

  std::string miter_aiger(int id, bool any_reset_value) const override {
    return hls::write_aiger(hls::miter_netlist(net_, list_.at(id - 1), any_reset_value),
                            {"differ_after_reset"});
  }

  std::string reset_values_miter_aiger(const std::vector<int>& ids) const override {
    return hls::write_aiger(hls::reset_values_miter(net_, listed(ids)), {"differ_after_reset"});
  }

  std::string logic_mutants_miter_aiger(const std::vector<int>& ids) const override {
    return hls::write_aiger(hls::logic_mutants_miter(net_, listed(ids)), {"differ_after_reset"});
  }

  std::vector<std::string> refuted_by_simulation(int id, bool any_reset_value,
                                                 int steps) const override {
    const hls::Netlist miter = hls::miter_netlist(net_, list_.at(id - 1), any_reset_value);
    hls::Interpreter sim(miter);
    std::mt19937_64 rng(scenario_seed + static_cast<std::uint64_t>(id));
    const auto& ports = miter.outputs();
    std::vector<bool> candidate(ports.size()), refuted(ports.size(), false);
    for (std::size_t o = 0; o < ports.size(); ++o) candidate[o] = ports[o].name.rfind("same_", 0) == 0;
    // Runs from a power-up, reset at its first edge, each until the next power-up: every
    // register at 0 (the iCE40's) or at random values, the same in both copies (the induction's
    // power-up: a register without a reset keeps its value past the reset). A state after the
    // reset is reachable and refutes a candidate.
    const auto& regs = miter.regs();
    const auto power_up = [&] {
      const bool from_zero = rng() % 2 == 0;
      std::map<std::string, std::uint64_t> values;
      for (std::size_t r = 0; r < regs.size(); ++r) {
        const std::string& name = regs[r].name;
        const bool gate = name.size() > 7 && name.compare(name.size() - 7, 7, "_mutant") == 0;
        const auto at =
            values.emplace(gate ? name.substr(0, name.size() - 7) : name, from_zero ? 0 : rng()).first;
        sim.set_reg(static_cast<int>(r), at->second);
      }
    };
    // Each input keeps its value for a while and then takes a random one, with a chance a step
    // that changes every 256 steps (every step, one in 8, one in 64): stretches in which the
    // controls stand still, as the lookup stages' enable needs, and ones in which they do not.
    std::vector<std::uint64_t> in(miter.inputs().size(), 0);
    constexpr unsigned change_odds[] = {1, 8, 64};
    bool from_reset = false;  // a reset since the last power-up
    for (int n = 0; n < steps; ++n) {
      const bool fresh = n == 0 || rng() % 128 == 0;  // a new power-up, reset at its first edge
      if (fresh) power_up();
      const unsigned odds = change_odds[(n / 256) % 3];
      for (std::uint64_t& v : in)
        if (rng() % odds == 0) v = rng();
      sim.set_inputs(in);
      const std::vector<std::uint64_t> out = sim.outputs();
      if (from_reset && !fresh) {  // after a power-up's reset, every state is reachable
        for (std::size_t o = 0; o < ports.size(); ++o)
          if (candidate[o] && out[o] == 0) refuted[o] = true;
      }
      sim.clock(fresh || rng() % 512 == 0);
      from_reset = true;
    }
    std::vector<std::string> names;
    for (std::size_t o = 0; o < ports.size(); ++o)
      if (refuted[o]) names.push_back(ports[o].name + "_o");
    return names;
  }

  std::string module_name() const override { return "topo_veto_core_" + std::to_string(MHz) + "mhz"; }

  std::string core_verilog(int id) const override {
    const std::string why = id == 0 ? "the core" : "mutant " + std::to_string(id) + " of the core (" +
                                                      records_.at(id - 1).signal + ": " +
                                                      records_.at(id - 1).change + ")";
    return hls::write_verilog(netlist_of(id), {module_name(),
                                               {"Written by topo-mutants: " + why +
                                                ", for a proof of the mutation run; never for a board."},
                                               "board clock"});
  }

  std::string instance_include(int id) const override {
    return hls::write_instance_include(netlist_of(id), {module_name(), {}, "board clock"});
  }

  bool reaches(int id, const std::vector<std::string>& registers,
               const std::vector<std::string>& outputs) const override {
    const std::vector<bool> reach =
        id == 0 ? std::vector<bool>(net_.nodes().size(), true) : hls::mutant_reach(net_, list_.at(id - 1));
    for (const hls::RegInfo& r : net_.regs())
      for (const std::string& name : registers)
        if (r.name == name && reach.at(r.q_node)) return true;
    for (const hls::PortInfo& p : net_.outputs())
      for (const std::string& name : outputs)
        if (p.name == name && reach.at(p.node)) return true;
    return false;
  }

  std::string az_age_checker_chparam() const override { return hls::az_age_checker_chparam<Cfg>(); }
  int az_age_proof_steps() const override { return hls::az_age_proof_steps<Cfg>(); }

 private:
  // The checks of mutant `id` up to the first mismatch, of its order (logic_order or, after a
  // ROM bit's own pair, rom_order) the first `checks` only.
  MutantVerdict run_checks(int id, std::size_t checks) const {
    record();
    const hls::MutantInputs selected =
        id == 0 ? hls::MutantInputs{} : hls::mutant_inputs(net_, list_.at(id - 1));
    MutantVerdict verdict;
    // Whether the driver found a mismatch; the verdict then names the check (and its part).
    const auto killed = [&](const CheckDriver& d, const std::string& name) {
      verdict.steps += d.killed() ? d.mismatch()->step + 1 : d.steps();
      if (!d.killed()) return false;
      verdict.killed = true;
      verdict.check = d.part_of_mismatch().empty() ? name : name + "/" + d.part_of_mismatch();
      verdict.detail = d.mismatch()->text();
      return true;
    };
    const int part = hls::mutant_part(list_, mutant_model_parts, id);
    // A ROM bit's own pair first, from reset, against the reference stepped beside it.
    if (id != 0 && list_.at(id - 1).kind == hls::MutantKind::rom_bit) {
      if (const std::optional<std::pair<RawInputs, std::pair<int, int>>> pair = rom_pair(list_.at(id - 1))) {
        CycleReference reference(tables_, timing_);
        bool k = false;
        with_part_model<MHz>(part, selected, [&](BoardModel& mutant) {
          CheckDriver d(timing_, reference, mutant);
          d.coincidence(pair->first, Pattern().set(pair->second.first), Pattern().set(pair->second.second));
          k = killed(d, "rom_pair");
        });
        if (k) return verdict;
      }
    }
    const bool logic = id == 0 || list_.at(id - 1).kind != hls::MutantKind::rom_bit;
    std::vector<const Check*> order = logic ? logic_order() : rom_order();
    order.resize(std::min(order.size(), checks));
    // The core itself (id 0) in every part: each must be the core with nothing selected.
    for (int p = id == 0 ? 0 : part; p <= (id == 0 ? mutant_model_parts - 1 : part); ++p)
      for (const Check* c : order) {
        bool k = false;
        with_part_model<MHz>(p, selected, [&](BoardModel& mutant) {
          CheckDriver d(timing_, mutant, c->tape, id == 0);
          c->inputs(d);
          k = killed(d, c->name);
          if (!k) d.finish();
        });
        if (k) return verdict;
      }
    return verdict;
  }

  hls::Netlist netlist_of(int id) const {
    return id == 0 ? net_ : hls::apply_core_mutant(net_, list_.at(id - 1));
  }

  // The pair a bit of the selection ROM decides: the controls that select its table (an Az
  // bin's centre or the ring) and its word's MAGIC-I macrocell with its bit's MAGIC-II one.
  std::optional<std::pair<RawInputs, std::pair<int, int>>> rom_pair(const hls::CoreMutant& m) const {
    if (net_.roms().at(static_cast<std::size_t>(m.rom)).name != hls::selection_rom.name) return std::nullopt;
    const int table = m.word >> hls::row_bits;
    const int row = m.word & ((1 << hls::row_bits) - 1);
    const RawInputs c =
        table == hls::rom::ring_table
            ? controls(0, ModeCode::ring, true)
            : controls(bin_centre(tables_.az_bins.bins.at(static_cast<std::size_t>(table))),
                       ModeCode::az_tables, true);
    return std::pair{c, std::pair{row, m.bit}};
  }

  // A check: its inputs, driven into a CheckDriver, and the reference's outputs on them.
  struct Check {
    std::string name;
    std::function<void(CheckDriver&)> inputs;
    Tape tape;
  };

  // The checks in the order a logic mutant runs them: the scenario pileup (dense: the most
  // kills per step), the parts of the pairs check alone, then the rest of the list.
  std::vector<const Check*> logic_order() const {
    std::vector<const Check*> order = {&checks_.front()};
    for (const Check& c : first_) order.push_back(&c);
    for (std::size_t i = 1; i < checks_.size(); ++i) order.push_back(&checks_[i]);
    return order;
  }
  // A ROM bit, whose own pair came first: the list.
  std::vector<const Check*> rom_order() const {
    std::vector<const Check*> order;
    for (const Check& c : checks_) order.push_back(&c);
    return order;
  }


  // The single-pair sweep: every (MAGIC-I, MAGIC-II) macrocell pair of every Az table and of
  // the ring, then single pairs that must fail open (Az invalid, bypass, an empty pattern).
  void pairs(CheckDriver& driver) const {
    const auto killed = [&driver]() { return driver.killed(); };
    auto sweep = [&](const RawInputs& c) {
      for (int m1 = 0; m1 < n_macrocells; ++m1)
        for (int m2 = 0; m2 < n_macrocells; ++m2) {
          driver.coincidence(c, Pattern().set(m1), Pattern().set(m2));
          if (killed()) return true;
        }
      return false;
    };
    for (const AzBin& bin : tables_.az_bins.bins)
      if (sweep(controls(bin_centre(bin), ModeCode::az_tables, true))) return;
    if (sweep(controls(0, ModeCode::ring, true))) return;
    driver.part("bin_edges");
    if (bin_edges(driver, killed)) return;
    driver.part("controls");
    if (controls_cases(driver, killed)) return;
    driver.part("row_overlaps");
    if (row_overlaps(driver, killed)) return;
    driver.part("row_pairs");
    if (row_pairs(driver, killed)) return;
    driver.part("traffic");
    if (traffic(driver, killed)) return;
    driver.part("traffic_from_resets");
    if (traffic_from_resets(driver, killed)) return;
    driver.part("fail_open");
    // A pair that the first bin's table vetoes, which the fail-open cases must accept.
    const std::uint16_t az = bin_centre(tables_.az_bins.bins.at(0));
    Pattern m1, m2;
    if (const auto pair = pair_telling_apart(tables_.az_tables.at(0), all_accepted()))
      m1.set(pair->first), m2.set(pair->second);
    for (const RawInputs& c : {controls(az, ModeCode::az_tables, false),
                               controls(az, ModeCode::bypass, true)}) {
      driver.coincidence(c, m1, m2);
      if (killed()) return;
    }
    driver.coincidence(controls(az, ModeCode::az_tables, true), Pattern(), m2);
  }

  // Every Az bin edge, from both sides and at the byte boundaries of its compare (the core
  // compares the Az with each edge high byte first): a pair on which the two tables around
  // the edge disagree shows which one the core used.
  template <class Killed>
  bool bin_edges(CheckDriver& driver, Killed killed) const {
    const auto& bins = tables_.az_bins.bins;
    for (std::size_t b = 0; b < bins.size(); ++b) {
      const std::optional<std::pair<int, int>> pair = pair_telling_apart(
          tables_.az_tables[(b + bins.size() - 1) % bins.size()], tables_.az_tables[b]);
      if (!pair) continue;  // the same table on both sides: nothing to see
      const Pattern m1 = Pattern().set(pair->first), m2 = Pattern().set(pair->second);
      const int edge = az_turn_at_least(bins[b].from_deg);
      const int high = edge & ~0xff;
      for (int az : {edge - 1, edge, edge + 1, high - 1, high, high + 0xff, high + 0x100,
                     edge - 0x100, edge + 0x100}) {
        driver.coincidence(controls(static_cast<std::uint16_t>(az & 0xffff), ModeCode::az_tables, true),
                           m1, m2);
        if (killed()) return true;
      }
    }
    return false;
  }

  // Pairs right after a reset; the slow control around single coincidences: every delay against a few of the other's,
  // with the lines apart by a few steps either way; masks that empty a pattern or leave part of
  // it; random multi-macrocell patterns; and the Az timeout: a pair vetoed while the Az is
  // fresh, accepted (fail open) once it is older than the limit, vetoed again after a write.
  // `az_timeout`: and the Az timeout at 1 ms, which takes a millisecond of steps.
  template <class Killed>
  bool controls_cases(CheckDriver& driver, Killed killed, bool az_timeout = true) const {
    const std::uint16_t az = bin_centre(tables_.az_bins.bins.at(0));
    const SelectionTable& table = tables_.az_tables.at(0);
    Pattern m1, m2;  // a pair the table vetoes
    if (const auto pair = pair_telling_apart(table, all_accepted())) m1.set(pair->first), m2.set(pair->second);
    RawInputs c = controls(az, ModeCode::az_tables, true);
    // A reset, then both L1 lines a few steps after it: what a register loads at a reset
    // shows in the first pair's patterns and verdict.
    // Single cells show a register that sets a cell; every cell, one that clears one.
    const Pattern all = Pattern().set();
    const std::pair<Pattern, Pattern> after_reset_pairs[] = {
        {Pattern().set(3), Pattern().set(15)}, {Pattern().set(10), Pattern().set(1)}, {all, all}};
    // With delays too: a delay in force through the reset takes the lines from the delay
    // line's registers and memory rather than the synchronizer, whose words the reset loads.
    // The lines on both DDR halves, or on one: a capture that starts on the falling half takes
    // in the rising half before it, which the reset loaded in the first step.
    const auto shape = [](int half, const Pattern& p) {
      TelescopeLines t = TelescopeLines::held(true, p);
      if (half == 1) t.rise = {};
      if (half == 2) t.fall = {};
      return t;
    };
    for (const auto& [d1, d2] : {std::pair{0, 0}, {1, 2}, {3, 5}, {15, 4}, {2, 15}})
    for (int after = 0; after < 6; ++after)
    for (int half = 0; half < 3; ++half)
      for (const auto& [a, b] : after_reset_pairs) {
        RawInputs r = c;
        r.m1_delay = c.m1_delay = static_cast<unsigned>(d1);
        r.m2_delay = c.m2_delay = static_cast<unsigned>(d2);
        r.reset = true;
        driver.step(r);
        driver.idle(EventDriver::quiet(c), after);
        RawInputs in = c;
        in.m1 = shape(half, a);
        in.m2 = shape(half, b);
        driver.step(in);
        driver.idle(EventDriver::quiet(c), driver.settle_steps());
        if (killed()) return true;
      }
    c.m1_delay = c.m2_delay = 0;
    const int max_delay = (1 << BoardPortBits::delay) - 1;
    // Every delay: each has its own one-hot bit, and a delay with none loses its samples.
    for (int d1 = 0; d1 <= max_delay; ++d1)
      for (int d2 : {0, d1, max_delay})
        for (int dt : {-3, 0, 2}) {
          c.m1_delay = static_cast<unsigned>(d1);
          c.m2_delay = static_cast<unsigned>(d2);
          driver.coincidence(c, m1, m2, dt);
          if (killed()) return true;
        }
    c.m1_delay = c.m2_delay = 0;
    // The coincidence window's edges with each DDR half: MAGIC-I's L1 on the rising half, the
    // falling one or both, MAGIC-II's likewise, every step apart from just outside the window
    // one way to just outside it the other (a capture that waits, or keeps waiting one step
    // for a partner on the falling half).
    const int window = timing_.coincidence_cycles + 2;
    for (int h1 = 0; h1 < 3; ++h1)
      for (int h2 = 0; h2 < 3; ++h2)
        for (int dt = -window; dt <= window; ++dt) {
          driver.idle(EventDriver::quiet(c), timing_.table_control_stages);
          const int m1_at = dt < 0 ? -dt : 0, m2_at = dt < 0 ? 0 : dt;
          for (int n = 0; n <= std::max(m1_at, m2_at); ++n) {
            RawInputs in = c;
            if (n == m1_at) in.m1 = shape(h1, m1);
            if (n == m2_at) in.m2 = shape(h2, m2);
            driver.step(in);
          }
          driver.idle(EventDriver::quiet(c), driver.settle_steps());
          if (killed()) return true;
        }
    std::mt19937_64 rng(scenario_seed);
    auto random_pattern = [&]() {
      Pattern p;
      for (int k = 0; k < 1 + static_cast<int>(rng() % 3); ++k) p.set(rng() % n_macrocells);
      return p;
    };
    for (int i = 0; i < 120; ++i) {
      RawInputs r = controls(bin_centre(tables_.az_bins.bins[rng() % tables_.az_bins.bins.size()]),
                             rng() % 4 == 0 ? ModeCode::ring : ModeCode::az_tables, true);
      if (i % 3 == 0) r.m1_mask = random_pattern();
      if (i % 3 == 1) r.m2_mask = random_pattern();
      driver.coincidence(r, random_pattern(), random_pattern(), static_cast<int>(rng() % 5) - 2);
      if (killed()) return true;
    }
    // Limits with a bit set in each 2-bit chunk of the age compare, against a fresh Az (age 0,
    // so every chunk but the limit's compares equal): a veto, unless a chunk's equal or above
    // flag lands on another chunk's.
    for (std::uint16_t limit : {0x0004, 0x0008, 0x0010, 0x0040, 0x0100, 0x0400, 0x1000, 0x4000,
                                0x5555, 0xaaaa, 0xffff}) {
      c.az_timeout_ms = limit;
      RawInputs write = c;
      write.az_strobe = true;
      driver.step(write);
      driver.coincidence(c, m1, m2);
      if (killed()) return true;
    }
    if (!az_timeout) return false;
    c.az_timeout_ms = 1;
    RawInputs write = c;
    write.az_strobe = true;
    // The Az timeout at 1 ms from a reset: written, fresh (a veto), then a pair every few steps
    // up to past the first millisecond tick after the reset, when the Az turns stale (fail
    // open): the step of the change shows a tick out of phase (a millisecond counter's reset
    // value). Written again: fresh.
    RawInputs reset = c;
    reset.reset = true;
    driver.step(reset);
    const std::int64_t first_tick = driver.steps() + Cfg::cycles_per_age_unit;
    driver.step(write);
    const int gap = 2 * timing_.busy_cycles + timing_.coincidence_cycles + 4;
    RawInputs pair = c;
    pair.m1 = TelescopeLines::held(true, m1);
    pair.m2 = TelescopeLines::held(true, m2);
    while (driver.steps() < first_tick + 4 * gap) {
      driver.step(pair);
      driver.idle(EventDriver::quiet(c), gap - 1);
    }
    driver.idle(EventDriver::quiet(c), driver.settle_steps());
    if (killed()) return true;
    // Stale, and another reason to fail open at the same time: bypass (the tables do not
    // decide), and a delay past the contract (at a clock that has one). A decision that fails
    // open on either alone but not on both (the reasons XOR-ed instead of OR-ed: 100 MHz
    // #1409, 200 MHz #1413, 400 MHz #1511) survived every other check.
    RawInputs bypass = c;
    bypass.mode = static_cast<unsigned>(ModeCode::bypass);
    driver.coincidence(bypass, m1, m2);
    driver.idle(EventDriver::quiet(c), driver.settle_steps());
    if (killed()) return true;
    if (timing_.max_contract_delay_cycles < timing_.max_delay_cycles) {
      RawInputs late = c;
      late.m1_delay = static_cast<unsigned>(timing_.max_contract_delay_cycles + 1);
      driver.coincidence(late, m1, m2);
      driver.idle(EventDriver::quiet(c), driver.settle_steps());
      if (killed()) return true;
    }
    // The limit at 2 ms, the age 1 since that tick: fresh again (a veto), which an age that
    // steps by more than one is not.
    c.az_timeout_ms = 2;
    driver.coincidence(c, m1, m2);
    if (killed()) return true;
    write.az_timeout_ms = 2;
    driver.step(write);
    driver.coincidence(c, m1, m2);
    return killed();
  }

  // Every MAGIC-I cell at once against each single MAGIC-II cell, in every table: the rows
  // of the fired cells are OR-ed, and a cell that several rows accept is where an OR that
  // became another gate shows. Then pairs of MAGIC-I cells, for the OR tree's inner nodes.
  template <class Killed>
  bool row_overlaps(CheckDriver& driver, Killed killed) const {
    std::vector<RawInputs> settings;
    for (const AzBin& bin : tables_.az_bins.bins)
      settings.push_back(controls(bin_centre(bin), ModeCode::az_tables, true));
    settings.push_back(controls(0, ModeCode::ring, true));
    std::mt19937_64 rng(scenario_seed + 2);
    for (const RawInputs& c : settings)
      for (int m2 = 0; m2 < n_macrocells; ++m2) {
        driver.coincidence(c, Pattern().set(), Pattern().set(m2));
        Pattern two;
        two.set(rng() % n_macrocells).set(rng() % n_macrocells);
        driver.coincidence(c, two, Pattern().set(m2));
        if (killed()) return true;
      }
    return false;
  }

  // Every two MAGIC-I cells fired together against one MAGIC-II cell that both their rows
  // accept, in the first table where they share one: the only pair on which an OR of the rows
  // that became an XOR (1 with 1 gives 0: a veto) shows, at the node joining the two rows, for
  // any shape of the OR tree. With more cells fired, another row usually covers the cell
  // (row_overlaps), and the scenarios' patterns rarely put two cells of one cluster on a row.
  template <class Killed>
  bool row_pairs(CheckDriver& driver, Killed killed) const {
    std::vector<std::pair<RawInputs, const SelectionTable*>> settings;
    for (std::size_t t = 0; t < tables_.az_bins.bins.size(); ++t)
      settings.emplace_back(controls(bin_centre(tables_.az_bins.bins[t]), ModeCode::az_tables, true),
                            &tables_.az_tables.at(t));
    settings.emplace_back(controls(0, ModeCode::ring, true), &tables_.ring);
    for (int a = 0; a < n_macrocells; ++a)
      for (int b = a + 1; b < n_macrocells; ++b)
        for (const auto& [c, table] : settings) {
          int shared = -1;
          for (int m2 = 0; m2 < n_macrocells && shared < 0; ++m2)
            if (table->selected(a, m2) && table->selected(b, m2)) shared = m2;
          if (shared < 0) continue;
          driver.coincidence(c, Pattern().set(a).set(b), Pattern().set(shared));
          if (killed()) return true;
          break;
        }
    return false;
  }

  // Every value of each byte of the Az compare, which the core makes with each bin edge byte
  // by byte in gates of the byte's bits: a fault in one of them shows only at the byte values
  // it gets wrong, which the edges' neighbourhoods (bin_edges) need not include.
  //  - Every high byte, with the low byte 255 (at least every edge's low byte, so that a high
  //    byte wrongly above or equal to an edge's moves the Az to another bin), and pairs on
  //    which the Az's table differs from every other table: the bin the core used shows.
  //  - Every low byte at the high byte of each edge: a fault in that edge's low byte compare
  //    moves the Az across that edge only, which the pair of bin_edges shows.
  void az_bytes(CheckDriver& driver) const {
    const auto& bins = tables_.az_bins.bins;
    const auto at = [&](int az, const std::vector<std::pair<int, int>>& pairs) {
      for (const auto& [m1, m2] : pairs) {
        driver.coincidence(controls(static_cast<std::uint16_t>(az), ModeCode::az_tables, true),
                           Pattern().set(m1), Pattern().set(m2));
        if (driver.killed()) return true;
      }
      return false;
    };
    std::vector<std::vector<std::pair<int, int>>> telling(bins.size());
    for (std::size_t t = 0; t < bins.size(); ++t) telling[t] = pairs_telling_apart(t);
    for (int high = 0; high < 0x100; ++high) {
      const int az = high << 8 | 0xff;
      const int bin = tables_.az_bins.bin_of(az_deg_of_turn(static_cast<std::uint16_t>(az)));
      if (at(az, telling.at(static_cast<std::size_t>(bin)))) return;
    }
    for (std::size_t b = 0; b < bins.size(); ++b) {
      const std::optional<std::pair<int, int>> pair = pair_telling_apart(
          tables_.az_tables[(b + bins.size() - 1) % bins.size()], tables_.az_tables[b]);
      if (!pair) continue;  // the same table on both sides: nothing to see
      const int high = az_turn_at_least(bins[b].from_deg) & ~0xff;
      for (int low = 0; low < 0x100; ++low)
        if (at(high | low, {*pair})) return;
    }
  }

  // A table that accepts every pair: what the core does when it fails open.
  static const SelectionTable& all_accepted() {
    static const SelectionTable table = [] {
      SelectionTable t;
      for (Pattern& row : t.rows) row.set();
      return t;
    }();
    return table;
  }

  // The first single pair on which two tables differ.
  static std::optional<std::pair<int, int>> pair_telling_apart(const SelectionTable& a,
                                                                const SelectionTable& b) {
    for (int x = 0; x < n_macrocells; ++x)
      for (int y = 0; y < n_macrocells; ++y)
        if (a.selected(x, y) != b.selected(x, y)) return std::make_pair(x, y);
    return std::nullopt;
  }

  // Single pairs (MAGIC-I cell, MAGIC-II cell) on which table `t` differs from each other
  // table (the Az tables and the ring), chosen greedily: the pair that tells it apart from the
  // most tables not yet told apart, until none is left.
  std::vector<std::pair<int, int>> pairs_telling_apart(std::size_t t) const {
    std::vector<const SelectionTable*> others;
    for (std::size_t u = 0; u < tables_.az_tables.size(); ++u)
      if (u != t) others.push_back(&tables_.az_tables[u]);
    others.push_back(&tables_.ring);
    const SelectionTable& mine = tables_.az_tables.at(t);
    std::vector<std::pair<int, int>> chosen;
    while (!others.empty()) {
      std::pair<int, int> best{-1, -1};
      std::size_t best_count = 0;
      for (int a = 0; a < n_macrocells; ++a)
        for (int b = 0; b < n_macrocells; ++b) {
          std::size_t count = 0;
          for (const SelectionTable* o : others) count += o->selected(a, b) != mine.selected(a, b);
          if (count > best_count) best_count = count, best = {a, b};
        }
      if (best_count == 0) break;  // a table equal to this one: no pair can tell them apart
      chosen.push_back(best);
      others.erase(std::remove_if(others.begin(), others.end(),
                                  [&](const SelectionTable* o) {
                                    return o->selected(best.first, best.second) !=
                                           mine.selected(best.first, best.second);
                                  }),
                   others.end());
    }
    return chosen;
  }

  // Dense random traffic in which the controls change under the captures: the delays (a step
  // two samples are bound for, a step none is, the memory's old words), the masks and the
  // Az; L1s on either DDR half or both, macrocells with and without an L1, the two
  // telescopes a few steps apart. The reference in lockstep on every step.
  template <class Killed>
  bool traffic(CheckDriver& driver, Killed killed) const {
    constexpr int traffic_steps = 6000;
    const int max_delay = (1 << BoardPortBits::delay) - 1;
    std::mt19937_64 rng(scenario_seed + 3);
    const auto& bins = tables_.az_bins.bins;
    RawInputs c = controls(bin_centre(bins.at(0)), ModeCode::az_tables, true);
    auto pattern = [&]() {
      Pattern p;
      for (int k = 0; k < 1 + static_cast<int>(rng() % 3); ++k) p.set(rng() % n_macrocells);
      return p;
    };
    auto lines = [&](TelescopeLines& t) {
      for (int half = 0; half < 2; ++half) {
        const unsigned r = rng() % 16;
        if (r < 2) t.sample(half) = {true, pattern()};
        else if (r < 4) t.sample(half) = {false, pattern()};
      }
    };
    for (int n = 0; n < traffic_steps; ++n) {
      if (rng() % 24 == 0) c.m1_delay = static_cast<unsigned>(rng() % (max_delay + 1));
      if (rng() % 24 == 0) c.m2_delay = static_cast<unsigned>(rng() % (max_delay + 1));
      if (rng() % 200 == 0) c.m1_mask = rng() % 2 ? Pattern() : pattern();
      if (rng() % 200 == 0) c.m2_mask = rng() % 2 ? Pattern() : pattern();
      if (rng() % 300 == 0) {
        c.az_turn = bin_centre(bins[rng() % bins.size()]);
        c.mode = static_cast<unsigned>(rng() % 4 == 0 ? ModeCode::ring : ModeCode::az_tables);
      }
      RawInputs in = c;
      lines(in.m1);
      lines(in.m2);
      driver.step(in);
      if (n % 256 == 255 && killed()) return true;
    }
    driver.idle(EventDriver::quiet(c), driver.settle_steps());
    return killed();
  }

  // Bursts in which one part of the controls (the Az's low byte, its high byte, the mode, the Az
  // valid flag, the mode and the valid flag together) changes on every step while the others stay, between two settings whose
  // verdicts on a pair differ, with the pair at every step of the burst and after it. The
  // lookup stages load for a few steps after each change of each part (controls_changed); a
  // fault in one part's change detection shows only while that part changes on steps in a
  // row, which the slow control's writes never make (and which the core must still follow).
  void control_bursts(CheckDriver& driver) const {
    constexpr int burst_steps[] = {6, 7};  // past the load's window, ending on either setting
    const auto& bins = tables_.az_bins.bins;
    const auto burst = [&](const RawInputs& a, const RawInputs& b, const std::pair<int, int>& pair) {
      for (int length : burst_steps)
        for (int at = 0; at < length + 4; ++at) {
          // a, then b and a in turn for `length` steps, then the last of them held.
          const RawInputs& last = (length - 1) % 2 == 0 ? b : a;
          driver.idle(EventDriver::quiet(a), driver.settle_steps());
          for (int n = 0; n < length + 4; ++n) {
            RawInputs in = EventDriver::quiet(n >= length ? last : n % 2 == 0 ? b : a);
            if (n == at) {
              in.m1 = TelescopeLines::held(true, Pattern().set(pair.first));
              in.m2 = TelescopeLines::held(true, Pattern().set(pair.second));
            }
            driver.step(in);
          }
          driver.idle(EventDriver::quiet(last), driver.settle_steps());
          if (driver.killed()) return true;
        }
      return false;
    };
    for (std::size_t e = 0; e < bins.size(); ++e) {
      const SelectionTable& below = tables_.az_tables[(e + bins.size() - 1) % bins.size()];
      const SelectionTable& above = tables_.az_tables[e];
      const int edge = az_turn_at_least(bins[e].from_deg);
      const auto at_edge = [&](int az, ModeCode mode, bool valid) {
        return controls(static_cast<std::uint16_t>(az & 0xffff), mode, valid);
      };
      if (const auto pair = pair_telling_apart(below, above)) {
        if ((edge & 0xff) != 0 &&  // the low byte alone: edge - 1 and edge share the high byte
            burst(at_edge(edge - 1, ModeCode::az_tables, true), at_edge(edge, ModeCode::az_tables, true), *pair))
          return;
        if (burst(at_edge(edge - 0x100, ModeCode::az_tables, true),  // the high byte alone
                  at_edge(edge, ModeCode::az_tables, true), *pair))
          return;
      }
      if (const auto pair = pair_telling_apart(above, tables_.ring)) {
        if (burst(at_edge(edge, ModeCode::az_tables, true), at_edge(edge, ModeCode::ring, true), *pair))
          return;
        // The mode and the valid flag at once (their change detection is one OR of the two).
        if (burst(at_edge(edge, ModeCode::ring, false), at_edge(edge, ModeCode::az_tables, true), *pair))
          return;
      }
      // The valid flag: a pair the table vetoes (accepted, failing open, without a valid Az).
      if (const auto pair = pair_telling_apart(above, all_accepted()))
        if (burst(at_edge(edge, ModeCode::az_tables, true), at_edge(edge, ModeCode::az_tables, false), *pair))
          return;
    }
  }

  // A pair at each step of the table's reload after an Az change, for every table row (each
  // MAGIC-I cell): the row, the table index and its one-hot load while the change comes
  // through (lookup_load) and hold otherwise; a row that loads at other times than these
  // shows, on a pair of that row whose verdict the two tables disagree on, at the steps in
  // which it holds the old table's row. The single pairs of the other checks come after the
  // reload is over.
  void table_reloads(CheckDriver& driver) const {
    const auto& bins = tables_.az_bins.bins;
    const int window = timing_.table_control_stages + 3;  // past the reload's last step
    for (int row = 0; row < n_macrocells; ++row) {
      // Two Az tables and a MAGIC-II cell on which they disagree in this row.
      std::optional<std::tuple<std::size_t, std::size_t, int>> found;
      for (std::size_t a = 0; a < bins.size() && !found; ++a)
        for (std::size_t b = 0; b < bins.size() && !found; ++b)
          for (int cell = 0; cell < n_macrocells && !found; ++cell)
            if (tables_.az_tables[a].selected(row, cell) != tables_.az_tables[b].selected(row, cell))
              found = std::make_tuple(a, b, cell);
      if (!found) continue;  // a row every table agrees on: no pair of it tells them apart
      const auto [a, b, cell] = *found;
      const RawInputs from = controls(bin_centre(bins[a]), ModeCode::az_tables, true);
      const RawInputs to = controls(bin_centre(bins[b]), ModeCode::az_tables, true);
      for (int at = 0; at <= window; ++at) {
        driver.idle(EventDriver::quiet(from), driver.settle_steps());
        driver.idle(EventDriver::quiet(to), at);
        RawInputs in = to;
        in.m1 = TelescopeLines::held(true, Pattern().set(row));
        in.m2 = TelescopeLines::held(true, Pattern().set(cell));
        driver.step(in);
        driver.idle(EventDriver::quiet(to), driver.settle_steps());
        if (driver.killed()) return;
      }
    }
  }

  // A delay made longer under dense traffic, for each telescope: the steps between the old
  // delay's last sample and the new one's first get none and show zeros, where the delay
  // line's memory still holds older words for them (written a memory depth earlier, gated off
  // by memory_holds). Every cell on both DDR halves and the L1 rising on every step, on one
  // half or the other, before the change, so that the words it left behind are all ones and a
  // capture is open into the gap; the other telescope's L1 likewise, with one cell, so that
  // the captures pair.
  void delay_gaps(CheckDriver& driver) const {
    const int max_delay = (1 << BoardPortBits::delay) - 1;
    const RawInputs c = controls(bin_centre(tables_.az_bins.bins.at(0)), ModeCode::az_tables, true);
    const Pattern all = Pattern().set();
    constexpr int traffic_steps = 24;  // past the memory's depth: every word written
    for (int telescope = 0; telescope < 2; ++telescope)
      for (int from : {0, 1, 2, 3, 4, 6, 9})
        for (int to : {from + 1, max_delay}) {
          RawInputs in = c;
          unsigned& delay = telescope == 0 ? in.m1_delay : in.m2_delay;
          TelescopeLines& mine = telescope == 0 ? in.m1 : in.m2;
          TelescopeLines& other = telescope == 0 ? in.m2 : in.m1;
          delay = static_cast<unsigned>(from);
          driver.idle(EventDriver::quiet(in), driver.settle_steps());
          for (int n = 0; n < traffic_steps + to + 4; ++n) {
            if (n == traffic_steps) delay = static_cast<unsigned>(to);
            // The L1 on the rising half of even steps and the falling half of odd ones: a
            // capture starts on either half, and one that starts on the falling half of the
            // old delay's last step takes in the first step of the gap.
            const Pattern one = Pattern().set(static_cast<std::size_t>(n % n_macrocells));
            mine.rise = {n % 2 == 0, all};
            mine.fall = {n % 2 == 1, all};
            other.rise = {n % 2 == 0, one};
            other.fall = {n % 2 == 1, one};
            driver.step(in);
          }
          driver.idle(EventDriver::quiet(in), driver.settle_steps());
          if (driver.killed()) return;
        }
    // Then the delay changed on every step of short bursts, to random values, under the same
    // traffic: a step's sample bound for a step that a later one, or none, is bound for, with
    // the memory's words written under the delays just before.
    std::mt19937_64 rng(scenario_seed + 5);
    for (int burst = 0; burst < 200; ++burst) {
      RawInputs in = c;
      driver.idle(EventDriver::quiet(in), driver.settle_steps());
      for (int n = 0; n < 16; ++n) {
        in.m1_delay = static_cast<unsigned>(rng() % (max_delay + 1));
        in.m2_delay = static_cast<unsigned>(rng() % (max_delay + 1));
        random_dense_lines(rng, in);
        driver.step(in);
      }
      driver.idle(EventDriver::quiet(in), driver.settle_steps());
      if (driver.killed()) return;
    }
  }

  // Both telescopes' lines on random DDR halves, each with every cell or one random cell.
  static void random_dense_lines(std::mt19937_64& rng, RawInputs& in) {
    const Pattern all = Pattern().set();
    for (TelescopeLines* t : {&in.m1, &in.m2}) {
      const Pattern p = rng() % 2 == 0 ? all : Pattern().set(rng() % n_macrocells);
      t->rise = {rng() % 2 == 0, p};
      t->fall = {rng() % 2 == 0, p};
    }
  }

  // Resets in the middle of traffic, one step long. The delay line's data registers and its
  // memory have no reset and keep the samples of the steps before it; the valid bits that the
  // reset clears keep those samples out. Random traffic under a delay held up to the reset (the
  // memory's words written under it), the reset, then quiet lines under another delay, so
  // that a sample let through shows as an L1 of its own.
  void resets_in_traffic(CheckDriver& driver) const {
    const int max_delay = (1 << BoardPortBits::delay) - 1;
    const RawInputs c = controls(bin_centre(tables_.az_bins.bins.at(0)), ModeCode::az_tables, true);
    std::mt19937_64 rng(scenario_seed + 6);
    for (int burst = 0; burst < 300; ++burst) {
      RawInputs in = c;
      in.m1_delay = static_cast<unsigned>(rng() % (max_delay + 1));
      in.m2_delay = static_cast<unsigned>(rng() % (max_delay + 1));
      const int traffic_steps = 1 + static_cast<int>(rng() % 20);  // up to past the memory's depth
      for (int n = 0; n < traffic_steps; ++n) {
        random_dense_lines(rng, in);
        driver.step(in);
      }
      in.reset = true;
      driver.step(in);
      RawInputs after = EventDriver::quiet(c);
      after.m1_delay = static_cast<unsigned>(rng() % (max_delay + 1));
      after.m2_delay = static_cast<unsigned>(rng() % (max_delay + 1));
      driver.idle(after, driver.settle_steps());
      if (driver.killed()) return;
    }
  }

  // Short bursts of random traffic right after a reset, every input changing on every step
  // (delays, masks, both DDR halves of each line): what the reset loads into a register
  // reaches the delay line's memory and the captures through paths no hand-made case takes.
  template <class Killed>
  bool traffic_from_resets(CheckDriver& driver, Killed killed) const {
    constexpr int bursts = 200, burst_steps = 12;
    const int max_delay = (1 << BoardPortBits::delay) - 1;
    const auto& bins = tables_.az_bins.bins;
    std::mt19937_64 rng(scenario_seed + 4);
    auto pattern = [&]() {
      Pattern p;
      for (int k = 0; k < 1 + static_cast<int>(rng() % 4); ++k) p.set(rng() % n_macrocells);
      return p;
    };
    for (int burst = 0; burst < bursts; ++burst) {
      RawInputs c = controls(bin_centre(bins[rng() % bins.size()]),
                             static_cast<ModeCode>(rng() % 2 == 0 ? 0 : rng() % 4), true);
      for (int n = 0; n <= burst_steps; ++n) {
        RawInputs in = c;
        in.reset = n == 0;
        in.m1_delay = static_cast<unsigned>(rng() % (max_delay + 1));
        in.m2_delay = static_cast<unsigned>(rng() % (max_delay + 1));
        if (rng() % 4 == 0) in.m1_mask = pattern();
        if (rng() % 4 == 0) in.m2_mask = pattern();
        for (TelescopeLines* t : {&in.m1, &in.m2})
          for (int half = 0; half < 2; ++half) {
            const unsigned r = rng() % 8;
            if (r < 2) t->sample(half) = {true, pattern()};
            else if (r < 4) t->sample(half) = {false, pattern()};
          }
        driver.step(in);
        c.m1_delay = in.m1_delay;
        c.m2_delay = in.m2_delay;
      }
      driver.idle(EventDriver::quiet(c), driver.settle_steps());
      if (killed()) return true;
    }
    return false;
  }

  const Tables& tables_;
  CycleTiming timing_;
  hls::Netlist net_;
  std::vector<hls::CoreMutant> list_;
  std::vector<MutantRecord> records_;
  std::vector<Stimulus> stimuli_;  // the scenarios' (scenario_plan)
  // The checks and, once recorded, their tapes (written once, under recorded_, then only read).
  mutable std::vector<Check> checks_;  // the list every mutant runs
  mutable std::vector<Check> first_;   // run by a logic mutant before the list's second
  mutable std::once_flag recorded_;
};

// The mutation run's clocks (a subset of the supported ones: the Verilated mutant cores).
constexpr auto clock_indices = std::make_index_sequence<std::size(mutant_clocks_mhz)>{};

template <std::size_t... I>
std::unique_ptr<CoreMutationRun> run_at(int clock_mhz, const Tables& tables,
                                        std::index_sequence<I...>) {
  std::unique_ptr<CoreMutationRun> run;
  ((clock_mhz == mutant_clocks_mhz[I] &&
    (run = std::make_unique<CoreRun<mutant_clocks_mhz[I]>>(tables), true)) ||
   ...);
  if (!run) {
    cycle_timing_of(clock_mhz);  // throws, naming the supported clocks
    throw std::invalid_argument("clock " + std::to_string(clock_mhz) +
                                " MHz has no mutation run (topo::mutant_clocks_mhz)");
  }
  return run;
}

}  // namespace

std::unique_ptr<CoreMutationRun> core_mutation_run(int clock_mhz, const Tables& tables) {
  return run_at(clock_mhz, tables, clock_indices);
}

}  // namespace topo::tb
