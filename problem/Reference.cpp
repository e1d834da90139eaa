#include "problem/Reference.hpp"

#include "kinematics/Continuation.hpp"

namespace cdpr {

CableParameters nominalOfBox(const ExtremaProblem& problem) {
  return problem.box.at(problem.nominal.parameters, problem.box.nominalPoint());
}

Reference nominalReference(const ExtremaProblem& problem, const SquareSystem& system) {
  return {system.toScaled(problem.nominal.configuration), nominalOfBox(problem),
          problem.nominal.configuration.pose};
}

Reference referenceAt(const ExtremaProblem& problem, const SquareSystem& system,
                      const Eigen::VectorXd& point, const Reference* near) {
  Reference nominal = nominalReference(problem, system);
  if (!problem.box.hasLengthRegion()) return nominal;
  Reference r;
  r.parameters = problem.box.at(problem.nominal.parameters, problem.box.referencePoint(point));
  auto follow = [&](const Reference& from) {
    r.u = continueBranch(system, from.u, from.parameters, r.parameters);
    r.pose = system.fromScaled(r.u).pose;
    return r;
  };
  if (near) {
    try {
      return follow(*near);
    } catch (const BranchLost&) {
      // From the nominal, which defines the branch.
    }
  }
  return follow(nominal);
}

}  // namespace cdpr
