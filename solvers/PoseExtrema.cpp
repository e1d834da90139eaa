#include "solvers/PoseExtrema.hpp"

#include "solvers/Recheck.hpp"

namespace cdpr {

ExtremaResult poseExtremaOf(const Solver& backend, const ExtremaProblem& problem,
                            const ExtremaQuery& query, const ExtremaAnswer& answer) {
  ExtremaResult r;
  r.backend = backend.name();
  r.ok = true;
  r.seconds = answer.seconds;
  r.evaluations = answer.evaluations;
  r.extrema.resize(problem.robot.dof());
  for (std::size_t t = 0; t < query.targets.size(); ++t) {
    const Target& target = query.targets[t];
    const ExtremumSolution& s = answer.solutions[t];
    if (!s.feasible || s.status != SolveStatus::Converged) {
      r.ok = false;
      r.message =
          target.quantity.name + (target.maximize ? " max: " : " min: ") +
          (s.status != SolveStatus::Converged ? statusName(s.status) + std::string(": ") + s.message
                                              : s.recheck);
    }
    const double value = backend.capabilities().exactValues ? s.value : s.checkedValue;
    ExtremumPoint& reported = target.maximize ? r.extrema[target.quantity.index].max
                                              : r.extrema[target.quantity.index].min;
    reported.value = value;
    reported.point = s.point;
    reported.vertex = problem.box.signsAt(s.point, kBoxTolerance);
    if (s.feasible && s.status == SolveStatus::Converged) reported.note = s.message;
  }
  return r;
}

}  // namespace cdpr
