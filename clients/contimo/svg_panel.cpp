#include "svg_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace contimo::cli::svg {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::string ramp(double u) {
  u = std::clamp(u, 0.0, 1.0);
  const double stops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  const double s = u * 4.0;
  const int k = std::min(3, static_cast<int>(s));
  const double f = s - k;
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(stops[k][0] + f * (stops[k + 1][0] - stops[k][0])),
                static_cast<int>(stops[k][1] + f * (stops[k + 1][1] - stops[k][1])),
                static_cast<int>(stops[k][2] + f * (stops[k + 1][2] - stops[k][2])));
  return buf;
}

Panel::Panel(std::ostringstream& o, Box b, double x0, double x1, double y0, double y1)
    : o_(o), b_(b), x0_(x0), x1_(x1 > x0 ? x1 : x0 + 1.0), y0_(y0), y1_(y1 > y0 ? y1 : y0 + 1.0) {}

void Panel::frame(const std::string& title, const std::string& xlabel, const std::string& ylabel) {
  o_ << "<rect x='" << b_.x << "' y='" << b_.y << "' width='" << b_.w << "' height='" << b_.h
     << "' fill='none' stroke='#888'/>\n";
  o_ << "<text x='" << b_.x << "' y='" << b_.y - 6 << "' font-size='13'>" << escape(title) << "</text>\n";
  o_ << "<text x='" << b_.x + b_.w / 2 << "' y='" << b_.y + b_.h + 28 << "' font-size='11' text-anchor='middle'>"
     << escape(xlabel) << "</text>\n";
  o_ << "<text x='" << b_.x - 44 << "' y='" << b_.y + b_.h / 2 << "' font-size='11' transform='rotate(-90 "
     << b_.x - 44 << " " << b_.y + b_.h / 2 << ")' text-anchor='middle'>" << escape(ylabel) << "</text>\n";
  for (int i = 0; i <= 4; ++i) {
    const double xv = x0_ + (x1_ - x0_) * i / 4, yv = y0_ + (y1_ - y0_) * i / 4;
    o_ << "<text x='" << px(xv) << "' y='" << b_.y + b_.h + 14 << "' font-size='10' text-anchor='middle'>" << num(xv)
       << "</text>\n";
    o_ << "<text x='" << b_.x - 4 << "' y='" << py(yv) + 3 << "' font-size='10' text-anchor='end'>" << num(yv)
       << "</text>\n";
  }
}
void Panel::line(const std::vector<std::pair<double, double>>& pts, const std::string& colour) {
  o_ << "<polyline fill='none' stroke='" << colour << "' stroke-width='1.5' points='";
  for (const auto& p : pts) o_ << px(p.first) << "," << py(p.second) << " ";
  o_ << "'/>\n";
}
void Panel::limit(double y, const std::string& label) {
  o_ << "<line x1='" << b_.x << "' x2='" << b_.x + b_.w << "' y1='" << py(y) << "' y2='" << py(y)
     << "' stroke='#c00' stroke-dasharray='5,4'/>\n";
  o_ << "<text x='" << b_.x + b_.w - 4 << "' y='" << py(y) - 3 << "' font-size='10' fill='#c00' text-anchor='end'>"
     << escape(label) << "</text>\n";
}
void Panel::marker(double x, double y, const std::string& label) {
  o_ << "<circle cx='" << px(x) << "' cy='" << py(y) << "' r='5' fill='#c00'/>\n";
  o_ << "<text x='" << px(x) + 8 << "' y='" << py(y) << "' font-size='11' fill='#c00'>" << escape(label) << "</text>\n";
}

void Panel::cell(double x0, double y0, double x1, double y1, const std::string& colour) {
  o_ << "<rect x='" << num(std::min(px(x0), px(x1))) << "' y='" << num(std::min(py(y0), py(y1))) << "' width='"
     << num(std::abs(px(x1) - px(x0))) << "' height='" << num(std::abs(py(y1) - py(y0))) << "' fill='" << colour
     << "'/>\n";
}

void Panel::dots(const std::vector<std::pair<double, double>>& pts, const std::string& colour) {
  o_ << "<g fill='" << colour << "'>";
  for (const auto& p : pts) o_ << "<circle cx='" << num(px(p.first)) << "' cy='" << num(py(p.second)) << "' r='1'/>";
  o_ << "</g>\n";
}

}  // namespace contimo::cli::svg
