#include "cdr_geometry.hpp"
#include "formulations.hpp"

namespace contimo::constrained {
namespace {

using Eigen::VectorXd;

class CdrProblem final : public JointlyEvaluatedProblem {
 public:
  CdrProblem(const CdrParams& p, const ConstrainedIkRequest& r, VectorXd start)
      : p_(p), chains_(cdr::chains(p)), target_(r.target), seed_(r.seed.value_or(start.segment<3>(3))),
        seed_weight_(r.seed ? r.options.seed_weight : 0.0), interference_(r.options.interference),
        min_singularity_(r.options.min_singularity), start_(std::move(start)) {
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) {  // closure row 3i+k: P_k, q_i, w_i
        structure_.emplace_back(3 * i + k, k);
        structure_.emplace_back(3 * i + k, 3 + i);
        structure_.emplace_back(3 * i + k, 6 + 2 * i);
        structure_.emplace_back(3 * i + k, 7 + 2 * i);
      }
    }
    for (int i = 0; i < 3; ++i) {  // bending row 9+i: w_i
      structure_.emplace_back(9 + i, 6 + 2 * i);
      structure_.emplace_back(9 + i, 7 + 2 * i);
    }
    if (interference_)
      for (int k = 0; k < 3; ++k)
        for (int c : {kPairs[k][0], kPairs[k][1]})
          for (int v : {3 + c, 6 + 2 * c, 7 + 2 * c}) structure_.emplace_back(12 + k, v);
    if (min_singularity_ > 0.0)
      for (int i = 0; i < 3; ++i) {
        structure_.emplace_back(sing_row() + i, 6 + 2 * i);
        structure_.emplace_back(sing_row() + i, 7 + 2 * i);
      }
  }

  int n() const override { return 12; }
  int m() const override { return sing_row() + (min_singularity_ > 0.0 ? 3 : 0); }

  void bounds(VectorXd& xl, VectorXd& xu, VectorXd& gl, VectorXd& gu) const override {
    xl = VectorXd::Constant(12, -1e20);
    xu = VectorXd::Constant(12, 1e20);
    xl.segment<3>(3).setConstant(p_.q_min);
    xu.segment<3>(3).setConstant(p_.q_max);
    gl = VectorXd::Zero(m());
    gu = VectorXd::Zero(m());
    gl.segment<3>(9).setZero();
    gu.segment<3>(9).setConstant(p_.max_bending * p_.max_bending);
    if (interference_) gu.segment<3>(12).setConstant(1e20);
    if (min_singularity_ > 0.0) {
      gl.segment<3>(sing_row()).setConstant(min_singularity_ * min_singularity_);
      gu.segment<3>(sing_row()).setConstant(1e20);
    }
  }
  VectorXd start() const override { return start_; }

  double f(const VectorXd& x) const override {
    const double k = 1.0 / (kLengthScale * kLengthScale);
    return k * ((x.head<3>() - target_).squaredNorm() + seed_weight_ * (x.segment<3>(3) - seed_).squaredNorm());
  }
  VectorXd grad_f(const VectorXd& x) const override {
    const double k = 2.0 / (kLengthScale * kLengthScale);
    VectorXd gr = VectorXd::Zero(12);
    gr.head<3>() = k * (x.head<3>() - target_);
    gr.segment<3>(3) = k * seed_weight_ * (x.segment<3>(3) - seed_);
    return gr;
  }

  const std::vector<std::pair<int, int>>& structure() const override { return structure_; }

  std::string variable_name(int j) const override {
    if (j >= 3 && j < 6) return "actuation q" + std::to_string(j - 2);
    return "variable " + std::to_string(j);
  }
  std::string constraint_name(int i) const override {
    if (i < 9) return "closure of chain " + std::to_string(i / 3 + 1);
    if (i < 12) return "bending " + std::to_string(i - 8);
    if (i >= sing_row()) return "singularity " + std::to_string(i - sing_row() + 1);
    return "interference " + std::to_string(kPairs[i - 12][0] + 1) + "-" + std::to_string(kPairs[i - 12][1] + 1);
  }

 private:
  static constexpr int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  int sing_row() const { return interference_ ? 15 : 12; }

  void eval(const VectorXd& x, VectorXd* g, Eigen::MatrixXd* J) const override {
    const Vec3 P = x.head<3>();
    std::array<cdr::TubeAxis, 3> axes;
    for (int i = 0; i < 3; ++i) {
      const cdr::Chain& c = chains_[static_cast<std::size_t>(i)];
      const double q = x(3 + i);
      const cdr::Vec2 w = x.segment<2>(6 + 2 * i);
      cdr::Mat33 d;
      const Vec3 tip = cdr::tip(p_, c, q, w, J ? &d : nullptr);
      if (g) {
        g->segment<3>(3 * i) = tip - c.attach - P;
        (*g)(9 + i) = w.squaredNorm();
      }
      if (J) {
        J->block<3, 3>(3 * i, 0) = -Eigen::Matrix3d::Identity();
        J->block<3, 1>(3 * i, 3 + i) = d.col(0);
        J->block<3, 2>(3 * i, 6 + 2 * i) = d.rightCols<2>();
        J->block<1, 2>(9 + i, 6 + 2 * i) = 2.0 * w.transpose();
      }
      if (interference_) axes[static_cast<std::size_t>(i)] = cdr::tube_axis(p_, c, q, w);
      if (min_singularity_ > 0.0) {
        // b^2 >= s^2: the measure's sign is fixed within a working mode, its size is what matters.
        Eigen::RowVector2d gb;
        const double b = cdr::serial_measure(p_, c, w, J ? &gb : nullptr);
        if (g) (*g)(sing_row() + i) = b * b;
        if (J) J->block<1, 2>(sing_row() + i, 6 + 2 * i) = 2.0 * b * gb;
      }
    }
    if (!interference_) return;
    for (int k = 0; k < 3; ++k) {
      const int a = kPairs[k][0], b = kPairs[k][1];
      Eigen::RowVector3d ga, gb;
      const double c = cdr::tube_clearance(p_, axes[static_cast<std::size_t>(a)], axes[static_cast<std::size_t>(b)],
                                           J ? &ga : nullptr, J ? &gb : nullptr);
      if (g) (*g)(12 + k) = c;
      if (J) {
        (*J)(12 + k, 3 + a) = ga(0);
        J->block<1, 2>(12 + k, 6 + 2 * a) = ga.tail<2>();
        (*J)(12 + k, 3 + b) = gb(0);
        J->block<1, 2>(12 + k, 6 + 2 * b) = gb.tail<2>();
      }
    }
  }

  const CdrParams& p_;
  std::array<cdr::Chain, 3> chains_;
  Vec3 target_, seed_;
  double seed_weight_;
  bool interference_;
  double min_singularity_;
  VectorXd start_;
  std::vector<std::pair<int, int>> structure_;
};

}  // namespace

std::unique_ptr<NlpProblem> make_cdr_problem(const CdrParams& p, const ConstrainedIkRequest& request,
                                             const VectorXd& start) {
  return std::make_unique<CdrProblem>(p, request, start);
}

VectorXd cdr_start(const Solution& s) {
  VectorXd x(12);
  x.head<3>() = s.pose;
  x.segment<3>(3) = s.actuation;
  for (int i = 0; i < 3; ++i)
    x.segment<2>(6 + 2 * i) = s.bending_angle(i) * cdr::Vec2(std::cos(s.bending_plane(i)), std::sin(s.bending_plane(i)));
  return x;
}

}  // namespace contimo::constrained
