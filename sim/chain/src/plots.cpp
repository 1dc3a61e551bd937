// SVG written as text: no plotting library, every coordinate computed here.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "topo/chain_plots.hpp"

namespace topo::chain {

namespace {

constexpr double width = 760, height = 520;
constexpr double left = 90, right = 230, top = 50, bottom = 70;
constexpr double plot_w = width - left - right, plot_h = height - top - bottom;

std::string num(double v, int precision = 1) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << v;
  return s.str();
}

// Maps data to pixels on a log or linear axis.
struct Axis {
  double lo, hi;
  bool log;
  double frac(double v) const {
    return log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
               : (v - lo) / (hi - lo);
  }
  double x(double v) const { return left + frac(v) * plot_w; }
  double y(double v) const { return top + (1 - frac(v)) * plot_h; }
};

std::string header(const std::string& title) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width, 0) + "\" height=\"" +
         num(height, 0) + "\" font-family=\"sans-serif\" font-size=\"12\">\n"
         "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"" +
         num(width / 2 - 60, 0) + "\" y=\"25\" text-anchor=\"middle\" font-size=\"15\">" +
         title + "</text>\n";
}

std::string frame(const std::string& xlabel, const std::string& ylabel) {
  std::ostringstream s;
  s << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << plot_w << "\" height=\""
    << plot_h << "\" fill=\"none\" stroke=\"black\"/>\n"
    << "<text x=\"" << left + plot_w / 2 << "\" y=\"" << height - 20
    << "\" text-anchor=\"middle\">" << xlabel << "</text>\n"
    << "<text transform=\"translate(25," << top + plot_h / 2
    << ") rotate(-90)\" text-anchor=\"middle\">" << ylabel << "</text>\n";
  return s.str();
}

// Decade ticks with labels (values in Hz shown in kHz).
std::string log_ticks(const Axis& a, bool horizontal) {
  std::ostringstream s;
  for (int e = static_cast<int>(std::floor(std::log10(a.lo))); std::pow(10.0, e) <= a.hi; ++e) {
    for (int m = 1; m < 10; ++m) {
      const double v = m * std::pow(10.0, e);
      if (v < a.lo || v > a.hi) continue;
      const double len = m == 1 ? 8 : 4;
      if (horizontal)
        s << "<line x1=\"" << a.x(v) << "\" y1=\"" << top + plot_h << "\" x2=\"" << a.x(v)
          << "\" y2=\"" << top + plot_h - len << "\" stroke=\"black\"/>\n";
      else
        s << "<line x1=\"" << left << "\" y1=\"" << a.y(v) << "\" x2=\"" << left + len
          << "\" y2=\"" << a.y(v) << "\" stroke=\"black\"/>\n";
      if (m != 1 && m != 2 && m != 5) continue;
      const std::string label = num(v / 1e3, v < 1e3 ? (v < 100 ? 2 : 1) : 0);
      if (horizontal)
        s << "<text x=\"" << a.x(v) << "\" y=\"" << top + plot_h + 18
          << "\" text-anchor=\"middle\">" << label << "</text>\n";
      else
        s << "<text x=\"" << left - 6 << "\" y=\"" << a.y(v) + 4 << "\" text-anchor=\"end\">"
          << label << "</text>\n";
    }
  }
  return s.str();
}

std::string marker(double x, double y, const std::string& shape, const std::string& colour) {
  std::ostringstream s;
  if (shape == "square")
    s << "<rect x=\"" << x - 4 << "\" y=\"" << y - 4
      << "\" width=\"8\" height=\"8\" fill=\"none\" stroke=\"" << colour << "\"/>\n";
  else if (shape == "triangle")
    s << "<polygon points=\"" << x << "," << y - 5 << " " << x - 5 << "," << y + 4 << " "
      << x + 5 << "," << y + 4 << "\" fill=\"" << colour << "\"/>\n";
  else
    s << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"4\" fill=\"" << colour << "\"/>\n";
  return s.str();
}

std::string error_bar(double x, double y_lo, double y_hi, const std::string& colour) {
  std::ostringstream s;
  s << "<line x1=\"" << x << "\" y1=\"" << y_lo << "\" x2=\"" << x << "\" y2=\"" << y_hi
    << "\" stroke=\"" << colour << "\"/>\n";
  return s.str();
}

std::string legend_entry(int row, const std::string& shape, const std::string& colour,
                         const std::string& text) {
  const double x = left + plot_w + 20, y = top + 20 + 22 * row;
  std::string s = shape == "line" ? "<line x1=\"" + num(x - 6) + "\" y1=\"" + num(y) +
                                        "\" x2=\"" + num(x + 6) + "\" y2=\"" + num(y) +
                                        "\" stroke=\"" + colour + "\" stroke-width=\"2\"/>\n"
                                  : marker(x, y, shape, colour);
  return s + "<text x=\"" + num(x + 12) + "\" y=\"" + num(y + 4) + "\">" + text + "</text>\n";
}

double geometric_mean(const Estimate& a, const Estimate& b) {
  return std::sqrt(a.value * b.value);
}

}  // namespace

SweepPoint sweep_point(const ChainResult& r) {
  return {r.l1_rate(TelescopeId::m1), r.l1_rate(TelescopeId::m2), r.stereo_rate(),
          r.rate_after_veto(Mode::az_tables), r.rate_after_veto(Mode::ring),
          r.stereo_rate_formula()};
}

std::string sweep_svg(const std::vector<SweepPoint>& points) {
  // The paper's Table 1: L1 rates and the stereo accidental rate.
  struct Paper { double m1, m2, stereo, err; };
  const Paper paper[] = {{PaperRates::nominal_m1_hz, PaperRates::nominal_m2_hz, 180, 40},
                         {PaperRates::reduced_m1_hz, PaperRates::reduced_m2_hz, 1800, 200}};
  double xlo = 1e9, xhi = 0, ylo = 1e12, yhi = 0;
  auto extend = [&](double x, double y) {
    if (!(x > 0) || !(y > 0)) return;
    xlo = std::min(xlo, x), xhi = std::max(xhi, x), ylo = std::min(ylo, y), yhi = std::max(yhi, y);
  };
  for (const SweepPoint& p : points) {
    const double x = geometric_mean(p.l1_m1, p.l1_m2);
    extend(x, p.stereo.value), extend(x, p.az_tables.value), extend(x, p.ring.value);
  }
  for (const Paper& p : paper) extend(std::sqrt(p.m1 * p.m2), p.stereo);
  const Axis ax{xlo / 1.3, xhi * 1.3, true}, ay{ylo / 2, yhi * 2, true};
  std::ostringstream s;
  s << header("Stereo accidental rate before and after the Topo veto")
    << frame("L1 rate, geometric mean sqrt(R1 R2) [kHz]", "stereo accidental rate [kHz]")
    << log_ticks(ax, true) << log_ticks(ay, false);
  std::string line;
  for (const SweepPoint& p : points)
    line += num(ax.x(geometric_mean(p.l1_m1, p.l1_m2))) + "," + num(ay.y(p.formula.value)) + " ";
  s << "<polyline points=\"" << line << "\" fill=\"none\" stroke=\"grey\" stroke-width=\"2\"/>\n";
  auto series = [&](auto get, const std::string& shape, const std::string& colour) {
    for (const SweepPoint& p : points) {
      const Estimate e = get(p);
      if (!(e.value > 0)) continue;
      const double x = ax.x(geometric_mean(p.l1_m1, p.l1_m2));
      s << error_bar(x, ay.y(std::max(e.value - e.error, ay.lo)), ay.y(e.value + e.error), colour)
        << marker(x, ay.y(e.value), shape, colour);
    }
  };
  series([](const SweepPoint& p) { return p.stereo; }, "square", "black");
  series([](const SweepPoint& p) { return p.ring; }, "triangle", "#d95f02");
  series([](const SweepPoint& p) { return p.az_tables; }, "circle", "#1b9e77");
  for (const Paper& p : paper) {
    const double x = ax.x(std::sqrt(p.m1 * p.m2));
    s << error_bar(x, ay.y(p.stereo - p.err), ay.y(p.stereo + p.err), "blue")
      << "<text x=\"" << x << "\" y=\"" << ay.y(p.stereo) + 5
      << "\" text-anchor=\"middle\" fill=\"blue\" font-size=\"16\">&#215;</text>\n";
  }
  s << legend_entry(0, "square", "black", "no veto (simulated)")
    << legend_entry(1, "triangle", "#d95f02", "ring selection")
    << legend_entry(2, "circle", "#1b9e77", "Az tables (mean of bins)")
    << legend_entry(3, "line", "grey", "R1 R2 W, W = 180 ns")
    << "<text x=\"" << left + plot_w + 14 << "\" y=\"" << top + 20 + 22 * 4 + 4
    << "\" fill=\"blue\">&#215; paper, Table 1</text>\n</svg>\n";
  return s.str();
}

std::string bins_svg(const ChainResult& r) {
  const std::size_t n = r.bins.size();
  const Estimate ring = r.rejection(Mode::ring);
  const double all_pairs = n_macrocells * n_macrocells;
  const double ring_naive = (all_pairs - r.ring_combinations) / all_pairs;
  double lo = ring.value, hi = ring.value;
  for (std::size_t i = 0; i < n; ++i) {
    const Estimate e = r.rejection(Mode::az_tables, static_cast<int>(i));
    lo = std::min({lo, e.value - e.error, r.bins[i].predicted_rejection_az});
    hi = std::max({hi, e.value + e.error, r.bins[i].predicted_rejection_az});
  }
  const Axis ay{std::floor(lo * 20 - 1) / 20, std::min(1.0, std::ceil(hi * 20 + 1) / 20), false};
  std::ostringstream s;
  s << header("Rejection of accidental stereo triggers per Az bin")
    << frame("Az bin [degrees]", "fraction of accidental stereo triggers rejected [%]");
  for (double v = ay.lo; v <= ay.hi + 1e-9; v += 0.05)
    s << "<line x1=\"" << left << "\" y1=\"" << ay.y(v) << "\" x2=\"" << left + plot_w
      << "\" y2=\"" << ay.y(v) << "\" stroke=\"#ddd\"/>\n<text x=\"" << left - 6 << "\" y=\""
      << ay.y(v) + 4 << "\" text-anchor=\"end\">" << num(100 * v, 0) << "</text>\n";
  const double slot = plot_w / static_cast<double>(std::max<std::size_t>(n, 1));
  for (std::size_t i = 0; i < n; ++i) {
    const Estimate e = r.rejection(Mode::az_tables, static_cast<int>(i));
    const double x = left + slot * static_cast<double>(i), bw = slot * 0.6;
    const double cx = x + slot / 2, pred = r.bins[i].predicted_rejection_az;
    const double naive = (all_pairs - r.bins[i].combinations) / all_pairs;
    s << "<rect x=\"" << cx - bw / 2 << "\" y=\"" << ay.y(e.value) << "\" width=\"" << bw
      << "\" height=\"" << ay.y(ay.lo) - ay.y(e.value) << "\" fill=\"#1b9e77\"/>\n"
      << error_bar(cx, ay.y(e.value - e.error), ay.y(e.value + e.error), "black")
      << "<line x1=\"" << cx - slot / 2 + 2 << "\" y1=\"" << ay.y(naive) << "\" x2=\""
      << cx + slot / 2 - 2 << "\" y2=\"" << ay.y(naive)
      << "\" stroke=\"red\" stroke-width=\"2\"/>\n"
      << "<line x1=\"" << cx - slot / 2 + 2 << "\" y1=\"" << ay.y(pred) << "\" x2=\""
      << cx + slot / 2 - 2 << "\" y2=\"" << ay.y(pred)
      << "\" stroke=\"red\" stroke-dasharray=\"3,2\"/>\n"
      << "<text x=\"" << cx << "\" y=\"" << top + plot_h + 16
      << "\" text-anchor=\"middle\" font-size=\"9\">" << r.bins[i].label << "</text>\n";
  }
  s << "<line x1=\"" << left << "\" y1=\"" << ay.y(ring.value) << "\" x2=\"" << left + plot_w
    << "\" y2=\"" << ay.y(ring.value) << "\" stroke=\"#d95f02\" stroke-width=\"2\"/>\n"
    << "<line x1=\"" << left << "\" y1=\"" << ay.y(ring_naive) << "\" x2=\""
    << left + plot_w << "\" y2=\"" << ay.y(ring_naive)
    << "\" stroke=\"#d95f02\" stroke-dasharray=\"6,3\"/>\n"
    << legend_entry(0, "line", "#1b9e77", "measured, Az tables")
    << legend_entry(1, "line", "red", "(361 - N) / 361")
    << legend_entry(2, "line", "red", "exact, with 2-cell")
    << "<text x=\"" << left + plot_w + 32 << "\" y=\"" << top + 20 + 22 * 2 + 18
    << "\" font-size=\"10\">(dashed)</text>\n"
    << legend_entry(4, "line", "#d95f02", "ring, measured")
    << legend_entry(5, "line", "#d95f02",
                    "ring, (361-" + std::to_string(r.ring_combinations) + ")/361 dashed")
    << "</svg>\n";
  return s.str();
}

}  // namespace topo::chain
