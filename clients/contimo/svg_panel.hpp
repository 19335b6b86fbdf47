#pragma once
// The pieces every contimo picture is drawn with (SVG, no dependencies): number formatting, text escaping, a
// colour ramp and a plot panel that scales data into a box and draws axes, lines, markers and filled cells.

#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace contimo::cli::svg {

struct Box {
  double x, y, w, h;  // panel position in the picture [px]
};

std::string num(double v);  //!< 4 significant digits
std::string escape(const std::string& s);
//! A colour from dark blue (0) through green to yellow (1), a perceptually ordered ramp.
std::string ramp(double u);

//! One panel: axes, polylines of (x, y) points scaled into the box, dashed limit lines, markers, cells.
class Panel {
 public:
  Panel(std::ostringstream& o, Box b, double x0, double x1, double y0, double y1);
  double px(double x) const { return b_.x + (x - x0_) / (x1_ - x0_) * b_.w; }
  double py(double y) const { return b_.y + b_.h - (y - y0_) / (y1_ - y0_) * b_.h; }
  void frame(const std::string& title, const std::string& xlabel, const std::string& ylabel);
  void line(const std::vector<std::pair<double, double>>& pts, const std::string& colour);
  void limit(double y, const std::string& label);
  void marker(double x, double y, const std::string& label);
  //! A filled rectangle from data (x0, y0) to (x1, y1).
  void cell(double x0, double y0, double x1, double y1, const std::string& colour);
  //! Small dots at data points.
  void dots(const std::vector<std::pair<double, double>>& pts, const std::string& colour);

 private:
  std::ostringstream& o_;
  Box b_;
  double x0_, x1_, y0_, y1_;
};

}  // namespace contimo::cli::svg
