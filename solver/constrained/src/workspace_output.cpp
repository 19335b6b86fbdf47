// CSV and SVG renderings of a workspace result, with no dependency beyond the standard library.
#include <algorithm>
#include <cstdio>
#include <sstream>

#include "contimo/workspace.hpp"

namespace contimo {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// One panel: the feasible cells of slice iz as run-length rectangles, y up, in millimetres.
void panel(std::ostringstream& s, const WorkspaceResult& r, int iz, double ox, double oy, double scale) {
  const double cell = r.resolution * 1000.0 * scale;
  for (int y = 0; y < r.cells[1]; ++y) {
    int x = 0;
    while (x < r.cells[0]) {
      if (!r.at(x, y, iz)) {
        ++x;
        continue;
      }
      const int start = x;
      while (x < r.cells[0] && r.at(x, y, iz)) ++x;
      s << "<rect x='" << num(ox + start * cell) << "' y='" << num(oy + (r.cells[1] - 1 - y) * cell) << "' width='"
        << num((x - start) * cell) << "' height='" << num(cell) << "'/>";
    }
  }
  s << "\n";
}

}  // namespace

std::string workspace_csv(const WorkspaceResult& r) {
  std::ostringstream s;
  if (r.robot == RobotType::planar) {
    s << "x,y\n";
    for (const Eigen::Vector2d& p : r.boundary()) s << num(p.x()) << "," << num(p.y()) << "\n";
    return s.str();
  }
  s << "x,y,z\n";
  if (r.inside.empty()) return s.str();
  for (int z = 0; z < r.cells[2]; ++z)
    for (int y = 0; y < r.cells[1]; ++y)
      for (int x = 0; x < r.cells[0]; ++x)
        if (r.at(x, y, z)) {
          const Vec3 c = r.centre(x, y, z);
          s << num(c.x()) << "," << num(c.y()) << "," << num(c.z()) << "\n";
        }
  return s.str();
}

std::string workspace_svg(const WorkspaceResult& r, int slices) {
  std::ostringstream s;
  const double scale = 1.0;  // 1 SVG unit per millimetre
  const double w = r.cells[0] * r.resolution * 1000.0 * scale, h = r.cells[1] * r.resolution * 1000.0 * scale;
  const double title_w = std::max(w + 20, 560.0);  // room for the caption
  if (r.inside.empty()) return "<svg xmlns='http://www.w3.org/2000/svg'/>\n";
  if (r.robot == RobotType::planar) {
    s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << num(title_w) << "' height='" << num(h + 40)
      << "' viewBox='-10 -30 " << num(title_w) << " " << num(h + 40) << "'>\n"
      << "<text x='0' y='-12' font-size='12'>planar translational workspace at phi = " << num(r.phi)
      << " rad: area " << num(r.measure * 1e6) << " mm^2 (" << num(r.resolution * 1000) << " mm cells)</text>\n"
      << "<g fill='steelblue' shape-rendering='crispEdges'>";
    panel(s, r, 0, 0, 0, scale);
    s << "</g>\n</svg>\n";
    return s.str();
  }
  // CDR: horizontal slices through the occupied height range.
  int zlo = r.cells[2], zhi = -1;
  const std::size_t per = static_cast<std::size_t>(r.cells[0]) * static_cast<std::size_t>(r.cells[1]);
  for (int z = 0; z < r.cells[2]; ++z)
    if (std::any_of(r.inside.begin() + static_cast<long>(z * per), r.inside.begin() + static_cast<long>((z + 1) * per),
                    [](std::uint8_t v) { return v != 0; })) {
      zlo = std::min(zlo, z);
      zhi = std::max(zhi, z);
    }
  if (zhi < 0) return "<svg xmlns='http://www.w3.org/2000/svg'/>\n";
  slices = std::max(1, std::min(slices, zhi - zlo + 1));
  const int cols = std::min(slices, 3), rows = (slices + cols - 1) / cols;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << num(cols * (w + 20)) << "' height='"
    << num(rows * (h + 40) + 30) << "'>\n<text x='10' y='18' font-size='14'>CDR workspace: volume "
    << num(r.measure * 1e9) << " mm^3 (" << num(r.resolution * 1000) << " mm cells, interference "
    << (r.interference ? "on" : "off") << ")</text>\n";
  for (int k = 0; k < slices; ++k) {
    const int iz = slices == 1 ? zlo : zlo + (zhi - zlo) * (2 * k + 1) / (2 * slices);
    const double ox = 10 + (k % cols) * (w + 20), oy = 30 + (k / cols) * (h + 40) + 20;
    s << "<text x='" << num(ox) << "' y='" << num(oy - 5) << "' font-size='12'>z = "
      << num(r.centre(0, 0, iz).z() * 1000) << " mm</text>\n<rect x='" << num(ox) << "' y='" << num(oy)
      << "' width='" << num(w) << "' height='" << num(h) << "' fill='none' stroke='gray'/>\n<g fill='steelblue' shape-rendering='crispEdges'>";
    panel(s, r, iz, ox, oy, scale);
    s << "</g>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace contimo
