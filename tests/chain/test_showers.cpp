// The shower toy: macrocells from camera points under the orientation, reproducibility, and the
// geometry it is there for (the parallax along the baseline, turning with the pointing Az).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "topo/derive.hpp"
#include "topo/showers.hpp"

namespace {

using namespace topo::showers;

const topo::Tables& project() {
  static const topo::Tables tables = topo::load_tables(topo::TableFiles::project_defaults());
  return tables;
}

const double pi = std::acos(-1.0);

// The camera point of macrocell k's centre under the orientation of c.
std::array<double, 2> centre(const ToyConfig& c, int k) {
  const topo::LatticePoint p = topo::lattice_position(project().geometry.cells[k]);
  const double y = c.mirror ? -p.y : p.y, r = c.rotation_deg * pi / 180;
  return {c.cell_pitch_deg * (p.x * std::cos(r) - y * std::sin(r)),
          c.cell_pitch_deg * (p.x * std::sin(r) + y * std::cos(r))};
}

topo::chain::Mask at(const ToyConfig& c, std::array<double, 2> p) {
  return cells_at(c, project().geometry, p[0], p[1]);
}

TEST(ShowerToy, ACellCentreFiresThatCellAlone) {
  for (bool mirror : {false, true}) {
    for (double rotation : {0.0, 37.0, 240.0}) {
      ToyConfig c;
      c.mirror = mirror;
      c.rotation_deg = rotation;
      for (int k = 0; k < topo::n_macrocells; ++k)
        EXPECT_EQ(at(c, centre(c, k)), topo::chain::Mask{1} << k) << k << " " << rotation;
    }
  }
}

TEST(ShowerToy, OrientationMovesTheNumbering) {
  ToyConfig c;
  c.rotation_deg = 0;
  c.mirror = false;
  EXPECT_EQ(at(c, {c.cell_pitch_deg, 0}), 1u << 1);  // macrocell 1 along camera x
  EXPECT_EQ(at(c, {c.cell_pitch_deg * 0.5, -c.cell_pitch_deg * std::sqrt(3.0) / 2}), 1u << 2);
  c.mirror = true;  // 2 and 6 swap sides
  EXPECT_EQ(at(c, {c.cell_pitch_deg * 0.5, -c.cell_pitch_deg * std::sqrt(3.0) / 2}), 1u << 6);
  c.mirror = false;
  c.rotation_deg = 90;
  EXPECT_EQ(at(c, {0, c.cell_pitch_deg}), 1u << 1);
}

TEST(ShowerToy, OverlapsFireTwoCellsAndOutsideNone) {
  ToyConfig c;
  c.rotation_deg = 0;
  c.mirror = false;
  const double half = c.cell_pitch_deg / 2;
  EXPECT_EQ(at(c, {half, 0}), (1u << 0) | (1u << 1));  // on the common side of 0 and 1
  EXPECT_EQ(at(c, {5, 5}), 0u);
  c.cell_size_deg = 0.2;  // smaller than the pitch allows: a gap between the cells
  EXPECT_EQ(at(c, {half, 0}), 0u);
}

std::vector<ToyEvent> draw(const ToyConfig& c, std::int64_t n, std::uint64_t seed) {
  std::vector<ToyEvent> events;
  simulate(c, project().geometry, n, seed, [&](const ToyEvent& e) { events.push_back(e); });
  return events;
}

TEST(ShowerToy, TheSeedFixesTheEvents) {
  const ToyConfig c;
  const auto a = draw(c, 500, 7), b = draw(c, 500, 7), other = draw(c, 500, 8);
  ASSERT_EQ(a.size(), 500u);
  int same = 0, differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same += a[i].az_deg == b[i].az_deg && a[i].m1 == b[i].m1 && a[i].m2 == b[i].m2;
    differ += a[i].az_deg != other[i].az_deg;
  }
  EXPECT_EQ(same, 500);
  EXPECT_GT(differ, 490);
  for (const ToyEvent& e : a) {
    EXPECT_GE(e.az_deg, 0);
    EXPECT_LT(e.az_deg, 360);
    EXPECT_NE(e.m1, 0u);
    EXPECT_NE(e.m2, 0u);
  }
}

TEST(ShowerToy, BadSettingsAreRejected) {
  ToyConfig c;
  c.cell_pitch_deg = 0;
  EXPECT_THROW(check(c), std::invalid_argument);
  c = ToyConfig{};
  c.zd_min_deg = 40;  // above zd_max
  EXPECT_THROW(check(c), std::invalid_argument);
  c = ToyConfig{};
  c.max_impact_m = std::nan("");
  EXPECT_THROW(check(c), std::invalid_argument);
}

// Without image extent the only thing that separates the two images is the parallax along the
// baseline: MAGIC-II's image lies on the side of MAGIC-I's away from the direction M2 -> M1, so
// at the Az of that direction and at the opposite Az the off-centre pairs are transposed, and
// a telescope pair with no baseline sees the same macrocell in both cameras.
TEST(ShowerToy, TheParallaxFollowsTheBaselineAndThePointing) {
  ToyConfig c;
  c.image_length_deg = c.image_width_deg = 0;
  c.hmax_sigma_m = 0;
  const auto events = draw(c, 20000, 3);
  topo::derive::HitMap map = topo::derive::HitMap::empty_for(project().az_bins);
  for (const ToyEvent& e : events) {
    topo::chain::RecordedEvent r;
    r.az_deg = e.az_deg;
    r.m1 = e.m1;
    r.m2 = e.m2;
    topo::derive::add_event(map, project().az_bins, r, 1, "toy");
  }
  // Bin 0 (19-49) holds the Az of M2 -> M1 and bin 6 (199-229) the opposite one.
  const auto& near = map.bins[0];
  const auto& far = map.bins[6];
  std::int64_t near_pairs = 0, transposed = 0;
  for (int a = 0; a < topo::n_macrocells; ++a)
    for (int b = 0; b < topo::n_macrocells; ++b) {
      if (a == b) continue;
      near_pairs += near.events[a][b];
      transposed += std::min(near.events[a][b], far.events[b][a]);
    }
  ASSERT_GT(near_pairs, 100);
  EXPECT_GT(static_cast<double>(transposed) / static_cast<double>(near_pairs), 0.7);

  ToyConfig same = c;
  same.telescopes[1] = same.telescopes[0];
  for (const ToyEvent& e : draw(same, 2000, 3)) EXPECT_EQ(e.m1, e.m2);
}

}  // namespace
