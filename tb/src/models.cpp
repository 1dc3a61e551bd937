#include "topo_tb/models.hpp"

#include <stdexcept>

#include "Vtopo_veto_core_100mhz.h"
#include "Vtopo_veto_core_100mhz_traced.h"
#include "Vtopo_veto_core_200mhz.h"
#include "Vtopo_veto_core_200mhz_traced.h"
#include "Vtopo_veto_core_400mhz.h"
#include "Vtopo_veto_core_400mhz_traced.h"
#include "topo_tb/native_model.hpp"
#include "topo_tb/rtl_model.hpp"

namespace topo::tb {

namespace {

template <class Cfg, class V, class VTraced>
ModelSet models_for(const Tables& tables, bool traced) {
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

std::string supported_list() {
  std::string list;
  for (int mhz : supported_clocks_mhz) list += (list.empty() ? "" : ", ") + std::to_string(mhz);
  return list;
}

}  // namespace

CycleTiming timing_of(int clock_mhz) {
  switch (clock_mhz) {
    case 100: return CycleTiming::of<Board100>();
    case 200: return CycleTiming::of<Board200>();
    case 400: return CycleTiming::of<Board400>();
    default:
      throw std::invalid_argument("clock " + std::to_string(clock_mhz) +
                                  " MHz is not built; supported: " + supported_list() + " MHz");
  }
}

ModelSet make_models(int clock_mhz, const Tables& tables, bool traced) {
  switch (clock_mhz) {
    case 100:
      return models_for<Board100, Vtopo_veto_core_100mhz, Vtopo_veto_core_100mhz_traced>(tables,
                                                                                       traced);
    case 200:
      return models_for<Board200, Vtopo_veto_core_200mhz, Vtopo_veto_core_200mhz_traced>(tables,
                                                                                       traced);
    case 400:
      return models_for<Board400, Vtopo_veto_core_400mhz, Vtopo_veto_core_400mhz_traced>(tables,
                                                                                       traced);
    default: timing_of(clock_mhz);  // throws with the list of clocks
  }
  throw std::logic_error("unreachable");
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
