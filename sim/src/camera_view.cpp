#include "topo/camera_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace topo {

namespace {

std::string selected_list(const Pattern& selected) {
  std::string list;
  for (int i = 0; i < n_macrocells; ++i) {
    if (selected.test(i)) list += (list.empty() ? "" : ", ") + std::to_string(i);
  }
  return list.empty() ? "none" : list;
}

// Four characters per cell: brackets for selected, parentheses for the MAGIC-I position, braces
// for both.
std::string cell_token(int id, bool selected, bool is_m1) {
  const char* format = " %2d ";
  if (selected && is_m1) format = "{%2d}";
  else if (selected) format = "[%2d]";
  else if (is_m1) format = "(%2d)";
  char token[8];
  std::snprintf(token, sizeof token, format, id);
  return token;
}

}  // namespace

std::string camera_text(const Geometry& geometry, const CameraPicture& picture) {
  // Pointy-top hexagons: row r, and within the row the column 2q + r, so that alternate rows are
  // offset by half a cell. Three characters per column step give a honeycomb.
  const auto& cells = geometry.cells;
  auto column = [](const Macrocell& c) { return 2 * c.q + c.r; };
  const auto [min_r, max_r] = std::minmax_element(
      cells.begin(), cells.end(), [](const auto& a, const auto& b) { return a.r < b.r; });
  const auto [min_c, max_c] = std::minmax_element(
      cells.begin(), cells.end(),
      [&](const auto& a, const auto& b) { return column(a) < column(b); });
  const int width = (column(*max_c) - column(*min_c)) * 3 + 4;

  std::ostringstream out;
  out << picture.title << "\n\n";
  for (int r = min_r->r; r <= max_r->r; ++r) {
    std::string line(static_cast<std::size_t>(width), ' ');
    for (const Macrocell& cell : cells) {
      if (cell.r != r) continue;
      const auto at = static_cast<std::size_t>((column(cell) - column(*min_c)) * 3);
      const bool selected = picture.selected.test(cell.id);
      line.replace(at, 4, cell_token(cell.id, selected, cell.id == picture.m1));
    }
    line.erase(line.find_last_not_of(' ') + 1);
    out << "    " << line << "\n\n";
  }
  out << "[n] selected   {n} MAGIC-I macrocell " << picture.m1 << "'s position, selected   (n) "
      << "its position, not selected\n";
  out << "Selected MAGIC-II macrocells (" << picture.selected.count()
      << "): " << selected_list(picture.selected) << "\n";
  return out.str();
}

namespace {

constexpr double hex_radius = 40.0;  // centre to corner, SVG units
constexpr double margin = 20.0;
constexpr double title_height = 40.0;
constexpr double legend_height = 50.0;

struct Point {
  double x = 0, y = 0;
};

Point centre_of(const Macrocell& cell) {
  const LatticePoint p = lattice_position(cell);
  return {hex_radius * std::sqrt(3.0) * p.x, hex_radius * std::sqrt(3.0) * p.y};
}

// White to dark blue with the percentage (0 to the largest of the picture).
std::string heat_colour(double percent, double max_percent) {
  const double f = max_percent > 0 ? std::clamp(percent / max_percent, 0.0, 1.0) : 0.0;
  char colour[8];
  std::snprintf(colour, sizeof colour, "#%02x%02x%02x", static_cast<int>(255 - 225 * f),
                static_cast<int>(255 - 165 * f), static_cast<int>(255 - 55 * f));
  return colour;
}

std::string fill_of(const Macrocell& cell, const CameraPicture& picture) {
  if (picture.percent) {
    const double max = *std::max_element(picture.percent->begin(), picture.percent->end());
    return heat_colour((*picture.percent)[static_cast<std::size_t>(cell.id)], max);
  }
  return picture.selected.test(cell.id) ? "#f5a623" : "#f4f4f4";
}

std::string hexagon_points(Point centre) {
  std::ostringstream points;
  const double pi = std::acos(-1.0);
  for (int k = 0; k < 6; ++k) {
    const double angle = pi / 180.0 * (30.0 + 60.0 * k);
    points << (k ? " " : "") << centre.x + hex_radius * std::cos(angle) << ","
           << centre.y + hex_radius * std::sin(angle);
  }
  return points.str();
}

std::string hexagon_element(const Macrocell& cell, Point offset, const CameraPicture& picture) {
  const Point c = centre_of(cell);
  const Point at{c.x + offset.x, c.y + offset.y};
  const bool is_m1 = cell.id == picture.m1;
  std::ostringstream svg;
  const bool outlined = picture.percent && picture.selected.test(cell.id);
  svg << "  <polygon points=\"" << hexagon_points(at) << "\" fill=\"" << fill_of(cell, picture)
      << "\" stroke=\"" << (is_m1 ? "#d0021b" : outlined ? "#f5a623" : "#555555")
      << "\" stroke-width=\"" << (is_m1 || outlined ? 5 : 1.5)
      << "\"/>\n";
  return svg.str();
}

std::string label_element(const Macrocell& cell, Point offset, const CameraPicture& picture) {
  const Point c = centre_of(cell);
  std::ostringstream svg;
  const double dy = picture.percent ? -4 : 6;
  svg << "  <text x=\"" << c.x + offset.x << "\" y=\"" << c.y + offset.y + dy
      << "\" text-anchor=\"middle\" font-size=\"18\">" << cell.id << "</text>\n";
  if (picture.percent) {
    char percent[16];
    std::snprintf(percent, sizeof percent, "%.1f%%",
                  (*picture.percent)[static_cast<std::size_t>(cell.id)]);
    svg << "  <text x=\"" << c.x + offset.x << "\" y=\"" << c.y + offset.y + 16
        << "\" text-anchor=\"middle\" font-size=\"13\">" << percent << "</text>\n";
  }
  return svg.str();
}

}  // namespace

std::string camera_svg(const Geometry& geometry, const CameraPicture& picture) {
  double min_x = 0, max_x = 0, min_y = 0, max_y = 0;
  for (const Macrocell& cell : geometry.cells) {
    const Point c = centre_of(cell);
    min_x = std::min(min_x, c.x - hex_radius);
    max_x = std::max(max_x, c.x + hex_radius);
    min_y = std::min(min_y, c.y - hex_radius);
    max_y = std::max(max_y, c.y + hex_radius);
  }
  const double width = std::max(max_x - min_x + 2 * margin, 460.0);
  const double height = max_y - min_y + 2 * margin + title_height + legend_height;
  const Point offset{width / 2 - (min_x + max_x) / 2, margin + title_height - min_y};

  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height << "\" font-family=\"sans-serif\">\n"
      << "  <title>" << picture.title << "</title>\n"
      << "  <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "  <text x=\"" << width / 2 << "\" y=\"" << margin + 10
      << "\" text-anchor=\"middle\" font-size=\"20\">" << picture.title << "</text>\n";
  // The MAGIC-I cell last, so that its thick outline is not covered by its neighbours.
  for (const Macrocell& cell : geometry.cells) {
    if (cell.id != picture.m1) svg << hexagon_element(cell, offset, picture);
  }
  svg << hexagon_element(geometry.cells.at(picture.m1), offset, picture);
  for (const Macrocell& cell : geometry.cells) svg << label_element(cell, offset, picture);
  const double legend_y = height - legend_height;
  svg << "  <text x=\"" << margin << "\" y=\"" << legend_y + 15
      << "\" font-size=\"13\">" << (picture.percent ? "orange outline" : "filled")
      << ": selected MAGIC-II macrocells: "
      << selected_list(picture.selected) << "</text>\n"
      << "  <text x=\"" << margin << "\" y=\"" << legend_y + 35
      << "\" font-size=\"13\">red outline: position of MAGIC-I macrocell " << picture.m1
      << "</text>\n"
      << "</svg>\n";
  return svg.str();
}

}  // namespace topo
