#include "solvers/formulations/BranchEvaluator.hpp"

#include <Eigen/LU>

#include "kinematics/Continuation.hpp"

namespace cdpr {

BranchEvaluator::BranchEvaluator(const ExtremaProblem& problem, Quantity quantity,
                                 Evaluations& counts)
    : problem_(problem),
      quantity_(std::move(quantity)),
      counts_(counts),
      system_(problem.robot, problem.nominal.scaling),
      u_(system_.toScaled(problem.nominal.configuration)),
      at_(problem.nominal.parameters),
      reference_(nominalReference(problem, system_)) {}

Eigen::VectorXd BranchEvaluator::implicitGradient(const Eigen::VectorXd& u,
                                                  const CableParameters& p,
                                                  const Eigen::VectorXd& du,
                                                  const Eigen::VectorXd& dp) const {
  Eigen::VectorXd h;
  Eigen::MatrixXd Hu, Hp;
  system_.linearize(u, p, h, Hu, &Hp);
  const Eigen::VectorXd lambda = Hu.transpose().partialPivLu().solve(du);
  return dp - Hp.transpose() * lambda;
}

double BranchEvaluator::value(const Eigen::VectorXd& point, Eigen::VectorXd* gradient) {
  const CableParameters p = problem_.box.at(problem_.nominal.parameters, point);
  ++counts_.branch;
  try {
    u_ = continueBranch(system_, u_, at_, p);
  } catch (const BranchLost&) {
    // From the last point the path may leave the branch's domain; from the nominal it is the
    // definition of the branch.
    u_ = continueBranch(system_, system_.toScaled(problem_.nominal.configuration),
                        problem_.nominal.parameters, p);
  }
  at_ = p;
  // A tension needs no reference: following one would be a second continuation for nothing.
  const bool fromReference = measuredFromReference(problem_, quantity_);
  if (fromReference) {
    ++counts_.branch;
    reference_ = referenceAt(problem_, system_, point, &reference_);
  }
  ++counts_.objective;
  Eigen::VectorXd du, dp;
  const double q = quantityAt(system_, quantity_, u_, p, reference_.pose, gradient ? &du : nullptr,
                              gradient ? &dp : nullptr);
  if (gradient) {
    ++counts_.gradient;
    const Eigen::VectorXd full = implicitGradient(u_, p, du, dp);
    const std::vector<double> g = problem_.box.toCoordinates(full, problem_.box.familySlope(point));
    *gradient = Eigen::Map<const Eigen::VectorXd>(g.data(), static_cast<Eigen::Index>(g.size()));
    if (fromReference) {
      // The reference moves with the region's lengths only: d(X - X_ref)/dr = dX/dr - dX_ref/dr.
      const Eigen::VectorXd referenceFull = implicitGradient(reference_.u, reference_.parameters,
                                                             du, Eigen::VectorXd::Zero(dp.size()));
      for (int j = 0; j < problem_.box.size(); ++j)
        if (problem_.box[j].region) (*gradient)[j] -= referenceFull[problem_.box.column(j)];
    }
  }
  return q;
}

}  // namespace cdpr
