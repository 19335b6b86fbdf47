#pragma once
// One CDR workspace cell: is the platform position P reachable within the limits, and (if asked) free of the
// interferences? Two methods that give the same answer: the reference (every chain's IK roots over all bending
// angles, then the checks) and the fast one the workspace grid uses, which first rules out, without refining a
// single root, the cells where some chain has no root that the limits could admit (cdr_cells.cpp says why that
// is exact). Internal header of the workspace library.

#include <array>

#include "cdr_geometry.hpp"
#include "cdr_model.hpp"

namespace contimo::cdr {

//! What a cell is: outside the limits, inside (feasible), or inside the limits but every root combination
//! interferes.
enum class Cell { outside = 0, inside = 1, interferes = 2 };

//! The reference: chain_roots over [0, pi] for every chain, then the interference checks.
Cell cell_reference(const CdrModel& m, const std::array<Chain, 3>& chains, const Vec3& P, bool interference);

//! The fast method, for cells on horizontal lines: set_height once per line of cells at that height, then ask
//! per cell. Allocation-free; one per thread.
class CellClassifier {
 public:
  CellClassifier(const CdrModel& m, bool interference);
  //! Precomputes the slider positions at every bending-grid angle for platform height z.
  void set_height(double z);
  //! No cell at this height can be inside the limits: no bending angle within the limit puts a slider within
  //! its travel.
  bool height_empty() const { return empty_; }
  //! The cell at P (P.z() the height last set); always equal to cell_reference's answer.
  Cell operator()(const Vec3& P) const;

 private:
  // Whether chain i, for attachment point c, has no root within the limits, surely has one, or may have one
  // (only refining the roots tells), judged from chain_roots' own grid values.
  enum class Reach { none, maybe, sure };
  Reach chain_reach(std::size_t i, const Vec3& c) const;

  const CdrModel& m_;
  const CdrParams& p_;
  std::array<Chain, 3> chains_;
  bool interference_;
  double inv_sin_ = 0.0, h_at_limit_ = 0.0;
  std::array<double, CdrModel::kGrid + 1> q_{};  // slider position at theta_k for the height set
  int first_ = 0, last_ = 0;          // grid values to look at: indices first_..last_
  int sure_from_ = 0, sure_to_ = -1;  // grid angles within the limits
  double theta_lo_ = 0.0, theta_hi_ = 0.0;  // the bending angles a root within the limits can have
  bool empty_ = false;
};

}  // namespace contimo::cdr
