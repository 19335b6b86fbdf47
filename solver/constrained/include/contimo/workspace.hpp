#pragma once
//! Workspace analysis by grid sampling: CDR translational workspace volume (actuation, bending and, optionally,
//! tube interference), planar translational workspace at a fixed orientation (area and boundary). Pure C++,
//! deterministic (the same request gives the same cells whatever the thread count), cancellable, with progress.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "contimo/robot_model.hpp"

namespace contimo {

struct WorkspaceRequest {
  double resolution = 0.005;  //!< grid spacing [m]; a cell counts when its centre is feasible
  double phi = 0.0;           //!< planar: platform orientation [rad]
  bool interference = true;   //!< CDR: tubes at least a diameter apart (solver/MODELS.md §2.5)
  int threads = 1;            //!< worker threads for the CDR grid (results do not depend on it)
  //! CDR: every cell by the reference method (all IK roots, then the checks) instead of the fast one that rules
  //! cells out first (the same cells: solver/constrained/README.md "Workspace speed"); for tests and benchmarks.
  bool reference = false;
};

struct WorkspaceProgress {
  std::size_t done = 0, total = 0;  //!< grid rows evaluated, of all rows
  double elapsed_s = 0.0;
  double fraction() const { return total ? static_cast<double>(done) / static_cast<double>(total) : 1.0; }
};
using WorkspaceProgressFn = std::function<void(const WorkspaceProgress&)>;

struct WorkspaceResult {
  Status status = Status::invalid_request;  //!< ok (completed), cancelled or invalid_request
  std::string message;
  RobotType robot = RobotType::cdr;
  double resolution = 0.0, phi = 0.0;
  bool interference = false;
  Vec3 origin = Vec3::Zero();        //!< centre of cell (0, 0, 0) [m]
  std::array<int, 3> cells{};        //!< grid size (planar: nz = 1)
  std::vector<std::uint8_t> inside;  //!< 1 per feasible cell, x fastest, then y, then z
  std::size_t count = 0;             //!< feasible cells
  double measure = 0.0;              //!< CDR volume [m^3]; planar area [m^2]
  std::size_t rejected_by_interference = 0;  //!< CDR: cells within limits that only interference excludes
  double elapsed_s = 0.0;

  Vec3 centre(int ix, int iy, int iz) const {
    return origin + resolution * Vec3(ix, iy, iz);
  }
  bool at(int ix, int iy, int iz) const {
    return inside[(static_cast<std::size_t>(iz) * static_cast<std::size_t>(cells[1]) + static_cast<std::size_t>(iy)) *
                      static_cast<std::size_t>(cells[0]) + static_cast<std::size_t>(ix)] != 0;
  }
  //! Planar: feasible cells with a 4-neighbour outside (the boundary), as cell centres (x, y).
  std::vector<Eigen::Vector2d> boundary() const;
};

//! Samples the workspace. `cancel` (may be null) is polled after every grid row (well under 100 ms);
//! `progress` (may be empty) is called at least every 0.25 s and once at the end. Never throws.
WorkspaceResult analyse_workspace(const RobotModel& model, const WorkspaceRequest& request,
                                  const std::atomic<bool>* cancel = nullptr, const WorkspaceProgressFn& progress = {});

//! The number of grid cells a request samples (memory ~1 byte each, time ~linear in it), without sampling;
//! 0 when the resolution is outside [1e-4, 0.1] m or phi is not finite. For admission limits (the daemon's jobs).
std::uint64_t workspace_cells(const RobotModel& model, const WorkspaceRequest& request);

//! Whether a CDR platform position is in the workspace (limits and, if asked, interference).
bool cdr_position_feasible(const RobotModel& model, const Vec3& position, bool interference);

//! The result as CSV: "x,y,z" (CDR points) or "x,y" (planar boundary), metres, with a header line.
std::string workspace_csv(const WorkspaceResult& r);
//! The result as a self-contained SVG: the planar area, or CDR horizontal slices (up to `slices`).
std::string workspace_svg(const WorkspaceResult& r, int slices = 6);

}  // namespace contimo
