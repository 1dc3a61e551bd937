// The three models of the board at one of the supported clocks: the golden cycle reference,
// the native kernel and the Verilated RTL, built for the same tables.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "topo/board_io.hpp"
#include "topo/cycle_reference.hpp"
#include "topo_hls/config.hpp"

namespace topo::tb {

struct ModelSet {
  CycleTiming timing;
  std::unique_ptr<CycleReference> reference;
  std::unique_ptr<BoardModel> native;
  std::unique_ptr<BoardModel> rtl;
  // Only for a set made with `traced`: starts an FST waveform of the RTL from the next step on;
  // closes it when called with "". Empty otherwise.
  std::function<void(const std::string&)> trace_rtl;

  // reference first: the lockstep driver compares every other model with models()[0]. A set
  // may leave native or rtl empty (the mutation run compares one model): those are left out.
  std::vector<BoardModel*> models() const {
    std::vector<BoardModel*> list = {reference.get()};
    for (BoardModel* m : {native.get(), rtl.get()})
      if (m) list.push_back(m);
    return list;
  }
};

// Throws std::invalid_argument naming the supported clocks for any other frequency.
CycleTiming timing_of(int clock_mhz);
// `traced`: the RTL model is the one Verilated with FST tracing (slower), for waveforms.
ModelSet make_models(int clock_mhz, const Tables& tables, bool traced = false);

// The RTL is generated from the kernel for the project's tables; a run with other tables would
// compare the reference against a ROM that does not hold them.
bool tables_match_rom(const Tables& tables);

}  // namespace topo::tb
