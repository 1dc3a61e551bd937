// The figures of a trigger-chain run, each with its statistical error: Poisson for rates,
// binomial for fractions of one bin, and for means over bins the spread of the per-pair mean
// (the bins decide the same pairs, so they are not independent samples).
#include <cmath>
#include <limits>

#include "topo/chain.hpp"

namespace topo::chain {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

Estimate poisson_rate(double count, double duration_s) {
  return {count / duration_s, std::sqrt(count) / duration_s};
}

Estimate binomial(std::int64_t k, std::int64_t n) {
  if (n <= 0) return {nan, nan};
  const double p = static_cast<double>(k) / static_cast<double>(n);
  return {p, std::sqrt(p * (1 - p) / static_cast<double>(n))};
}

// Mean over n pairs of c / bins, c the number of bins accepting a pair.
Estimate mean_over_bins(std::int64_t sum_c, std::int64_t sum_c2, std::int64_t n, int bins) {
  if (n <= 0 || bins <= 0) return {nan, nan};
  const double nb = bins, dn = static_cast<double>(n);
  const double mean = static_cast<double>(sum_c) / (nb * dn);
  const double var = static_cast<double>(sum_c2) / (nb * nb * dn) - mean * mean;
  return {mean, std::sqrt(std::max(var, 0.0) / dn)};
}

const ModeCounts& counts(const BinResult& b, Mode mode) {
  return mode == Mode::ring ? b.ring : b.az_tables;
}

Estimate complement(const Estimate& e) { return {1 - e.value, e.error}; }

nlohmann::json mode_json(const ChainResult& r, Mode mode, int bin_index) {
  const Estimate rate = r.rate_after_veto(mode, bin_index);
  const Estimate rej = r.rejection(mode, bin_index);
  const Estimate eff = r.gamma_efficiency(mode, bin_index);
  return {{"rate_after_veto_hz", rate.value},   {"rate_after_veto_err_hz", rate.error},
          {"rejection", rej.value},             {"rejection_err", rej.error},
          {"predicted_rejection", r.predicted_rejection(mode, bin_index)},
          {"gamma_efficiency", eff.value},      {"gamma_efficiency_err", eff.error}};
}

}  // namespace

Estimate ChainResult::l1_rate(TelescopeId t) const {
  return poisson_rate(static_cast<double>(t == TelescopeId::m1 ? l1_m1 : l1_m2),
                      config.duration_s);
}

Estimate ChainResult::stereo_rate() const {
  return poisson_rate(static_cast<double>(accidental_pairs), config.duration_s);
}

Estimate ChainResult::stereo_rate_formula() const {
  const Estimate r1 = l1_rate(TelescopeId::m1), r2 = l1_rate(TelescopeId::m2);
  const double window_s = 2.0 * static_cast<double>(TimingContract::coincidence_ps) * 1e-12;
  const double value = r1.value * r2.value * window_s;
  return {value, value * std::hypot(r1.error / r1.value, r2.error / r2.value)};
}

Estimate ChainResult::rate_after_veto(Mode mode, int bin_index) const {
  if (bin_index >= 0)
    return poisson_rate(static_cast<double>(counts(bins.at(bin_index), mode).accidental_accepted),
                        config.duration_s);
  const BinSums& s = mode == Mode::ring ? ring_sums : az_tables_sums;
  const double nb = static_cast<double>(bins.size());
  return {static_cast<double>(s.accidental_c) / nb / config.duration_s,
          std::sqrt(static_cast<double>(s.accidental_c2)) / nb / config.duration_s};
}

Estimate ChainResult::rejection(Mode mode, int bin_index) const {
  if (bin_index >= 0)
    return complement(binomial(counts(bins.at(bin_index), mode).accidental_accepted,
                               accidental_pairs));
  const BinSums& s = mode == Mode::ring ? ring_sums : az_tables_sums;
  return complement(mean_over_bins(s.accidental_c, s.accidental_c2, accidental_pairs,
                                   static_cast<int>(bins.size())));
}

Estimate ChainResult::gamma_efficiency(Mode mode, int bin_index) const {
  if (bin_index >= 0)
    return binomial(counts(bins.at(bin_index), mode).gamma_accepted, gamma_pairs);
  const BinSums& s = mode == Mode::ring ? ring_sums : az_tables_sums;
  return mean_over_bins(s.gamma_c, s.gamma_c2, gamma_pairs, static_cast<int>(bins.size()));
}

double ChainResult::predicted_rejection(Mode mode, int bin_index) const {
  auto of = [mode](const BinResult& b) {
    return mode == Mode::ring ? b.predicted_rejection_ring : b.predicted_rejection_az;
  };
  if (bin_index >= 0) return of(bins.at(bin_index));
  double sum = 0;
  for (const BinResult& b : bins) sum += of(b);
  return bins.empty() ? nan : sum / static_cast<double>(bins.size());
}

nlohmann::json ChainResult::to_json() const {
  const Estimate r1 = l1_rate(TelescopeId::m1), r2 = l1_rate(TelescopeId::m2);
  const Estimate st = stereo_rate(), formula = stereo_rate_formula();
  nlohmann::json bins_json = nlohmann::json::array();
  for (std::size_t i = 0; i < bins.size(); ++i) {
    const int k = static_cast<int>(i);
    bins_json.push_back({{"bin", bins[i].bin}, {"az", bins[i].label},
                         {"combinations", bins[i].combinations},
                         {"az_tables", mode_json(*this, Mode::az_tables, k)},
                         {"ring", mode_json(*this, Mode::ring, k)}});
  }
  return {
      {"duration_s", config.duration_s},
      {"seed", config.seed},
      {"l1_rate_m1_input_hz", config.l1_rate_m1_hz},
      {"l1_rate_m2_input_hz", config.l1_rate_m2_hz},
      {"l1_rate_m1_hz", r1.value}, {"l1_rate_m1_err_hz", r1.error},
      {"l1_rate_m2_hz", r2.value}, {"l1_rate_m2_err_hz", r2.error},
      {"stereo_rate_hz", st.value}, {"stereo_rate_err_hz", st.error},
      {"stereo_rate_formula_hz", formula.value}, {"stereo_rate_formula_err_hz", formula.error},
      {"accidental_pairs", accidental_pairs},
      {"two_macrocell_fraction", config.two_macrocell_fraction},
      {"gamma",
       {{"note", "toy gamma-like showers, not the MAGIC Monte Carlo"},
        {"rate_hz", config.gamma_rate_hz}, {"model", gamma_kind_name(config.gamma.kind)},
        {"same_fraction", config.gamma.same_fraction},
        {"off_table_fraction", config.gamma.off_table_fraction},
        {"showers", showers}, {"pairs", gamma_pairs}}},
      {"az_tables", mode_json(*this, Mode::az_tables, -1)},
      {"ring", mode_json(*this, Mode::ring, -1)},
      {"bins", bins_json},
      {"wall_seconds", wall_seconds},
  };
}

}  // namespace topo::chain
