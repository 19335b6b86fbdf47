// The planar paper's workspace method (§II-C): leg point clouds from the discretised joint spaces, CGAL alpha
// shapes around them, their intersection. See contimo/planar_alpha_workspace.hpp and solver/constrained/README.md.
#include "contimo/planar_alpha_workspace.hpp"

#include <CGAL/Alpha_shape_2.h>
#include <CGAL/Alpha_shape_face_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "planar_model.hpp"

namespace contimo {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;
using Tds = CGAL::Triangulation_data_structure_2<CGAL::Alpha_shape_vertex_base_2<K>, CGAL::Alpha_shape_face_base_2<K>>;
using AlphaShape = CGAL::Alpha_shape_2<CGAL::Delaunay_triangulation_2<K, Tds>>;
using Vec2 = Eigen::Vector2d;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

Eigen::Matrix2d rotation(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}

// Leg i's cloud: the platform centre for every sample of the bending angle and the passive joint at M_i within
// their limits, whose actuation and passive joint at P_i (fixed by phi) are within limits too. The paper keeps
// only points within l_st + l_C of (CF)_0's origin.
std::vector<Point> leg_cloud(const PlanarModel& m, int i, const AlphaWorkspaceRequest& r) {
  const PlanarParams& p = m.description().planar();
  const PlanarChain& c = p.chains[static_cast<std::size_t>(i)];
  const Vec2 offset = m.joint_p(i, Vec3(0.0, 0.0, r.phi));  // centre -> P_i at this orientation
  const double reach = c.link_length + c.segment_length;
  const int nt = static_cast<int>(std::floor(2.0 * p.max_bending / r.joint_step + 1e-9));
  const int nb = static_cast<int>(std::floor((p.passive_max - p.passive_min) / r.joint_step + 1e-9));
  std::vector<Point> out;
  out.reserve(static_cast<std::size_t>((nt + 1) * (nb + 1)));
  for (int a = 0; a <= nt; ++a) {
    const double theta = -p.max_bending + a * r.joint_step;
    double dl = 0.0;
    if (!m.actuator(i).displacement(theta / c.segment_length, dl) || dl < p.actuator.min || dl > p.actuator.max) continue;
    const Vec2 mi = m.joint_m(i, theta);
    const Vec2 tangent = rotation(c.orientation) * Vec2(std::sin(theta), std::cos(theta));
    for (int b = 0; b <= nb; ++b) {
      const Vec2 link = rotation(p.passive_min + b * r.joint_step) * tangent;  // the joint at M_i is this angle
      const Vec2 pi = mi + c.link_length * link;
      const Vec2 centre = pi - offset;
      const double at_p = std::atan2(cross(link, -offset), link.dot(-offset));
      if (at_p < p.passive_min || at_p > p.passive_max || centre.norm() > reach) continue;
      out.emplace_back(centre.x(), centre.y());
    }
  }
  return out;
}

bool inside(const AlphaShape& s, const Point& q) {
  const AlphaShape::Face_handle f = s.locate(q);
  return f != AlphaShape::Face_handle() && !s.is_infinite(f) && s.classify(f) == AlphaShape::INTERIOR;
}

double area(const AlphaShape& s) {
  double a = 0.0;
  for (auto f = s.finite_faces_begin(); f != s.finite_faces_end(); ++f)
    if (s.classify(f) == AlphaShape::INTERIOR) a += std::abs(CGAL::to_double(s.triangle(f).area()));
  return a;
}

}  // namespace

AlphaWorkspaceResult planar_alpha_workspace(const RobotModel& model, const AlphaWorkspaceRequest& r,
                                            const std::atomic<bool>* cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  AlphaWorkspaceResult out;
  const auto* m = dynamic_cast<const PlanarModel*>(&model);
  if (!m) {
    out.message = "the alpha-shape workspace is the planar robot's (planar paper §II-C)";
    return out;
  }
  if (!std::isfinite(r.phi) || !(r.alpha >= 1e-4 && r.alpha <= 1.0) || !(r.joint_step >= 1e-3 && r.joint_step <= 0.2)) {
    out.message = "phi must be finite, alpha in [0.0001, 1] m and the joint step in [0.001, 0.2] rad";
    return out;
  }
  const auto cancelled = [&] { return cancel && cancel->load(); };
  const double alpha2 = r.alpha * r.alpha;  // CGAL's alpha is the squared radius
  std::array<std::vector<Point>, 3> clouds;
  std::array<std::unique_ptr<AlphaShape>, 3> legs;
  for (int i = 0; i < 3; ++i) {
    auto& cloud = clouds[static_cast<std::size_t>(i)];
    cloud = leg_cloud(*m, i, r);
    out.leg_points[static_cast<std::size_t>(i)] = cloud.size();
    legs[static_cast<std::size_t>(i)] =
        std::make_unique<AlphaShape>(cloud.begin(), cloud.end(), K::FT(alpha2), AlphaShape::REGULARIZED);
    out.leg_area[static_cast<std::size_t>(i)] = area(*legs[static_cast<std::size_t>(i)]);
    if (cancelled()) break;
  }
  std::vector<Point> common;
  for (std::size_t i = 0; i < 3 && !cancelled(); ++i)
    for (const Point& q : clouds[i]) {
      bool all = true;
      for (std::size_t j = 0; j < 3 && all; ++j) all = j == i || inside(*legs[j], q);
      if (all) common.push_back(q);
    }
  out.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (cancelled()) {
    out.status = Status::cancelled;
    out.message = "cancelled";
    return out;
  }
  out.points = common.size();
  if (!common.empty()) {
    const AlphaShape shape(common.begin(), common.end(), K::FT(alpha2), AlphaShape::REGULARIZED);
    out.area = area(shape);
    for (auto e = shape.alpha_shape_edges_begin(); e != shape.alpha_shape_edges_end(); ++e) {
      const K::Segment_2 s = shape.segment(*e);
      out.boundary.emplace_back(s.source().x(), s.source().y());
    }
  }
  out.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.status = Status::ok;
  return out;
}

DesignMeasureFn alpha_shape_measure(AlphaWorkspaceRequest request) {
  return [request](const RobotDescription& design, const std::atomic<bool>* cancel) {
    DesignPoint d;
    try {
      const AlphaWorkspaceResult w = planar_alpha_workspace(*make_model(design), request, cancel);
      d.status = w.status;
      d.message = w.message;
      d.measure = w.area;
      d.cells = w.points;
      d.boundary = w.boundary;
    } catch (const std::exception& e) {
      d.status = Status::invalid_request;
      d.message = e.what();
    }
    return d;
  };
}

}  // namespace contimo
