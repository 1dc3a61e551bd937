// Records the kernel into a netlist: one symbolic run of VetoKernel<Cfg, sym>::step(), with
// every input a port, every State member a register and every output a port.
#pragma once

#include <string>
#include <type_traits>

#include "topo_hls/kernel.hpp"
#include "topo_hls/netlist.hpp"
#include "topo_hls/ram.hpp"
#include "topo_hls/sym.hpp"

namespace topo::hls {

template <class Cfg>
Netlist record_kernel() {
  using Kernel = VetoKernel<Cfg, sym>;
  Netlist net;
  Recording recording(net);

  typename Kernel::Inputs in;
  in.visit([&](const std::string& name, auto& s, const std::string& comment) {
    s.id = net.input(name, std::decay_t<decltype(s)>::width, comment);
  });
  typename Kernel::State q;
  q.visit([&](const std::string& name, auto& s, const std::string& comment, RegKind kind) {
    s.id = net.reg(name, std::decay_t<decltype(s)>::width, comment, kind.reset, kind.keep,
                   kind.reset_value);
  });
  visit_memories(q, [&](const std::string& name, auto& m, const std::string& comment) {
    using M = std::decay_t<decltype(m)>;
    m.index = net.add_memory(name, M::addr_bits, M::data_bits, comment);
  });

  typename Kernel::State d;
  Kernel::step(q, in, d);

  int reg_index = 0;
  d.visit([&](const std::string&, auto& s, const std::string&, RegKind) {
    net.set_next(reg_index++, detail::use(s));
  });
  typename Kernel::Outputs out = Kernel::outputs(q);
  out.visit([&](const std::string& name, auto& s, const std::string& comment) {
    net.output(name, detail::use(s), comment);
  });
  net.check();
  return net;
}

}  // namespace topo::hls
