#include "contimo/workspace.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "cdr_geometry.hpp"
#include "cdr_interference.hpp"
#include "cdr_model.hpp"

namespace contimo {
namespace {

using Clock = std::chrono::steady_clock;

// The CDR bounding box: heights and horizontal reach over every slider position and bending angle.
void cdr_box(const CdrParams& p, Vec3& lo, Vec3& hi) {
  double hmin = 1e9, hmax = -1e9, rho_max = 0.0;
  for (int k = 0; k <= 400; ++k) {
    const double t = p.max_bending * k / 400.0;
    const double h = 2 * p.joint_length * arc::sinc(t) + p.tube_length * std::cos(t);
    const double rho = 2 * p.joint_length * arc::versinc(t) + p.tube_length * std::sin(t);
    hmin = std::min(hmin, h);
    hmax = std::max(hmax, h);
    rho_max = std::max(rho_max, rho);
  }
  double r = 0.0;
  for (double a : p.attach_radius) r = std::max(r, a);
  const double R = p.q_max * std::cos(p.inclination) + rho_max + r;
  const double s = std::sin(p.inclination);
  lo = Vec3(-R, -R, p.q_min * s - hmax);
  hi = Vec3(R, R, p.q_max * s - hmin);
}

// The planar bounding box at orientation phi: the centre is within the reach of every chain.
void planar_box(const PlanarParams& p, double phi, Vec3& lo, Vec3& hi) {
  lo = Vec3(-1e9, -1e9, phi);
  hi = Vec3(1e9, 1e9, phi);
  for (std::size_t i = 0; i < 3; ++i) {
    const PlanarChain& pc = p.chains[i];
    const double reach = pc.segment_length + pc.tip_extension + pc.link_length;
    const Eigen::Vector2d b(pc.base[0], pc.base[1]);
    const double a = pc.joint_angle + phi;
    const Eigen::Vector2d c = b - pc.joint_radius * Eigen::Vector2d(std::cos(a), std::sin(a));
    lo.head<2>() = lo.head<2>().cwiseMax((c.array() - reach).matrix());
    hi.head<2>() = hi.head<2>().cwiseMin((c.array() + reach).matrix());
  }
}

// 0: outside the limits; 1: inside; 2: inside the limits but every root combination interferes.
int cdr_cell(const CdrModel& m, const std::array<cdr::Chain, 3>& chains, const Vec3& P, bool interference) {
  const CdrParams& p = m.description().cdr();
  std::array<std::array<cdr::Vec2, CdrModel::kMaxRoots>, 3> w;
  std::array<std::array<double, CdrModel::kMaxRoots>, 3> q;
  std::array<int, 3> n{};
  std::array<CdrModel::ChainRoot, CdrModel::kMaxRoots> roots;
  if (p.interference.workspace_box) {
    // The design cuboid bounds the workspace itself (CDR paper §2.2), interference checks or not.
    Vec3 lo, hi;
    cdr::workspace_box(p, lo, hi);
    if ((P - lo).minCoeff() < 0.0 || (hi - P).minCoeff() < 0.0) return 0;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec3 c = P + chains[i].attach;
    // Cheap necessary condition first: the tip is at most the straight length 2L + D from the guideway segment.
    const double qs = std::clamp(c.dot(chains[i].u), p.q_min, p.q_max), reach = 2 * p.joint_length + p.tube_length;
    if ((c - qs * chains[i].u).squaredNorm() > reach * reach) return 0;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec3 c = P + chains[i].attach;
    const int found = m.chain_roots(static_cast<int>(i), c, roots);
    for (int r = 0; r < found; ++r) {
      const auto& cr = roots[static_cast<std::size_t>(r)];
      if (cr.q < p.q_min || cr.q > p.q_max || cr.theta > p.max_bending) continue;
      const Eigen::Vector2d d = c.head<2>() - cr.q * chains[i].u.head<2>();
      const double dn = d.norm();
      w[i][static_cast<std::size_t>(n[i])] = dn > 1e-12 ? Eigen::Vector2d(cr.theta * d / dn) : Eigen::Vector2d::Zero();
      q[i][static_cast<std::size_t>(n[i])] = cr.q;
      ++n[i];
    }
    if (n[i] == 0) return 0;
  }
  if (!interference) return 1;
  // Any combination of feasible roots (working modes) whose tubes keep clear, and, with the structural model,
  // whose translators keep clear of each other and of the guideways, makes the cell feasible.
  const bool structural = p.interference.structural;
  for (int a = 0; a < n[0]; ++a)
    for (int b = 0; b < n[1]; ++b)
      for (int c = 0; c < n[2]; ++c) {
        const std::array<int, 3> k{a, b, c};
        std::array<cdr::TubeAxis, 3> ax;
        for (std::size_t i = 0; i < 3; ++i)
          ax[i] = cdr::tube_axis(p, chains[i], q[i][static_cast<std::size_t>(k[i])], w[i][static_cast<std::size_t>(k[i])]);
        if (!(cdr::tube_clearance(p, ax[0], ax[1]) >= 0.0 && cdr::tube_clearance(p, ax[0], ax[2]) >= 0.0 &&
              cdr::tube_clearance(p, ax[1], ax[2]) >= 0.0))
          continue;
        if (!structural) return 1;
        const std::array<double, 3> qs{q[0][static_cast<std::size_t>(a)], q[1][static_cast<std::size_t>(b)],
                                       q[2][static_cast<std::size_t>(c)]};
        const std::array<cdr::Vec2, 3> ws{w[0][static_cast<std::size_t>(a)], w[1][static_cast<std::size_t>(b)],
                                          w[2][static_cast<std::size_t>(c)]};
        if (cdr::structural_interference(p, chains, qs, ws, P).kind == cdr::InterferenceKind::none) return 1;
      }
  return 2;
}

// The grid of a request: cells centred on multiples of the resolution over the robot's bounding box, so grids
// of different extents agree cell by cell.
void grid(const RobotModel& model, const WorkspaceRequest& req, Vec3& origin, std::array<int, 3>& cells) {
  const double res = req.resolution;
  Vec3 lo, hi;
  const bool cdr = model.type() == RobotType::cdr;
  if (cdr) {
    const CdrParams& p = model.description().cdr();
    cdr_box(p, lo, hi);
    if (p.interference.workspace_box) {
      Vec3 blo, bhi;
      cdr::workspace_box(p, blo, bhi);
      lo = lo.cwiseMax(blo);
      hi = hi.cwiseMin(bhi);
    }
  } else planar_box(model.description().planar(), req.phi, lo, hi);
  std::array<int, 3> first{}, last{};
  for (int k = 0; k < (cdr ? 3 : 2); ++k) {
    first[static_cast<std::size_t>(k)] = static_cast<int>(std::floor(lo(k) / res));
    last[static_cast<std::size_t>(k)] = static_cast<int>(std::ceil(hi(k) / res));
  }
  for (int k = 0; k < 3; ++k)
    cells[static_cast<std::size_t>(k)] = last[static_cast<std::size_t>(k)] - first[static_cast<std::size_t>(k)] + 1;
  origin = res * Vec3(first[0], first[1], first[2]);
  if (!cdr) {
    cells[2] = 1;
    origin.z() = req.phi;
  }
}

}  // namespace

bool cdr_position_feasible(const RobotModel& model, const Vec3& position, bool interference) {
  const auto* m = dynamic_cast<const CdrModel*>(&model);
  if (!m || !position.allFinite()) return false;
  return cdr_cell(*m, cdr::chains(m->description().cdr()), position, interference) == 1;
}

std::uint64_t workspace_cells(const RobotModel& model, const WorkspaceRequest& request) {
  if (!(request.resolution >= 1e-4 && request.resolution <= 0.1) || !std::isfinite(request.phi)) return 0;
  Vec3 origin;
  std::array<int, 3> cells{};
  grid(model, request, origin, cells);
  std::uint64_t n = 1;
  for (int c : cells) n *= static_cast<std::uint64_t>(std::max(c, 0));
  return n;
}

WorkspaceResult analyse_workspace(const RobotModel& model, const WorkspaceRequest& req, const std::atomic<bool>* cancel,
                                  const WorkspaceProgressFn& progress) {
  const auto t0 = Clock::now();
  WorkspaceResult out;
  out.robot = model.type();
  out.resolution = req.resolution;
  out.phi = req.phi;
  out.interference = req.interference && model.type() == RobotType::cdr;
  if (!(req.resolution >= 1e-4 && req.resolution <= 0.1) || !std::isfinite(req.phi) || req.threads < 1 || req.threads > 64) {
    out.message = "resolution must be in [0.0001, 0.1] m, phi finite and threads in [1, 64]";
    return out;
  }
  if (model.type() == RobotType::cdr && !model.description().cdr().uniform_guideways()) {
    // The CDR cells use one guideway inclination and no slider offsets (cdr_geometry.hpp, cdr_box).
    out.message = "the CDR workspace needs one guideway inclination and no slider offsets; this robot file gives "
                  "them per chain (a calibrated CDR)";
    return out;
  }
  const double res = req.resolution;
  const bool cdr = model.type() == RobotType::cdr;
  grid(model, req, out.origin, out.cells);
  const std::size_t nx = static_cast<std::size_t>(out.cells[0]);
  const std::size_t rows = static_cast<std::size_t>(out.cells[1]) * static_cast<std::size_t>(out.cells[2]);
  out.inside.assign(nx * rows, 0);

  std::atomic<bool> stop{false};
  std::atomic<std::size_t> rows_done{0};
  const int threads = req.threads;
  std::vector<std::size_t> rejected(static_cast<std::size_t>(threads), 0);
  const auto* cdr_model = dynamic_cast<const CdrModel*>(&model);
  const auto chains = cdr ? cdr::chains(model.description().cdr()) : std::array<cdr::Chain, 3>{};
  auto work = [&](int t) {
    // Rows interleave across threads; each cell depends only on its centre, so results match any thread count.
    for (std::size_t row = static_cast<std::size_t>(t); row < rows && !stop.load(std::memory_order_relaxed);
         row += static_cast<std::size_t>(threads)) {
      const int iy = static_cast<int>(row % static_cast<std::size_t>(out.cells[1]));
      const int iz = static_cast<int>(row / static_cast<std::size_t>(out.cells[1]));
      std::uint8_t* cells = &out.inside[row * nx];
      for (std::size_t ix = 0; ix < nx; ++ix) {
        const Vec3 c = out.centre(static_cast<int>(ix), iy, iz);
        if (cdr) {
          const int v = cdr_cell(*cdr_model, chains, c, out.interference);
          cells[ix] = v == 1;
          rejected[static_cast<std::size_t>(t)] += v == 2;
        } else {
          cells[ix] = model.ik(IkRequest{Vec3(c.x(), c.y(), req.phi), std::nullopt}).status == Status::ok;
        }
      }
      rows_done.fetch_add(1, std::memory_order_relaxed);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work, t);
  // The calling thread watches: cancel within ~10 ms plus one row, progress every 0.25 s.
  auto last_report = Clock::now();
  auto report = [&] {
    if (progress)
      progress({rows_done.load(), rows, std::chrono::duration<double>(Clock::now() - t0).count()});
    last_report = Clock::now();
  };
  report();
  while (rows_done.load() < rows && !stop.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (cancel && cancel->load()) stop = true;
    if (Clock::now() - last_report >= std::chrono::milliseconds(250)) report();
  }
  for (std::thread& th : pool) th.join();
  out.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (stop.load() && rows_done.load() < rows) {
    out.status = Status::cancelled;
    out.message = "cancelled after " + std::to_string(rows_done.load()) + " of " + std::to_string(rows) + " rows";
    out.inside.clear();
    report();
    return out;
  }
  report();
  for (std::uint8_t v : out.inside) out.count += v;
  for (std::size_t r : rejected) out.rejected_by_interference += r;
  out.measure = static_cast<double>(out.count) * res * res * (cdr ? res : 1.0);
  out.status = Status::ok;
  return out;
}

std::vector<Eigen::Vector2d> WorkspaceResult::boundary() const {
  std::vector<Eigen::Vector2d> pts;
  if (inside.empty()) return pts;
  auto in = [&](int x, int y) { return x >= 0 && y >= 0 && x < cells[0] && y < cells[1] && at(x, y, 0); };
  for (int y = 0; y < cells[1]; ++y)
    for (int x = 0; x < cells[0]; ++x)
      if (in(x, y) && (!in(x - 1, y) || !in(x + 1, y) || !in(x, y - 1) || !in(x, y + 1)))
        pts.push_back(centre(x, y, 0).head<2>());
  return pts;
}

}  // namespace contimo
