// A geometric TOY of gamma-ray showers seen by two telescopes, for topo-derive: not the MAGIC
// Monte Carlo (no CORSIKA, no light yield, no pixels). It keeps only the geometry that makes
// the Topo-trigger tables depend on Az (docs/table-study.md, "Where the toy's figures come
// from"):
//
//   - pointing Zd, Az drawn over the paper's ranges (Sec. 3); the source 0.4 deg from the
//     camera centre, the wobble direction drawn uniformly;
//   - the shower axis along the source direction, its core uniform within a radius around the
//     array centre (in the plane perpendicular to the axis); a height of the shower maximum
//     drawn from a normal distribution;
//   - each telescope triggers with a probability that is 1 inside the light pool and falls
//     exponentially outside it, with the telescope's distance to the axis;
//   - the image's trigger point in each camera is the direction of the shower maximum seen from
//     that telescope (so it is displaced from the source along the projected telescope-to-core
//     vector by the parallax angle), moved by the image extent: a normal offset along the
//     image axis (source to maximum) and across it, drawn for each telescope;
//   - the camera frame follows the alt-az mount (x towards increasing Az, y towards increasing
//     altitude), so the baseline's direction in the camera turns with the pointing Az;
//   - a macrocell fires when the trigger point lies inside its trigger region, a hexagon around
//     its centre (centres on the lattice of tables/geometry.txt, the hexagon's flat sides
//     facing the neighbours); overlapping regions make several cells fire.
//
// The orientation of the hexagon of macrocells on the sky is unknown: one global rotation and
// mirror, the same for both cameras and every pointing.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>

#include "topo/fast_decision.hpp"
#include "topo/tables.hpp"

namespace topo::showers {

// Ground frame of ctapipe: x north, y west, z up; metres.
struct Telescope {
  std::string name;
  double x = 0, y = 0, z = 0;
};

struct ToyConfig {
  // ctapipe_io_magic's positions of MAGIC-I and MAGIC-II (docs/table-study.md).
  std::array<Telescope, 2> telescopes{{{"M1", 34.99, -24.02, 0}, {"M2", -34.99, 24.02, 0}}};
  double zd_min_deg = 5, zd_max_deg = 35;    // paper Sec. 3
  double az_min_deg = 0, az_max_deg = 360;   // paper Sec. 3
  double wobble_deg = 0.4;                   // paper Sec. 3
  double max_impact_m = 350;                 // paper Sec. 3
  double hmax_mean_m = 7800;                 // paper Sec. 3.1: ~7.8 km above the telescopes
  double hmax_sigma_m = 1000;
  double pool_radius_m = 120;
  double pool_falloff_m = 40;
  double image_length_deg = 0.12;
  double image_width_deg = 0.04;
  // The macrocells. Pitch, rotation and mirror are unknown (docs/table-study.md); the defaults
  // are the best agreement of the study's scan with the paper's tables, where every
  // value tried is reported. The old MAGIC-I camera had a pitch of 0.346 deg.
  double cell_pitch_deg = 0.50;  // distance of neighbouring centres
  double cell_size_deg = 0.30;   // trigger region, centre to corner: 3 pixel pitches of 0.1 deg
  // The camera point of a lattice point (tables::lattice_position times the pitch): y
  // negated when mirrored, then turned counter-clockwise by rotation_deg. So macrocell 1 lies
  // at rotation_deg from camera x; the numbering 1, 2, 3, ... runs clockwise (camera y up),
  // counter-clockwise when mirrored.
  double rotation_deg = 240;
  bool mirror = true;
};

// Throws std::invalid_argument naming the first figure out of its range.
void check(const ToyConfig& config);

struct ToyEvent {
  double az_deg = 0;  // pointing Az, [0, 360)
  chain::Mask m1 = 0, m2 = 0;
};

struct ToyCounts {
  std::int64_t showers = 0;   // drawn
  std::int64_t triggered = 0; // with at least one macrocell in both cameras (written)
  std::int64_t one_one = 0;   // of those, exactly one macrocell in each camera
};

// Draws showers until `events` stereo events are made, calling `emit` with each; gives up
// (std::runtime_error) after 10^4 showers per wanted event.
ToyCounts simulate(const ToyConfig& config, const Geometry& geometry, std::int64_t events,
                   std::uint64_t seed, const std::function<void(const ToyEvent&)>& emit);

// The macrocells whose trigger regions hold a camera point (degrees, camera frame).
chain::Mask cells_at(const ToyConfig& config, const Geometry& geometry, double x_deg,
                     double y_deg);

// Reads telescope positions: two lines '<name> <x> <y> <z>' (MAGIC-I's role first); '#' starts
// a comment. Throws std::runtime_error "<file>:<line>: ..." on a bad line.
std::array<Telescope, 2> read_telescopes(const std::string& path);

}  // namespace topo::showers
