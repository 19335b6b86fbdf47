#include "cmd_design.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "cmd_calibration.hpp"
#include "contimo/design_study.hpp"
#include "contimo_cli/json_output.hpp"
#include "contimo/planar_alpha_workspace.hpp"
#include "stop_signal.hpp"
#include "svg_panel.hpp"

namespace contimo::cli {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// NAME=FROM:TO:STEP; alpha is given in degrees (as the CDR paper states it) and converted to rad here.
DesignSweep parse_sweep(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw CLI::ValidationError("--sweep", "expected NAME=FROM:TO:STEP, got '" + text + "'");
  DesignSweep s;
  s.name = text.substr(0, eq);
  std::istringstream in(text.substr(eq + 1));
  char c1 = 0, c2 = 0;
  if (!(in >> s.from >> c1 >> s.to >> c2 >> s.step) || c1 != ':' || c2 != ':' || !(in >> std::ws).eof())
    throw CLI::ValidationError("--sweep", "expected NAME=FROM:TO:STEP with numbers, got '" + text + "'");
  if (s.name == "alpha") {
    s.from *= kDeg;
    s.to *= kDeg;
    s.step *= kDeg;
  }
  return s;
}

std::string study_csv(const DesignStudyResult& r) {
  std::ostringstream s;
  s.precision(10);
  for (const std::string& n : r.names) s << n << (n == "alpha" ? "_rad," : "_m,");
  s << (r.robot == RobotType::cdr ? "volume_m3" : "area_m2") << ",cells,rejected_by_interference\n";
  for (const DesignPoint& d : r.designs) {
    for (double v : d.values) s << v << ",";
    s << d.measure << "," << d.cells << "," << d.rejected_by_interference << "\n";
  }
  return s.str();
}

double shown(const std::string& name, double v) { return name == "alpha" ? v / kDeg : v * 1e3; }
std::string unit_label(const std::string& name) { return name == "alpha" ? name + " [deg]" : name + " [mm]"; }

std::string svg_open(double w, double h, const std::string& title) {
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h << "' font-family='sans-serif'>\n"
    << "<rect width='100%' height='100%' fill='white'/>\n<text x='20' y='24' font-size='15' font-weight='bold'>"
    << svg::escape(title) << "</text>\n";
  return o.str();
}

// The alpha-L map (CDR paper Fig. 4b): one cell per design coloured by volume, the optimum marked.
std::string volume_map_svg(const DesignStudyResult& r, const std::string& note) {
  std::vector<double> xs, ys;
  for (const DesignPoint& d : r.designs) {
    xs.push_back(shown(r.names[0], d.values[0]));
    ys.push_back(shown(r.names[1], d.values[1]));
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  const double dx = xs.size() > 1 ? xs[1] - xs[0] : 1.0, dy = ys.size() > 1 ? ys[1] - ys[0] : 1.0;
  double vmax = 0.0;
  for (const DesignPoint& d : r.designs) vmax = std::max(vmax, d.measure);
  std::ostringstream o;
  o << svg_open(780, 560, "CDR workspace volume over alpha and L") << "<text x='20' y='42' font-size='12'>"
    << svg::escape(note) << "</text>\n";
  svg::Panel p(o, {80, 70, 520, 420}, xs.front() - dx / 2, xs.back() + dx / 2, ys.front() - dy / 2, ys.back() + dy / 2);
  for (const DesignPoint& d : r.designs) {
    const double x = shown(r.names[0], d.values[0]), y = shown(r.names[1], d.values[1]);
    p.cell(x - dx / 2, y - dy / 2, x + dx / 2, y + dy / 2, svg::ramp(vmax > 0 ? d.measure / vmax : 0.0));
  }
  p.frame("volume [mm^3] (colour: 0 .. " + svg::num(vmax * 1e9) + ")", unit_label(r.names[0]), unit_label(r.names[1]));
  if (r.optimum >= 0) {
    const DesignPoint& best = r.designs[static_cast<std::size_t>(r.optimum)];
    p.marker(shown(r.names[0], best.values[0]), shown(r.names[1], best.values[1]), "");
    o << "<text x='80' y='540' font-size='12' fill='#c00'>optimum (red dot): " << unit_label(r.names[0]) << " "
      << svg::num(shown(r.names[0], best.values[0])) << ", " << unit_label(r.names[1]) << " "
      << svg::num(shown(r.names[1], best.values[1])) << ": " << svg::num(best.measure * 1e9) << " mm^3</text>\n";
  }
  for (int k = 0; k <= 10; ++k)  // colour bar
    o << "<rect x='640' y='" << 470 - 40 * k << "' width='20' height='40' fill='" << svg::ramp(k / 10.0) << "'/>"
      << "<text x='666' y='" << 494 - 40 * k << "' font-size='10'>" << svg::num(vmax * 1e9 * k / 10.0) << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

// A curve of the best measure per value of one parameter (CDR paper Fig. 4c: L-Vmax), the maximum marked.
std::string best_curve_svg(const DesignStudyResult& r, std::size_t along, const std::string& title, const std::string& note) {
  std::map<double, double> best;
  for (const DesignPoint& d : r.designs)
    if (d.status == Status::ok) {
      double& b = best[d.values[along]];
      b = std::max(b, d.measure);
    }
  const double scale = r.robot == RobotType::cdr ? 1e9 : 1e6;
  std::vector<std::pair<double, double>> pts;
  double ymax = 0.0;
  for (const auto& [v, m] : best) {
    pts.emplace_back(shown(r.names[along], v), m * scale);
    ymax = std::max(ymax, m * scale);
  }
  std::ostringstream o;
  o << svg_open(720, 480, title) << "<text x='20' y='42' font-size='12'>" << svg::escape(note) << "</text>\n";
  if (!pts.empty()) {
    svg::Panel p(o, {90, 70, 580, 340}, pts.front().first, pts.back().first, 0.0, ymax * 1.1);
    p.frame(r.robot == RobotType::cdr ? "largest volume [mm^3]" : "area [mm^2]", unit_label(r.names[along]), "");
    p.line(pts, "#1f5fbf");
    const auto top = std::max_element(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    p.marker(top->first, top->second, "");
    o << "<text x='90' y='460' font-size='12' fill='#c00'>maximum (red dot) at " << unit_label(r.names[along]) << " "
      << svg::num(top->first) << ": " << svg::num(top->second) << (r.robot == RobotType::cdr ? " mm^3" : " mm^2")
      << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

// The planar workspace contours per r_Base (planar paper Fig. 4): boundary cells, up to 8 designs and the optimum.
std::string contours_svg(const DesignStudyResult& r, const std::string& note) {
  double span = 0.05;
  for (const DesignPoint& d : r.designs)
    for (const Eigen::Vector2d& b : d.boundary) span = std::max(span, b.cwiseAbs().maxCoeff());
  span *= 1.1e3;
  std::ostringstream o;
  o << svg_open(900, 640, "planar translational workspace per r_base") << "<text x='20' y='42' font-size='12'>"
    << svg::escape(note) << "</text>\n";
  svg::Panel p(o, {80, 70, 500, 500}, -span, span, -span, span);
  p.frame("boundary (cell centres)", "x [mm]", "y [mm]");
  std::vector<std::size_t> chosen;
  const std::size_t n = r.designs.size(), every = std::max<std::size_t>(1, (n + 7) / 8);
  for (std::size_t i = 0; i < n; i += every) chosen.push_back(i);
  if (r.optimum >= 0 && std::find(chosen.begin(), chosen.end(), static_cast<std::size_t>(r.optimum)) == chosen.end())
    chosen.push_back(static_cast<std::size_t>(r.optimum));
  int row = 0;
  for (std::size_t i : chosen) {
    const DesignPoint& d = r.designs[i];
    const std::string colour = svg::ramp(n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.5);
    std::vector<std::pair<double, double>> pts;
    for (const Eigen::Vector2d& b : d.boundary) pts.emplace_back(b.x() * 1e3, b.y() * 1e3);
    p.dots(pts, colour);
    o << "<rect x='600' y='" << 80 + 18 * row << "' width='12' height='12' fill='" << colour << "'/><text x='618' y='"
      << 91 + 18 * row << "' font-size='11'>" << svg::num(d.values[0] * 1e3) << " mm: " << svg::num(d.measure * 1e6)
      << " mm^2" << (static_cast<int>(i) == r.optimum ? " (max)" : "") << "</text>\n";
    ++row;
  }
  o << "</svg>\n";
  return o.str();
}

std::vector<std::string> write_pictures(const DesignStudyResult& r, const std::string& dir, const std::string& note) {
  std::vector<std::string> out;
  auto put = [&](const std::string& name, const std::string& text) {
    const std::string path = dir + "/" + name;
    write_text(path, text);
    out.push_back(path);
  };
  if (r.robot == RobotType::planar) {
    put("planar-contours.svg", contours_svg(r, note));
    put("planar-area-curve.svg", best_curve_svg(r, 0, "planar workspace area per r_base", note));
    return out;
  }
  if (r.names.size() == 2) put("cdr-volume-map.svg", volume_map_svg(r, note));
  const auto L = std::find(r.names.begin(), r.names.end(), "L");
  const std::size_t along = L != r.names.end() ? static_cast<std::size_t>(L - r.names.begin()) : 0;
  put("cdr-" + r.names[along] + "-Vmax.svg",
      best_curve_svg(r, along, "CDR: largest workspace volume per " + r.names[along], note));
  return out;
}

}  // namespace

CLI::App* add_design_command(CLI::App& app, DesignOptions& o) {
  auto* d = app.add_subcommand(
      "design",
      "Design study: the workspace of every design of a parameter sweep and the optimum. A daemon job (progress,\n"
      "Ctrl-C cancels), cut into one slice per daemon instance when several serve; --local runs it here.\n"
      "  cdr:    --sweep alpha=45:85:1 (degrees) --sweep L=0.040:0.080:0.001 (m)   (CDR paper §2.2, Fig. 4)\n"
      "  planar: --sweep r_base=0.20:0.35:0.005 (m) [--phi P]                      (planar paper §II-C, Fig. 4)\n"
      "Other parameters come from the robot file; the CDR keeps the file's d_op,min = q_min cos(alpha), the slider\n"
      "travel and (--hold) the tube length D or the translator's length 2L + D. JSON output is SI (rad, m, m^3, m^2).");
  d->add_option("--sweep", o.sweeps, "NAME=FROM:TO:STEP (alpha in degrees; L and r_base in m); repeat for two")
      ->required();
  d->add_option("--resolution", o.resolution, "Workspace grid spacing [m] (default 0.01 for cdr, 0.002 for planar; a daemon job: at least 0.001)")
      ->check(CLI::Range(1e-4, 0.1));
  d->add_option("--phi", o.phi, "Planar: platform orientation [rad]")->capture_default_str();
  d->add_option("--interference", o.interference,
                "CDR: the interference checks of the robot file (tube clearance; structural ones if it turns them on)")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  d->add_option("--structural", o.structural,
                "CDR: the structural interferences (solver/constrained/CDR-INTERFERENCE.md), overriding the robot file")
      ->check(CLI::IsMember({"on", "off"}));
  d->add_option("--box", o.box, "CDR: the design cuboid Omega_initial bounds the workspace, overriding the robot file")
      ->check(CLI::IsMember({"on", "off"}));
  d->add_option("--hold", o.hold, "CDR, while L changes: keep the tube length D, or the translator length 2L + D")
      ->check(CLI::IsMember({"tube", "translator"}))->capture_default_str();
  d->add_option("--csv", o.csv, "Write the table of designs here");
  d->add_option("--svg-dir", o.svg_dir, "Write the pictures into this directory (it must exist)");
  d->add_option("--instances", o.instances,
                "Daemon: wait (up to 10 s) until this many instances serve, then cut the study into one slice each\n"
                "(default: the instances on the status topic within one status period, 1.2 s)")
      ->check(CLI::Range(1, 64));
  d->add_option("--threads", o.threads, "--local: designs evaluated at once (a daemon uses its --job-threads)")->check(CLI::Range(1, 64))->capture_default_str();
  d->add_option("--method", o.method,
                "Planar: the workspace by grid cells (IK per cell), or by the planar paper's method: leg point clouds\n"
                "from 1-degree joint grids, alpha shapes (CGAL) and their intersection")
      ->check(CLI::IsMember({"grid", "alpha"}))->capture_default_str();
  d->add_option("--alpha", o.alpha, "Planar, --method alpha: alpha-disk radius [m] (the paper's alpha = 5, in mm)")
      ->check(CLI::Range(1e-4, 1.0))->capture_default_str();
  d->fallthrough();
  return d;
}

int run_design(Backend& backend, const std::string& robot, const DesignOptions& o, bool json, bool local) {
  const RobotDescription base = backend.describe(robot);
  DesignStudyRequest req;
  for (const std::string& s : o.sweeps) req.sweeps.push_back(parse_sweep(s));
  req.resolution = o.resolution.value_or(base.type == RobotType::cdr ? 0.01 : 0.002);
  req.phi = o.phi;
  req.interference = o.interference == "on";
  req.hold = o.hold == "tube" ? CdrHold::tube_length : CdrHold::translator_length;
  req.threads = o.threads;
  if (!o.structural.empty()) req.structural = o.structural == "on";
  if (!o.box.empty()) req.workspace_box = o.box == "on";
  const bool alpha = o.method == "alpha";
  if (alpha && base.type != RobotType::planar) throw std::runtime_error("design: --method alpha is for the planar robot");
  if (alpha && local) {
    AlphaWorkspaceRequest a;
    a.phi = o.phi;
    a.alpha = o.alpha;
    req.measure = alpha_shape_measure(a);
  }
  std::atomic<bool>& stop = stop_requested();
  auto bar = [](double fraction, double elapsed_s) { progress_line(fraction, elapsed_s); };
  Backend::DesignSlices slices;
  const DesignStudyResult r =
      local ? run_design_study(base, req, &stop,
                               [&](std::size_t done, std::size_t total, double t) {
                                 bar(total ? static_cast<double>(done) / static_cast<double>(total) : 1.0, t);
                               })
            : backend.design(robot, req, {alpha, o.alpha, static_cast<std::size_t>(o.instances)}, bar, &stop, &slices);
  progress_line(1.0, r.elapsed_s);
  end_progress_line();
  if (r.status == Status::cancelled) {
    std::fprintf(stderr, "contimo: design study cancelled (%s)\n", r.message.c_str());
    return 130;
  }
  if (r.status != Status::ok) throw std::runtime_error("design: " + r.message);
  for (const DesignPoint& d : r.designs)
    if (d.status != Status::ok) throw std::runtime_error("design: a design failed: " + d.message);

  const bool cdr = base.type == RobotType::cdr;
  CdrInterference in = cdr ? base.cdr().interference : CdrInterference{};
  in.structural = req.structural.value_or(in.structural);
  in.workspace_box = req.workspace_box.value_or(in.workspace_box);
  std::ostringstream note;
  note << base.name << ", " << r.designs.size() << " designs, ";
  if (alpha) note << "alpha shapes (radius " << o.alpha * 1e3 << " mm, 1 deg joint grids)";
  else note << req.resolution * 1e3 << " mm cells";
  if (cdr)
    note << ", interference " << (req.interference ? (in.structural ? "tubes + structural" : "tubes") : "off")
         << (in.workspace_box ? ", in Omega_initial" : "") << ", holding " << (o.hold == "tube" ? "D" : "2L + D");
  else
    note << ", phi = " << req.phi << " rad";
  std::vector<std::string> pictures;
  if (!o.svg_dir.empty()) pictures = write_pictures(r, o.svg_dir, note.str());
  if (!o.csv.empty()) write_text(o.csv, study_csv(r));

  if (json) {
    nlohmann::json j = {{"robot", base.name}, {"command", "design"}, {"resolution_m", req.resolution},
                        {"elapsed_s", r.elapsed_s}, {"units", "SI (rad, m, m^3, m^2)"}};
    if (cdr) {
      j["interference"] = req.interference;
      j["structural"] = in.structural;
      j["workspace_box"] = in.workspace_box;
      j["hold"] = o.hold == "tube" ? "tube_length" : "translator_length";
    } else {
      j["phi_rad"] = req.phi;
      j["method"] = alpha ? "alpha_shapes" : "grid";
      if (alpha) j["alpha_m"] = o.alpha;
    }
    j.update(design_object(r));  // designs and optimum, as the gateway gives them
    if (!o.csv.empty()) j["csv"] = o.csv;
    if (!pictures.empty()) j["svg"] = pictures;
    if (!local) {  // where the daemon jobs ran: one slice per instance
      j["slices"] = nlohmann::json::array();
      for (std::size_t k = 0; k < slices.instances.size(); ++k)
        j["slices"].push_back({{"instance", slices.instances[k]}, {"designs", slices.designs[k]}});
    }
    std::cout << j.dump() << std::endl;
    return 0;
  }
  std::printf("%s: %zu designs in %.1f s\n", note.str().c_str(), r.designs.size(), r.elapsed_s);
  if (slices.instances.size() > 1) {
    std::printf("spread over %zu daemons:", slices.instances.size());
    for (std::size_t k = 0; k < slices.instances.size(); ++k)
      std::printf("%s %s (%zu designs)", k ? "," : "", slices.instances[k].c_str(), slices.designs[k]);
    std::printf("\n");
  }
  if (r.optimum >= 0) {
    const DesignPoint& b = r.designs[static_cast<std::size_t>(r.optimum)];
    std::printf("optimum:");
    for (std::size_t k = 0; k < r.names.size(); ++k)
      std::printf(" %s = %g %s", r.names[k].c_str(), shown(r.names[k], b.values[k]), r.names[k] == "alpha" ? "deg" : "mm");
    if (cdr) std::printf(": volume %.4g mm^3\n", b.measure * 1e9);
    else std::printf(": area %.6g mm^2\n", b.measure * 1e6);
  }
  if (!o.csv.empty()) std::printf("wrote %s\n", o.csv.c_str());
  for (const std::string& p : pictures) std::printf("wrote %s\n", p.c_str());
  return 0;
}

}  // namespace contimo::cli
