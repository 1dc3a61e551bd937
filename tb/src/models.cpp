#include "topo_tb/models.hpp"

#include <iterator>
#include <stdexcept>
#include <utility>

#include "topo_tb/native_model.hpp"
#include "topo_tb/rtl_model.hpp"
#include "verilated_cores.hpp"  // generated: VerilatedCore<MHz> for every supported clock

namespace topo::tb {

namespace {

template <int MHz>
ModelSet models_for(const Tables& tables, bool traced) {
  using Cfg = BoardConfig<MHz>;
  using V = typename VerilatedCore<MHz>::fast;
  using VTraced = typename VerilatedCore<MHz>::traced;
  ModelSet set;
  set.timing = CycleTiming::of<Cfg>();
  set.reference = std::make_unique<CycleReference>(tables, set.timing);
  set.native = std::make_unique<NativeKernelModel<Cfg>>();
  if (!traced) {
    set.rtl = std::make_unique<RtlModel<Cfg, V>>();
    return set;
  }
  auto rtl = std::make_unique<RtlModel<Cfg, VTraced, true>>();
  RtlModel<Cfg, VTraced, true>* raw = rtl.get();
  set.trace_rtl = [raw](const std::string& path) {
    if (path.empty())
      raw->close_trace();
    else
      raw->open_trace(path);
  };
  set.rtl = std::move(rtl);
  return set;
}

constexpr auto clock_indices = std::make_index_sequence<std::size(supported_clocks_mhz)>{};

template <std::size_t... I>
ModelSet models_at(int clock_mhz, const Tables& tables, bool traced, std::index_sequence<I...>) {
  ModelSet set;
  const bool found = ((clock_mhz == supported_clocks_mhz[I] &&
                       (set = models_for<supported_clocks_mhz[I]>(tables, traced), true)) ||
                      ...);
  if (!found) cycle_timing_of(clock_mhz);  // throws, naming the supported clocks
  return set;
}

}  // namespace

CycleTiming timing_of(int clock_mhz) { return cycle_timing_of(clock_mhz); }

ModelSet make_models(int clock_mhz, const Tables& tables, bool traced) {
  return models_at(clock_mhz, tables, traced, clock_indices);
}

bool tables_match_rom(const Tables& tables) {
  const int n_bins = static_cast<int>(tables.az_tables.size());
  if (n_bins != hls::rom::n_az_bins) return false;
  for (int b = 0; b <= n_bins; ++b) {
    const SelectionTable& t = b < n_bins ? tables.az_tables[b] : tables.ring;
    for (int m = 0; m < n_macrocells; ++m)
      if (t.rows[m].to_ulong() != hls::rom::rows[b][m]) return false;
  }
  return true;
}

}  // namespace topo::tb
