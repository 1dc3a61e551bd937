// Records the kernel into a netlist: a symbolic run of VetoKernel<Cfg, sym>::step(), with every
// input a port, every State member a register (but its constant bits) and every output a port.
#pragma once

#include <string>
#include <type_traits>
#include <vector>

#include "topo_hls/constant_bits.hpp"
#include "topo_hls/kernel.hpp"
#include "topo_hls/netlist.hpp"
#include "topo_hls/ram.hpp"
#include "topo_hls/sym.hpp"

namespace topo::hls {

namespace detail {

// One symbolic run of step(). `fixed` (empty: none) gives per kernel register the bits that are
// constants: a register of which some are gets a narrower flip-flop register for the others
// (RegInfo::kernel_bits), one of which all are gets none.
template <class Cfg>
Netlist record_kernel_once(const std::vector<ConstantBits>& fixed) {
  using Kernel = VetoKernel<Cfg, sym>;
  Netlist net;
  Recording recording(net);

  typename Kernel::Inputs in;
  in.visit([&](const std::string& name, auto& s, const std::string& comment) {
    s.id = net.input(name, std::decay_t<decltype(s)>::width, comment);
  });
  typename Kernel::State q;
  std::vector<int> reg_of;  // per kernel register: its netlist register, -1 for none
  std::vector<int> widened;  // per kernel register with constant bits: its value (s.id)
  q.visit([&](const std::string& name, auto& s, const std::string& comment, RegKind kind) {
    constexpr int width = std::decay_t<decltype(s)>::width;
    const ConstantBits f = fixed.empty() ? ConstantBits{} : fixed.at(reg_of.size());
    if (f.mask == 0) {
      reg_of.push_back(static_cast<int>(net.regs().size()));
      widened.push_back(-1);
      s.id = net.reg(name, width, comment, kind.reset, kind.keep, kind.reset_value);
      return;
    }
    if (f.mask == width_mask(width)) {
      reg_of.push_back(-1);
      s.id = net.constant_register(name, width, comment, f.value);
      widened.push_back(s.id);
      return;
    }
    const std::uint64_t held = width_mask(width) & ~f.mask;
    int held_width = 0;
    std::uint64_t reset_value = 0;
    for (int b = 0; b < width; ++b)
      if ((held >> b) & 1) reset_value |= ((kind.reset_value >> b) & 1) << held_width++;
    const int index = static_cast<int>(net.regs().size());
    reg_of.push_back(index);
    const int narrow = net.reg(name, held_width, comment + constant_bits_note(width, f), kind.reset,
                               kind.keep, reset_value);
    net.set_kernel_bits(index, width, held, f.value);
    s.id = widen_register(net, narrow, width, f);
    widened.push_back(s.id);
  });
  visit_memories(q, [&](const std::string& name, auto& m, const std::string& comment) {
    using M = std::decay_t<decltype(m)>;
    m.index = net.add_memory(name, M::addr_bits, M::data_bits, comment);
  });

  typename Kernel::State d;
  Kernel::step(q, in, d);

  std::size_t kernel_reg = 0;
  d.visit([&](const std::string&, auto& s, const std::string&, RegKind) {
    const int index = reg_of.at(kernel_reg);
    const ConstantBits f = fixed.empty() ? ConstantBits{} : fixed.at(kernel_reg);
    ++kernel_reg;
    if (index < 0) return;
    const int next = detail::use(s);
    if (f.mask == 0) {
      net.set_next(index, next);
      return;
    }
    // A register with an enable keeps it: it loads the held bits of what it loaded.
    const Node n = net.nodes()[next];
    const int q_node = net.regs()[index].q_node;
    if (net.is_enable_mux(next) && n.c == widened[kernel_reg - 1])
      net.set_next(index, net.enable_mux(n.a, held_bits(net, n.b, f.mask), q_node));
    else
      net.set_next(index, held_bits(net, next, f.mask));
  });
  typename Kernel::Outputs out = Kernel::outputs(q);
  out.visit([&](const std::string& name, auto& s, const std::string& comment) {
    net.output(name, detail::use(s), comment);
  });
  net.check();
  return net;
}

}  // namespace detail

// The kernel as the generator writes it: recorded once as written, then again with the
// register bits that never change (constant_register_bits(), e.g. the table rows' bits that
// are one value in every selection table) made constants. Every register of the kernel is one
// of the netlist (narrower when some of its bits are constants) unless all its bits are.
template <class Cfg>
Netlist record_kernel() {
  Netlist as_written = detail::record_kernel_once<Cfg>({});
  const std::vector<ConstantBits> fixed = constant_register_bits(as_written);
  for (const ConstantBits& f : fixed)
    if (f.mask != 0) return detail::record_kernel_once<Cfg>(fixed);
  return as_written;
}

}  // namespace topo::hls
