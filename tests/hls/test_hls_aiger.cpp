// The AIGER writer (hls/gen/aiger.hpp) against the netlist interpreter: the graph read back by
// a reader of the binary format of its own and simulated from every latch at 0 gives every
// output bit of the interpreter's, cycle for cycle, on random inputs with random resets, for
// the core and for the equivalence miters of mutants of every kind (the proofs' input). A
// wrong gate, a swapped operand or a misnumbered latch shows as a first mismatch.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "aiger.hpp"
#include "core200.hpp"
#include "interpret.hpp"
#include "mutants.hpp"

namespace {

using topo::hls::Netlist;

// A binary AIGER graph read back and stepped: inputs, latches from 0, gates in order.
class AigerModel {
 public:
  explicit AigerModel(const std::string& bytes) {
    std::size_t at = 0;
    const auto line = [&] {
      const std::size_t end = bytes.find('\n', at);
      if (end == std::string::npos) throw std::runtime_error("AIGER: a line is cut short");
      std::string l = bytes.substr(at, end - at);
      at = end + 1;
      return l;
    };
    std::istringstream header(line());
    std::string tag;
    std::uint32_t m = 0, outputs = 0;
    header >> tag >> m >> inputs_ >> latches_ >> outputs >> gates_;
    if (tag != "aig" || m != inputs_ + latches_ + gates_) throw std::runtime_error("AIGER: bad header");
    for (std::uint32_t l = 0; l < latches_; ++l) next_.push_back(static_cast<std::uint32_t>(std::stoul(line())));
    for (std::uint32_t o = 0; o < outputs; ++o) outputs_.push_back(static_cast<std::uint32_t>(std::stoul(line())));
    const auto delta = [&] {
      std::uint32_t x = 0;
      for (int shift = 0;; shift += 7) {
        if (at >= bytes.size()) throw std::runtime_error("AIGER: the gates are cut short");
        const auto byte = static_cast<unsigned char>(bytes[at++]);
        x |= static_cast<std::uint32_t>(byte & 0x7f) << shift;
        if (!(byte & 0x80)) return x;
      }
    };
    for (std::uint32_t k = 0; k < gates_; ++k) {
      const std::uint32_t lhs = 2 * (inputs_ + latches_ + k + 1);
      const std::uint32_t rhs0 = lhs - delta();
      const std::uint32_t rhs1 = rhs0 - delta();
      if (rhs0 >= lhs || rhs1 > rhs0) throw std::runtime_error("AIGER: gate out of order");
      gates_in_.emplace_back(rhs0, rhs1);
    }
    if (at != bytes.size()) throw std::runtime_error("AIGER: bytes after the gates");
    values_.assign(1 + inputs_ + latches_ + gates_, 0);
  }

  std::uint32_t inputs() const { return inputs_; }
  std::uint32_t latches() const { return latches_; }

  // The outputs for these input bits and the current latches.
  std::vector<int> outputs(const std::vector<int>& input_bits) {
    evaluate(input_bits);
    std::vector<int> out;
    for (std::uint32_t o : outputs_) out.push_back(lit(o));
    return out;
  }
  void clock() {
    std::vector<int> next;
    for (std::uint32_t n : next_) next.push_back(lit(n));
    for (std::uint32_t l = 0; l < latches_; ++l) values_[1 + inputs_ + l] = next[l];
  }

 private:
  int lit(std::uint32_t l) const { return values_[l >> 1] ^ static_cast<int>(l & 1); }
  void evaluate(const std::vector<int>& input_bits) {
    for (std::uint32_t i = 0; i < inputs_; ++i) values_[1 + i] = input_bits.at(i);
    for (std::uint32_t k = 0; k < gates_; ++k)
      values_[1 + inputs_ + latches_ + k] = lit(gates_in_[k].first) & lit(gates_in_[k].second);
  }

  std::uint32_t inputs_ = 0, latches_ = 0, gates_ = 0;
  std::vector<std::uint32_t> next_, outputs_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> gates_in_;
  std::vector<int> values_;
};

// The first cycle (from 0) in which an output bit of the AIG differs from the interpreter's,
// or -1; on a mismatch, `what` names the output, the cycle and both values.
int first_mismatch(const Netlist& net, int cycles, std::uint64_t seed, std::string& what) {
  std::vector<std::string> names;
  for (const auto& p : net.outputs()) names.push_back(p.name);
  AigerModel aig(topo::hls::write_aiger(net, names));
  topo::hls::Interpreter sim(net);
  std::uint32_t latches = 0;
  for (std::size_t r = 0; r < net.regs().size(); ++r) {
    sim.set_reg(static_cast<int>(r), 0);  // the AIG's power-up: every latch 0
    latches += static_cast<std::uint32_t>(net.regs()[r].width);
  }
  for (const auto& m : net.memories()) latches += static_cast<std::uint32_t>(m.data_bits) << m.addr_bits;
  EXPECT_EQ(aig.latches(), latches);
  std::mt19937_64 rng(seed);
  for (int cycle = 0; cycle < cycles; ++cycle) {
    std::vector<std::uint64_t> in;
    std::vector<int> bits;
    for (const auto& p : net.inputs()) {
      std::uint64_t v = rng();
      // Sparse trigger lines, so that captures complete and pair.
      if (p.name.find("_l1") != std::string::npos || p.name.find("_mc") != std::string::npos)
        v &= rng() & rng() & rng();
      in.push_back(v);
      for (int i = 0; i < p.width; ++i) bits.push_back(static_cast<int>((v >> i) & 1));
    }
    const bool rst = cycle == 3 || rng() % 211 == 0;
    bits.push_back(rst);
    sim.set_inputs(in);
    const std::vector<std::uint64_t> want = sim.outputs();
    const std::vector<int> got = aig.outputs(bits);
    std::size_t bit = 0;
    for (std::size_t o = 0; o < net.outputs().size(); ++o)
      for (int i = 0; i < net.outputs()[o].width; ++i, ++bit)
        if (got.at(bit) != static_cast<int>((want[o] >> i) & 1)) {
          what = "cycle " + std::to_string(cycle) + ": output " + net.outputs()[o].name + " bit " +
                 std::to_string(i) + ": interpreter " + std::to_string((want[o] >> i) & 1) +
                 ", AIG " + std::to_string(got[bit]);
          return cycle;
        }
    sim.clock(rst);
    aig.clock();
  }
  return -1;
}

using topo_hls_test::core200;

TEST(HlsAiger, TheCoreIsTheInterpretersCoreCycleForCycle) {
  std::string what;
  EXPECT_EQ(first_mismatch(core200(), 4000, 1, what), -1) << what;
}

TEST(HlsAiger, EveryKindsMiterIsTheInterpretersMiter) {
  // The first and last mutant of each kind, and a reset value at any value.
  const std::vector<topo::hls::CoreMutant> list = topo::hls::list_core_mutants(core200());
  std::map<topo::hls::MutantKind, std::vector<const topo::hls::CoreMutant*>> by_kind;
  for (const auto& m : list) by_kind[m.kind].push_back(&m);
  int miters = 0;
  for (const auto& [kind, mutants] : by_kind)
    for (const topo::hls::CoreMutant* m : {mutants.front(), mutants.back()}) {
      std::string what;
      const Netlist miter = topo::hls::miter_netlist(core200(), *m);
      EXPECT_EQ(first_mismatch(miter, 600, 2 + m->id, what), -1)
          << "#" << m->id << " " << topo::hls::kind_name(kind) << " " << m->signal << ": " << what;
      if (kind == topo::hls::MutantKind::reset_value) {
        const Netlist any = topo::hls::miter_netlist(core200(), *m, true);
        EXPECT_EQ(first_mismatch(any, 600, 3 + m->id, what), -1)
            << "#" << m->id << " at any reset value: " << what;
      }
      ++miters;
    }
  EXPECT_GE(miters, 2 * 8);
}

TEST(HlsAiger, AnUnknownOutputIsAnError) {
  EXPECT_THROW(topo::hls::write_aiger(core200(), {"no_such_output"}), std::invalid_argument);
}

}  // namespace
