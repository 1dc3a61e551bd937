// Pictures of the MAGIC-II camera's 19 macrocells for topo-tables show: which macrocells a
// selection row accepts, and where the MAGIC-I macrocell of that row sits.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "topo/tables.hpp"

namespace topo {

struct CameraPicture {
  std::string title;  // e.g. "Az 19-49, MAGIC-I macrocell 3"
  Pattern selected;   // MAGIC-II macrocells accepted
  int m1 = 0;         // MAGIC-I macrocell, marked at its own position in the MAGIC-II camera
  // When set (the paper's Fig. 5): the percentage of gammas in each MAGIC-II macrocell, shown
  // in the cell and as its fill colour; the selected cells are then outlined.
  std::optional<std::array<double, n_macrocells>> percent;
};

// Honeycomb as text, one line per row of hexagons, with a legend and the selected list.
std::string camera_text(const Geometry& geometry, const CameraPicture& picture);

// A complete SVG document: pointy-top hexagons placed by their axial coordinates.
std::string camera_svg(const Geometry& geometry, const CameraPicture& picture);

}  // namespace topo
