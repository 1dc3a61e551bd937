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
#ifdef TOPO_COVERAGE
#include "topo_tb/verilated_coverage.hpp"
#endif

namespace topo::tb {

template <class Cfg, class V, bool Traced = false>
class RtlModel : public BoardModel {
 public:
  RtlModel() : RtlModel([](V&) {}) {}
  ~RtlModel() override {
    if (trace_) trace_->close();
    top_->final();
#ifdef TOPO_COVERAGE
    collect_verilated_coverage(*context_);  // while the model (its counters) still exists
#endif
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
    // Every input port from the record, by the list (topo/board_interface.def).
#define TOPO_LINES(tel, kind, width, doc) set_port(top_->tel##_##kind##_i, packed_##kind(in.tel));
#define TOPO_CONTROL(port, field, type, width, format, doc) \
  set_port(top_->port##_i, checked_port(port_value(in.field), width, #port));
#define TOPO_PULSE TOPO_CONTROL
#include "topo/board_interface.def"
    top_->clk_i = 1;
    top_->eval();
    dump();
    BoardOutputs o;
#define TOPO_OUTPUT(port, type, width, format, doc) o.port = from_port<type>(top_->port##_o);
#include "topo/board_interface.def"
    return o;
  }

 protected:
  // `set_ports(top)` sets the ports beyond the board's (the mutants' selector) before the
  // reset, so that a register that loads one at that clock edge holds it from the first step.
  template <class SetPorts>
  explicit RtlModel(SetPorts set_ports) : context_(std::make_unique<VerilatedContext>()) {
    if constexpr (Traced) context_->traceEverOn(true);
    top_ = std::make_unique<V>(context_.get(), "top");
    set_ports(*top_);
    top_->clk_i = 0;
    top_->rst_i = 1;  // registers start cleared, as the native models do
    top_->eval();
    top_->clk_i = 1;
    top_->eval();
    top_->rst_i = 0;
    top_->clk_i = 0;
    top_->eval();
  }

  // The Verilated top, for a model with ports beyond the board's (the mutants' selector).
  V& top() { return *top_; }

 private:
  // Verilator's port types: CData, SData, IData or QData by the width.
  template <class Port>
  static void set_port(Port& port, std::uint64_t value) {
    port = static_cast<Port>(value);
  }

  // Half a period per phase, in the waveform's picosecond time unit: phase k at k T / 2
  // rounded down (the period need not be a whole number of ps).
  void dump() {
    if constexpr (Traced) {
      ++phases_;
      const auto t = topo::edge_ps_floor(static_cast<std::int64_t>(phases_), 2 * Cfg::clock_mhz);
      if (trace_) trace_->dump(static_cast<std::uint64_t>(t));
    }
  }

  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<V> top_;
  std::unique_ptr<VerilatedFstC> trace_;
  std::uint64_t phases_ = 0;
};

}  // namespace topo::tb
