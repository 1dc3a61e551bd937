#include "topo/showers.hpp"

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace topo::showers {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double deg = pi / 180;

struct Vec {
  double x = 0, y = 0, z = 0;
};
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec operator*(double k, Vec a) { return {k * a.x, k * a.y, k * a.z}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec unit(Vec a) { return (1 / std::sqrt(dot(a, a))) * a; }

// Ground frame x north, y west, z up; Az from north through east.
Vec direction(double zd_rad, double az_rad) {
  return {std::sin(zd_rad) * std::cos(az_rad), -std::sin(zd_rad) * std::sin(az_rad),
          std::cos(zd_rad)};
}

// The camera frame of an alt-az telescope pointing at (zd, az): x towards increasing Az,
// y towards increasing altitude (decreasing Zd), both perpendicular to the pointing.
struct CameraFrame {
  Vec pointing, x, y;
  CameraFrame(double zd_rad, double az_rad)
      : pointing(direction(zd_rad, az_rad)),
        x{-std::sin(az_rad), -std::cos(az_rad), 0},
        y{-std::cos(zd_rad) * std::cos(az_rad), std::cos(zd_rad) * std::sin(az_rad),
          std::sin(zd_rad)} {}

  // A direction's position in the camera, degrees (gnomonic projection).
  std::array<double, 2> project(Vec v) const {
    const double along = dot(v, pointing);
    return {dot(v, x) / along / deg, dot(v, y) / along / deg};
  }
};

Vec position(const Telescope& t) { return {t.x, t.y, t.z}; }

// A unit vector perpendicular to s, and a second one perpendicular to both.
std::array<Vec, 2> perpendiculars(Vec s) {
  const Vec helper = std::abs(s.z) < 0.9 ? Vec{0, 0, 1} : Vec{1, 0, 0};
  const Vec a = unit(helper - dot(helper, s) * s);
  const Vec b{s.y * a.z - s.z * a.y, s.z * a.x - s.x * a.z, s.x * a.y - s.y * a.x};
  return {a, b};
}

class Toy {
 public:
  Toy(const ToyConfig& c, const Geometry& g, std::uint64_t seed) : c_(c), g_(g), rng_(seed) {}

  // One shower; false when it gave no stereo event.
  bool shower(ToyEvent& event) {
    const double cos_zd = uniform(std::cos(c_.zd_max_deg * deg), std::cos(c_.zd_min_deg * deg));
    const double zd = std::acos(cos_zd), az = uniform(c_.az_min_deg, c_.az_max_deg) * deg;
    const CameraFrame camera(zd, az);
    const double psi = uniform(0, 2 * pi);
    const Vec source = unit(camera.pointing + std::tan(c_.wobble_deg * deg) *
                                                  (std::cos(psi) * camera.x + std::sin(psi) * camera.y));
    const Vec core = draw_core(source);
    const double height = std::max(1000.0, normal(c_.hmax_mean_m, c_.hmax_sigma_m));
    const Vec maximum = core + ((height - core.z) / source.z) * source;
    event.az_deg = wrap_az_deg(az / deg);
    event.m1 = image(c_.telescopes[0], camera, source, core, maximum);
    if (event.m1 == 0) return false;
    event.m2 = image(c_.telescopes[1], camera, source, core, maximum);
    return event.m2 != 0;
  }

 private:
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  double normal(double mean, double sigma) {
    return sigma > 0 ? std::normal_distribution<double>(mean, sigma)(rng_) : mean;
  }

  // Uniform within max_impact_m of the array centre, in the plane perpendicular to the axis.
  Vec draw_core(Vec source) {
    const Vec centre = 0.5 * (position(c_.telescopes[0]) + position(c_.telescopes[1]));
    const auto [a, b] = perpendiculars(source);
    const double r = c_.max_impact_m * std::sqrt(uniform(0, 1)), phi = uniform(0, 2 * pi);
    return centre + (r * std::cos(phi)) * a + (r * std::sin(phi)) * b;
  }

  bool triggers(double distance_m) {
    if (distance_m <= c_.pool_radius_m) return true;
    if (c_.pool_falloff_m <= 0) return false;
    return uniform(0, 1) < std::exp(-(distance_m - c_.pool_radius_m) / c_.pool_falloff_m);
  }

  // The macrocells that fire in one telescope (0: it did not trigger).
  chain::Mask image(const Telescope& t, const CameraFrame& camera, Vec source, Vec core,
                    Vec maximum) {
    const Vec to_core = core - position(t);
    const Vec off_axis = to_core - dot(to_core, source) * source;
    if (!triggers(std::sqrt(dot(off_axis, off_axis)))) return 0;
    const auto src = camera.project(source);
    const auto max = camera.project(unit(maximum - position(t)));
    double ux = max[0] - src[0], uy = max[1] - src[1];
    const double norm = std::hypot(ux, uy);
    if (norm > 0) ux /= norm, uy /= norm;
    else ux = 1, uy = 0;
    const double along = normal(0, c_.image_length_deg), across = normal(0, c_.image_width_deg);
    return cells_at(c_, g_, max[0] + along * ux - across * uy, max[1] + along * uy + across * ux);
  }

  const ToyConfig& c_;
  const Geometry& g_;
  std::mt19937_64 rng_;
};

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

void check(const ToyConfig& c) {
  require(c.zd_min_deg >= 0 && c.zd_min_deg <= c.zd_max_deg && c.zd_max_deg < 90,
          "zenith range must satisfy 0 <= min <= max < 90 deg");
  require(c.az_min_deg <= c.az_max_deg && c.az_max_deg - c.az_min_deg <= 360,
          "Az range must satisfy min <= max, at most 360 deg wide");
  require(c.wobble_deg >= 0 && c.wobble_deg <= 5, "wobble must be 0-5 deg");
  require(c.max_impact_m > 0 && c.max_impact_m <= 5000, "max impact must be in (0, 5000] m");
  require(c.hmax_mean_m >= 1000 && c.hmax_mean_m <= 30000, "mean shower maximum must be 1-30 km");
  require(c.hmax_sigma_m >= 0 && c.hmax_sigma_m <= 10000, "spread of the maximum must be 0-10 km");
  require(c.pool_radius_m >= 0 && c.pool_falloff_m >= 0, "light-pool radius and fall-off must be >= 0");
  require(c.image_length_deg >= 0 && c.image_width_deg >= 0 && c.image_length_deg <= 2 &&
              c.image_width_deg <= 2, "image length and width must be 0-2 deg");
  require(c.cell_pitch_deg > 0 && c.cell_pitch_deg <= 2, "macrocell pitch must be in (0, 2] deg");
  require(c.cell_size_deg > 0 && c.cell_size_deg <= 2, "macrocell size must be in (0, 2] deg");
  require(std::isfinite(c.rotation_deg), "rotation must be finite");
  for (const Telescope& t : c.telescopes)
    require(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z),
            "telescope positions must be finite");
}

chain::Mask cells_at(const ToyConfig& c, const Geometry& g, double x_deg, double y_deg) {
  // Into the macrocells' lattice frame: undo the rotation, then the mirror; units of the pitch.
  const double r = -c.rotation_deg * deg;
  double x = (x_deg * std::cos(r) - y_deg * std::sin(r)) / c.cell_pitch_deg;
  double y = (x_deg * std::sin(r) + y_deg * std::cos(r)) / c.cell_pitch_deg;
  if (c.mirror) y = -y;
  const double inradius = c.cell_size_deg / c.cell_pitch_deg * std::sqrt(3.0) / 2;
  chain::Mask mask = 0;
  for (const Macrocell& cell : g.cells) {
    const LatticePoint p = lattice_position(cell);
    const double dx = x - p.x, dy = y - p.y;
    bool inside = true;
    for (int k = 0; k < 3 && inside; ++k)  // flat sides facing the neighbours: normals 0, 60, 120
      inside = std::abs(dx * std::cos(k * pi / 3) + dy * std::sin(k * pi / 3)) <= inradius;
    if (inside) mask |= chain::Mask{1} << cell.id;
  }
  return mask;
}

ToyCounts simulate(const ToyConfig& config, const Geometry& geometry, std::int64_t events,
                   std::uint64_t seed, const std::function<void(const ToyEvent&)>& emit) {
  check(config);
  Toy toy(config, geometry, seed);
  ToyCounts counts;
  const std::int64_t limit = 10000 * std::max<std::int64_t>(events, 1);
  ToyEvent event;
  while (counts.triggered < events) {
    if (++counts.showers > limit)
      throw std::runtime_error("fewer than one stereo event in 10^4 showers: check the settings");
    if (!toy.shower(event)) continue;
    ++counts.triggered;
    counts.one_one += (event.m1 & (event.m1 - 1)) == 0 && (event.m2 & (event.m2 - 1)) == 0;
    emit(event);
  }
  return counts;
}

std::array<Telescope, 2> read_telescopes(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::array<Telescope, 2> out;
  std::size_t n = 0;
  std::string text;
  for (long line = 1; std::getline(in, text); ++line) {
    std::istringstream words(text);
    Telescope t;
    if (!(words >> t.name) || t.name[0] == '#') continue;
    std::string extra;
    const auto where = path + ":" + std::to_string(line) + ": ";
    if (!(words >> t.x >> t.y >> t.z) || !std::isfinite(t.x + t.y + t.z) || (words >> extra))
      throw std::runtime_error(where + "expected '<name> <x> <y> <z>' (metres)");
    if (n == 2) throw std::runtime_error(where + "a third telescope (the format has two)");
    out[n++] = t;
  }
  if (n != 2) throw std::runtime_error(path + ":0: expected two telescopes, found " + std::to_string(n));
  return out;
}

}  // namespace topo::showers
