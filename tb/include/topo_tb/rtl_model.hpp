// The generated Verilog under Verilator, as a BoardModel: one clock cycle per step, inputs set
// while the clock is low, outputs read after the rising edge. A model Verilated with tracing
// (Traced = true) can write an FST waveform; tracing costs speed, so the plain runs use models
// Verilated without it.
#pragma once

#include <verilated.h>
#include <verilated_fst_c.h>

#include <cstdint>
#include <memory>
#include <string>

#include "topo/board_io.hpp"
#include "topo_tb/native_model.hpp"

namespace topo::tb {

template <class Cfg, class V, bool Traced = false>
class RtlModel : public BoardModel {
 public:
  RtlModel() : context_(std::make_unique<VerilatedContext>()) {
    if constexpr (Traced) context_->traceEverOn(true);
    top_ = std::make_unique<V>(context_.get(), "top");
    top_->clk_i = 0;
    top_->rst_i = 1;  // registers start cleared, as the native models do
    top_->eval();
    top_->clk_i = 1;
    top_->eval();
    top_->rst_i = 0;
    top_->clk_i = 0;
    top_->eval();
  }
  ~RtlModel() override {
    if (trace_) trace_->close();
    top_->final();
  }

  const char* name() const override { return "Verilated RTL"; }

  // Starts writing the waveform of every following step to `path`.
  void open_trace(const std::string& path) {
    static_assert(Traced, "this model was Verilated without tracing");
    trace_ = std::make_unique<VerilatedFstC>();
    top_->trace(trace_.get(), 99);
    trace_->open(path.c_str());
  }
  void close_trace() {
    if (trace_) trace_->close();
    trace_.reset();
  }

  BoardOutputs step(const RawInputs& in) override {
    // Falling edge first, with the previous inputs still applied: nothing but the clock
    // changes, so this evaluation is cheap. The new inputs then meet the rising edge.
    top_->clk_i = 0;
    top_->eval();
    dump();
    top_->rst_i = in.reset;
    top_->m1_l1_i = packed_l1(in.m1);
    top_->m1_mc_i = packed_mc(in.m1);
    top_->m1_delay_i = checked_field(in.m1_delay, Cfg::max_delay_cycles, "m1_delay");
    top_->m2_l1_i = packed_l1(in.m2);
    top_->m2_mc_i = packed_mc(in.m2);
    top_->m2_delay_i = checked_field(in.m2_delay, Cfg::max_delay_cycles, "m2_delay");
    top_->az_turn_i = in.az_turn;
    top_->az_valid_i = in.az_valid;
    top_->mode_i = checked_field(in.mode, 3, "mode");
    top_->m1_mask_i = static_cast<std::uint32_t>(in.m1_mask.to_ulong());
    top_->m2_mask_i = static_cast<std::uint32_t>(in.m2_mask.to_ulong());
    top_->az_strobe_i = in.az_strobe;
    top_->az_timeout_i = in.az_timeout_ms;
    top_->clk_i = 1;
    top_->eval();
    dump();
    BoardOutputs o;
    o.decision_valid = top_->decision_valid_o;
    o.accept = top_->accept_o;
    o.veto = top_->veto_o;
    o.decision_m1 = Pattern(top_->decision_m1_o);
    o.decision_m2 = Pattern(top_->decision_m2_o);
    o.az_stale = top_->az_stale_o;
    return o;
  }

 private:
  // Half a period per phase, in the waveform's picosecond time unit.
  void dump() {
    if constexpr (Traced) {
      time_ps_ += Cfg::period_ps / 2;
      if (trace_) trace_->dump(time_ps_);
    }
  }

  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<V> top_;
  std::unique_ptr<VerilatedFstC> trace_;
  std::uint64_t time_ps_ = 0;
};

}  // namespace topo::tb
