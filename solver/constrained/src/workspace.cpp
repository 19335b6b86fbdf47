#include "contimo/workspace.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "cdr_cells.hpp"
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

// Whether the CDR is its own mirror image in the XZ plane (y -> -y): every chain's guideway azimuth and
// attachment negated is another chain's, at the same radius (the robot files' 0, 120, 240 deg layout is). Its
// workspace is then mirror-symmetric too: the mirrored chains reach the mirrored cell with mirrored roots, and
// the interference checks are distances, which a mirror keeps. (Floating point may round a cell exactly on a
// limit differently on the two sides; the tests compare the volumes with the reference's.)
bool mirror_symmetric(const CdrParams& p) {
  constexpr double kTwoPi = 6.28318530717958647692;
  auto same_angle = [&](double a, double b) {
    const double d = std::remainder(a - b, kTwoPi);
    return std::abs(d) < 1e-12;
  };
  for (std::size_t i = 0; i < 3; ++i) {
    bool found = false;
    for (std::size_t j = 0; j < 3 && !found; ++j)
      found = same_angle(p.azimuth[j], -p.azimuth[i]) &&
              (p.attach_radius[i] == 0.0 || same_angle(p.attach_angle[j], -p.attach_angle[i])) &&
              p.attach_radius[j] == p.attach_radius[i];
    if (!found) return false;
  }
  return true;
}

}  // namespace

bool cdr_position_feasible(const RobotModel& model, const Vec3& position, bool interference) {
  const auto* m = dynamic_cast<const CdrModel*>(&model);
  if (!m || !position.allFinite()) return false;
  return cdr::cell_reference(*m, cdr::chains(m->description().cdr()), position, interference) == cdr::Cell::inside;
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
  std::vector<std::uint32_t> rejected(rows, 0);  // per row
  const auto* cdr_model = dynamic_cast<const CdrModel*>(&model);
  const auto chains = cdr ? cdr::chains(model.description().cdr()) : std::array<cdr::Chain, 3>{};
  std::vector<cdr::CellClassifier> classifier;  // one per thread (it holds the current height's slider positions)
  if (cdr)
    for (int t = 0; t < threads; ++t) classifier.emplace_back(*cdr_model, out.interference);
  // The fast method on a robot that is its own mirror image in the XZ plane: the row at -y is the row at y.
  const int ny = out.cells[1], y0 = static_cast<int>(std::lround(out.origin.y() / res));
  const bool mirror = cdr && !req.reference && mirror_symmetric(model.description().cdr());
  auto mirrored_from = [&](int iy) {  // the row index this row copies, or -1
    const int from = -2 * y0 - iy;
    return mirror && y0 + iy < 0 && from >= 0 && from < ny ? from : -1;
  };
  auto work = [&](int t) {
    // Rows interleave across threads; each cell depends only on its centre, so results match any thread count.
    for (std::size_t row = static_cast<std::size_t>(t); row < rows && !stop.load(std::memory_order_relaxed);
         row += static_cast<std::size_t>(threads)) {
      const int iy = static_cast<int>(row % static_cast<std::size_t>(out.cells[1]));
      const int iz = static_cast<int>(row / static_cast<std::size_t>(out.cells[1]));
      if (mirrored_from(iy) >= 0) {  // filled in after the others
        rows_done.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      std::uint8_t* cells = &out.inside[row * nx];
      if (cdr && !req.reference) classifier[static_cast<std::size_t>(t)].set_height(out.centre(0, iy, iz).z());
      for (std::size_t ix = 0; ix < nx; ++ix) {
        const Vec3 c = out.centre(static_cast<int>(ix), iy, iz);
        if (cdr) {
          const cdr::Cell v = req.reference ? cdr::cell_reference(*cdr_model, chains, c, out.interference)
                                            : classifier[static_cast<std::size_t>(t)](c);
          cells[ix] = v == cdr::Cell::inside;
          rejected[row] += v == cdr::Cell::interferes;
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
  for (std::size_t row = 0; row < rows; ++row) {
    const int from = mirrored_from(static_cast<int>(row % static_cast<std::size_t>(ny)));
    if (from < 0) continue;
    const std::size_t src = row - row % static_cast<std::size_t>(ny) + static_cast<std::size_t>(from);
    std::copy_n(&out.inside[src * nx], nx, &out.inside[row * nx]);
    rejected[row] = rejected[src];
  }
  for (std::uint8_t v : out.inside) out.count += v;
  for (std::uint32_t r : rejected) out.rejected_by_interference += r;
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
