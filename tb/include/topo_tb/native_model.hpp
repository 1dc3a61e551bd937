// The synthesizable kernel run natively (bits<W>), as a BoardModel for the lockstep run.
#pragma once

#include <stdexcept>
#include <utility>
#include <string>

#include "topo/board_io.hpp"
#include "topo_hls/bits.hpp"
#include "topo_hls/kernel.hpp"

namespace topo::tb {

// The refusal of checked_port(), out of line: the check runs for every port on every cycle,
// and the message's string work would keep it from inlining.
[[noreturn, gnu::cold, gnu::noinline]] inline void refuse_port(std::uint64_t value,
                                                                std::uint64_t max_value,
                                                                const char* port) {
  throw std::out_of_range(std::string(port) + " " + std::to_string(value) + " exceeds " +
                          std::to_string(max_value));
}

// A field's value for its port of `width` bits; a value the port cannot hold is refused, as
// the board's registers would refuse it.
inline std::uint64_t checked_port(std::uint64_t value, int width, const char* port) {
  const std::uint64_t max_value = (std::uint64_t{1} << width) - 1;
  if (value > max_value)
    refuse_port(value, max_value, port);
  return value;
}

template <class Cfg>
class NativeKernelModel : public BoardModel {
 public:
  using Kernel = hls::VetoKernel<Cfg, hls::bits>;

  NativeKernelModel() = default;
  NativeKernelModel(const NativeKernelModel&) = delete;  // q_ and d_ point into this object
  NativeKernelModel& operator=(const NativeKernelModel&) = delete;

  const char* name() const override { return "native kernel"; }

  BoardOutputs step(const RawInputs& in) override {
    if (in.reset) {
      *q_ = Kernel::reset_state();
    } else {
      // step() assigns every register's next state (the RTL generator checks this when it
      // records the kernel), so the two state buffers simply swap roles. The table control's
      // enable makes step() skip the slow control's work while it has not changed.
      Kernel::step(*q_, to_kernel(in), *d_);
      std::swap(q_, d_);
    }
    typename Kernel::Outputs out = Kernel::outputs(*q_);
    BoardOutputs o;
#define TOPO_OUTPUT(port, type, width, format, doc) o.port = from_port<type>(out.port.v);
#include "topo/board_interface.def"
    return o;
  }

 private:
  // Every input port from the record, by the list (topo/board_interface.def).
  static typename Kernel::Inputs to_kernel(const RawInputs& in) {
    typename Kernel::Inputs k;
#define TOPO_LINES(tel, kind, width, doc) k.tel##_##kind = hls::bits<width>(packed_##kind(in.tel));
#define TOPO_CONTROL(port, field, type, width, format, doc) \
  k.port = hls::bits<width>(checked_port(port_value(in.field), width, #port));
#define TOPO_PULSE TOPO_CONTROL
#include "topo/board_interface.def"
    return k;
  }

  typename Kernel::State state_a_ = Kernel::reset_state();
  typename Kernel::State state_b_ = Kernel::reset_state();
  typename Kernel::State* q_ = &state_a_;  // the registers
  typename Kernel::State* d_ = &state_b_;  // their next state, written by step()
};

}  // namespace topo::tb
