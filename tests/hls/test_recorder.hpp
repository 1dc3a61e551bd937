// A generic recorder and native runner for the test kernels (test_kernels.hpp and the
// generated random_kernel.hpp), modelled on hls/include/topo_hls/record.hpp: every input a
// port, every State member a register, one symbolic step(), every output a port. Unlike the
// real kernel, the test kernels' outputs(q, in) also read the inputs of the cycle.
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "topo_hls/bits.hpp"
#include "topo_hls/kernel.hpp"
#include "topo_hls/netlist.hpp"
#include "topo_hls/ram.hpp"
#include "topo_hls/sym.hpp"

namespace topo_hls_test {

template <template <template <int> class> class Kernel>
topo::hls::Netlist record_test_kernel() {
  using K = Kernel<topo::hls::sym>;
  using topo::hls::RegKind;
  topo::hls::Netlist net;
  topo::hls::Recording recording(net);

  typename K::Inputs in;
  in.visit([&](const std::string& name, auto& s, const std::string& comment) {
    s.id = net.input(name, std::decay_t<decltype(s)>::width, comment);
  });
  typename K::State q;
  q.visit([&](const std::string& name, auto& s, const std::string& comment, RegKind kind) {
    s.id = net.reg(name, std::decay_t<decltype(s)>::width, comment, kind.reset, kind.keep,
                   kind.reset_value);
  });
  topo::hls::visit_memories(q, [&](const std::string& name, auto& m, const std::string& comment) {
    using M = std::decay_t<decltype(m)>;
    m.index = net.add_memory(name, M::addr_bits, M::data_bits, comment);
  });

  typename K::State d;
  K::step(q, in, d);
  int reg_index = 0;
  d.visit([&](const std::string&, auto& s, const std::string&, RegKind) {
    net.set_next(reg_index++, topo::hls::detail::use(s));
  });
  typename K::Outputs out = K::outputs(q, in);
  out.visit([&](const std::string& name, auto& s, const std::string& comment) {
    net.output(name, topo::hls::detail::use(s), comment);
  });
  net.check();
  return net;
}

// Port and register values in visit order, as plain integers: what the tests feed to and read
// from both the native kernel and the Verilated model.
using Values = std::vector<std::uint64_t>;

template <class Struct>
std::vector<int> widths_of() {
  std::vector<int> widths;
  Struct s;
  s.visit([&](const std::string&, auto& v, const std::string&, auto...) {
    widths.push_back(std::decay_t<decltype(v)>::width);
  });
  return widths;
}

template <class Struct>
Values values_of(Struct& s) {
  Values values;
  s.visit([&](const std::string&, auto& v, const std::string&, auto...) {
    values.push_back(v.value());
  });
  return values;
}

template <class Struct>
Struct struct_of(const Values& values) {
  Struct s;
  std::size_t i = 0;
  s.visit([&](const std::string&, auto& v, const std::string&, auto...) {
    v = std::decay_t<decltype(v)>(values.at(i++));
  });
  return s;
}

// The kernel run natively over bits<W>, one clock() per cycle. The reset is applied as the
// generated Verilog does it: registers with reset (state_reg, copy_reg, RegKind{true, ...})
// load their reset value, pipe_reg ones still take their next state.
template <template <template <int> class> class Kernel>
class NativeRun {
 public:
  using K = Kernel<topo::hls::bits>;

  Values outputs(const Values& inputs) {
    auto in = struct_of<typename K::Inputs>(inputs);
    auto out = K::outputs(q_, in);
    return values_of(out);
  }

  void clock(const Values& inputs, bool rst) {
    const auto in = struct_of<typename K::Inputs>(inputs);
    typename K::State d;
    K::step(q_, in, d);
    d.visit([&](const std::string&, auto& reg, const std::string&, topo::hls::RegKind kind) {
      if (rst && kind.reset) reg = std::decay_t<decltype(reg)>(kind.reset_value);
    });
    q_ = d;
  }

 private:
  typename K::State q_;
};

}  // namespace topo_hls_test
