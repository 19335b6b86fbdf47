#include "calib_svg.hpp"

#include "svg_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace contimo::cli {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.5g", v);
  return buf;
}

using svg::ramp;

}  // namespace

std::string error_vectors_svg(const std::string& title, const std::vector<ErrorPanel>& panels) {
  const double size = 420, margin = 50;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, longest = 0.0;
  for (const auto& p : panels)
    for (const PoseError& e : p.pairs) {
      x0 = std::min(x0, e.measured.x());
      x1 = std::max(x1, e.measured.x());
      y0 = std::min(y0, e.measured.y());
      y1 = std::max(y1, e.measured.y());
      longest = std::max(longest, (e.predicted - e.measured).head<2>().norm());
    }
  if (!(x1 > x0)) x0 = -0.1, x1 = 0.1;
  if (!(y1 > y0)) y0 = -0.1, y1 = 0.1;
  const double span = std::max(x1 - x0, y1 - y0) * 1.15, cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  // One magnification for every panel, so before and after compare at a glance.
  const double gain = longest > 0.0 ? 0.08 * span / longest : 1.0;
  const double w = panels.size() * (size + margin) + margin, h = size + 2.5 * margin;
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h << "' font-family='sans-serif' font-size='12'>\n"
    << "<rect width='100%' height='100%' fill='white'/>\n<text x='" << margin << "' y='22' font-size='15'>" << title << "</text>\n"
    << "<text x='" << margin << "' y='" << h - 12 << "'>arrows: measured -> model, magnified " << num(gain)
    << "x; longest " << num(longest * 1e3) << " mm; axes in mm</text>\n";
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const double bx = margin + k * (size + margin), by = 1.4 * margin;
    auto px = [&](double x) { return bx + (x - (cx - span / 2)) / span * size; };
    auto py = [&](double y) { return by + size - (y - (cy - span / 2)) / span * size; };
    o << "<rect x='" << bx << "' y='" << by << "' width='" << size << "' height='" << size << "' fill='none' stroke='#888'/>\n"
      << "<text x='" << bx << "' y='" << by - 6 << "'>" << panels[k].label << "</text>\n";
    for (int t = 0; t <= 4; ++t) {
      const double v = cx - span / 2 + span * t / 4, u = cy - span / 2 + span * t / 4;
      o << "<text x='" << px(v) - 12 << "' y='" << by + size + 14 << "' font-size='10'>" << num(v * 1e3) << "</text>"
        << "<text x='" << bx - 40 << "' y='" << py(u) + 4 << "' font-size='10'>" << num(u * 1e3) << "</text>\n";
    }
    for (const PoseError& e : panels[k].pairs) {
      const Vec3 d = (e.predicted - e.measured) * gain;
      o << "<circle cx='" << num(px(e.measured.x())) << "' cy='" << num(py(e.measured.y())) << "' r='1.5' fill='#333'/>"
        << "<line x1='" << num(px(e.measured.x())) << "' y1='" << num(py(e.measured.y())) << "' x2='"
        << num(px(e.measured.x() + d.x())) << "' y2='" << num(py(e.measured.y() + d.y())) << "' stroke='#c0392b'/>\n";
    }
  }
  o << "</svg>\n";
  return o.str();
}

std::string backlash_svg(const std::string& title, const BacklashMap& m) {
  const double size = 480, margin = 60, bar = 20;
  const double w = size + 3 * margin + bar, h = size + 2.2 * margin;
  const double span_x = std::max(1, m.nx) * m.resolution, span_y = std::max(1, m.ny) * m.resolution;
  const double span = std::max(span_x, span_y);
  const double cell = m.resolution / span * size;
  auto px = [&](double x) { return margin + (x - m.x0) / span * size; };
  auto py = [&](double y) { return 1.2 * margin + size - (y - m.y0) / span * size; };
  const double top = m.worst >= 0 ? m.cells[static_cast<std::size_t>(m.worst)].position : 1.0;
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h << "' font-family='sans-serif' font-size='12'>\n"
    << "<rect width='100%' height='100%' fill='white'/>\n<text x='" << margin << "' y='24' font-size='15'>" << title
    << "</text>\n";
  for (const BacklashCell& c : m.cells)
    o << "<rect x='" << num(px(c.x - m.resolution / 2)) << "' y='" << num(py(c.y + m.resolution / 2)) << "' width='"
      << num(cell + 0.3) << "' height='" << num(cell + 0.3) << "' fill='" << ramp(c.position / top) << "'/>\n";
  o << "<rect x='" << margin << "' y='" << 1.2 * margin << "' width='" << size << "' height='" << size
    << "' fill='none' stroke='#888'/>\n";
  for (int t = 0; t <= 4; ++t) {
    const double v = m.x0 + span * t / 4, u = m.y0 + span * t / 4;
    o << "<text x='" << px(v) - 12 << "' y='" << 1.2 * margin + size + 16 << "' font-size='10'>" << num(v * 1e3) << "</text>"
      << "<text x='" << margin - 40 << "' y='" << py(u) + 4 << "' font-size='10'>" << num(u * 1e3) << "</text>\n";
  }
  const double bx = 2 * margin + size;
  for (int k = 0; k < 50; ++k)
    o << "<rect x='" << bx << "' y='" << num(1.2 * margin + size * (1.0 - (k + 1) / 50.0)) << "' width='" << bar
      << "' height='" << num(size / 50 + 0.5) << "' fill='" << ramp((k + 0.5) / 50.0) << "'/>\n";
  o << "<text x='" << bx << "' y='" << 1.2 * margin - 6 << "'>" << num(top * 1e3) << " mm</text>"
    << "<text x='" << bx << "' y='" << 1.2 * margin + size + 14 << "'>0</text>\n";
  if (m.worst >= 0) {
    const BacklashCell& c = m.cells[static_cast<std::size_t>(m.worst)];
    o << "<circle cx='" << num(px(c.x)) << "' cy='" << num(py(c.y)) << "' r='7' fill='none' stroke='red' stroke-width='2'/>"
      << "<text x='" << num(px(c.x) + 10) << "' y='" << num(py(c.y) - 8) << "' fill='red'>max " << num(c.position * 1e3)
      << " mm at (" << num(c.x * 1e3) << ", " << num(c.y * 1e3) << ") mm</text>\n";
  }
  o << "<text x='" << margin << "' y='" << h - 14 << "'>eq. 10: |J| dq, dq = 2 pi r_act n_S / n_spr = " << num(m.displacement.x() * 1e6)
    << ", " << num(m.displacement.y() * 1e6) << ", " << num(m.displacement.z() * 1e6) << " um; phi = " << num(m.phi)
    << " rad; axes in mm</text>\n</svg>\n";
  return o.str();
}

}  // namespace contimo::cli
