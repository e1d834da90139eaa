#include "kinematics/DampedNewton.hpp"

#include <Eigen/LU>
#include <cmath>

#include "model/ModelError.hpp"

namespace cdpr {

NewtonReport dampedNewton(const NewtonSystem& system, Eigen::VectorXd& u,
                          const NewtonOptions& options) {
  NewtonReport report;
  Eigen::VectorXd H, Htrial, step, trial;
  Eigen::MatrixXd J;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  for (int i : system.positive)
    if (!(u[i] > 0)) {
      report.message = "the start has a non-positive value where one must stay positive (index " +
                       std::to_string(i) + "): a cable would push";
      return report;
    }
  for (int it = 0; it < options.maxIterations; ++it) {
    report.iterations = it;
    system.linearize(u, H, J);
    const double r = H.lpNorm<Eigen::Infinity>();
    report.residual = r;
    if (!std::isfinite(r)) {
      report.message = "the residual is not finite";
      return report;
    }
    if (r <= options.residualTolerance * 1e-2) {
      report.converged = true;
      return report;
    }
    lu.compute(J);
    if (!(lu.rcond() > options.singularRcond)) {
      report.message = "the Jacobian is singular (rcond " + messageNumber(lu.rcond()) + ")";
      return report;
    }
    step = -lu.solve(H);

    double alpha = 1.0;
    for (int i : system.positive)
      if (step[i] < 0) alpha = std::min(alpha, options.boundaryFraction * u[i] / -step[i]);

    // Natural monotonicity test (Deuflhard): the simplified Newton correction at the trial
    // point, lu.solve(H(trial)), must be smaller than the step. Unlike the residual norm it
    // does not depend on how the equations are scaled, which stiff cables make uneven.
    const double size = step.lpNorm<Eigen::Infinity>();
    bool accepted = false;
    double rTrial = r;
    for (; alpha >= options.minimumDamping; alpha *= 0.5) {
      trial = u + alpha * step;
      system.residual(trial, Htrial);
      rTrial = Htrial.lpNorm<Eigen::Infinity>();
      if (!std::isfinite(rTrial)) continue;
      if (rTrial <= options.residualTolerance ||
          lu.solve(Htrial).lpNorm<Eigen::Infinity>() <= (1.0 - 0.25 * alpha) * size) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      report.message = "the line search failed (residual " + std::to_string(r) + ")";
      return report;
    }
    u = trial;
    report.residual = rTrial;
    if (alpha == 1.0 && step.lpNorm<Eigen::Infinity>() <= options.stepTolerance) {
      report.iterations = it + 1;
      report.converged = rTrial <= options.residualTolerance;
      if (!report.converged) report.message = "stalled at residual " + messageNumber(rTrial);
      return report;
    }
  }
  report.iterations = options.maxIterations;
  report.converged = report.residual <= options.residualTolerance;
  if (!report.converged)
    report.message = "no convergence in " + std::to_string(options.maxIterations) + " iterations";
  return report;
}

}  // namespace cdpr
