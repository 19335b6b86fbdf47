#pragma once
// An NLP as the constrained IK states it, free of Ipopt types: the formulations implement it, the Ipopt
// adapter (ipopt_nlp.hpp) consumes it, and tests check its derivatives against finite differences.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace contimo::constrained {

class NlpProblem {
 public:
  virtual ~NlpProblem() = default;
  virtual int n() const = 0;  // variables
  virtual int m() const = 0;  // constraints
  virtual void bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl, Eigen::VectorXd& gu) const = 0;
  virtual Eigen::VectorXd start() const = 0;
  virtual double f(const Eigen::VectorXd& x) const = 0;
  virtual Eigen::VectorXd grad_f(const Eigen::VectorXd& x) const = 0;
  virtual Eigen::VectorXd g(const Eigen::VectorXd& x) const = 0;
  //! Dense constraint Jacobian (m x n); only entries in structure() may be nonzero.
  virtual Eigen::MatrixXd jac(const Eigen::VectorXd& x) const = 0;
  //! Structural nonzeros of the Jacobian (row, column), fixed for the problem's life.
  virtual const std::vector<std::pair<int, int>>& structure() const = 0;
  //! Human name of variable bound j or constraint i, for the active-constraint report.
  virtual std::string variable_name(int j) const = 0;
  virtual std::string constraint_name(int i) const = 0;
};

//! A problem whose constraints and their Jacobian come from one evaluation (they share the chain
//! kinematics): the formulation writes eval(), g() and jac() are its two halves.
class JointlyEvaluatedProblem : public NlpProblem {
 public:
  Eigen::VectorXd g(const Eigen::VectorXd& x) const final {
    Eigen::VectorXd out(m());
    eval(x, &out, nullptr);
    return out;
  }
  Eigen::MatrixXd jac(const Eigen::VectorXd& x) const final {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m(), n());
    eval(x, nullptr, &J);
    return J;
  }

 protected:
  //! Fills the constraint values and/or the dense Jacobian (either may be null; J starts at zero).
  virtual void eval(const Eigen::VectorXd& x, Eigen::VectorXd* g, Eigen::MatrixXd* J) const = 0;
};

}  // namespace contimo::constrained
