// The synthesizable kernel run natively (bits<W>), as a BoardModel for the lockstep run.
#pragma once

#include <stdexcept>
#include <utility>
#include <string>

#include "topo/board_io.hpp"
#include "topo_hls/bits.hpp"
#include "topo_hls/kernel.hpp"

namespace topo::tb {

// Checks that a slow-control value fits its port; the board's registers would refuse it too.
inline unsigned checked_field(unsigned value, unsigned max_value, const char* what) {
  if (value > max_value)
    throw std::out_of_range(std::string(what) + " " + std::to_string(value) + " exceeds " +
                            std::to_string(max_value));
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
    const typename Kernel::Outputs out = Kernel::outputs(*q_);
    BoardOutputs o;
    o.decision_valid = out.decision_valid.v;
    o.accept = out.accept.v;
    o.veto = out.veto.v;
    o.decision_m1 = Pattern(out.decision_m1.v);
    o.decision_m2 = Pattern(out.decision_m2.v);
    o.az_stale = out.az_stale.v;
    return o;
  }

 private:
  static typename Kernel::Inputs to_kernel(const RawInputs& in) {
    using hls::bits;
    typename Kernel::Inputs k;
    k.m1.l1 = bits<2>(packed_l1(in.m1));
    k.m1.mc = bits<2 * hls::mc_lines>(packed_mc(in.m1));
    k.m1.delay = bits<Cfg::delay_bits>(checked_field(in.m1_delay, Cfg::max_delay_cycles, "m1_delay"));
    k.m2.l1 = bits<2>(packed_l1(in.m2));
    k.m2.mc = bits<2 * hls::mc_lines>(packed_mc(in.m2));
    k.m2.delay = bits<Cfg::delay_bits>(checked_field(in.m2_delay, Cfg::max_delay_cycles, "m2_delay"));
    k.az_turn = bits<Cfg::az_bits>(in.az_turn);
    k.az_valid = bits<1>(in.az_valid);
    k.mode = bits<2>(checked_field(in.mode, 3, "mode"));
    k.m1.mask = bits<hls::mc_lines>(in.m1_mask.to_ulong());
    k.m2.mask = bits<hls::mc_lines>(in.m2_mask.to_ulong());
    k.az_strobe = bits<1>(in.az_strobe);
    k.az_timeout = bits<Cfg::az_age_bits>(in.az_timeout_ms);
    return k;
  }

  typename Kernel::State state_a_ = Kernel::reset_state();
  typename Kernel::State state_b_ = Kernel::reset_state();
  typename Kernel::State* q_ = &state_a_;  // the registers
  typename Kernel::State* d_ = &state_b_;  // their next state, written by step()
};

}  // namespace topo::tb
